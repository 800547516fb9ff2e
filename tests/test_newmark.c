/*
 * test_newmark.c — the hand-coded Newmark loop on the free vibration of a simply supported beam
 *: energy ½vᵀMv + ½xᵀKx conserved to 1e-9 over 1000 steps (average
 * acceleration is energy-conserving for linear undamped systems), and the observed order of
 * accuracy in dt, fitted over four halvings against the exact modal solution φ cos(ωt).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "assert_close.h"
#include "case_builders.h"
#include "assemble/modes.h"
#include "solve/simulation.h"

static const double L = 25.0, E = 2.87e9, I = 2.9, m = 2303.0;

/* A beam case with no vehicles, started in its first vertical mode (x = φ, v = 0, a = −ω²φ).
 * Returns ω; phi (size n) receives the mode. */
static double start_in_first_mode(ttbi_sim **sim, double dt_s, double **phi)
{
    ttbi_case c;
    tc_defaults(&c);
    tc_continuous_beam(&c, &L, 1, E, I, m, 1.0);
    c.solver.dt_s = dt_s;
    ttbi_error err;
    assert_int_equal(ttbi_sim_create(&c, sim, &err), TTBI_OK);
    coupled_system *s = sim_system(*sim);
    bridge_modes modes;
    assert_int_equal(bridge_modes_compute(&s->bridge, 1, &modes, &err), TTBI_OK);
    long k = 0;
    while (!modes.vertical[k]) k++;
    double omega = 2 * M_PI * modes.freq_Hz[k];
    size_t n = (size_t)s->n;
    *phi = malloc(n * sizeof **phi);
    /* scale to 10 mm at mid-span */
    memcpy(*phi, &modes.shapes[(size_t)k * n], n * sizeof **phi);
    double mid = system_girder_value(s, *phi, L / 2), scale = 0.01 / mid;
    for (size_t i = 0; i < n; i++) {
        (*phi)[i] *= scale;
        sim_displacement(*sim)[i] = (*phi)[i];
        sim_acceleration(*sim)[i] = -omega * omega * (*phi)[i];
    }
    bridge_modes_free(&modes);
    return omega;
}

static double energy(ttbi_sim *sim)
{
    coupled_system *s = sim_system(sim);
    size_t n = (size_t)s->n;
    double *y = malloc(n * sizeof *y), e = 0.0;
    csc_multiply(&s->P0, s->M0x, sim_velocity(sim), y);
    for (size_t i = 0; i < n; i++) e += 0.5 * sim_velocity(sim)[i] * y[i];
    csc_multiply(&s->P0, s->K0x, sim_displacement(sim), y);
    for (size_t i = 0; i < n; i++) e += 0.5 * sim_displacement(sim)[i] * y[i];
    free(y);
    return e;
}

static void test_energy_conserved(void **state)
{
    (void)state;
    ttbi_sim *sim;
    double *phi;
    start_in_first_mode(&sim, 2e-3, &phi);
    ttbi_error err;
    double e0 = energy(sim), worst = 0.0;
    for (int k = 1; k <= 1000; k++) {
        assert_int_equal(sim_newmark_step(sim, k * 2e-3, &err), TTBI_OK);
        worst = fmax(worst, fabs(energy(sim) - e0) / e0);
    }
    print_message("energy drift over 1000 steps: %.3e relative\n", worst);
    assert_true(worst < 1e-9);
    /* and the motion is not trivially zero: it oscillates through the static position */
    assert_true(e0 > 0.0);
    free(phi);
    ttbi_sim_free(sim);
}

/* Error of the mid-span displacement at t_end against the exact 0.01 cos(ωt). */
static double error_at_end(double dt_s, double t_end_s)
{
    ttbi_sim *sim;
    double *phi;
    double omega = start_in_first_mode(&sim, dt_s, &phi);
    ttbi_error err;
    long n = lround(t_end_s / dt_s);
    for (long k = 1; k <= n; k++)
        assert_int_equal(sim_newmark_step(sim, (double)k * dt_s, &err), TTBI_OK);
    double w = system_girder_value(sim_system(sim), sim_displacement(sim), L / 2);
    double exact = 0.01 * cos(omega * t_end_s);
    free(phi);
    ttbi_sim_free(sim);
    return fabs(w - exact);
}

static void test_second_order(void **state)
{
    (void)state;
    const double t_end = 1.0; /* ≈ 4.8 periods of the 4.78 Hz mode */
    double log_dt[5], log_err[5];
    for (int i = 0; i < 5; i++) {
        double dt = 8e-3 / pow(2.0, i);
        log_dt[i] = log(dt);
        log_err[i] = log(error_at_end(dt, t_end));
    }
    /* least-squares slope of log(err) against log(dt) */
    double mx = 0, my = 0, sxy = 0, sxx = 0;
    for (int i = 0; i < 5; i++) mx += log_dt[i] / 5, my += log_err[i] / 5;
    for (int i = 0; i < 5; i++) {
        sxy += (log_dt[i] - mx) * (log_err[i] - my);
        sxx += (log_dt[i] - mx) * (log_dt[i] - mx);
    }
    double order = sxy / sxx;
    print_message("observed order of accuracy: %.3f (errors %.3e ... %.3e m)\n", order,
                  exp(log_err[0]), exp(log_err[4]));
    assert_close(order, 2.0, 0.0, 0.2);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_energy_conserved),
        cmocka_unit_test(test_second_order),
    };
    return cmocka_run_group_tests_name("newmark", tests, NULL, NULL);
}
