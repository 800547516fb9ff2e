/*
 * test_sn_curve.c — S–N curves of EN 1993-1-9 and Palmgren–Miner damage (src/MODEL.md
 * "Fatigue"), through ttbi_sn_curve_en1993, ttbi_sn_cycles_to_failure and ttbi_miner_damage:
 *   cycles at Δσ_C: D = n / 2·10⁶; the two slopes meet at Δσ_D = (2/5)^(1/3) Δσ_C (5·10⁶
 *   cycles) and the cut-off Δσ_L = (5/100)^(1/5) Δσ_D (10⁸), nothing below; a spectrum across
 *   both slopes and the cut-off against the formulas written out here; the partial factors
 *   shift N as γ_Mf γ_Ff Δσ on the unfactored curve; a user curve (EN 1993-1-9's shear curve,
 *   one slope 5, cut-off 0.457 Δτ_C); the damage of a periodic stress history counted with its
 *   residue closed does not depend on where the period is cut; bad input.
 */
#include <stdlib.h>
#include <string.h>

#include "assert_close.h"
#include "ttbi.h"

static const double C71_Pa = 71e6;

static ttbi_sn_curve en1993(double category_MPa, double gamma_Ff, double gamma_Mf)
{
    ttbi_sn_curve c;
    ttbi_error err;
    assert_int_equal(ttbi_sn_curve_en1993(category_MPa, gamma_Ff, gamma_Mf, &c, &err), TTBI_OK);
    return c;
}

static double cycles_to_failure(const ttbi_sn_curve *c, double range_Pa)
{
    double N = -1.0;
    ttbi_error err;
    assert_int_equal(ttbi_sn_cycles_to_failure(c, range_Pa, &N, &err), TTBI_OK);
    return N;
}

static double damage(const ttbi_sn_curve *c, const ttbi_cycle *cycles, size_t n)
{
    double D = -1.0;
    ttbi_error err;
    assert_int_equal(ttbi_miner_damage(c, cycles, n, &D, &err), TTBI_OK);
    return D;
}

static void test_detail_category(void **state)
{
    (void)state;
    ttbi_sn_curve c = en1993(71.0, 1.0, 1.0);
    assert_true(c.delta_sigma_C_Pa == C71_Pa && c.m1 == 3.0 && c.m2 == 5.0);
    assert_true(c.N_D == 5e6 && c.N_L == 1e8);
    assert_true(cycles_to_failure(&c, C71_Pa) == 2e6);
    enum { N_CYCLES = 1000 };
    ttbi_cycle cycles[N_CYCLES];
    for (size_t i = 0; i < N_CYCLES; i++) cycles[i] = (ttbi_cycle){C71_Pa, 0.0, 1.0};
    assert_close(damage(&c, cycles, N_CYCLES), N_CYCLES / 2e6, 1e-15, 0.0);
    ttbi_cycle many = {C71_Pa, 10e6, 1e6};
    assert_close(damage(&c, &many, 1), 0.5, 1e-15, 0.0);
    assert_true(damage(&c, NULL, 0) == 0.0);
}

static void test_knees_and_cut_off(void **state)
{
    (void)state;
    ttbi_sn_curve c = en1993(71.0, 1.0, 1.0);
    const double D_Pa = C71_Pa * cbrt(0.4), L_Pa = D_Pa * pow(0.05, 0.2);
    assert_close(D_Pa / C71_Pa, 0.737, 0.0, 5e-4); /* EN 1993-1-9 Fig. 7.1's rounded ratios */
    assert_close(L_Pa / D_Pa, 0.549, 0.0, 5e-4);
    /* Each slope on its side of a knee, and where they meet. */
    const double h = 1e-9;
    assert_close(cycles_to_failure(&c, D_Pa * (1 + h)), 5e6 * pow(1 + h, -3.0), 1e-12, 0.0);
    assert_close(cycles_to_failure(&c, D_Pa * (1 - h)), 5e6 * pow(1 - h, -5.0), 1e-12, 0.0);
    assert_close(cycles_to_failure(&c, D_Pa), 5e6, 1e-12, 0.0);
    assert_close(cycles_to_failure(&c, L_Pa * (1 + h)), 1e8 * pow(1 + h, -5.0), 1e-12, 0.0);
    assert_true(cycles_to_failure(&c, L_Pa * (1 - h)) == INFINITY);
    assert_true(cycles_to_failure(&c, 0.0) == INFINITY);
    ttbi_cycle below = {0.4 * C71_Pa, 0.0, 1e9};
    assert_true(damage(&c, &below, 1) == 0.0);
}

/* 1000 cycles at 1.2 Δσ_C (slope 3), 10⁵ at 0.6 Δσ_C and 2·10⁵ at 0.5 Δσ_C (slope 5: below
 * 0.737 Δσ_C, above 0.405 Δσ_C), 10⁶ at 0.4 Δσ_C (below the cut-off: nothing), as half and full
 * cycles. */
