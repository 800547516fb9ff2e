/*
 * lowpass.c — the second-order Butterworth low-pass (lowpass.h): H(z) of the bilinear transform
 * with K = tan(π f_c Δt) (the cut-off pre-warped) and Q = 1/√2,
 *   b0 = b2 = K² / (1 + √2 K + K²),  b1 = 2 b0,
 *   a1 = 2 (K² − 1) / (1 + √2 K + K²),  a2 = (1 − √2 K + K²) / (1 + √2 K + K²),
 * |H|² = 1 / (1 + (tan(π f Δt) / K)⁴): ½ at f_c (−3 dB), −12 dB per octave beyond.
 * Causal: direct form I, sample by sample.  Zero-phase (ttbi_lowpass_zero_phase): transposed
 * direct form II forward and then backward, each pass starting from the steady state of its
 * first sample (no start-up transient for a history away from zero; a constant is kept
 * exactly); the magnitude is |H|² (−6 dB at f_c, −24 dB per octave beyond), the phase zero.
 */
#include "output/lowpass.h"

#include <math.h>
#include <string.h>

#include "base/error.h"

void lowpass_init(lowpass *f, double cutoff_Hz, double sample_dt_s)
{
    memset(f, 0, sizeof *f);
    if (cutoff_Hz <= 0.0 || cutoff_Hz >= 0.5 / sample_dt_s) return; /* none, or above Nyquist */
    double K = tan(M_PI * cutoff_Hz * sample_dt_s), q = M_SQRT2;
    double norm = 1.0 / (1.0 + q * K + K * K);
    f->b0 = K * K * norm;
    f->b1 = 2.0 * f->b0;
    f->b2 = f->b0;
    f->a1 = 2.0 * (K * K - 1.0) * norm;
    f->a2 = (1.0 - q * K + K * K) * norm;
    f->active = 1;
}

double lowpass_step(lowpass *f, double x)
{
    if (!f->active) return x;
    double y = f->b0 * x + f->b1 * f->x1 + f->b2 * f->x2 - f->a1 * f->y1 - f->a2 * f->y2;
    f->x2 = f->x1;
    f->x1 = x;
    f->y2 = f->y1;
    f->y1 = y;
    return y;
}

/* One pass over x[first], x[first ± stride], … (n samples; backward when reverse), in
 * transposed direct form II: the departure from the first sample c filtered from rest, and c
 * added back — the filter started in its steady state at c, and a constant kept exactly. */
static void pass(const lowpass *f, double *x, size_t n, size_t stride, int reverse)
{
    size_t first = reverse ? (n - 1) * stride : 0;
    double c = x[first], z1 = 0.0, z2 = 0.0;
    for (size_t i = 0; i < n; i++) {
        double *xi = &x[reverse ? first - i * stride : i * stride];
        double in = *xi - c, out = f->b0 * in + z1;
        z1 = f->b1 * in - f->a1 * out + z2;
        z2 = f->b2 * in - f->a2 * out;
        *xi = out + c;
    }
}

ttbi_status ttbi_lowpass_zero_phase(double *x, size_t n, size_t stride, double cutoff_Hz,
                                    double dt_s, ttbi_error *err)
{
    error_clear(err);
    if (x == NULL && n > 0) {
        error_set(err, NULL, 0, 0, "ttbi_lowpass_zero_phase: x is NULL");
        return TTBI_ERR_INPUT;
    }
    if (stride == 0) {
        error_set(err, NULL, 0, 0, "ttbi_lowpass_zero_phase: stride is 0; expected 1 or more");
        return TTBI_ERR_INPUT;
    }
    if (!(cutoff_Hz > 0.0) || !(dt_s > 0.0) || !isfinite(cutoff_Hz) || !isfinite(dt_s)) {
        error_set(err, NULL, 0, 0, "ttbi_lowpass_zero_phase: cutoff_Hz = %g and dt_s = %g; "
                  "expected both positive and finite", cutoff_Hz, dt_s);
        return TTBI_ERR_INPUT;
    }
    lowpass f;
    lowpass_init(&f, cutoff_Hz, dt_s);
    if (n < 2 || !f.active) return TTBI_OK;
    pass(&f, x, n, stride, 0);
    pass(&f, x, n, stride, 1);
    return TTBI_OK;
}
