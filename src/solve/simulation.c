/*
 * simulation.c — a run of the coupled system: static equilibrium with the train standing at its
 * start, then the hand-coded Newmark-β loop (paper §3.4, Fig. 3; src/MODEL.md "Integration"),
 * each step refilling the values, refactoring with KLU on the kept analysis (analysed again only
 * when the system's pattern changes), and re-solving while any wheel changes its contact state
 * (src/MODEL.md "Wheel–rail contact").  The steps run in
 * one call (ttbi_sim_run) or in slices the host asks for (ttbi_sim_advance); every output step
 * goes to the history file, if any, and to the observer.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/clock.h"
#include "base/error.h"
#include "base/safe_file.h"
#include "solve/ida_integrator.h"
#include "solve/klu_solver.h"
#include "solve/newmark.h"
#include "output/output.h"
#include "output/probes.h"
#include "model/resolution.h"
#include "solve/simulation.h"
#include "assemble/system.h"
#include "solve/system_ida.h"

/* A displacement beyond this (m) means the solution has blown up. */
static const double divergence_limit_m = 100.0;

struct ttbi_sim {
    ttbi_case c;
    coupled_system sys;
    klu_solver klu;           /* the factors of K̂ on sys.P */
    long klu_pattern_version; /* the sys.pattern_version klu analysed (0: none) */
    newmark nm;
    double *x, *v, *a, *x_new;
    double *MuCw;             /* M u + C w: the Newmark history terms of F̂ (newmark.h) */
    probe probes[CASE_MAX_PROBES];
    double values[CASE_MAX_PROBES]; /* the probes at the last output step */
    ttbi_stats stats;
    ttbi_observer_fn observer;
    void *observer_user;
    long k_done;      /* steps done; -1 before the static equilibrium */
    int sampled;      /* values holds an output step */
    int failed;       /* a call failed other than by cancellation: only a run (starting over) */
    ttbi_error error; /* the outcome of the last call (ttbi_sim_last_error) */
    double t_done_s;                /* time of the last completed step */
    char warnings[RESOLUTION_MAX_WARNINGS][RESOLUTION_WARNING_LEN];
    int n_warnings;
    sim_checks checks; /* envelopes, dynamic amplification, code checks (issue 12) */
};

static void model_stats(ttbi_sim *sim)
{
    const coupled_system *s = &sim->sys;
    ttbi_stats *stats = &sim->stats;
    stats->n_dof_bridge = (long)s->n_bridge;
    stats->n_dof_rail = (long)s->n_rail;
    stats->n_dof_vehicle = (long)s->n_vehicle;
    stats->n_dof_total = (long)s->n;
    stats->n_bridge_elements = s->bridge.n_elements;
    stats->n_rail_elements = sim->c.track.present ? s->track.n_elements : 0;
    stats->n_vehicles = s->n_vehicles;
    stats->n_wheels = s->n_wheels;
    stats->nnz_matrix = (long)s->P.nnz;
    stats->n_steps_planned = s->n_steps;
}

/* Counters and probes as before the first step. */
static void reset_results(ttbi_sim *sim)
{
    const ttbi_case *c = &sim->c;
    memset(&sim->stats, 0, sizeof sim->stats);
    probes_init(sim->probes, &c->outputs, &sim->sys, c->solver.dt_s * c->outputs.every);
    sim_checks_reset(&sim->checks);
    model_stats(sim);
    sim->stats.min_rcond = INFINITY;
    sim->stats.integrator = c->solver.integrator == INTEGRATOR_IDA ? "ida" : "newmark";
    sim->k_done = -1;
    sim->t_done_s = 0.0;
    sim->sampled = 0;
    sim->failed = 0;
}

