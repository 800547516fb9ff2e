/*
 * test_lowpass.c — the one low-pass filter (src/output/lowpass.c) against its closed form: the
 * second-order Butterworth section by the bilinear transform has |H(f)|² = 1 / (1 + (tan(π f Δt)
 * / tan(π f_c Δt))⁴), ½ at the cut-off.  The causal step (filtered probes) passes a long sine
 * with amplitude |H|; the zero-phase filter of ttbi.h with |H|² and no phase shift, a constant
 * unchanged, strided columns alone; its argument checks.
 */
#include <stdlib.h>
#include <string.h>

#include "assert_close.h"
#include "output/lowpass.h"
#include "ttbi.h"

#define DT_S 1e-3
#define CUTOFF_HZ 10.0

enum { N_SAMPLES = 40000, EDGE = 4000 }; /* 40 s; the first and last 4 s are not judged */

static double gain_squared(double f_Hz)
{
    double r = tan(M_PI * f_Hz * DT_S) / tan(M_PI * CUTOFF_HZ * DT_S);
    return 1.0 / (1.0 + r * r * r * r);
}

/* Amplitude of y's sin(2π f t) and cos(2π f t) parts over the judged samples (a whole number of
 * periods for the frequencies used here). */
static void projection(const double *y, size_t stride, double f_Hz, double *in_phase,
                       double *quadrature)
{
    double s = 0.0, c = 0.0;
    for (size_t i = EDGE; i < N_SAMPLES - EDGE; i++) {
        double w = 2.0 * M_PI * f_Hz * (double)i * DT_S;
        s += y[i * stride] * sin(w);
        c += y[i * stride] * cos(w);
    }
    *in_phase = 2.0 * s / (N_SAMPLES - 2 * EDGE);
    *quadrature = 2.0 * c / (N_SAMPLES - 2 * EDGE);
}

static double *sine(double f_Hz)
{
    double *x = malloc(N_SAMPLES * sizeof *x);
    assert_non_null(x);
    for (size_t i = 0; i < N_SAMPLES; i++) x[i] = sin(2.0 * M_PI * f_Hz * (double)i * DT_S);
    return x;
}

static void test_zero_phase_magnitude_and_phase(void **state)
{
    (void)state;
    const double f_Hz[] = {CUTOFF_HZ, CUTOFF_HZ / 20.0, 2.0 * CUTOFF_HZ};
    for (size_t k = 0; k < sizeof f_Hz / sizeof *f_Hz; k++) {
        double *x = sine(f_Hz[k]), a, b;
        ttbi_error err;
        assert_int_equal(ttbi_lowpass_zero_phase(x, N_SAMPLES, 1, CUTOFF_HZ, DT_S, &err), TTBI_OK);
        projection(x, 1, f_Hz[k], &a, &b);
        if (k == 0) assert_close(a, 0.5, 0.0, 1e-3);           /* |H|² = ½ at the cut-off */
        if (k == 1) assert_close(a, 1.0, 0.0, 1e-4);           /* passed far below it */
        assert_close(a, gain_squared(f_Hz[k]), 0.0, 1e-4);     /* 0.5, 1 − 6e-6, 0.059 */
        assert_close(b, 0.0, 0.0, 1e-4);                       /* no phase shift */
        free(x);
    }
}

/* The causal section of the filtered probes: amplitude |H| = √½ at the cut-off, lagging by 90°
 * (the phase of a second-order Butterworth section there). */
static void test_causal_step_at_the_cutoff(void **state)
{
    (void)state;
    double *x = sine(CUTOFF_HZ), a, b;
    lowpass f;
    lowpass_init(&f, CUTOFF_HZ, DT_S);
    assert_true(f.active);
    for (size_t i = 0; i < N_SAMPLES; i++) x[i] = lowpass_step(&f, x[i]);
    projection(x, 1, CUTOFF_HZ, &a, &b);
    assert_close(hypot(a, b), sqrt(0.5), 0.0, 1e-4);
    assert_close(a, 0.0, 0.0, 1e-3); /* sin(ωt − 90°) = −cos(ωt) */
    assert_close(b, -sqrt(0.5), 0.0, 1e-3);
    free(x);
    lowpass_init(&f, 600.0, DT_S); /* above the Nyquist frequency: none */
    assert_false(f.active);
    assert_close(lowpass_step(&f, 0.25), 0.25, 0.0, 0.0);
}

