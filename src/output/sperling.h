/*
 * sperling.h — Sperling's ride index (Wertungszahl) of a vertical acceleration record
 * (internal; cases/README.md "checks" gives the formula and its source).
 */
#ifndef TTBI_SPERLING_H
#define TTBI_SPERLING_H

/* The vertical frequency weighting F(f) of the index (GB 5599): 0.325 f² for 0.5–5.9 Hz, 400/f²
 * for 5.9–20 Hz, 1 above 20 Hz, 0 outside 0.5–40 Hz. */
double sperling_weight_vertical(double f_Hz);
/* Wz = 0.896 (Σ_j A_j³ F(f_j) / f_j)^(1/10) over the harmonics of a record of n samples a_m_s2
 * at dt_s (its mean removed), A_j the amplitude of harmonic j = f_j n dt in cm/s².  0 for a
 * record of fewer than 4 samples. */
double sperling_index(const double *a_m_s2, long n, double dt_s);

#endif