static void test_spectrum(void **state)
{
    (void)state;
    ttbi_sn_curve c = en1993(71.0, 1.0, 1.0);
    const ttbi_cycle cycles[] = {{1.2 * C71_Pa, 0, 1000},   {0.6 * C71_Pa, 5e6, 0.5e5},
                                 {0.6 * C71_Pa, -5e6, 0.5e5}, {0.5 * C71_Pa, 0, 2e5},
                                 {0.4 * C71_Pa, 0, 1e6},     {0.4 * C71_Pa, 0, 0.5}};
    const double D_ratio = cbrt(0.4); /* Δσ_D / Δσ_C */
    double expected = 1000.0 / (2e6 / (1.2 * 1.2 * 1.2)) +
                      1e5 / (5e6 * pow(D_ratio / 0.6, 5.0)) +
                      2e5 / (5e6 * pow(D_ratio / 0.5, 5.0));
    assert_close(damage(&c, cycles, sizeof cycles / sizeof cycles[0]), expected, 1e-12, 0.0);
    assert_close(expected, 8.640e-4 + 7.1618e-3 + 5.7563e-3, 1e-4, 0.0); /* by hand */
}

/* γ_Ff = 1.1 and γ_Mf = 1.35: N(Δσ) is the unfactored curve's N(1.485 Δσ). */
static void test_partial_factors(void **state)
{
    (void)state;
    ttbi_sn_curve c = en1993(71.0, 1.1, 1.35), c1 = en1993(71.0, 1.0, 1.0);
    const double g = 1.1 * 1.35;
    assert_close(cycles_to_failure(&c, C71_Pa), 2e6 / (g * g * g), 1e-14, 0.0);
    for (double s = 0.2; s <= 1.5; s += 0.05) {
        double N = cycles_to_failure(&c, s * C71_Pa), N1 = cycles_to_failure(&c1, g * s * C71_Pa);
        if (isinf(N1))
            assert_true(isinf(N));
        else
            assert_close(N, N1, 1e-13, 0.0);
    }
    const double L_Pa = C71_Pa * cbrt(0.4) * pow(0.05, 0.2);
    assert_true(isinf(cycles_to_failure(&c, 0.99 * L_Pa / g)));
    assert_close(cycles_to_failure(&c, 1.01 * L_Pa / g), 1e8 / pow(1.01, 5.0), 1e-12, 0.0);
}

/* EN 1993-1-9 Fig. 7.2, shear: one slope m = 5 from Δτ_C (2·10⁶) to the cut-off at 10⁸,
 * Δτ_L = (2/100)^(1/5) Δτ_C = 0.457 Δτ_C; with no cut-off (N_L = INFINITY) every range counts. */
static void test_user_curve(void **state)
{
    (void)state;
    ttbi_sn_curve c = {.delta_sigma_C_Pa = 80e6, .m1 = 5, .m2 = 5, .N_D = 5e6, .N_L = 1e8,
                       .gamma_Ff = 1.0, .gamma_Mf = 1.0};
    const double L_Pa = 80e6 * pow(0.02, 0.2);
    assert_close(L_Pa / 80e6, 0.457, 0.0, 5e-4);
    assert_close(cycles_to_failure(&c, 1.0001 * L_Pa), 1e8 / pow(1.0001, 5.0), 1e-12, 0.0);
    assert_true(isinf(cycles_to_failure(&c, 0.9999 * L_Pa)));
    assert_close(cycles_to_failure(&c, 100e6), 2e6 * pow(0.8, 5.0), 1e-13, 0.0);
    c.N_L = INFINITY;
    assert_close(cycles_to_failure(&c, 1e6), 2e6 * pow(80.0, 5.0), 1e-13, 0.0);
}

/* Deterministic uniform numbers in [−1, 1) (xorshift64*). */
static double uniform(unsigned long long *state)
{
    *state ^= *state >> 12;
    *state ^= *state << 25;
    *state ^= *state >> 27;
    return (double)((*state * 2685821657736338717ULL) >> 11) / 4503599627370496.0 - 1.0;
}

static double closed_damage(const ttbi_sn_curve *c, const double *x, size_t n)
{
    ttbi_cycle *cycles = malloc(n * sizeof *cycles);
    assert_non_null(cycles);
    size_t n_cycles;
    ttbi_error err;
    assert_int_equal(ttbi_rainflow(x, n, 1, cycles, n, &n_cycles, &err), TTBI_OK);
    double D = damage(c, cycles, n_cycles);
    free(cycles);
    return D;
}

/* A period of 2000 stresses within ±60 MPa on detail category 36 (ranges on both slopes and
 * below the cut-off), cut at 20 places. */