ttbi_status ttbi_sim_create(const ttbi_case *c, ttbi_sim **out, ttbi_error *err)
{
    error_clear(err);
    if (c == NULL || out == NULL) {
        error_set(err, NULL, 0, 0, "ttbi_sim_create: c and out must not be NULL");
        return TTBI_ERR_INPUT;
    }
    *out = NULL;
    ttbi_sim *sim = calloc(1, sizeof *sim);
    if (sim == NULL) return error_nomem(err, "the simulation");
    sim->c = *c;
    klu_solver_init(&sim->klu, c->solver.rcond_min);
    ttbi_status status = system_build(&sim->c, &sim->sys, err);
    if (status != TTBI_OK) {
        free(sim);
        return status;
    }
    size_t n = (size_t)sim->sys.n;
    double **vec[] = {&sim->x, &sim->v, &sim->a, &sim->x_new, &sim->MuCw};
    for (size_t i = 0; i < sizeof vec / sizeof *vec; i++)
        if ((*vec[i] = calloc(n ? n : 1, sizeof(double))) == NULL) {
            ttbi_sim_free(sim);
            return error_nomem(err, "the state vectors");
        }
    newmark_init(&sim->nm, c->solver.dt_s, c->solver.beta, c->solver.gamma);
    status = sim_checks_create(&sim->checks, &sim->c, &sim->sys,
                               c->solver.dt_s * c->outputs.every, err);
    if (status != TTBI_OK) {
        ttbi_sim_free(sim);
        return status;
    }
    reset_results(sim);
    sim->n_warnings = resolution_warnings(&sim->c, sim->warnings);
    *out = sim;
    return TTBI_OK;
}

void ttbi_sim_free(ttbi_sim *sim)
{
    if (sim == NULL) return;
    system_free(&sim->sys);
    klu_solver_free(&sim->klu);
    sim_checks_free(&sim->checks);
    free(sim->x);
    free(sim->v);
    free(sim->a);
    free(sim->x_new);
    free(sim->MuCw);
    free(sim);
}

/* The symbolic analysis of the current pattern: kept while the system's pattern stays, done
 * again when it changed (a wheel left its window). */
static ttbi_status analyse_pattern(ttbi_sim *sim, ttbi_error *err)
{
    if (sim->klu_pattern_version == sim->sys.pattern_version) return TTBI_OK;
    TRY(klu_solver_analyze(&sim->klu, &sim->sys.P, err));
    sim->klu_pattern_version = sim->sys.pattern_version;
    return TTBI_OK;
}

/* One solve of K̂ x_new = F̂ with the current contact set (with_history = 0: F̂ = F, statics),
 * then the contact states from x_new; *changed: how many wheels changed state. */
static ttbi_status solve_once(ttbi_sim *sim, double a0, double a1, int with_history, long *changed,
                              ttbi_error *err)
{
    coupled_system *s = &sim->sys;
    ttbi_stats *stats = &sim->stats;
    const size_t n = (size_t)s->n;
    double t0 = clock_monotonic_s();
    if (with_history) memcpy(sim->x_new, sim->MuCw, n * sizeof *sim->x_new);
    else memset(sim->x_new, 0, n * sizeof *sim->x_new);
    system_fill_add(s, a0, a1, sim->x_new); /* F̂ = F + M u + C w */
    double t1 = clock_monotonic_s();
    stats->time_refill_s += t1 - t0;
    TRY(klu_solver_factor(&sim->klu, &s->P, s->Ax, err));
    double t2 = clock_monotonic_s();
    stats->time_refactor_s += t2 - t1;
    TRY(klu_solver_solve(&sim->klu, s->n, sim->x_new, err));
    double t3 = clock_monotonic_s();
    stats->time_solve_s += t3 - t2;
    *changed = system_update_contacts(s, sim->x_new);
    stats->time_contact_s += clock_monotonic_s() - t3;
    return TTBI_OK;
}

/* Solve K̂ x_new = F̂ with the current contact set, re-solving while any wheel changes state (at
 * most max_contact_iterations solves); with_history = 0 for statics. */
static ttbi_status solve_with_contacts(ttbi_sim *sim, double a0, double a1, int with_history,
                                       ttbi_error *err)
{
    ttbi_stats *stats = &sim->stats;
    TRY(analyse_pattern(sim, err));
    for (int iter = 1;; iter++) {
        long changed;
        TRY(solve_once(sim, a0, a1, with_history, &changed, err));
        if (changed == 0) return TTBI_OK;
        if (iter >= sim->c.solver.max_contact_iterations) {
            stats->n_contact_unsettled++;
            return TTBI_OK;
        }
        stats->n_contact_resolves++;
        if (iter == 1) stats->n_steps_resolved++;
    }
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
    TRY(singular_at(sim, 0.0, solve_with_contacts(sim, 0.0, 0.0, 0, err), err));
    TRY(check_finite(sim, 0.0, err));
    memcpy(sim->x, sim->x_new, (size_t)sim->sys.n * sizeof *sim->x);
    memset(sim->v, 0, (size_t)sim->sys.n * sizeof *sim->v);
    memset(sim->a, 0, (size_t)sim->sys.n * sizeof *sim->a); /* M a = F − K x − C v = 0 */
    return TTBI_OK;
}

