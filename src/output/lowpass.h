/*
 * lowpass.h — the library's one low-pass filter (internal): a second-order Butterworth section
 * by the bilinear transform with the cut-off pre-warped, run causally sample by sample on the
 * filtered probes, the deck envelope and the ride comfort (src/MODEL.md "Integration": EN 1990
 * A2 judges deck acceleration up to a cut-off), or forward and backward without phase shift
 * (ttbi_lowpass_zero_phase of ttbi.h, for comparing histories).
 */
#ifndef TTBI_LOWPASS_H
#define TTBI_LOWPASS_H

typedef struct {
    double b0, b1, b2, a1, a2; /* biquad coefficients (a0 = 1) */
    double x1, x2, y1, y2;     /* past inputs and outputs */
    int active;                /* 0: no filter (no cut-off, or one at or above Nyquist) */
} lowpass;

/* The section at cutoff_Hz for samples sample_dt_s apart, at rest; inactive (the identity) for
 * a cut-off not positive or at or above the Nyquist frequency 1 / (2 sample_dt_s). */
void lowpass_init(lowpass *f, double cutoff_Hz, double sample_dt_s);
/* The filtered value of the next sample x (direct form I). */
double lowpass_step(lowpass *f, double x);

#endif