static void test_zero_phase_keeps_a_constant(void **state)
{
    (void)state;
    const double values[] = {0.0, 1.0, -3.7, 2.5e-3};
    double x[1000];
    for (size_t k = 0; k < sizeof values / sizeof *values; k++) {
        for (size_t i = 0; i < 1000; i++) x[i] = values[k];
        assert_int_equal(ttbi_lowpass_zero_phase(x, 1000, 1, CUTOFF_HZ, DT_S, NULL), TTBI_OK);
        for (size_t i = 0; i < 1000; i++) assert_close(x[i], values[k], 0.0, 0.0);
    }
}

/* Column 1 of two interleaved columns: filtered as if alone; column 0 untouched. */
static void test_zero_phase_strided(void **state)
{
    (void)state;
    double *alone = sine(2.0 * CUTOFF_HZ), *pair = malloc(2 * N_SAMPLES * sizeof *pair);
    assert_non_null(pair);
    for (size_t i = 0; i < N_SAMPLES; i++) {
        pair[2 * i] = (double)i;
        pair[2 * i + 1] = alone[i];
    }
    assert_int_equal(ttbi_lowpass_zero_phase(alone, N_SAMPLES, 1, CUTOFF_HZ, DT_S, NULL), TTBI_OK);
    assert_int_equal(ttbi_lowpass_zero_phase(pair + 1, N_SAMPLES, 2, CUTOFF_HZ, DT_S, NULL),
                     TTBI_OK);
    for (size_t i = 0; i < N_SAMPLES; i++) {
        assert_close(pair[2 * i], (double)i, 0.0, 0.0);
        assert_close(pair[2 * i + 1], alone[i], 0.0, 0.0);
    }
    free(alone);
    free(pair);
}

static void test_zero_phase_arguments(void **state)
{
    (void)state;
    ttbi_error err;
    assert_int_equal(ttbi_lowpass_zero_phase(NULL, 10, 1, CUTOFF_HZ, DT_S, &err), TTBI_ERR_INPUT);
    assert_string_equal(err.message, "ttbi_lowpass_zero_phase: x is NULL");
    assert_int_equal(ttbi_lowpass_zero_phase(NULL, 0, 1, CUTOFF_HZ, DT_S, &err), TTBI_OK);
    assert_string_equal(err.message, "");
    double x[4] = {1.0, -2.0, 3.0, 0.5}, copy[4];
    memcpy(copy, x, sizeof x);
    assert_int_equal(ttbi_lowpass_zero_phase(x, 4, 0, CUTOFF_HZ, DT_S, &err), TTBI_ERR_INPUT);
    assert_int_equal(ttbi_lowpass_zero_phase(x, 4, 1, 0.0, DT_S, &err), TTBI_ERR_INPUT);
    assert_int_equal(ttbi_lowpass_zero_phase(x, 4, 1, NAN, DT_S, &err), TTBI_ERR_INPUT);
    assert_int_equal(ttbi_lowpass_zero_phase(x, 4, 1, CUTOFF_HZ, -DT_S, &err), TTBI_ERR_INPUT);
    /* at or above the Nyquist frequency (500 Hz here): unchanged */
    assert_int_equal(ttbi_lowpass_zero_phase(x, 4, 1, 500.0, DT_S, &err), TTBI_OK);
    assert_int_equal(ttbi_lowpass_zero_phase(x, 4, 1, 1e6, DT_S, &err), TTBI_OK);
    assert_memory_equal(x, copy, sizeof x);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_zero_phase_magnitude_and_phase),
        cmocka_unit_test(test_causal_step_at_the_cutoff),
        cmocka_unit_test(test_zero_phase_keeps_a_constant),
        cmocka_unit_test(test_zero_phase_strided),
        cmocka_unit_test(test_zero_phase_arguments),
    };
    return cmocka_run_group_tests_name("lowpass", tests, NULL, NULL);
}
