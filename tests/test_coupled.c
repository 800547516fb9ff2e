/*
 * test_coupled.c — the full train–track–bridge system: static wheel loads
 * at rest, loss of contact over a deep dip, and KLU refactorisation against a fresh factorisation.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "assert_close.h"
#include "case_builders.h"
#include "run_dir.h"
#include "solve/simulation.h"

/* A 32 m simply supported span with 30 m approaches and three heavy-haul wagons. */
static void small_system(ttbi_case *c)
{
    tc_defaults(c);
    const double span = 32.0;
    tc_continuous_beam(c, &span, 1, 3.45e10, 9.0, 7.0 * 2500 + 6000, 1.0);
    tc_track(c, 30.0, 30.0, 0.5);
    case_vehicle_type wagon = tc_heavy_haul_wagon();
    tc_add_vehicles(c, &wagon, 3);
    c->train.speed_m_s = 80 / 3.6;
    c->train.start_x_m = -2.0;
    c->solver.dt_s = 1e-3;
    c->solver.end = END_PAST_BRIDGE;
    c->solver.past_bridge_m = 0.0;
}

static void test_static_wheel_loads(void **state)
{
    (void)state;
    ttbi_case c;
    small_system(&c);
    ttbi_sim *sim;
    ttbi_error err;
    assert_int_equal(ttbi_sim_create(&c, &sim, &err), TTBI_OK);
    assert_int_equal(sim_static_equilibrium(sim, &err), TTBI_OK);
    coupled_system *s = sim_system(sim);
    const case_vehicle_type *w = &c.train.vehicle_types[0];
    const double wagon_weight = (w->m_c_kg + 2 * w->m_t_kg + 4 * w->m_w_kg) * 9.81;
    double sum = 0.0;
    assert_int_equal(s->n_wheels, 12);
    for (long k = 0; k < s->n_wheels; k++) {
        assert_close(s->wheels[k].force_N, wagon_weight / 4, 1e-9, 0);
        sum += s->wheels[k].force_N;
    }
    assert_close(sum, 3 * wagon_weight, 1e-9, 0);
    /* the front wheels stand on the ballasted rail, the rear ones on the rigid ground */
    assert_true(s->wheels[0].element >= 0);
    assert_true(s->wheels[11].element < 0);
    ttbi_sim_free(sim);
}

static void test_loss_of_contact(void **state)
{
    (void)state;
    ttbi_case c;
    small_system(&c);
    /* dips 4 mm deep and 1 m long, far deeper than the static compression P/k_wr = 0.09 mm,
     * taken at 22 m/s: the wheel cannot follow it */
    c.irregularity.kind = IRREG_SINE;
    c.irregularity.amplitude_m = 2e-3;
    c.irregularity.wavelength_m = 1.0;
    c.irregularity.x0_m = 5.0;
    ttbi_sim *sim;
    ttbi_error err;
    assert_int_equal(ttbi_sim_create(&c, &sim, &err), TTBI_OK);
    assert_int_equal(sim_static_equilibrium(sim, &err), TTBI_OK);
    coupled_system *s = sim_system(sim);
    long zero_force = 0;
    for (long k = 1; k <= 600; k++) {
        assert_int_equal(sim_newmark_step(sim, (double)k * c.solver.dt_s, &err), TTBI_OK);
        for (long w = 0; w < s->n_wheels; w++) {
            const wheel_state *ws = &s->wheels[w];
            assert_true(ws->force_N >= 0.0);
            if (!ws->in_contact) {
                zero_force++;
                assert_true(ws->force_N == 0.0);
                assert_true(ws->penetration_m <= 0.0);
            } else assert_true(ws->penetration_m > 0.0);
        }
    }
    ttbi_stats st = {.size = sizeof st};
    ttbi_sim_stats(sim, &st, NULL);
    print_message("wheel-steps out of contact %ld, contact re-solves %ld in %ld steps\n", zero_force,
                  st.n_contact_resolves, st.n_steps_resolved);
    assert_true(zero_force > 0);
    assert_int_equal(st.n_contact_losses, zero_force);
    assert_true(st.n_steps_resolved > 0);
    assert_true(st.n_contact_resolves >= st.n_steps_resolved);
    assert_int_equal(st.n_contact_unsettled, 0); /* every step's contact set settled */
    ttbi_sim_free(sim);
}

