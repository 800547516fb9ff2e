/*
 * test_train_signature.c — ttbi_case_axle_spacing, the dominant spacing d of a train from its
 * signature G(λ) = |Σ_k P_k exp(−2πi x_k / λ)| (README "Studies", "Speed sweeps and resonance").
 *
 * The reference is closed form: a regular train of N identical vehicles of length D has
 *     G(λ) = |V(λ)| · |sin(N π D / λ) / sin(π D / λ)|,
 * V the signature of one vehicle; the second factor peaks, at N, exactly at λ = D / i, so d = D
 * to the grid step (1 mm) as long as |V(D)| is at least half the largest |V(D / i)| of the
 * range.  For a 4-axle coach of bogie centres b and axle spacing a,
 *     |V(λ)| = 4 |cos(π a / λ) cos(π b / λ)|,
 * computed here to show that each coach below meets that condition.  The consist of
 * an articulated train like HSLM-A's (shared bogies, power cars at the ends) has its coach length;
 * cases/short-span.yaml written as its axles gives the length ttbi_case_dominant_vehicle gives;
 * one axle, a signature without a peak and NULL arguments are input errors.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "assert_close.h"
#include "text_file.h"
#include "ttbi.h"

static const double step_m = 1.0e-3;   /* the signature's wavelength step */
static const double lambda_min_m = 2.0; /* the shortest wavelength searched */
static const double load_N = 170.0e3;  /* every axle, 17 t */

/* cases/short-span.yaml with its train block replaced by `train`. */
static ttbi_case *short_span_with(const char *train)
{
    char *text = case_text_with_train("cases/short-span.yaml", train);
    ttbi_case *c = NULL;
    ttbi_error err;
    if (ttbi_case_load_buffer(text, strlen(text), "short-span-axles", NULL, 0, &c, &err) !=
        TTBI_OK)
        fail_msg("%s", err.message);
    free(text);
    return c;
}

/* A train block of axles at x_m[0..n) (first at 0), all of load_N, at 290 km/h. */
static char *axle_train(const double *x_m, int n)
{
    size_t size = 64 + (size_t)n * 64;
    char *text = malloc(size);
    assert_non_null(text);
    int used = snprintf(text, size, "train:\n  axles:\n");
    for (int k = 0; k < n; k++)
        used += snprintf(text + used, size - (size_t)used, "    - {x_m: %.6f, load_N: %g}\n",
                         x_m[k], load_N);
    snprintf(text + used, size - (size_t)used, "  speed_km_h: 290\n  start_x_m: 0.0\n");
    return text;
}

/* |V(λ)| / 4 of a 4-axle coach (bogie centres b_m, axle spacing a_m). */
static double coach_signature(double a_m, double b_m, double lambda_m)
{
    return fabs(cos(M_PI * a_m / lambda_m) * cos(M_PI * b_m / lambda_m));
}

/* n_coaches 4-axle coaches of length D_m: their d from the signature. */
static double coach_train_spacing_m(int n_coaches, double D_m, double b_m, double a_m)
{
    /* the condition of the closed form: |V(D)| >= half of every |V(D / i)| in the range */
    for (int i = 2; D_m / i >= lambda_min_m; i++)
        assert_true(coach_signature(a_m, b_m, D_m) >= 0.5 * coach_signature(a_m, b_m, D_m / i));
    double x_m[4 * 64];
    assert_true(n_coaches <= 64);
    for (int c = 0; c < n_coaches; c++) {
        const double at[4] = {0.0, a_m, b_m, b_m + a_m};
        for (int j = 0; j < 4; j++) x_m[4 * c + j] = c * D_m + at[j];
    }
    char *train = axle_train(x_m, 4 * n_coaches);
    ttbi_case *c = short_span_with(train);
    free(train);
    double d_m = 0.0;
    size_t n_axles = 0;
    ttbi_error err;
    if (ttbi_case_axle_spacing(c, &d_m, &n_axles, &err) != TTBI_OK) fail_msg("%s", err.message);
    assert_int_equal(n_axles, 4 * n_coaches);
    ttbi_case_free(c);
    return d_m;
}

static void test_regular_coaches(void **state)
{
    (void)state;
    /* 25 m coaches, bogie centres 17.5 m, axles 2.5 m apart in a bogie */
    assert_close(coach_train_spacing_m(20, 25.0, 17.5, 2.5), 25.0, 0.0, 0.5 * step_m);
    /* 18 m coaches (HSLM-A's shortest), bogie centres 12.5 m, axles 2.5 m apart */
    assert_close(coach_train_spacing_m(20, 18.0, 12.5, 2.5), 18.0, 0.0, 0.5 * step_m);
}

/* An articulated train like HSLM-A's (assumed numbers, not the standard's table): a power car
 * and an end bogie at each end, between them 10 bogies of 2 axles 2.5 m apart shared by the
 * coaches, D = 18 m apart.  The ends break the regularity; the coaches' D remains the period. */
