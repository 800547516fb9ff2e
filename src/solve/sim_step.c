/*
 * sim_step.c — one step of the coupled system (paper §3.4, Fig. 3; src/MODEL.md "Integration"):
 * the static equilibrium with the train standing at its start, and the Newmark-β step, each a
 * solve with the contact set iterated (contact_solve.c; src/MODEL.md "Wheel–rail contact") on
 * the kept KLU analysis, analysed again only when the system's pattern changes; a singular matrix
 * or a diverged state is reported with the DOF concerned.
 */
#include <math.h>
#include <string.h>

#include "base/clock.h"
#include "base/error.h"
#include "solve/contact_solve.h"
#include "solve/sim_private.h"

/* A displacement beyond this (m) means the solution has blown up. */
static const double divergence_limit_m = 100.0;

/* The symbolic analysis of the current pattern: kept while the system's pattern stays, done
 * again when it changed (a wheel left its window). */
static ttbi_status analyse_pattern(ttbi_sim *sim, ttbi_error *err)
{
    if (sim->klu_pattern_version == sim->sys.pattern_version) return TTBI_OK;
    TRY(klu_solver_analyze(&sim->klu, &sim->sys.P, err));
    sim->klu_pattern_version = sim->sys.pattern_version;
    return TTBI_OK;
}

/* Solve K̂ x_new = F̂ with the contact set iterated (contact_solve.h); F̂ = F + history (the
 * Newmark terms M u + C w; NULL for statics). */
static ttbi_status solve_with_contacts(ttbi_sim *sim, double a0, double a1, const double *history,
                                       ttbi_error *err)
{
    TRY(analyse_pattern(sim, err));
    return contact_solve(&sim->sys, &sim->klu, a0, a1, history,
                         sim->c.solver.max_contact_iterations, sim->x_new, &sim->stats, err);
}

/* A singular factorisation: say when, and which DOF has the first zero pivot. */
static ttbi_status singular_at(ttbi_sim *sim, double t_s, ttbi_status status, ttbi_error *err)
{
    long col = (long)sim->klu.common.singular_col;
    if (status != TTBI_ERR_SOLVER || col < 0 || col >= (long)sim->sys.n) return status;
    char what[160], cause[sizeof err->message];
    system_describe_dof(&sim->sys, (idx_t)col, what, sizeof what);
    snprintf(cause, sizeof cause, "%s", err->message);
    error_set(err, NULL, 0, 0, "singular at t = %.6f s, first zero pivot at %s: %.700s", t_s,
              what, cause);
    return status;
}

static ttbi_status check_finite(ttbi_sim *sim, double t_s, ttbi_error *err)
{
    for (idx_t i = 0; i < sim->sys.n; i++) {
        double x = sim->x_new[i];
        if (isfinite(x) && fabs(x) < divergence_limit_m) continue;
        char what[160];
        system_describe_dof(&sim->sys, i, what, sizeof what);
        error_set(err, NULL, 0, 0, "diverged at t = %.6f s: %s = %g (limit %g m); try a smaller "
                  "solver.dt_s", t_s, what, x, divergence_limit_m);
        return TTBI_ERR_DIVERGED;
    }
    return TTBI_OK;
}

ttbi_status sim_static_equilibrium(ttbi_sim *sim, ttbi_error *err)
{
    system_move_wheels(&sim->sys, 0.0);
    TRY(singular_at(sim, 0.0, solve_with_contacts(sim, 0.0, 0.0, NULL, err), err));
    TRY(check_finite(sim, 0.0, err));
    memcpy(sim->x, sim->x_new, (size_t)sim->sys.n * sizeof *sim->x);
    memset(sim->v, 0, (size_t)sim->sys.n * sizeof *sim->v);
    memset(sim->a, 0, (size_t)sim->sys.n * sizeof *sim->a); /* M a = F − K x − C v = 0 */
    return TTBI_OK;
}

/* Wheels (of vehicles with DOFs) out of contact now: one wheel-step each. */
void sim_count_contact_losses(ttbi_sim *sim)
{
    const coupled_system *s = &sim->sys;
    for (long k = 0; k < s->n_wheels; k++)
        if (!s->wheels[k].in_contact && s->vehicles[s->wheels[k].vehicle].n_dof > 0)
            sim->stats.n_contact_losses++;
}

/* One Newmark step from t to t + dt. */
ttbi_status sim_newmark_step(ttbi_sim *sim, double t1_s, ttbi_error *err)
{
    coupled_system *s = &sim->sys;
    const newmark *nm = &sim->nm;
    if (system_move_wheels(s, t1_s)) TRY(system_pattern_update(s, err));
    double t0 = clock_monotonic_s();
    newmark_history_product(nm, &s->P0, s->M0x, s->C0x, sim->x, sim->v, sim->a, sim->MuCw);
    sim->stats.time_refill_s += clock_monotonic_s() - t0;
    TRY(singular_at(sim, t1_s, solve_with_contacts(sim, nm->a0, nm->a1, sim->MuCw, err), err));
    TRY(check_finite(sim, t1_s, err));
    newmark_advance(nm, (long)s->n, sim->x_new, sim->x, sim->v, sim->a);
    sim_count_contact_losses(sim);
    return TTBI_OK;
}

void sim_solver_stats(ttbi_sim *sim)
{
    const klu_solver *k = &sim->klu;
    ttbi_stats *stats = &sim->stats;
    stats->n_analyses = k->n_analyses;
    stats->n_factorisations = k->n_factorisations;
    stats->n_refactorisations = k->n_refactorisations;
    stats->nnz_lu = klu_solver_nnz_lu(k);
    stats->nnz_matrix = (long)sim->sys.P.nnz;
    stats->min_rcond = k->min_rcond;
}