static void test_refactor_equals_fresh_factor(void **state)
{
    (void)state;
    ttbi_case c;
    small_system(&c);
    c.irregularity.kind = IRREG_SINE;
    c.irregularity.amplitude_m = 0.5e-3;
    c.irregularity.wavelength_m = 5.0;
    ttbi_sim *sim;
    ttbi_error err;
    assert_int_equal(ttbi_sim_create(&c, &sim, &err), TTBI_OK);
    assert_int_equal(sim_static_equilibrium(sim, &err), TTBI_OK);
    for (long k = 1; k <= 300; k++)
        assert_int_equal(sim_newmark_step(sim, (double)k * c.solver.dt_s, &err), TTBI_OK);
    coupled_system *s = sim_system(sim);
    klu_solver *k = sim_klu(sim);
    assert_true(k->n_refactorisations > 100);
    size_t n = (size_t)s->n;
    double *b1 = malloc(n * sizeof *b1), *b2 = malloc(n * sizeof *b2);
    for (size_t i = 0; i < n; i++) b1[i] = b2[i] = sin(0.37 * (double)i) * 1e5;
    assert_int_equal(klu_solver_solve(k, s->n, b1, &err), TTBI_OK); /* refactored */
    klu_l_numeric *fresh = klu_l_factor(s->P.Ap, s->P.Ai, s->Ax, k->symbolic, &k->common);
    assert_non_null(fresh);
    assert_true(klu_l_solve(k->symbolic, fresh, s->n, 1, b2, &k->common));
    double diff = 0, norm = 0;
    for (size_t i = 0; i < n; i++) {
        diff = fmax(diff, fabs(b1[i] - b2[i]));
        norm = fmax(norm, fabs(b2[i]));
    }
    print_message("refactor vs fresh factor: max difference %.3e of max %.3e\n", diff, norm);
    assert_true(diff <= 1e-12 * norm);
    klu_l_free_numeric(&fresh, &k->common);
    free(b1);
    free(b2);
    ttbi_sim_free(sim);
}

static void test_run_counts_analyses(void **state)
{
    (void)state;
    ttbi_case c;
    small_system(&c);
    c.irregularity.kind = IRREG_SINE;
    c.irregularity.amplitude_m = 0.5e-3;
    c.irregularity.wavelength_m = 5.0;
    c.outputs.every = 10;
    tc_add_probe(&c, "bridge_midspan_disp", PROBE_BRIDGE, QTY_DISPLACEMENT, 16.0, 0, 0);
    tc_add_probe(&c, "wheel1_force", PROBE_CONTACT_FORCE, QTY_FORCE, 0, 2, 1);
    char dir[] = "/tmp/ttbi_test_XXXXXX";
    assert_non_null(mkdtemp(dir));
    ttbi_sim *sim;
    ttbi_error err;
    assert_int_equal(ttbi_sim_create(&c, &sim, &err), TTBI_OK);
    assert_int_equal(ttbi_sim_run(sim, dir, NULL, 0, NULL, NULL, &err), TTBI_OK);
    ttbi_stats st = {.size = sizeof st};
    ttbi_sim_stats(sim, &st, NULL);
    print_message("steps %ld, analyses %ld, factorisations %ld, refactorisations %ld\n",
                  st.n_steps_done, st.n_analyses, st.n_factorisations, st.n_refactorisations);
    assert_int_equal(st.n_steps_done, st.n_steps_planned);
    assert_true(st.n_analyses >= 1);
    assert_true(st.n_analyses * 20 < st.n_steps_done);
    assert_true(st.n_refactorisations + st.n_factorisations >= st.n_steps_done);
    /* the summary reports them */
    char path[256], line[256];
    snprintf(path, sizeof path, "%s/summary.yaml", dir);
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    long analyses = -1;
    while (fgets(line, sizeof line, f)) sscanf(line, " analyses: %ld", &analyses);
    fclose(f);
    assert_int_equal(analyses, st.n_analyses);
    run_dir_remove(dir);
    ttbi_sim_free(sim);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_static_wheel_loads),
        cmocka_unit_test(test_loss_of_contact),
        cmocka_unit_test(test_refactor_equals_fresh_factor),
        cmocka_unit_test(test_run_counts_analyses),
    };
    return cmocka_run_group_tests_name("coupled", tests, NULL, NULL);
}
