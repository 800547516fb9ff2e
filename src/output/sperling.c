/*
 * sperling.c — Sperling's ride index of a record (README "Code checks"): the single-harmonic index
 * W = 0.896 (A³ F(f) / f)^(1/10), A in cm/s², combined over the harmonics of the record as
 * Wz = (Σ W_j¹⁰)^(1/10) (GB 5599; Sperling's Wertungszahl).  The harmonics come from a direct
 * DFT over the weighted band 0.5–40 Hz only (a few hundred bins, once per record at the end of
 * a run): A_j = 2 |X_j| / n.
 */
#include "output/sperling.h"

#include <math.h>

double sperling_weight_vertical(double f_Hz)
{
    if (f_Hz < 0.5 || f_Hz > 40.0) return 0.0;
    if (f_Hz < 5.9) return 0.325 * f_Hz * f_Hz;
    if (f_Hz < 20.0) return 400.0 / (f_Hz * f_Hz);
    return 1.0;
}

/* Amplitude (same unit as a) of harmonic j of the zero-mean record. */
static double harmonic_amplitude(const double *a, long n, double mean, long j)
{
    double re = 0.0, im = 0.0, step = -2.0 * M_PI * (double)j / (double)n;
    double c = 1.0, s = 0.0, cs = cos(step), sn = sin(step);
    for (long i = 0; i < n; i++) {
        re += (a[i] - mean) * c;
        im += (a[i] - mean) * s;
        double c2 = c * cs - s * sn; /* e^{i(i+1)step} by rotation */
        s = c * sn + s * cs;
        c = c2;
    }
    return 2.0 * hypot(re, im) / (double)n;
}

double sperling_index(const double *a_m_s2, long n, double dt_s)
{
    if (n < 4 || !(dt_s > 0.0)) return 0.0;
    double mean = 0.0;
    for (long i = 0; i < n; i++) mean += a_m_s2[i];
    mean /= (double)n;
    const double df_Hz = 1.0 / ((double)n * dt_s);
    double sum = 0.0;
    for (long j = 1; j < n / 2; j++) {
        double f = (double)j * df_Hz, F = sperling_weight_vertical(f);
        if (F == 0.0) {
            if (f > 40.0) break;
            continue;
        }
        double A_cm_s2 = 100.0 * harmonic_amplitude(a_m_s2, n, mean, j);
        sum += A_cm_s2 * A_cm_s2 * A_cm_s2 * F / f;
    }
    return 0.896 * pow(sum, 0.1);
}