static void test_articulated_train(void **state)
{
    (void)state;
    const double D_m = 18.0, a_m = 2.5;
    double x_m[64];
    int n = 0;
    const double power_car[4] = {0.0, 3.0, 14.0, 17.0};
    for (int j = 0; j < 4; j++) x_m[n++] = power_car[j];
    double bogie_m = 24.0; /* the end coach's front bogie */
    for (int k = 0; k <= 10; k++, bogie_m += D_m) {
        x_m[n++] = bogie_m;
        x_m[n++] = bogie_m + a_m;
    }
    double rear_m = bogie_m - D_m + a_m + 7.0; /* the rear power car, 7 m behind */
    for (int j = 0; j < 4; j++) x_m[n++] = rear_m + power_car[j];
    char *train = axle_train(x_m, n);
    ttbi_case *c = short_span_with(train);
    free(train);
    double d_m = 0.0;
    ttbi_error err;
    if (ttbi_case_axle_spacing(c, &d_m, NULL, &err) != TTBI_OK) fail_msg("%s", err.message);
    assert_close(d_m, D_m, 0.0, 0.5 * step_m);
    ttbi_case_free(c);
}

/* cases/short-span.yaml's 12 forces of 390 kN, 18 m apart, as a consist and as axles. */
static void test_consist_and_its_axles_agree(void **state)
{
    (void)state;
    ttbi_case *consist = short_span_with(
        "train:\n  vehicle_types:\n"
        "    - {name: bogie, kind: moving_force, force_N: 390.0e3, length_m: 18.0}\n"
        "  consist: [{type: bogie, count: 12}]\n  speed_km_h: 290\n  start_x_m: 0.0\n");
    double dominant_m = 0.0, d_m = 0.0;
    size_t n = 0;
    ttbi_error err;
    assert_int_equal(ttbi_case_dominant_vehicle(consist, NULL, NULL, &dominant_m, &err), TTBI_OK);
    assert_close(dominant_m, 18.0, 0.0, 0.0);
    /* the consist's own wheels */
    assert_int_equal(ttbi_case_axle_spacing(consist, &d_m, &n, &err), TTBI_OK);
    assert_int_equal(n, 12);
    assert_close(d_m, dominant_m, 0.0, 0.5 * step_m);
    ttbi_case_free(consist);
    /* the same forces written as train.axles */
    double x_m[12];
    for (int k = 0; k < 12; k++) x_m[k] = 18.0 * k;
    char *train = axle_train(x_m, 12);
    ttbi_case *axles = short_span_with(train);
    free(train);
    assert_int_equal(ttbi_case_dominant_vehicle(axles, NULL, NULL, &dominant_m, &err),
                     TTBI_ERR_INPUT); /* no vehicles */
    d_m = 0.0;
    assert_int_equal(ttbi_case_axle_spacing(axles, &d_m, &n, &err), TTBI_OK);
    assert_int_equal(n, 12);
    assert_close(d_m, 18.0, 0.0, 0.5 * step_m);
    ttbi_case_free(axles);
}

static void test_input_errors(void **state)
{
    (void)state;
    ttbi_error err;
    double d_m = -1.0;
    /* one axle: no spacing */
    const double one[1] = {0.0};
    char *train = axle_train(one, 1);
    ttbi_case *c = short_span_with(train);
    free(train);
    assert_int_equal(ttbi_case_axle_spacing(c, &d_m, NULL, &err), TTBI_ERR_INPUT);
    assert_non_null(strstr(err.message, "has 1 axle;"));
    assert_close(d_m, -1.0, 0.0, 0.0); /* untouched */
    ttbi_case_free(c);
    /* two axles 1 m apart: G = 2 |cos(π / λ)| rises over the whole range, no peak in it */
    const double two[2] = {0.0, 1.0};
    train = axle_train(two, 2);
    c = short_span_with(train);
    free(train);
    assert_int_equal(ttbi_case_axle_spacing(c, &d_m, NULL, &err), TTBI_ERR_INPUT);
    assert_non_null(strstr(err.message, "no peak between 2 and 60 m"));
    /* bad arguments */
    assert_int_equal(ttbi_case_axle_spacing(NULL, &d_m, NULL, &err), TTBI_ERR_INPUT);
    assert_string_equal(err.message, "ttbi_case_axle_spacing: c is NULL");
    assert_int_equal(ttbi_case_axle_spacing(c, NULL, NULL, &err), TTBI_ERR_INPUT);
    assert_string_equal(err.message, "ttbi_case_axle_spacing: spacing_m is NULL");
    ttbi_case_free(c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_regular_coaches),
        cmocka_unit_test(test_articulated_train),
        cmocka_unit_test(test_consist_and_its_axles_agree),
        cmocka_unit_test(test_input_errors),
    };
    return cmocka_run_group_tests_name("train_signature", tests, NULL, NULL);
}
