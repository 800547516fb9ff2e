/*
 * simulation.h — the back doors into a simulation, for the tests and the benchmarks (internal):
 * one static solve and one Newmark step (sim_step.c), the system, its KLU factorisation, the
 * state vectors and the checks (sim_access.c).  Embedders use ttbi.h.
 */
#ifndef TTBI_SIMULATION_H
#define TTBI_SIMULATION_H

#include "assemble/system.h"
#include "solve/klu_solver.h"
#include "solve/run_checks.h"

/* Static equilibrium with the train at its t = 0 position (contact set iterated). */
ttbi_status sim_static_equilibrium(ttbi_sim *sim, ttbi_error *err);
/* One Newmark step to time t1_s from the current state. */
ttbi_status sim_newmark_step(ttbi_sim *sim, double t1_s, ttbi_error *err);
coupled_system *sim_system(ttbi_sim *sim);
/* The KLU factorisation of the Newmark steps (its analysis follows sim_system(sim)->P). */
klu_solver *sim_klu(ttbi_sim *sim);
/* The state vectors (size sim_system(sim)->n), writable to set an initial state. */
double *sim_displacement(ttbi_sim *sim);
double *sim_velocity(ttbi_sim *sim);
double *sim_acceleration(ttbi_sim *sim);
/* The envelopes and checks of the simulation (run_checks.h). */
const sim_checks *sim_checks_of(const ttbi_sim *sim);

#endif