/* Wheels (of vehicles with DOFs) out of contact now: one wheel-step each. */
static void count_contact_losses(ttbi_sim *sim)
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
    TRY(singular_at(sim, t1_s, solve_with_contacts(sim, nm->a0, nm->a1, 1, err), err));
    TRY(check_finite(sim, t1_s, err));
    newmark_advance(nm, (long)s->n, sim->x_new, sim->x, sim->v, sim->a);
    count_contact_losses(sim);
    return TTBI_OK;
}

/* An output step: the probes on state (x, v, a) at t_s, to the history (if any) and the observer
 * (TTBI_ERR_CANCELLED if it says stop). */
static ttbi_status sample_probes(ttbi_sim *sim, double t_s, const double *x, const double *v,
                                 const double *a, FILE *history, ttbi_error *err)
{
    double t0 = clock_monotonic_s();
    int n = sim->c.outputs.n_probes;
    for (int i = 0; i < n; i++)
        sim->values[i] = probe_sample(&sim->probes[i], &sim->sys, x, v, a, t_s);
    sim_checks_sample(&sim->checks, &sim->sys, x, a, t_s);
    sim->sampled = 1;
    if (history != NULL) history_write_row(history, t_s, sim->values, n);
    sim->stats.time_output_s += clock_monotonic_s() - t0;
    if (sim->observer == NULL ||
        sim->observer(sim->observer_user, t_s, sim->values, (size_t)n) == 0)
        return TTBI_OK;
    error_set(err, NULL, 0, 0, "cancelled by the observer at t = %.6f s", t_s);
    return TTBI_ERR_CANCELLED;
}

static void solver_stats(ttbi_sim *sim)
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

/* ---- the IDA cross-check (issue 5) --------------------------------------------------------- */

typedef struct {
    ttbi_sim *sim;
    FILE *history;
    ttbi_progress_fn progress;
    void *user;
    long n_outputs;
} ida_output_context;

static int ida_output(void *user, double t_s, const double *x, const double *v, const double *a)
{
    ida_output_context *o = user;
    ttbi_sim *sim = o->sim;
    coupled_system *s = &sim->sys;
    system_move_wheels(s, t_s);
    system_evaluate_contacts(s, x);
    if (sample_probes(sim, t_s, x, v, a, o->history, NULL) != TTBI_OK) return 1;
    count_contact_losses(sim);
    o->n_outputs++;
    sim->t_done_s = t_s;
    double fraction = sim->sys.t_end_s > 0 ? t_s / sim->sys.t_end_s : 1.0;
    return o->progress && o->progress(o->user, fraction);
}

static ttbi_status integrate_ida(ttbi_sim *sim, FILE *history, ttbi_progress_fn progress,
                                 void *user, ttbi_error *err)
{
    TRY(sim_static_equilibrium(sim, err));
    const case_solver *cs = &sim->c.solver;
    const double output_dt = cs->dt_s * sim->c.outputs.every;
    ida_output_context out = {.sim = sim, .history = history, .progress = progress, .user = user};
    system_ida_context context = {.err = err};
    ida_model model;
    TRY(system_ida_model(&sim->sys, cs->atol_rail / cs->atol, &context, &model, err));
    ida_options opt = {.rtol = cs->rtol, .atol = cs->atol,
                       .max_step_s = cs->max_step_s > 0 ? cs->max_step_s : cs->dt_s};
    ida_stats ida = {0};
    ttbi_status status = ida_integrate(&model, sim->x, sim->v, sim->sys.t_end_s, output_dt, &opt,
                                       ida_output, &out, &ida, err);
    system_ida_free(&context);
    ttbi_stats *stats = &sim->stats;
    stats->n_ida_steps = ida.n_steps;
    stats->n_ida_residuals = ida.n_residuals;
    stats->n_ida_jacobians = ida.n_jacobians;
    stats->n_ida_roots = ida.n_roots_found;
    stats->n_ida_reinits = ida.n_reinits;
    stats->n_steps_done = status == TTBI_OK ? sim->sys.n_steps
                        : out.n_outputs > 0 ? out.n_outputs - 1 : 0;
    sim->k_done = stats->n_steps_done;
    return status;
}

