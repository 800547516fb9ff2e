/*
 * test_moving_load.c — the coupled solver on the classical single-span benchmarks: a constant
 * force crossing a simply supported beam against Frýba's closed-form modal series, and the Yang &
 * Yau (1997) sprung mass (run by beam_run.c) against an independent modal solution.
 */
#include <math.h>
#include <stdlib.h>

#include "assert_close.h"
#include "beam_run.h"
#include "case_builders.h"
#include "reference_beam.h"
#include "solve/simulation.h"

static const double L = 25.0, E = 2.87e9, I = 2.9, m = 2303.0;

static void beam_case(ttbi_case *c, double speed_m_s)
{
    tc_defaults(c);
    tc_continuous_beam(c, &L, 1, E, I, m, 0.5);
    c->train.speed_m_s = speed_m_s;
    c->train.start_x_m = 0.0;
    c->solver.dt_s = 1e-3;
    c->solver.t_end_s = L / speed_m_s;
}

static void test_moving_force_fryba(void **state)
{
    (void)state;
    const double P = 5750 * 9.81, v = 27.78;
    ttbi_case c;
    beam_case(&c, v);
    case_vehicle_type force = {.kind = VEHICLE_MOVING_FORCE, .force_N = P};
    tc_add_vehicles(&c, &force, 1);
    ttbi_sim *sim;
    ttbi_error err;
    assert_int_equal(ttbi_sim_create(&c, &sim, &err), TTBI_OK);
    assert_int_equal(sim_static_equilibrium(sim, &err), TTBI_OK);
    coupled_system *s = sim_system(sim);
    double sum_sq = 0.0, peak = 0.0;
    long n = 0;
    for (long k = 1; k <= s->n_steps; k++) {
        double t = (double)k * c.solver.dt_s;
        assert_int_equal(sim_newmark_step(sim, t, &err), TTBI_OK);
        double w = system_girder_value(s, sim_displacement(sim), L / 2);
        double ref = ref_moving_force_deflection_m(L / 2, t, L, E * I, m, P, v, 50);
        sum_sq += (w - ref) * (w - ref);
        peak = fmax(peak, fabs(ref));
        n++;
    }
    double rms = sqrt(sum_sq / (double)n);
    print_message("moving force: peak %.6e m, RMS difference %.3e m = %.4f %% of the peak\n", peak,
                  rms, 100 * rms / peak);
    assert_true(rms < 1e-3 * peak); /* measured 0.026 % */
    assert_close(peak, 2.3969e-3, 1e-3, 0); /* the reference itself: Frýba's series */
    ttbi_sim_free(sim);
}

static void test_sprung_mass_yang_yau(void **state)
{
    (void)state;
    ref_sprung_mass_params p;
    ref_sprung_mass_params_yang_yau_1997(&p);
    ref_sprung_mass_peaks ref;
    assert_int_equal(ref_sprung_mass_peaks_compute(&p, 20, 1e-5, &ref), 0);

    ttbi_case c;
    beam_case(&c, p.v_m_s);
    beam_run_peaks run = sprung_mass_run(&c, &p);
    print_message("sprung mass: peak deflection %.6e m (reference %.6e), peak acceleration "
                  "%.5f m/s^2 (reference %.5f)\n", run.w_m, ref.w_mid_peak_m,
                  run.vehicle_acc_m_s2, ref.z_acc_peak_m_s2);
    /* measured: −0.017 % and +0.03 %; a 1 % heavier girder moves them by +0.2 % and −1.2 % */
    assert_close(run.w_m, ref.w_mid_peak_m, 1e-3, 0);
    assert_close(run.vehicle_acc_m_s2, ref.z_acc_peak_m_s2, 3e-3, 0);
    assert_close(ref.w_mid_peak_m, 2.41e-3, 0.01, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_moving_force_fryba),
        cmocka_unit_test(test_sprung_mass_yang_yau),
    };
    return cmocka_run_group_tests_name("moving_load", tests, NULL, NULL);
}
