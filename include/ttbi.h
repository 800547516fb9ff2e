/*
 * ttbi.h — the embedding API of ttbi, a coupled train–track–bridge dynamics solver.
 *
 * Everything that is not in this header is internal.  The library keeps no global mutable state:
 * every object is created and freed by its owner, two simulations in two threads do not interfere.
 * No function exits, aborts or prints; each returns a ttbi_status (0 ok, < 0 error) and, on error,
 * fills the caller's ttbi_error with a message and, for input errors, the file, line and column.
 *
 * Units: SI throughout (m, kg, s, N, Pa); names carry their unit (speed_m_s, dt_s).
 */
#ifndef TTBI_H
#define TTBI_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(__GNUC__) && __GNUC__ >= 4
#define TTBI_API __attribute__((visibility("default")))
#else
#define TTBI_API
#endif

#define TTBI_VERSION "0.1.0"

typedef enum {
    TTBI_OK = 0,
    TTBI_ERR_INPUT = -1,    /* the case file or an override is invalid */
    TTBI_ERR_NOMEM = -2,    /* an allocation failed */
    TTBI_ERR_SOLVER = -3,   /* the linear solver failed (singular matrix) */
    TTBI_ERR_DIVERGED = -4, /* the response became non-finite or unbounded */
    TTBI_ERR_IO = -5,       /* an output file could not be written */
    TTBI_ERR_CANCELLED = -6 /* the progress callback asked to stop */
} ttbi_status;

/* Where and why an operation failed.  line and column are 1-based; 0 when not applicable. */
typedef struct {
    char message[1024];
    char file[512];
    long line;
    long column;
} ttbi_error;

/* "FILE:LINE:COLUMN: message" (or just the message when there is no location), into buf. */
TTBI_API void ttbi_error_format(const ttbi_error *err, char *buf, size_t size);
TTBI_API const char *ttbi_status_name(ttbi_status status);

/* ---- cases ---------------------------------------------------------------------------------- */

typedef struct ttbi_case ttbi_case;

/* Load and validate a YAML case.  overrides are "path.to.key=value" strings applied before
 * validation (sequence items by index: "train.consist.0.count=3"); n_overrides may be 0. */
TTBI_API ttbi_status ttbi_case_load(const char *path, const char *const *overrides,
                                    size_t n_overrides, ttbi_case **out, ttbi_error *err);
TTBI_API void ttbi_case_free(ttbi_case *c);
TTBI_API const char *ttbi_case_name(const ttbi_case *c);

/* ---- size estimate and limits ------------------------------------------------------------- */

/* The size of a case's run estimated from the case alone, before anything is allocated
 * (estimate.c says how).  Counts are doubles so that absurd cases do not overflow. */
typedef struct {
    double n_dof_total, n_wheels;
    double nnz_matrix;          /* nonzeros of the effective stiffness pattern */
    double n_steps, duration_s;
    double memory_bytes;        /* peak memory of ttbi_sim_create and the run (an upper bound) */
    double dof_steps;           /* n_dof_total × n_steps: the work of the run */
    double run_time_s;          /* dof_steps at this machine's measured cost per DOF-step */
    double history_bytes;       /* size of history.csv */
} ttbi_estimate;

/* A run is refused beyond these. */
typedef struct {
    double max_memory_bytes;    /* default: half of the machine's physical memory */
    double max_dof_steps;       /* default: 1e12 (about a day and a half) */
} ttbi_limits;

TTBI_API void ttbi_limits_default(ttbi_limits *out);
TTBI_API void ttbi_case_estimate(const ttbi_case *c, ttbi_estimate *out);
/* The estimate (into out, if not NULL) and TTBI_ERR_INPUT with a message naming it and the limit
 * when it exceeds one.  ttbi_sim_create does not check limits: call this first. */
TTBI_API ttbi_status ttbi_case_check_limits(const ttbi_case *c, const ttbi_limits *limits,
                                            ttbi_estimate *out, ttbi_error *err);

/* ---- simulations ---------------------------------------------------------------------------- */

typedef struct ttbi_sim ttbi_sim;

/* Model size and solver counters of a simulation. */
typedef struct {
    const char *integrator;     /* "newmark" or "ida" */
    long n_dof_bridge, n_dof_rail, n_dof_vehicle, n_dof_total;
    long n_bridge_elements, n_rail_elements, n_vehicles, n_wheels;
    long nnz_matrix;            /* nonzeros of the effective stiffness pattern */
    long nnz_lu;                /* nonzeros of L + U (last factorisation) */
    long n_steps_planned, n_steps_done;
    long n_analyses;            /* klu_analyze calls (pattern changes) */
    long n_factorisations;      /* klu_factor calls (first, after analyses, rcond fallbacks) */
    long n_refactorisations;    /* klu_refactor calls */
    long n_contact_resolves;    /* extra solves because a wheel changed contact state */
    long n_steps_resolved;      /* steps that needed at least one contact re-solve */
    long n_contact_losses;      /* wheel-steps spent out of contact */
    long n_contact_unsettled;   /* steps whose contact set still changed after the last allowed
                                   re-solve (solver.max_contact_iterations); the last one is kept */
    double wall_time_s;
    double time_refill_s, time_refactor_s, time_solve_s, time_contact_s, time_output_s;
    double min_rcond;           /* smallest klu_rcond seen */
    /* IDA only: internal steps, residual and Jacobian evaluations, roots (contact changes)
     * found and re-initialisations */
    long n_ida_steps, n_ida_residuals, n_ida_jacobians, n_ida_roots, n_ida_reinits;
} ttbi_stats;