/* The static equilibrium and its output step, t = 0. */
static ttbi_status begin(ttbi_sim *sim, FILE *history, ttbi_error *err)
{
    TRY(sim_static_equilibrium(sim, err));
    sim->k_done = 0;
    return sample_probes(sim, 0.0, sim->x, sim->v, sim->a, history, err);
}

/* Newmark steps from the one after the last done to k_end, sampling the output steps (every
 * outputs.every and the last of the run). */
static ttbi_status integrate_to(ttbi_sim *sim, long k_end, FILE *history,
                                ttbi_progress_fn progress, void *user, ttbi_error *err)
{
    const long n_steps = sim->sys.n_steps;
    for (long k = sim->k_done + 1; k <= k_end; k++) {
        double t1 = (double)k * sim->c.solver.dt_s;
        TRY(sim_newmark_step(sim, t1, err));
        sim->k_done = sim->stats.n_steps_done = k;
        sim->t_done_s = t1;
        if (k % sim->c.outputs.every == 0 || k == n_steps)
            TRY(sample_probes(sim, t1, sim->x, sim->v, sim->a, history, err));
        if (history != NULL && ferror(history))
            return TTBI_ERR_IO; /* a full disk: stop now (finish_outputs) */
        /* every step, so that a signal stops the run at the end of the current one */
        if (progress && progress(user, (double)k / (double)n_steps)) {
            error_set(err, NULL, 0, 0, "cancelled at t = %.6f s", t1);
            return TTBI_ERR_CANCELLED;
        }
    }
    return TTBI_OK;
}

static ttbi_status integrate(ttbi_sim *sim, FILE *history, ttbi_progress_fn progress, void *user,
                             ttbi_error *err)
{
    if (sim->c.solver.integrator == INTEGRATOR_IDA) return integrate_ida(sim, history, progress, user, err);
    TRY(begin(sim, history, err));
    return integrate_to(sim, sim->sys.n_steps, history, progress, user, err);
}

/* Back to the state ttbi_sim_create left, unless nothing has happened since: the model is
 * rebuilt, so that a run after any other gives its results bit for bit. */
static ttbi_status start_over(ttbi_sim *sim, ttbi_error *err)
{
    if (sim->k_done < 0 && !sim->failed) return TTBI_OK;
    system_free(&sim->sys);
    klu_solver_free(&sim->klu);
    klu_solver_init(&sim->klu, sim->c.solver.rcond_min);
    sim->klu_pattern_version = 0;
    sim->failed = 1; /* until the model stands again */
    TRY(system_build(&sim->c, &sim->sys, err));
    reset_results(sim);
    return TTBI_OK;
}

/* The outcome of a call on sim: kept in the handle, given to the caller (if err is not NULL);
 * any failure but a cancellation or a refused argument leaves only a run to start over. */
static ttbi_status keep_outcome(ttbi_sim *sim, ttbi_status status, ttbi_error *err)
{
    if (status != TTBI_OK && status != TTBI_ERR_CANCELLED && status != TTBI_ERR_INPUT)
        sim->failed = 1;
    if (err != NULL) *err = sim->error;
    return status;
}

static ttbi_status null_sim(const char *function, ttbi_error *err)
{
    error_clear(err);
    error_set(err, NULL, 0, 0, "%s: sim must not be NULL", function);
    return TTBI_ERR_INPUT;
}

/* The history so far, the irregularity and the summary of a run. */
static ttbi_status write_outputs(ttbi_sim *sim, const char *dir, safe_file *history,
                                 const summary_content *sc, ttbi_error *err)
{
    TRY(safe_file_commit(history, err));
    TRY(irregularity_write_files(&sim->c, sim->sys.irr, &sim->sys.track, dir, err));
    if (sim->checks.finished) TRY(sim_checks_write(&sim->checks, &sim->sys, dir, err));
    return summary_write(dir, sc, err);
}

/* The files of a finished or stopped run (write_outputs); the summary says complete: false and
 * why when the run stopped (status, message in err).  A run that failed writing its files is
 * not summarised (there may be no room for it); a run without a directory writes nothing. */
