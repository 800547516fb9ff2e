/*
 * sim_private.h — the layout of a simulation (ttbi_sim of ttbi.h) and what the files of a run
 * share (internal to solve/): simulation.c holds the public entry points and the run loop,
 * sim_step.c the Newmark step with its contact iteration, sim_ida.c the run by IDA, sim_outputs.c
 * the output steps and the run's files, sim_access.c the back doors of simulation.h.
 */
#ifndef TTBI_SIM_PRIVATE_H
#define TTBI_SIM_PRIVATE_H

#include <stdio.h>

#include "assemble/system.h"
#include "base/safe_file.h"
#include "model/resolution.h"
#include "output/fatigue_run.h"
#include "output/probes.h"
#include "solve/klu_solver.h"
#include "solve/newmark.h"
#include "solve/run_checks.h"
#include "solve/simulation.h"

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
    sim_checks checks; /* envelopes, dynamic amplification, code checks */
    fatigue_run fatigue; /* the case's fatigue block: the stress probes' turning points, cycles */
};

/* sim_step.c (sim_static_equilibrium and sim_newmark_step: simulation.h) */
/* Wheels (of vehicles with DOFs) out of contact now: one wheel-step each. */
void sim_count_contact_losses(ttbi_sim *sim);
/* The KLU counters and the size of the matrix into sim->stats. */
void sim_solver_stats(ttbi_sim *sim);

/* sim_ida.c: the static equilibrium, then the run by IDA, its output steps to history (if not
 * NULL) and the observer (solver.integrator: ida). */
ttbi_status sim_integrate_ida(ttbi_sim *sim, FILE *history, ttbi_progress_fn progress,
                              void *user, ttbi_error *err);

/* sim_outputs.c */
/* DIR/history.csv opened (to be committed by sim_finish_outputs) with its header row. */
ttbi_status sim_history_open(ttbi_sim *sim, const char *dir, safe_file *history,
                             ttbi_error *err);
/* An output step: the probes on state (x, v, a) at t_s, to the history (if not NULL) and the
 * observer (TTBI_ERR_CANCELLED if it says stop). */
ttbi_status sim_sample(ttbi_sim *sim, double t_s, const double *x, const double *v,
                       const double *a, FILE *history, ttbi_error *err);
/* The files of a finished or stopped run (status: its outcome so far; dir NULL: none). */
ttbi_status sim_finish_outputs(ttbi_sim *sim, const char *dir, safe_file *history,
                               ttbi_status status, const char *const *overrides_used,
                               size_t n_overrides, ttbi_error *err);

#endif
