/*
 * contact_solve.c — K̂ x = F̂ with the contact set iterated (contact_solve.h; src/MODEL.md
 * "Wheel–rail contact"): fill the values and the load for the current contact states, refactor on
 * the kept analysis, solve, set every state from the new penetrations (a_k of Eq. 3), and again
 * while any wheel changed.
 */
#include "solve/contact_solve.h"

#include <string.h>

#include "base/clock.h"
#include "base/error.h"

/* One solve with the current contact set, then the contact states from x; *changed: how many
 * wheels changed state. */
static ttbi_status solve_once(coupled_system *s, klu_solver *klu, double a0, double a1,
                              const double *history, double *x, long *changed,
                              ttbi_stats *stats, ttbi_error *err)
{
    const size_t n = (size_t)s->n;
    double t0 = clock_monotonic_s();
    if (history != NULL) memcpy(x, history, n * sizeof *x);
    else memset(x, 0, n * sizeof *x);
    system_fill_add(s, a0, a1, x); /* F̂ = F + M u + C w */
    double t1 = clock_monotonic_s();
    stats->time_refill_s += t1 - t0;
    TRY(klu_solver_factor(klu, &s->P, s->Ax, err));
    double t2 = clock_monotonic_s();
    stats->time_refactor_s += t2 - t1;
    TRY(klu_solver_solve(klu, s->n, x, err));
    double t3 = clock_monotonic_s();
    stats->time_solve_s += t3 - t2;
    *changed = system_update_contacts(s, x);
    stats->time_contact_s += clock_monotonic_s() - t3;
    return TTBI_OK;
}

ttbi_status contact_solve(coupled_system *s, klu_solver *klu, double a0, double a1,
                          const double *history, int max_iterations, double *x,
                          ttbi_stats *stats, ttbi_error *err)
{
    for (int iter = 1;; iter++) {
        long changed;
        TRY(solve_once(s, klu, a0, a1, history, x, &changed, stats, err));
        if (changed == 0) return TTBI_OK;
        if (iter >= max_iterations) {
            stats->n_contact_unsettled++;
            return TTBI_OK;
        }
        stats->n_contact_resolves++;
        if (iter == 1) stats->n_steps_resolved++;
    }
}
