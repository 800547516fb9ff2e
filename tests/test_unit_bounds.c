/*
 * test_unit_bounds.c — the calibration's bounds transform (src/fit/bounds.c) against its closed
 * forms: x = lo + (hi − lo)(1 + sin p)/2 stays in [lo, hi] for every p and takes lo, the middle
 * and hi at p = −π/2, 0, π/2; its inverse p = asin(2(x − lo)/(hi − lo) − 1) round-trips every x
 * of the box and clamps x outside it to ∓π/2; dx/dp = (hi − lo) cos p / 2 against a central
 * difference.  End to end a wrong derivative would only scale the reported standard errors.
 */
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "assert_close.h"
#include "fit/fit.h"

static const double pi_ = 3.14159265358979323846, lo = 0.5, hi = 2.0;

static void test_value_at_the_ends_and_in_the_box(void **state)
{
    (void)state;
    assert_close(bounded_value(-pi_ / 2, lo, hi), lo, 0.0, 1e-15);
    assert_close(bounded_value(0.0, lo, hi), (lo + hi) / 2, 1e-15, 0.0);
    assert_close(bounded_value(pi_ / 2, lo, hi), hi, 1e-15, 0.0);
    assert_close(bounded_value(pi_ / 6, lo, hi), lo + (hi - lo) * 0.75, 1e-15, 0.0);
    for (double p = -20.0; p <= 20.0; p += 0.01) {
        double x = bounded_value(p, lo, hi);
        assert_true(x >= lo && x <= hi);
        assert_close(bounded_value(p + 2 * pi_, lo, hi), x, 1e-12, 1e-12); /* periodic */
    }
}

static void test_inverse_round_trips_and_clamps(void **state)
{
    (void)state;
    for (double x = lo; x <= hi; x += (hi - lo) / 1000) {
        double p = bounded_parameter(x, lo, hi);
        assert_true(p >= -pi_ / 2 && p <= pi_ / 2);
        assert_close(bounded_value(p, lo, hi), x, 1e-12, 1e-14);
    }
    assert_close(bounded_parameter((lo + hi) / 2, lo, hi), 0.0, 0.0, 1e-15);
    assert_close(bounded_parameter(hi + 1.0, lo, hi), pi_ / 2, 1e-15, 0.0);
    assert_close(bounded_parameter(lo - 1.0, lo, hi), -pi_ / 2, 1e-15, 0.0);
}

static void test_derivative(void **state)
{
    (void)state;
    assert_close(bounded_derivative(pi_ / 3, lo, hi), (hi - lo) / 4, 1e-15, 0.0);
    assert_close(bounded_derivative(pi_ / 2, lo, hi), 0.0, 0.0, 1e-15);
    const double h = 1e-5;
    for (double p = -3.0; p <= 3.0; p += 0.1) {
        double fd = (bounded_value(p + h, lo, hi) - bounded_value(p - h, lo, hi)) / (2 * h);
        assert_close(bounded_derivative(p, lo, hi), fd, 0.0, 1e-9);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_value_at_the_ends_and_in_the_box),
        cmocka_unit_test(test_inverse_round_trips_and_clamps),
        cmocka_unit_test(test_derivative),
    };
    return cmocka_run_group_tests_name("unit_bounds", tests, NULL, NULL);
}
