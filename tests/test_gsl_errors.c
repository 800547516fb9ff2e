/*
 * test_gsl_errors.c — a GSL error is a status, never an abort, in a program that links only the
 * modal bridge's path of the static library (base/gsl_errors.h): no calibration (the object that
 * alone turned GSL's handler off before), yet the handler is off from the start; an invalid spline
 * and every allocation failing inside modal_bridge_create (ours and GSL's: failing_allocator.c replaces
 * malloc & co. for the whole process, as in test_out_of_memory_anywhere.c) return statuses and
 * leave nothing of ours allocated (GSL 2.7's gsl_linalg_solve_symm_tridiag, under gsl_spline_init,
 * loses its other three work arrays when one of the four fails: those are counted, reported and
 * released, not failed); a modal case loads and runs through ttbi_case_load and ttbi_sim_*, its
 * peak against the quasi-static closed form.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "assert_close.h"
#include "failing_allocator.h"
#include "model/modal_bridge.h"
#include "run_dir.h"
#include "ttbi.h"

/* A weak reference does not take calibrate.o out of the archive: NULL unless something else
 * linked it. */
#pragma weak ttbi_calibrate

/* Three sine modes of a 25 m deck at 13 points. */
enum { N_MODES = 3, N_X = 13 };
static const double f_Hz[N_MODES] = {5.0, 20.0, 45.0}, zeta[N_MODES] = {0.02, 0.02, 0.02},
                    mass_kg[N_MODES] = {1e5, 1e5, 1e5};

static void sine_shapes(double *x_m, double *phi)
{
    for (int k = 0; k < N_X; k++) {
        x_m[k] = 25.0 * k / (N_X - 1);
        for (int i = 0; i < N_MODES; i++) phi[i * N_X + k] = sin((i + 1) * M_PI * x_m[k] / 25.0);
    }
}

static void test_calibration_is_not_linked(void **state)
{
    (void)state;
    assert_true(ttbi_calibrate == NULL);
}

/* Off before main: turning it off again returns GSL's off-handler, not NULL (GSL's default). */
static void test_handler_is_off_from_the_start(void **state)
{
    (void)state;
    gsl_error_handler_t *before = gsl_set_error_handler_off();
    gsl_error_handler_t *off = gsl_set_error_handler(before);
    assert_non_null(before);
    assert_true(before == off);
}

/* x not increasing: gsl_spline_init's GSL_EINVAL (the default handler would abort here). */
static void test_an_invalid_spline_is_a_status(void **state)
{
    (void)state;
    double x_m[N_X], phi[N_MODES * N_X];
    sine_shapes(x_m, phi);
    x_m[5] = x_m[7];
    modal_bridge mb;
    ttbi_error err;
    assert_int_equal(modal_bridge_create(N_MODES, f_Hz, zeta, mass_kg, N_X, x_m, phi, 25.0, &mb,
                                         &err), TTBI_ERR_INPUT);
    assert_non_null(strstr(err.message, "mode 1: the spline of its shape could not be built"));
}

/* Every allocation of modal_bridge_create failing in turn, GSL's inside gsl_spline_alloc too. */
static void test_every_allocation_failing(void **state)
{
    (void)state;
    double x_m[N_X], phi[N_MODES * N_X];
    sine_shapes(x_m, phi);
    modal_bridge mb;
    ttbi_error err;
    failing_allocator_arm(0);
    ttbi_status st = modal_bridge_create(N_MODES, f_Hz, zeta, mass_kg, N_X, x_m, phi, 25.0, &mb,
                                         &err);
    modal_bridge_free(&mb);
    failing_allocator_disarm();
    assert_int_equal(st, TTBI_OK);
    assert_int_equal(failing_allocator_live(), 0);
    long n_total = failing_allocator_calls(), n_gsl_losses = 0;
    assert_true(n_total > 5 + N_MODES); /* our copies and splines array, then GSL's per mode */
    for (long fail_at = 1; fail_at <= n_total; fail_at++) {
        failing_allocator_arm(fail_at);
        st = modal_bridge_create(N_MODES, f_Hz, zeta, mass_kg, N_X, x_m, phi, 25.0, &mb, &err);
        failing_allocator_disarm();
        if (st != TTBI_ERR_NOMEM)
            fail_msg("allocation %ld of %ld: status %d: %s", fail_at, n_total, st, err.message);
        assert_true(strlen(err.message) > 0);
        n_gsl_losses += failing_allocator_library_lost((const void *)gsl_spline_init, fail_at,
                                                       n_total);
    }
    printf("modal_bridge_create: %ld allocations, each failing in turn a status; %ld with blocks "
           "lost inside GSL\n", n_total, n_gsl_losses);
}

