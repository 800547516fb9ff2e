/*
 * test_unit_ride.c — the windows of the Sperling check over the car bodies' records
 * (ride_sperling_max, src/output/ride.c) against the closed form of a sine,
 * W = 0.896 (A³ F(f) / f)^(1/10) with A in cm/s² and F(f) = 0.325 f² for 0.5–5.9 Hz: windows of
 * window_s from each record's start, the last one ending at the record's end (a loud last 4 s of a
 * 10 s record are one window, t = 6 s after its start), a record shorter than a window as one
 * window, the loudest of two car bodies, and no car body.  End to end only the maximum over
 * windows is seen, so a window that straddles the loud part would pass unnoticed.
 */
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>
#include <setjmp.h>
#include <cmocka.h>

#include "assert_close.h"
#include "output/ride.h"

static const double pi_ = 3.14159265358979323846, dt_s = 0.005, f_Hz = 2.0;

/* Sperling's index of a sine of amplitude a_m_s2 at f_Hz (a whole number of periods). */
static double sine_index(double a_m_s2)
{
    double A_cm_s2 = 100.0 * a_m_s2;
    return 0.896 * pow(A_cm_s2 * A_cm_s2 * A_cm_s2 * 0.325 * f_Hz * f_Hz / f_Hz, 0.1);
}

/* A ride record of n_bodies car bodies with room for n samples each, all recorded, t_first 1.5 s. */
static ride_record record(int n_bodies, long n)
{
    ride_record r = {.n_bodies = n_bodies, .record_dt_s = dt_s, .capacity = n};
    r.records = calloc((size_t)(n_bodies * n), sizeof *r.records);
    r.n_recorded = calloc((size_t)n_bodies, sizeof *r.n_recorded);
    r.t_first_s = calloc((size_t)n_bodies, sizeof *r.t_first_s);
    assert_true(r.records && r.n_recorded && r.t_first_s);
    for (int b = 0; b < n_bodies; b++) r.n_recorded[b] = n, r.t_first_s[b] = 1.5;
    return r;
}

static void fill_sine(ride_record *r, int body, double from_s, double to_s, double a_m_s2)
{
    for (long i = (long)lround(from_s / dt_s); i < (long)lround(to_s / dt_s); i++)
        r->records[(size_t)body * (size_t)r->capacity + (size_t)i] =
            a_m_s2 * sin(2 * pi_ * f_Hz * (double)i * dt_s);
}

static void release(ride_record *r)
{
    free(r->records);
    free(r->n_recorded);
    free(r->t_first_s);
}

static void test_one_sine(void **state)
{
    (void)state;
    ride_record r = record(1, 1600); /* 8 s */
    fill_sine(&r, 0, 0.0, 8.0, 0.5);
    int body;
    double t_s;
    assert_close(ride_sperling_max(&r, 4.0, &body, &t_s), sine_index(0.5), 1e-9, 0.0);
    assert_int_equal(body, 0);
    assert_true(t_s == 1.5 || fabs(t_s - 5.5) < 1e-12);
    release(&r);
}

static void test_the_last_window_ends_at_the_end(void **state)
{
    (void)state;
    ride_record r = record(1, 2000); /* 10 s: 0.2 m/s² for 6 s, then 0.6 m/s² */
    fill_sine(&r, 0, 0.0, 6.0, 0.2);
    fill_sine(&r, 0, 6.0, 10.0, 0.6);
    int body;
    double t_s;
    assert_close(ride_sperling_max(&r, 4.0, &body, &t_s), sine_index(0.6), 1e-9, 0.0);
    assert_close(t_s, 1.5 + 6.0, 1e-12, 0.0);
    release(&r);
}

static void test_a_short_record_is_one_window(void **state)
{
    (void)state;
    ride_record r = record(1, 600); /* 3 s, window 5 s */
    fill_sine(&r, 0, 0.0, 3.0, 0.3);
    int body;
    double t_s;
    assert_close(ride_sperling_max(&r, 5.0, &body, &t_s), sine_index(0.3), 1e-9, 0.0);
    assert_close(t_s, 1.5, 1e-15, 0.0);
    release(&r);
}

static void test_the_loudest_car_body(void **state)
{
    (void)state;
    ride_record r = record(2, 800);
    fill_sine(&r, 0, 0.0, 4.0, 0.1);
    fill_sine(&r, 1, 0.0, 4.0, 0.4);
    int body;
    double t_s;
    assert_close(ride_sperling_max(&r, 4.0, &body, &t_s), sine_index(0.4), 1e-9, 0.0);
    assert_int_equal(body, 1);
    release(&r);
    ride_record none = {.record_dt_s = dt_s};
    assert_close(ride_sperling_max(&none, 4.0, &body, &t_s), 0.0, 0.0, 0.0);
    assert_int_equal(body, -1);
    assert_true(isnan(t_s));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_one_sine),
        cmocka_unit_test(test_the_last_window_ends_at_the_end),
        cmocka_unit_test(test_a_short_record_is_one_window),
        cmocka_unit_test(test_the_loudest_car_body),
    };
    return cmocka_run_group_tests_name("unit_ride", tests, NULL, NULL);
}