static ttbi_status finish_outputs(ttbi_sim *sim, const char *dir, safe_file *history,
                                  ttbi_status status, const char *const *overrides_used,
                                  size_t n_overrides, ttbi_error *err)
{
    if (dir == NULL) return status; /* a run without files */
    if (status == TTBI_ERR_IO) safe_file_abandon(history, err);
    if (status == TTBI_ERR_NOMEM) safe_file_discard(history);
    if (status == TTBI_ERR_IO || status == TTBI_ERR_NOMEM) return status;
    ttbi_error out_err;
    ttbi_error *e = status == TTBI_OK ? err : &out_err; /* a stopped run keeps its first message */
    const char *warnings[RESOLUTION_MAX_WARNINGS];
    for (int i = 0; i < sim->n_warnings; i++) warnings[i] = sim->warnings[i];
    summary_content sc = {.case_name = sim->c.name, .complete = status == TTBI_OK,
                          .reason = status == TTBI_ERR_CANCELLED ? "interrupted" : err->message,
                          .t_stopped_s = sim->t_done_s, .warnings = warnings,
                          .n_warnings = sim->n_warnings, .overrides = overrides_used,
                          .n_overrides = n_overrides, .stats = &sim->stats,
                          .probes = sim->probes, .n_probes = sim->c.outputs.n_probes,
                          .dt_s = sim->c.solver.dt_s, .t_end_s = sim->sys.t_end_s,
                          .output_every = sim->c.outputs.every,
                          .references = sim->c.references, .n_references = sim->c.n_references,
                          .checks = sim->checks.finished ? &sim->checks.results : NULL};
    ttbi_status out = write_outputs(sim, dir, history, &sc, e);
    if (out != TTBI_OK && status != TTBI_OK) /* both: the run's message, then the file's */
        snprintf(err->message + strlen(err->message), sizeof err->message - strlen(err->message),
                 "; and %s: %s", out_err.file, out_err.message);
    return status != TTBI_OK ? status : out;
}

static ttbi_status run(ttbi_sim *sim, const char *dir, const char *const *overrides_used,
                       size_t n_overrides, ttbi_progress_fn progress, void *user, ttbi_error *err)
{
    double t_start = clock_monotonic_s();
    TRY(start_over(sim, err));
    safe_file history = {.file = NULL};
    if (dir != NULL) {
        TRY(safe_file_open(&history, dir, "history.csv", err));
        history_write_header(history.file, sim->probes, sim->c.outputs.n_probes);
    }
    ttbi_status status = integrate(sim, history.file, progress, user, err);
    solver_stats(sim);
    sim->stats.wall_time_s = clock_monotonic_s() - t_start;
    if (status == TTBI_OK) status = sim_checks_finish(&sim->checks, &sim->c, &sim->sys, err);
    return finish_outputs(sim, dir, &history, status, overrides_used, n_overrides, err);
}

ttbi_status ttbi_sim_run(ttbi_sim *sim, const char *dir, const char *const *overrides_used,
                         size_t n_overrides, ttbi_progress_fn progress, void *user,
                         ttbi_error *err)
{
    if (sim == NULL) return null_sim("ttbi_sim_run", err);
    error_clear(&sim->error);
    ttbi_status status = run(sim, dir, overrides_used, n_overrides, progress, user, &sim->error);
    return keep_outcome(sim, status, err);
}

/* The last step at or before t_s, at most the last step of the run. */
static long step_at(const ttbi_sim *sim, double t_s)
{
    const long n_steps = sim->sys.n_steps;
    double k = floor(t_s / sim->c.solver.dt_s + 1e-9);
    return t_s >= sim->sys.t_end_s || k >= (double)n_steps ? n_steps : (long)k;
}

static ttbi_status advance(ttbi_sim *sim, double t_s, ttbi_error *err)
{
    if (!(t_s >= 0.0)) {
        error_set(err, NULL, 0, 0, "ttbi_sim_advance: t_s = %g; expected a time >= 0 s", t_s);
        return TTBI_ERR_INPUT;
    }
    if (sim->c.solver.integrator == INTEGRATOR_IDA) {
        error_set(err, NULL, 0, 0, "ttbi_sim_advance integrates by Newmark only; the case sets "
                  "solver.integrator: ida (ttbi_sim_run runs it)");
        return TTBI_ERR_INPUT;
    }
    if (sim->failed) {
        error_set(err, NULL, 0, 0, "ttbi_sim_advance: the simulation failed earlier; only "
                  "ttbi_sim_run (which starts over) or ttbi_sim_free may follow");
        return TTBI_ERR_INPUT;
    }
    if (sim->k_done < 0) TRY(begin(sim, NULL, err));
    return integrate_to(sim, step_at(sim, t_s), NULL, NULL, NULL, err);
}

