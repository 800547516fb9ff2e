/*
 * sim_ida.c — a run by the second integrator (solver.integrator: ida; README "IDA
 * cross-check"): the static equilibrium as for Newmark, then SUNDIALS IDA (ida_integrator.c) on
 * the coupled system (system_ida.c), its output steps sampled like Newmark's and its counters in
 * the run's statistics.
 */
#include "base/error.h"
#include "solve/ida_integrator.h"
#include "solve/sim_private.h"
#include "solve/system_ida.h"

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
    if (sim_sample(sim, t_s, x, v, a, o->history, NULL) != TTBI_OK) return 1;
    sim_count_contact_losses(sim);
    o->n_outputs++;
    sim->t_done_s = t_s;
    double fraction = sim->sys.t_end_s > 0 ? t_s / sim->sys.t_end_s : 1.0;
    return o->progress && o->progress(o->user, fraction);
}

ttbi_status sim_integrate_ida(ttbi_sim *sim, FILE *history, ttbi_progress_fn progress,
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
