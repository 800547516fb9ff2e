/*
 * beam_run.c — a crossing of the beam run through the solver step by step, its peaks; the Yang &
 * Yau sprung mass put on the beam (beam_run.h).
 */
#include "beam_run.h"

#include <math.h>

#include "assert_close.h"
#include "case_builders.h"
#include "solve/simulation.h"

beam_run_peaks beam_run(const ttbi_case *c, double x_m)
{
    ttbi_sim *sim;
    ttbi_error err;
    assert_int_equal(ttbi_sim_create(c, &sim, &err), TTBI_OK);
    assert_int_equal(sim_static_equilibrium(sim, &err), TTBI_OK);
    coupled_system *s = sim_system(sim);
    int vehicle_dof = s->n_vehicles > 0 && s->vehicles[0].n_dof > 0;
    beam_run_peaks peaks = {0.0, 0.0, 0.0};
    for (long k = 1; k <= s->n_steps; k++) {
        assert_int_equal(sim_newmark_step(sim, (double)k * c->solver.dt_s, &err), TTBI_OK);
        const double *d = sim_displacement(sim), *a = sim_acceleration(sim);
        peaks.w_m = fmax(peaks.w_m, fabs(system_girder_value(s, d, x_m)));
        peaks.w_acc_m_s2 = fmax(peaks.w_acc_m_s2, fabs(system_girder_value(s, a, x_m)));
        if (vehicle_dof)
            peaks.vehicle_acc_m_s2 = fmax(peaks.vehicle_acc_m_s2, fabs(a[s->vehicle_dof0[0]]));
    }
    ttbi_sim_free(sim);
    return peaks;
}

beam_run_peaks sprung_mass_run(ttbi_case *c, const ref_sprung_mass_params *p)
{
    c->train.n_vehicle_types = c->train.n_consist = 0;
    case_vehicle_type mass = {.kind = VEHICLE_SPRUNG_MASS, .mass_kg = p->M_kg, .k_N_m = p->k_N_m};
    tc_add_vehicles(c, &mass, 1);
    c->train.speed_m_s = p->v_m_s;
    c->train.start_x_m = 0.0;
    c->train.gravity_m_s2 = p->g_m_s2;
    c->solver.t_end_s = p->L_m / p->v_m_s;
    return beam_run(c, p->L_m / 2);
}
