/*
 * sprung_mass_run.c — the Yang & Yau sprung mass run through the solver step by step, its peaks
 * (sprung_mass_run.h).
 */
#include "sprung_mass_run.h"

#include <math.h>

#include "assert_close.h"
#include "case_builders.h"
#include "solve/simulation.h"

sprung_mass_run_peaks sprung_mass_run(ttbi_case *c, const ref_sprung_mass_params *p)
{
    c->train.n_vehicle_types = c->train.n_consist = 0;
    case_vehicle_type mass = {.kind = VEHICLE_SPRUNG_MASS, .mass_kg = p->M_kg, .k_N_m = p->k_N_m};
    tc_add_vehicles(c, &mass, 1);
    c->train.speed_m_s = p->v_m_s;
    c->train.start_x_m = 0.0;
    c->train.gravity_m_s2 = p->g_m_s2;
    c->solver.t_end_s = p->L_m / p->v_m_s;
    ttbi_sim *sim;
    ttbi_error err;
    assert_int_equal(ttbi_sim_create(c, &sim, &err), TTBI_OK);
    assert_int_equal(sim_static_equilibrium(sim, &err), TTBI_OK);
    coupled_system *s = sim_system(sim);
    sprung_mass_run_peaks peaks = {0.0, 0.0};
    for (long k = 1; k <= s->n_steps; k++) {
        assert_int_equal(sim_newmark_step(sim, (double)k * c->solver.dt_s, &err), TTBI_OK);
        peaks.w_mid_m = fmax(peaks.w_mid_m,
                             fabs(system_girder_value(s, sim_displacement(sim), p->L_m / 2)));
        peaks.z_acc_m_s2 = fmax(peaks.z_acc_m_s2,
                                fabs(sim_acceleration(sim)[s->vehicle_dof0[0]]));
    }
    ttbi_sim_free(sim);
    return peaks;
}
