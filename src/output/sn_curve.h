/*
 * sn_curve.h — S–N curves of EN 1993-1-9 and Palmgren–Miner damage (internal; src/MODEL.md
 * "Fatigue").  The curve is ttbi.h's ttbi_sn_curve; these functions take a checked one.
 */
#ifndef TTBI_SN_CURVE_H
#define TTBI_SN_CURVE_H

#include <stddef.h>

#include "ttbi.h"

/* The EN 1993-1-9 curve of detail category delta_sigma_C_Pa (m1 3, m2 5, N_D 5·10⁶, N_L 10⁸). */
ttbi_sn_curve sn_curve_en1993(double delta_sigma_C_Pa, double gamma_Ff, double gamma_Mf);
/* TTBI_ERR_INPUT, with a message "FN: c->MEMBER is V; expected ...", unless Δσ_C > 0, m1, m2 > 0
 * and N_D > 0 are finite, N_L > N_D (INFINITY allowed) and both γ >= 1 and finite. */
ttbi_status sn_curve_check(const ttbi_sn_curve *c, const char *fn, ttbi_error *err);
/* The constant-amplitude limit Δσ_D = Δσ_C (N_C/N_D)^(1/m1) and the cut-off
 * Δσ_L = Δσ_D (N_D/N_L)^(1/m2) (0 for N_L = INFINITY), in Pa, of the curve without factors. */
double sn_curve_limit_D_Pa(const ttbi_sn_curve *c);
double sn_curve_cutoff_L_Pa(const ttbi_sn_curve *c);
/* Cycles to failure of the range range_Pa >= 0 (INFINITY below the cut-off). */
double sn_curve_cycles(const ttbi_sn_curve *c, double range_Pa);
/* Σ count_i / N(range_i) of n cycles, summed with Neumaier's compensation. */
double sn_miner_damage(const ttbi_sn_curve *c, const ttbi_cycle *cycles, size_t n);

#endif