/* Build the model of a case: mesh, matrices, sparsity pattern, symbolic analysis. */
TTBI_API ttbi_status ttbi_sim_create(const ttbi_case *c, ttbi_sim **out, ttbi_error *err);
TTBI_API void ttbi_sim_free(ttbi_sim *sim);

/* Progress callback: fraction in [0, 1]; return nonzero to cancel the run. */
typedef int (*ttbi_progress_fn)(void *user, double fraction);

/* Run from static equilibrium to the end time; write DIR/history.csv and DIR/summary.yaml
 * (each written to a temporary name and renamed when complete).  dir must exist.
 * overrides_used are recorded in the summary (may be NULL when n is 0).  The progress callback
 * is called after every step (IDA: every output); a nonzero return stops the run there with
 * TTBI_ERR_CANCELLED.  A run that stops (cancelled, diverged, singular) keeps the history up to
 * its last step and writes a summary with complete: false and the reason; only an output or
 * memory failure leaves no summary. */
TTBI_API ttbi_status ttbi_sim_run(ttbi_sim *sim, const char *dir, const char *const *overrides_used,
                                  size_t n_overrides, ttbi_progress_fn progress, void *user,
                                  ttbi_error *err);

TTBI_API void ttbi_sim_stats(const ttbi_sim *sim, ttbi_stats *out);
/* The time of the last completed step (0 before the first). */
TTBI_API double ttbi_sim_time_done(const ttbi_sim *sim);

/* Resolution warnings of the case (the step or the rail mesh under-resolve the shortest
 * irregularity wavelength); also printed by the CLI and kept in summary.yaml. */
TTBI_API size_t ttbi_sim_warning_count(const ttbi_sim *sim);
TTBI_API const char *ttbi_sim_warning(const ttbi_sim *sim, size_t i);

/* Per-probe extremes of a finished run. */
typedef struct {
    const char *name;   /* column name without unit, e.g. "bridge_midspan_disp" */
    const char *unit;   /* "m", "m/s", "m/s^2", "N" */
    double max, min, abs_max, t_abs_max_s;
} ttbi_probe_result;

TTBI_API size_t ttbi_sim_probe_count(const ttbi_sim *sim);
TTBI_API ttbi_status ttbi_sim_probe_result(const ttbi_sim *sim, size_t i, ttbi_probe_result *out);

/* A reference value of the case (its `reference:` list) beside this run's absolute maximum. */
typedef struct {
    const char *probe, *unit, *source;
    double reference, run;      /* the probe's absolute maximum, in unit */
    double difference_pct;      /* 100 (run − reference) / reference */
} ttbi_reference_result;

TTBI_API size_t ttbi_sim_reference_count(const ttbi_sim *sim);
TTBI_API ttbi_status ttbi_sim_reference_result(const ttbi_sim *sim, size_t i,
                                               ttbi_reference_result *out);

/* ---- track irregularity ------------------------------------------------------------------- */

/* Write the irregularity of the case's run to dir/irregularity.csv (x_m, r_m; r positive down,
 * a dip) and, for a PSD sample, dir/irregularity_psd.csv (Omega_rad_m, the sample's Welch
 * estimate and the analytic one-sided spectrum in m²/(rad/m), in_band).  dir must exist. */
TTBI_API ttbi_status ttbi_irregularity_write(const ttbi_case *c, const char *dir, ttbi_error *err);

/* ---- bridge modes --------------------------------------------------------------------------- */

/* Natural frequencies of the bridge alone (no track, no train), ascending, in Hz.
 * Writes min(n, available) values to freq_Hz (and, if vertical is not NULL, 1 for a mode whose
 * kinetic energy is mostly vertical) and returns the count in *n_out.  If dir is not NULL, writes
 * dir/mode_shapes.csv: x_m along the girder and the vertical displacement of each mode
 * (mass-normalised, m·kg^-1/2). */
TTBI_API ttbi_status ttbi_bridge_modes(const ttbi_case *c, size_t n, double *freq_Hz, int *vertical,
                                       size_t *n_out, const char *dir, ttbi_error *err);

#ifdef __cplusplus
}
#endif
#endif /* TTBI_H */