static void test_periodic_damage_independent_of_cut(void **state)
{
    (void)state;
    enum { P = 2000 };
    static double x[P], rotated[P];
    unsigned long long seed = 2024;
    for (size_t i = 0; i < P; i++) x[i] = 60e6 * uniform(&seed);
    ttbi_sn_curve c = en1993(36.0, 1.0, 1.15);
    double D = closed_damage(&c, x, P);
    assert_true(D > 0.0);
    for (size_t cut = 1; cut < P; cut += 101) {
        for (size_t i = 0; i < P; i++) rotated[i] = x[(i + cut) % P];
        assert_close(closed_damage(&c, rotated, P), D, 1e-12, 0.0);
    }
}

static void expect_input_error(ttbi_status status, const ttbi_error *err, const char *text)
{
    assert_int_equal(status, TTBI_ERR_INPUT);
    if (strstr(err->message, text) == NULL) fail_msg("message \"%s\" lacks \"%s\"", err->message, text);
}

static void test_bad_input(void **state)
{
    (void)state;
    ttbi_sn_curve c;
    ttbi_error err;
    double v;
    expect_input_error(ttbi_sn_curve_en1993(-71.0, 1.0, 1.0, &c, &err), &err,
                       "detail_category_MPa is -71; expected a positive");
    expect_input_error(ttbi_sn_curve_en1993(NAN, 1.0, 1.0, &c, &err), &err, "detail_category_MPa");
    expect_input_error(ttbi_sn_curve_en1993(71.0, 0.9, 1.0, &c, &err), &err,
                       "gamma_Ff is 0.9; expected a finite partial factor >= 1");
    expect_input_error(ttbi_sn_curve_en1993(71.0, 1.0, NAN, &c, &err), &err, "gamma_Mf");
    expect_input_error(ttbi_sn_curve_en1993(71.0, 1.0, 1.0, NULL, &err), &err,
                       "ttbi_sn_curve_en1993: out is NULL");
    const ttbi_sn_curve good = en1993(71.0, 1.0, 1.0);
    c = good, c.delta_sigma_C_Pa = -1.0;
    expect_input_error(ttbi_sn_cycles_to_failure(&c, 1e6, &v, &err), &err,
                       "ttbi_sn_cycles_to_failure: c->delta_sigma_C_Pa is -1");
    c = good, c.m1 = 0.0;
    expect_input_error(ttbi_sn_cycles_to_failure(&c, 1e6, &v, &err), &err, "c->m1 is 0");
    c = good, c.m2 = -5.0;
    expect_input_error(ttbi_miner_damage(&c, NULL, 0, &v, &err), &err,
                       "ttbi_miner_damage: c->m2 is -5");
    c = good, c.N_L = c.N_D;
    expect_input_error(ttbi_sn_cycles_to_failure(&c, 1e6, &v, &err), &err,
                       "c->N_L is 5e+06; expected more cycles than N_D");
    c = good, c.N_D = NAN;
    expect_input_error(ttbi_sn_cycles_to_failure(&c, 1e6, &v, &err), &err, "c->N_D is nan");
    expect_input_error(ttbi_sn_cycles_to_failure(&good, NAN, &v, &err), &err, "range_Pa is nan");
    expect_input_error(ttbi_sn_cycles_to_failure(&good, -1.0, &v, &err), &err, "range_Pa is -1");
    expect_input_error(ttbi_sn_cycles_to_failure(NULL, 1.0, &v, &err), &err,
                       "ttbi_sn_cycles_to_failure: c is NULL");
    expect_input_error(ttbi_sn_cycles_to_failure(&good, 1.0, NULL, &err), &err, "N_out is NULL");
    ttbi_cycle bad[] = {{1e6, 0, 1}, {NAN, 0, 1}};
    expect_input_error(ttbi_miner_damage(&good, bad, 2, &v, &err), &err,
                       "cycles[1].range is nan");
    bad[1] = (ttbi_cycle){1e6, 0, -0.5};
    expect_input_error(ttbi_miner_damage(&good, bad, 2, &v, &err), &err, "cycles[1].count is -0.5");
    expect_input_error(ttbi_miner_damage(&good, NULL, 2, &v, &err), &err, "cycles is NULL");
    expect_input_error(ttbi_miner_damage(&good, bad, 1, NULL, &err), &err, "damage is NULL");
    /* err may be NULL. */
    assert_int_equal(ttbi_miner_damage(NULL, bad, 1, &v, NULL), TTBI_ERR_INPUT);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_detail_category),
        cmocka_unit_test(test_knees_and_cut_off),
        cmocka_unit_test(test_spectrum),
        cmocka_unit_test(test_partial_factors),
        cmocka_unit_test(test_user_curve),
        cmocka_unit_test(test_periodic_damage_independent_of_cut),
        cmocka_unit_test(test_bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
