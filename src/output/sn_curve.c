/*
 * sn_curve.c — the S–N curve of EN 1993-1-9 §7 (Fig. 7.1, eqs. 7.1–7.3) with the partial
 * factors of §3, and Palmgren–Miner damage (src/MODEL.md "Fatigue"):
 *   Δσ_D = Δσ_C (N_C/N_D)^(1/m1),  Δσ_L = Δσ_D (N_D/N_L)^(1/m2),  r = γ_Mf γ_Ff Δσ:
 *   N = N_C (Δσ_C/r)^m1 for r >= Δσ_D;  N_D (Δσ_D/r)^m2 for Δσ_L <= r < Δσ_D;  ∞ below;
 *   D = Σ n_i / N_i.
 * (γ_Ff Δσ against the curve divided by γ_Mf is r against the curve itself.)
 */
#include "output/sn_curve.h"

#include <math.h>

#include "base/error.h"

ttbi_sn_curve sn_curve_en1993(double delta_sigma_C_Pa, double gamma_Ff, double gamma_Mf)
{
    return (ttbi_sn_curve){.delta_sigma_C_Pa = delta_sigma_C_Pa, .m1 = 3.0, .m2 = 5.0,
                           .N_D = 5e6, .N_L = 1e8, .gamma_Ff = gamma_Ff, .gamma_Mf = gamma_Mf};
}

static ttbi_status member_error(ttbi_error *err, const char *fn, const char *member, double v,
                                const char *expected)
{
    error_set(err, NULL, 0, 0, "%s: c->%s is %g; expected %s", fn, member, v, expected);
    return TTBI_ERR_INPUT;
}

static int positive_finite(double v)
{
    return v > 0.0 && isfinite(v);
}

ttbi_status sn_curve_check(const ttbi_sn_curve *c, const char *fn, ttbi_error *err)
{
    if (!positive_finite(c->delta_sigma_C_Pa))
        return member_error(err, fn, "delta_sigma_C_Pa", c->delta_sigma_C_Pa,
                            "a positive finite detail category in Pa");
    if (!positive_finite(c->m1)) return member_error(err, fn, "m1", c->m1, "a positive slope");
    if (!positive_finite(c->m2)) return member_error(err, fn, "m2", c->m2, "a positive slope");
    if (!positive_finite(c->N_D))
        return member_error(err, fn, "N_D", c->N_D, "a positive finite number of cycles");
    if (!(c->N_L > c->N_D))
        return member_error(err, fn, "N_L", c->N_L, "more cycles than N_D (or INFINITY)");
    if (!(c->gamma_Ff >= 1.0 && isfinite(c->gamma_Ff)))
        return member_error(err, fn, "gamma_Ff", c->gamma_Ff, "a finite partial factor >= 1");
    if (!(c->gamma_Mf >= 1.0 && isfinite(c->gamma_Mf)))
        return member_error(err, fn, "gamma_Mf", c->gamma_Mf, "a finite partial factor >= 1");
    return TTBI_OK;
}

double sn_curve_limit_D_Pa(const ttbi_sn_curve *c)
{
    return c->delta_sigma_C_Pa * pow(TTBI_SN_N_C / c->N_D, 1.0 / c->m1);
}

double sn_curve_cutoff_L_Pa(const ttbi_sn_curve *c)
{
    return sn_curve_limit_D_Pa(c) * pow(c->N_D / c->N_L, 1.0 / c->m2);
}

double sn_curve_cycles(const ttbi_sn_curve *c, double range_Pa)
{
    const double r = c->gamma_Mf * c->gamma_Ff * range_Pa, limit_D = sn_curve_limit_D_Pa(c);
    if (r >= limit_D) return TTBI_SN_N_C * pow(c->delta_sigma_C_Pa / r, c->m1);
    if (r > 0.0 && r >= sn_curve_cutoff_L_Pa(c)) return c->N_D * pow(limit_D / r, c->m2);
    return INFINITY;
}

double sn_miner_damage(const ttbi_sn_curve *c, const ttbi_cycle *cycles, size_t n)
{
    double sum = 0.0, compensation = 0.0;
    for (size_t i = 0; i < n; i++) {
        double term = cycles[i].count / sn_curve_cycles(c, cycles[i].range);
        double t = sum + term;
        compensation += fabs(sum) >= fabs(term) ? (sum - t) + term : (term - t) + sum;
        sum = t;
    }
    return sum + compensation;
}