ttbi_status ttbi_sim_advance(ttbi_sim *sim, double t_s, ttbi_error *err)
{
    if (sim == NULL) return null_sim("ttbi_sim_advance", err);
    error_clear(&sim->error);
    double t_start = clock_monotonic_s();
    /* after the quasi-static sweep the system holds the sweep's pattern, not the run's */
    int finished = sim->checks.finished;
    ttbi_status status = advance(sim, t_s, &sim->error);
    if (!finished) solver_stats(sim);
    sim->stats.wall_time_s += clock_monotonic_s() - t_start;
    if (status == TTBI_OK && sim->k_done == sim->sys.n_steps)
        status = sim_checks_finish(&sim->checks, &sim->c, &sim->sys, &sim->error);
    return keep_outcome(sim, status, err);
}

ttbi_status ttbi_sim_set_observer(ttbi_sim *sim, ttbi_observer_fn fn, void *user)
{
    if (sim == NULL) return TTBI_ERR_INPUT;
    sim->observer = fn;
    sim->observer_user = user;
    return TTBI_OK;
}

double ttbi_sim_time_s(const ttbi_sim *sim)
{
    return sim->k_done > 0 ? (double)sim->k_done * sim->c.solver.dt_s : 0.0;
}

double ttbi_sim_end_time_s(const ttbi_sim *sim)
{
    return sim->sys.t_end_s;
}

const ttbi_error *ttbi_sim_last_error(const ttbi_sim *sim)
{
    return sim != NULL ? &sim->error : NULL;
}

void ttbi_sim_stats(const ttbi_sim *sim, ttbi_stats *out)
{
    *out = sim->stats;
}

size_t ttbi_sim_probe_count(const ttbi_sim *sim)
{
    return (size_t)sim->c.outputs.n_probes;
}

const char *ttbi_sim_probe_name(const ttbi_sim *sim, size_t i)
{
    return i < (size_t)sim->c.outputs.n_probes ? sim->probes[i].spec->name : NULL;
}

const char *ttbi_sim_probe_unit(const ttbi_sim *sim, size_t i)
{
    return i < (size_t)sim->c.outputs.n_probes ? sim->probes[i].unit : NULL;
}

ttbi_status ttbi_sim_probe_values(const ttbi_sim *sim, double *values, size_t n)
{
    if (sim == NULL || (values == NULL && n > 0) || n > (size_t)sim->c.outputs.n_probes ||
        !sim->sampled)
        return TTBI_ERR_INPUT;
    memcpy(values, sim->values, n * sizeof *values);
    return TTBI_OK;
}

ttbi_status ttbi_sim_probe_result(const ttbi_sim *sim, size_t i, ttbi_probe_result *out)
{
    if (i >= (size_t)sim->c.outputs.n_probes) return TTBI_ERR_INPUT;
    const probe *p = &sim->probes[i];
    out->name = p->spec->name;
    out->unit = p->unit;
    out->max = p->max;
    out->min = p->min;
    out->abs_max = p->abs_max;
    out->t_abs_max_s = p->t_abs_max_s;
    return TTBI_OK;
}

size_t ttbi_sim_warning_count(const ttbi_sim *sim)
{
    return (size_t)sim->n_warnings;
}

const char *ttbi_sim_warning(const ttbi_sim *sim, size_t i)
{
    return i < (size_t)sim->n_warnings ? sim->warnings[i] : NULL;
}

double ttbi_sim_time_done(const ttbi_sim *sim)
{
    return sim->t_done_s;
}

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

size_t ttbi_sim_reference_count(const ttbi_sim *sim)
{
    return (size_t)sim->c.n_references;
}

ttbi_status ttbi_sim_reference_result(const ttbi_sim *sim, size_t i, ttbi_reference_result *out)
{
    if (i >= (size_t)sim->c.n_references) return TTBI_ERR_INPUT;
    const case_reference *r = &sim->c.references[i];
    const probe *p = &sim->probes[r->probe];
    out->probe = p->spec->name;
    out->unit = p->unit;
    out->source = r->source;
    out->reference = r->value;
    out->run = p->abs_max;
    out->difference_pct = r->value != 0.0 ? 100.0 * (p->abs_max - r->value) / r->value : NAN;
    return TTBI_OK;
}
