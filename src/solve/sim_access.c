/*
 * sim_access.c — the back doors of simulation.h: a simulation's system, KLU factors, state
 * vectors and checks, for the tests, the benchmarks and the check getters of run_checks.c.
 */
#include "solve/sim_private.h"

coupled_system *sim_system(ttbi_sim *sim)
{
    return &sim->sys;
}

klu_solver *sim_klu(ttbi_sim *sim)
{
    return &sim->klu;
}

double *sim_displacement(ttbi_sim *sim)
{
    return sim->x;
}

double *sim_velocity(ttbi_sim *sim)
{
    return sim->v;
}

double *sim_acceleration(ttbi_sim *sim)
{
    return sim->a;
}

const sim_checks *sim_checks_of(const ttbi_sim *sim)
{
    return &sim->checks;
}