/* A force of P crossing at 1 m/s a deck of one 5 Hz mode (α = v / (2 f L) = 0.004): the peak at
 * mid-span is the quasi-static P / (ω² m) within 1 %. */
static void test_a_modal_case_runs(void **state)
{
    (void)state;
    char dir[] = "/tmp/ttbi_gsl_errors_XXXXXX", shapes[600], yaml[2048];
    assert_non_null(mkdtemp(dir));
    snprintf(shapes, sizeof shapes, "%s/sine.csv", dir);
    FILE *f = fopen(shapes, "w");
    assert_non_null(f);
    fprintf(f, "x_m,mode1_v\n");
    for (int k = 0; k < N_X; k++)
        fprintf(f, "%.17g,%.17g\n", 25.0 * k / (N_X - 1), sin(M_PI * k / (N_X - 1)));
    fclose(f);
    int n = snprintf(yaml, sizeof yaml,
                     "name: one-mode\nbridge:\n  length_m: 25\n  element_length_m: 0.5\n"
                     "  modal:\n    shapes_file: %s\n"
                     "    modes: [{f_Hz: 5, damping_ratio: 0.02, modal_mass_kg: 1e5}]\n"
                     "train:\n  vehicle_types: [{name: P, kind: moving_force, force_N: 1e5}]\n"
                     "  consist: [{type: P, count: 1}]\n  speed_m_s: 1.0\n  start_x_m: 0.0\n"
                     "solver: {dt_s: 1.0e-3, t_end_s: 25.0}\noutputs:\n  probes:\n"
                     "    - {name: mid, kind: bridge, x_m: 12.5, quantity: displacement}\n",
                     shapes);
    assert_true(n > 0 && (size_t)n < sizeof yaml);
    ttbi_case *c = NULL;
    ttbi_sim *sim = NULL;
    ttbi_error err;
    if (ttbi_case_load_buffer(yaml, (size_t)n, "one-mode.yaml", NULL, 0, &c, &err) != TTBI_OK)
        fail_msg("%s", err.message);
    if (ttbi_sim_create(c, &sim, &err) != TTBI_OK) fail_msg("%s", err.message);
    if (ttbi_sim_run(sim, NULL, NULL, 0, NULL, NULL, &err) != TTBI_OK) fail_msg("%s", err.message);
    ttbi_probe_result r = {.size = sizeof r};
    assert_int_equal(ttbi_sim_probe_result(sim, 0, &r, &err), TTBI_OK);
    double w = 2 * M_PI * 5.0;
    assert_close(r.abs_max, 1e5 / (w * w * 1e5), 0.01, 0);
    ttbi_sim_free(sim);
    ttbi_case_free(c);
    run_dir_remove(dir);
    test_handler_is_off_from_the_start(state); /* and nothing of the run turned it on */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_calibration_is_not_linked),
        cmocka_unit_test(test_handler_is_off_from_the_start),
        cmocka_unit_test(test_an_invalid_spline_is_a_status),
        cmocka_unit_test(test_every_allocation_failing),
        cmocka_unit_test(test_a_modal_case_runs),
    };
    return cmocka_run_group_tests_name("gsl_errors", tests, NULL, NULL);
}
