/*
 * contact_solve.h — one solve of the coupled system with its contact set iterated (internal;
 * src/MODEL.md "Wheel–rail contact", Eq. 3): K̂ x = F̂ for the current contact states, the states
 * set again from x, and solved again while any wheel changed.  The static equilibrium, every
 * Newmark step and every position of the quasi-static sweep solve this way.
 */
#ifndef TTBI_CONTACT_SOLVE_H
#define TTBI_CONTACT_SOLVE_H

#include "assemble/system.h"
#include "solve/klu_solver.h"

/* x = K̂⁻¹ F̂ with K̂ = K + a0 M + a1 C and F̂ = F + history (history NULL: F̂ = F, a static
 * solve), at most max_iterations solves (the last contact set is kept if it still changes).
 * klu holds the analysis of s->P.  stats: the time of each part (time_refill_s, time_refactor_s,
 * time_solve_s, time_contact_s) and the counts n_contact_resolves, n_steps_resolved and
 * n_contact_unsettled are added to. */
ttbi_status contact_solve(coupled_system *s, klu_solver *klu, double a0, double a1,
                          const double *history, int max_iterations, double *x,
                          ttbi_stats *stats, ttbi_error *err);

#endif
