/*
 * ttbi.h — the embedding API of ttbi, a coupled train–track–bridge dynamics solver.
 *
 * Everything that is not in this header is internal.  The library keeps no global mutable state:
 * every object is created and freed by its owner; two simulations in two threads do not
 * interfere.  No function exits, aborts or prints.
 *
 * The contract, kept by every function of this header:
 *  1. Two kinds of function.  A function that can fail returns a ttbi_status (TTBI_OK = 0, an
 *     error < 0) and takes `ttbi_error *err` as its last parameter (err may be NULL): on failure
 *     it fills err with a message and, for input errors, the file, line and column; on success
 *     it clears it.  Every function that fills a caller's struct or array is of this kind.
 *     A function that cannot fail (free, counts, names, times, version, status names) returns
 *     its value directly, and its comment says what a NULL handle or an index beyond the count
 *     gives.
 *  2. NULL, the same everywhere.  Free functions: NULL is harmless.  Status functions: a NULL
 *     handle or a NULL required pointer is TTBI_ERR_INPUT with the message "FUNCTION: NAME is
 *     NULL" ("ttbi_sim_stats: sim is NULL").  For a NULL handle count getters give 0, string
 *     getters NULL, time getters NAN.  An index beyond the count: string getters give NULL,
 *     status functions TTBI_ERR_INPUT with a message naming the index and the count.
 *  3. Errors are kept: in the caller's err of every failing call; a simulation also keeps the
 *     outcome of its last ttbi_sim_run or ttbi_sim_advance (ttbi_sim_last_error), so that a
 *     host that passed err = NULL can still read the message.
 *  4. Limits are named constants: TTBI_MAX_OVERRIDES, TTBI_FIT_MAX_KEYS, TTBI_FIT_MAX_COLUMNS.
 *  5. Versioning.  Within a major version (libttbi.so.MAJOR) a minor version only adds: new
 *     functions, new statuses at the end of TTBI_STATUS_LIST, new members at the end of growable
 *     structs; it never removes or changes a function's signature or meaning, a status value or
 *     a member.  A patch version changes no declaration.  Before 1.0 a minor version may break
 *     this (and the README says so); from 0.3.0 on it is kept.
 *  6. Growable structs (marked "growable": the caller allocates, the library fills or reads
 *     them) begin with `size_t size`, which the caller sets to the size of the struct as its
 *     ttbi.h declares it:   ttbi_stats st = {.size = sizeof st};
 *     The library touches only the first size bytes.  An output is filled whole inside the
 *     library and its first size bytes are copied out (size stays as the caller set it); an
 *     input's first size bytes are copied over a zeroed struct, so a member the caller's header
 *     does not know is 0, its default.  A size below the struct's size in 0.3.0 or above this
 *     library's is TTBI_ERR_INPUT ("ttbi_stats.size is N; this library expects M..K (built
 *     against another ttbi.h?)").  Structs marked "frozen" never change within a major version.
 *
 * Units: SI throughout (m, kg, s, N, Pa); names carry their unit (speed_m_s, dt_s).
 *
 * Locale: the numbers of every file the library reads or writes (cases, profiles, records,
 * history.csv, summary.yaml, …) have a '.' decimal point whatever the host's locale
 * (setlocale(LC_ALL, "de_DE.UTF-8") included).  The library switches the calling thread alone
 * to the C numeric locale (uselocale) while it parses a number or runs a call that writes files,
 * and restores it before returning; the process's locale and other threads are never touched.
 * The observer and the progress callback of a ttbi_sim_run with a directory therefore run with
 * the C numeric locale.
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

/* The version of this header (the contract's point 5); ttbi_version() is the library's, at run
 * time. */
#define TTBI_VERSION_MAJOR 0
#define TTBI_VERSION_MINOR 5
#define TTBI_VERSION_PATCH 0
#define TTBI_VERSION_STRING_(x) #x
#define TTBI_VERSION_STRING(x) TTBI_VERSION_STRING_(x)
#define TTBI_VERSION                                                  \
    TTBI_VERSION_STRING(TTBI_VERSION_MAJOR) "." TTBI_VERSION_STRING(  \
        TTBI_VERSION_MINOR) "." TTBI_VERSION_STRING(TTBI_VERSION_PATCH)

/* "MAJOR.MINOR.PATCH" of the linked library (static storage).  Thread-safe. */
TTBI_API const char *ttbi_version(void);

/* ---- status and errors ---------------------------------------------------------------------- */

/* Every status: X(enumerator, value, name).  0 ok, < 0 error; the name is ttbi_status_name's. */
#define TTBI_STATUS_LIST(X)                                                                    \
    X(TTBI_OK, 0, "ok")                                                                        \
    X(TTBI_ERR_INPUT, -1, "invalid input")      /* the case, an override or an argument */    \
    X(TTBI_ERR_NOMEM, -2, "out of memory")      /* an allocation failed */                     \
    X(TTBI_ERR_SOLVER, -3, "linear solver failure") /* singular matrix */                      \
    X(TTBI_ERR_DIVERGED, -4, "diverged")        /* the response became non-finite, unbounded */ \
    X(TTBI_ERR_IO, -5, "output error")          /* a file could not be read or written */      \
    X(TTBI_ERR_CANCELLED, -6, "cancelled")      /* the progress callback or observer said stop */ \
    X(TTBI_ERR_BUSY, -7, "directory in use")    /* another writer holds the output directory */

typedef enum {
#define TTBI_STATUS_ENUMERATOR(name, value, text) name = value,
    TTBI_STATUS_LIST(TTBI_STATUS_ENUMERATOR)
#undef TTBI_STATUS_ENUMERATOR
} ttbi_status;

/* Where and why an operation failed.  line and column are 1-based; 0 when not applicable.
 * Frozen. */
typedef struct {
    char message[1024];
    char file[512];
    long line;
    long column;
} ttbi_error;

/* "FILE:LINE:COLUMN: message" (or just the message when there is no location), into buf of
 * size bytes (always NUL-terminated when size > 0; truncated if short); a NULL err gives "", a
 * NULL buf or a size of 0 writes nothing.  Thread-safe. */
TTBI_API void ttbi_error_format(const ttbi_error *err, char *buf, size_t size);
/* The name of a status ("out of memory"; "unknown status" for a value not in the list), static
 * storage.  Thread-safe. */
TTBI_API const char *ttbi_status_name(ttbi_status status);

/* ---- cases ---------------------------------------------------------------------------------- */

typedef struct ttbi_case ttbi_case;

/* The most overrides a case load, a study point or a calibration (with its fitted keys) takes. */
enum { TTBI_MAX_OVERRIDES = 64 };

/* Load and validate a YAML case file (cases/README.md documents every key).
 *   path         the file; a relative irregularity.file in it is taken from the file's directory
 *   overrides    n_overrides "path.to.key=value" strings (at most TTBI_MAX_OVERRIDES) applied
 *                before validation, sequence items by index ("train.consist.0.count=3"); may be
 *                NULL when n is 0; not kept after the call
 *   out          on success the new case, owned by the caller (ttbi_case_free); NULL on error
 *   err          may be NULL; on error the message and the file, line and column of the fault
 * Errors: TTBI_ERR_INPUT (invalid case or override, more than TTBI_MAX_OVERRIDES, NULL path or
 * out, NULL overrides with n_overrides > 0), TTBI_ERR_IO (the file cannot be opened),
 * TTBI_ERR_NOMEM.  Thread-safe (no shared state). */
TTBI_API ttbi_status ttbi_case_load(const char *path, const char *const *overrides,
                                    size_t n_overrides, ttbi_case **out, ttbi_error *err);

/* The same from len bytes of YAML text in memory (UTF-8; need not be NUL-terminated; not kept
 * after the call).  name_for_errors names the text in error locations ("NAME:LINE:COLUMN"); NULL
 * means "<buffer>".  A relative irregularity.file is taken from
 * name_for_errors' directory when it has one, else from the working directory.  Errors as
 * ttbi_case_load (TTBI_ERR_INPUT also for a NULL yaml).  Thread-safe. */
TTBI_API ttbi_status ttbi_case_load_buffer(const char *yaml, size_t len,
                                           const char *name_for_errors,
                                           const char *const *overrides, size_t n_overrides,
                                           ttbi_case **out, ttbi_error *err);

/* Free a case (NULL is harmless).  Simulations created from it keep their own copy. */
TTBI_API void ttbi_case_free(ttbi_case *c);
/* The case's name (storage owned by c), NULL for a NULL case. */
TTBI_API const char *ttbi_case_name(const ttbi_case *c);
/* The vehicle type that makes up most of the case's train (the most vehicles in the consist; on a
 * tie, the first to appear in it): its length_m, the spacing d of a regular train of it (a bridge
 * of first frequency f1 resonates at v_i = f1 d / i), into *length_m; its name (storage owned by
 * c) into *type and its number of vehicles into *n_vehicles when these are not NULL.
 * Errors: TTBI_ERR_INPUT (NULL c or length_m, a train without vehicles).  Thread-safe. */
TTBI_API ttbi_status ttbi_case_dominant_vehicle(const ttbi_case *c, const char **type,
                                                size_t *n_vehicles, double *length_m,
                                                ttbi_error *err);
/* The dominant spacing d of the case's train from its signature, for any train (given as its
 * axles, or the wheels of its consist's vehicles): G(λ) = |Σ_k P_k exp(−2πi x_k / λ)| over the
 * axles (x_k their places, P_k their static loads; ERRI D214, the method behind EN 1991-2
 * Annex E), sampled every 1 mm over λ = 2..60 m.  Its peak at the largest λ of a local maximum
 * of at least half its largest value there (a train repeating every D peaks at D / i) brackets
 * d; d is the distance between two axles that repeats most within the bracket (D itself for a
 * regular train), or the peak's λ when none repeats.  d into *spacing_m, the number of axles
 * (wheels of the vehicles) into *n_axles when not NULL.
 * Errors: TTBI_ERR_INPUT (NULL c or spacing_m, fewer than 2 axles, no such peak, the train's
 * layout refused as by ttbi_sim_create), TTBI_ERR_NOMEM.  Thread-safe. */
TTBI_API ttbi_status ttbi_case_axle_spacing(const ttbi_case *c, double *spacing_m,
                                            size_t *n_axles, ttbi_error *err);

/* ---- size estimate and limits ------------------------------------------------------------- */

/* The size of a case's run estimated from the case alone, before anything is allocated
 * (cases/README.md, "Plausibility bounds and size limits", says how).  Counts are doubles so
 * that absurd cases do not overflow.  Growable. */
typedef struct {
    size_t size;                /* sizeof(ttbi_estimate), set by the caller */
    double n_dof_total, n_wheels;
    double nnz_matrix;          /* nonzeros of the effective stiffness pattern */
    double n_steps, duration_s;
    double memory_bytes;        /* peak memory of ttbi_sim_create and the run (an upper bound) */
    double dof_steps;           /* n_dof_total × n_steps: the work of the run */
    double run_time_s;          /* dof_steps at this machine's measured cost per DOF-step */
    double history_bytes;       /* size of history.csv */
} ttbi_estimate;

/* A run is refused beyond these.  Growable (a member added later is 0 for its default). */
typedef struct {
    size_t size;                /* sizeof(ttbi_limits), set by the caller */
    double max_memory_bytes;    /* default: half of the machine's physical memory */
    double max_dof_steps;       /* default: 1e12 (about a day and a half) */
} ttbi_limits;

/* The default limits of this machine into *out.  Errors: TTBI_ERR_INPUT (NULL out, a wrong
 * out->size).  Thread-safe. */
TTBI_API ttbi_status ttbi_limits_default(ttbi_limits *out, ttbi_error *err);
/* The estimate of c's run into *out.  Errors: TTBI_ERR_INPUT (NULL c or out, a wrong out->size).
 * Thread-safe. */
TTBI_API ttbi_status ttbi_case_estimate(const ttbi_case *c, ttbi_estimate *out, ttbi_error *err);
/* The estimate (into out, if not NULL) and TTBI_ERR_INPUT with a message naming it and the limit
 * when it exceeds one (also for NULL c or limits, a wrong size).  ttbi_sim_create does not check
 * limits: call this first.  Thread-safe. */
TTBI_API ttbi_status ttbi_case_check_limits(const ttbi_case *c, const ttbi_limits *limits,
                                            ttbi_estimate *out, ttbi_error *err);

/* ---- simulations ---------------------------------------------------------------------------- */

typedef struct ttbi_sim ttbi_sim;

/* Model size and solver counters of a simulation.  Growable. */
typedef struct {
    size_t size;                /* sizeof(ttbi_stats), set by the caller */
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

/*
 * The life of a simulation.  ttbi_sim_create builds the model; the state then advances in fixed
 * steps of solver.dt_s from the static equilibrium of the whole system with the train standing
 * at its start (t = 0) to the case's end time, ttbi_sim_end_time_s.  Either
 *   - ttbi_sim_run integrates the whole run in one call, or
 *   - ttbi_sim_advance(sim, t_s) integrates from where the simulation stands to t_s, the host
 *     driving the clock; repeated calls with increasing times give bit for bit the steps, probe
 *     values and extremes of one ttbi_sim_run.
 * ttbi_sim_run always starts over: after an earlier run or after ttbi_sim_advance it rebuilds
 * the model and starts again from the static equilibrium at t = 0, so a second run gives the
 * results of the first bit for bit.  ttbi_sim_advance continues from where the last call (run or
 * advance) left the simulation: after a complete run it stands at the end time and has nothing
 * left to do; after a cancellation it continues from the last completed step.  After any other
 * failure (divergence, solver, memory) only ttbi_sim_run (which starts over) or ttbi_sim_free
 * may follow.
 *
 * At every output step (every outputs.every steps, t = 0 and the last step included) the
 * observer, if set, receives the probe values in probe order; a nonzero return stops the run or
 * advance right there (no further step) with TTBI_ERR_CANCELLED.
 *
 * Thread safety: different simulations may be used at the same time from different threads
 * (also when created from one case); one simulation must not be used by two threads at once.
 * The observer and the progress callback run on the calling thread, inside the call.
 * ttbi_sim_run and ttbi_sim_advance also keep their outcome in the simulation
 * (ttbi_sim_last_error); the getters, which take a const simulation, leave it as it is.
 */

/* Build the model of a case: mesh, matrices, sparsity pattern, symbolic analysis.  c is copied
 * (it may be freed afterwards); *out, owned by the caller (ttbi_sim_free), is NULL on error.
 * Errors: TTBI_ERR_INPUT (a NULL argument, a case the model cannot be built from),
 * TTBI_ERR_NOMEM, TTBI_ERR_SOLVER, TTBI_ERR_IO (an irregularity file cannot be read). */
TTBI_API ttbi_status ttbi_sim_create(const ttbi_case *c, ttbi_sim **out, ttbi_error *err);
/* Free a simulation and everything it holds (NULL is harmless). */
TTBI_API void ttbi_sim_free(ttbi_sim *sim);

/* Progress callback of ttbi_sim_run: the fraction of the run done, in [0, 1], after every step
 * (IDA: at every output step); return nonzero to cancel the run. */
typedef int (*ttbi_progress_fn)(void *user, double fraction);

/* Observer: at every output step, the time t_s (s) and the n_values probe values (in probe order,
 * each in ttbi_sim_probe_unit; the array is valid during the call only).  user is the pointer
 * given to ttbi_sim_set_observer.  Return 0 to go on, nonzero to stop with TTBI_ERR_CANCELLED.
 * It must not call functions on the same simulation. */
typedef int (*ttbi_observer_fn)(void *user, double t_s, const double *values, size_t n_values);

/* Set (or with fn NULL remove) the observer of sim; it stays until replaced.
 * Errors: TTBI_ERR_INPUT for a NULL sim. */
TTBI_API ttbi_status ttbi_sim_set_observer(ttbi_sim *sim, ttbi_observer_fn fn, void *user,
                                           ttbi_error *err);

/* The whole run, starting over from the static equilibrium at t = 0 (see above) to the end time.
 *   dir             an existing directory for DIR/history.csv (t_s and one column per probe) and
 *                   DIR/summary.yaml, each written under a temporary name and renamed when
 *                   complete, and the irregularity files (ttbi_irregularity_write); NULL: no
 *                   files, the results only through the observer and the probe results
 *   overrides_used  n_overrides strings recorded in the summary (may be NULL when n is 0)
 *   progress, user  optional progress callback (NULL for none) and its argument, called after
 *                   every step (IDA: every output); a nonzero return stops the run there with
 *                   TTBI_ERR_CANCELLED
 * A run that stops (cancelled, diverged, singular) keeps the history up to its last step and
 * writes a summary with complete: false and the reason; only an output or memory failure leaves
 * no summary.
 * One writer per directory: with a dir, the run holds dir's lock (the file dir/.ttbi.lock, left
 * in place) from before its first step to its end; if another run or process holds it, the call
 * returns TTBI_ERR_BUSY at once, writes nothing and leaves sim as it was.  Having the lock, the
 * run first removes the files an earlier run left in dir (history, summary, irregularity and
 * envelope files), so none of them stays beside this run's.
 * Errors: TTBI_ERR_INPUT (NULL sim), TTBI_ERR_DIVERGED, TTBI_ERR_SOLVER, TTBI_ERR_NOMEM,
 * TTBI_ERR_IO, TTBI_ERR_CANCELLED, TTBI_ERR_BUSY. */
TTBI_API ttbi_status ttbi_sim_run(ttbi_sim *sim, const char *dir, const char *const *overrides_used,
                                  size_t n_overrides, ttbi_progress_fn progress, void *user,
                                  ttbi_error *err);

/* Integrate from where sim stands to the last step at or before t_s (s; beyond the end time: to
 * the end).  The first call solves the static equilibrium first and observes t = 0; a t_s not
 * ahead of the simulation does nothing.  Writes no files.  Newmark only (solver.integrator:
 * newmark, the default).  Errors: TTBI_ERR_INPUT (NULL sim, t_s negative or NaN, the IDA
 * integrator, a simulation that failed), TTBI_ERR_DIVERGED, TTBI_ERR_SOLVER, TTBI_ERR_NOMEM,
 * TTBI_ERR_CANCELLED (by the observer; the step before stays, a later call continues). */
TTBI_API ttbi_status ttbi_sim_advance(ttbi_sim *sim, double t_s, ttbi_error *err);

/* The time of the last step done (s; IDA: of the last output step): 0 before the first step;
 * after a complete run the last step's, at the end time or less than one step past it; after a
 * stop, the step the run stopped at.  NAN for a NULL sim. */
TTBI_API double ttbi_sim_time_s(const ttbi_sim *sim);
/* The end time of the case's run (s): solver.t_end_s, or the last wheel past the bridge.  NAN
 * for a NULL sim. */
TTBI_API double ttbi_sim_end_time_s(const ttbi_sim *sim);

/* The outcome of the last ttbi_sim_run or ttbi_sim_advance on sim: an empty message after a
 * success or before the first.  Owned by sim, valid until its next run or advance; NULL for a
 * NULL sim. */
TTBI_API const ttbi_error *ttbi_sim_last_error(const ttbi_sim *sim);

/* The model size and the solver counters so far into *out (the integrator string is static).
 * Errors: TTBI_ERR_INPUT (NULL sim or out, a wrong out->size). */
TTBI_API ttbi_status ttbi_sim_stats(const ttbi_sim *sim, ttbi_stats *out, ttbi_error *err);

/* Resolution warnings of the case (the step or the rail mesh under-resolve the shortest
 * irregularity wavelength); also printed by the CLI and kept in summary.yaml.  The count is 0
 * for a NULL sim; a warning (owned by sim) NULL for i >= the count. */
TTBI_API size_t ttbi_sim_warning_count(const ttbi_sim *sim);
TTBI_API const char *ttbi_sim_warning(const ttbi_sim *sim, size_t i);

/* The extremes of a probe over the output steps so far.  Growable. */
typedef struct {
    size_t size;        /* sizeof(ttbi_probe_result), set by the caller */
    const char *name;   /* column name without unit, e.g. "bridge_midspan_disp" */
    const char *unit;   /* "m", "m/s", "m/s^2", "N" */
    double max, min, abs_max, t_abs_max_s;
} ttbi_probe_result;

/* The number of probes (outputs.probes of the case; 0 for a NULL sim), their names (as in the
 * case, without unit) and units ("m", "m/s", "m/s^2", "N", "rad"); NULL for i >= the count.
 * Strings owned by sim. */
TTBI_API size_t ttbi_sim_probe_count(const ttbi_sim *sim);
TTBI_API const char *ttbi_sim_probe_name(const ttbi_sim *sim, size_t i);
TTBI_API const char *ttbi_sim_probe_unit(const ttbi_sim *sim, size_t i);

/* The probe values of the last output step (the last ones given to the observer) into values,
 * n of them (n at most ttbi_sim_probe_count; values may be NULL when n is 0).
 * Errors: TTBI_ERR_INPUT for a NULL sim or values, n above the count, or no output step yet. */
TTBI_API ttbi_status ttbi_sim_probe_values(const ttbi_sim *sim, double *values, size_t n,
                                           ttbi_error *err);

/* Extremes of probe i over the output steps so far (the whole run after ttbi_sim_run).
 * Errors: TTBI_ERR_INPUT (NULL sim or out, i >= the count, a wrong out->size). */
TTBI_API ttbi_status ttbi_sim_probe_result(const ttbi_sim *sim, size_t i, ttbi_probe_result *out,
                                           ttbi_error *err);

/* A reference value of the case (its `reference:` list) beside this run's absolute maximum.
 * Growable. */
typedef struct {
    size_t size;                /* sizeof(ttbi_reference_result), set by the caller */
    const char *probe, *unit, *source;
    double reference, run;      /* the probe's absolute maximum, in unit */
    double difference_pct;      /* 100 (run − reference) / reference */
} ttbi_reference_result;

/* The number of reference values of the case (0 for a NULL sim); reference i (strings owned by
 * sim).  Errors: TTBI_ERR_INPUT (NULL sim or out, i >= the count, a wrong out->size). */
TTBI_API size_t ttbi_sim_reference_count(const ttbi_sim *sim);
TTBI_API ttbi_status ttbi_sim_reference_result(const ttbi_sim *sim, size_t i,
                                               ttbi_reference_result *out, ttbi_error *err);

/* The train's speed at time t_s ≥ 0 (m/s) by the case's law: train.speed_m_s for a constant
 * speed, or from acceleration_m_s2 or the speed profile table (cases/README.md, "train"); the
 * speed at a probe's peak is ttbi_sim_speed_m_s(sim, result.t_abs_max_s).  NAN for a NULL sim
 * or a t_s that is negative or NaN. */
TTBI_API double ttbi_sim_speed_m_s(const ttbi_sim *sim, double t_s);

/* ---- envelopes, dynamic amplification and code checks ---------------------------------------- */

/* After a complete run (ttbi_sim_run, or ttbi_sim_advance up to the end time) the simulation
 * holds the envelopes over the whole deck and train (DIR/envelope.csv, DIR/wheel_envelope.csv),
 * the dynamic amplification of each span and the code checks (cases/README.md, "checks"); the
 * counts are 0 before.  Train checks consider wheels and car bodies while they are on the bridge
 * (0 <= x <= girder length). */

/* One check: value against limit, in unit (m/s^2; "" for a ratio or an index; wheel-steps).
 * Growable. */
typedef struct {
    size_t size;        /* sizeof(ttbi_check_result), set by the caller */
    const char *name;   /* deck_acceleration, wheel_unloading, contact_loss,
                           car_body_acceleration, sperling */
    const char *unit, *source; /* source: where the limit comes from */
    const char *where;  /* where it occurred, in words */
    double value, limit;
    double margin;      /* (limit - value) / limit; NAN for a zero limit */
    int pass;           /* value <= limit */
    double x_m, t_s;    /* position and time of the value (s, m); NAN where it does not apply */
} ttbi_check_result;

/* The number of checks (0 for a NULL sim); check i (strings owned by sim).
 * Errors: TTBI_ERR_INPUT (NULL sim or out, i >= the count, a wrong out->size). */
TTBI_API size_t ttbi_sim_check_count(const ttbi_sim *sim);
TTBI_API ttbi_status ttbi_sim_check_result(const ttbi_sim *sim, size_t i, ttbi_check_result *out,
                                           ttbi_error *err);

/* The dynamic amplification of a span [x_begin_m, x_end_m]: the peak dynamic displacement of its
 * girder nodes (m, positive downward) over the peak static one, the train moved quasi-statically
 * (a static solve per position, no irregularity; t_static_s: the time the train stands where the
 * static peak occurs).  Growable. */
typedef struct {
    size_t size;        /* sizeof(ttbi_span_result), set by the caller */
    double x_begin_m, x_end_m;
    double dynamic_m, x_dynamic_m, t_dynamic_s;
    double static_m, x_static_m, t_static_s;
    double daf;         /* dynamic_m / static_m */
} ttbi_span_result;

/* The number of spans (0 for a NULL sim); span i.
 * Errors: TTBI_ERR_INPUT (NULL sim or out, i >= the count, a wrong out->size). */
TTBI_API size_t ttbi_sim_span_count(const ttbi_sim *sim);
TTBI_API ttbi_status ttbi_sim_span_result(const ttbi_sim *sim, size_t i, ttbi_span_result *out,
                                          ttbi_error *err);

/* The bridge's modes (the deck filter's f1 and f3, the Rayleigh fit at the bridge's own modes,
 * ttbi_bridge_modes) of a bridge of up to this many DOFs are the dense eigenproblem's (LAPACK
 * dsygvd: every mode, 40 n² bytes, O(n³) time); beyond it the lowest modes are found by ARPACK's
 * shift-invert Lanczos with K − σM factored by KLU (O(n) memory and time for a frame: 0.4 s for
 * the 20 lowest modes of 10,000 DOFs).  In 0.3.0 the deck filter skipped the modes beyond it. */
enum { TTBI_DECK_FILTER_MAX_BRIDGE_DOFS = 1500 };

/* The low-pass of the deck acceleration check (EN 1990 A2.4.4.2.1): cutoff_Hz = max(30 Hz,
 * 1.5 f1, f3) of the bridge's first and third vertical modes (NAN if the bridge has fewer among
 * its lowest 100 modes), or the case's checks.deck_lowpass_Hz (from_case = 1; f1_Hz, f3_Hz
 * NAN).  modes_skipped is always 0: the modes of a bridge of any size are computed (it was 1
 * for a bridge beyond TTBI_DECK_FILTER_MAX_BRIDGE_DOFS in 0.3.0, and stays for the
 * versioning).  Available from ttbi_sim_create on.  Growable. */
typedef struct {
    size_t size;        /* sizeof(ttbi_deck_filter), set by the caller */
    double f1_Hz, f3_Hz, cutoff_Hz;
    int from_case;
    int modes_skipped;
} ttbi_deck_filter;

/* The deck filter of sim into *out.  Errors: TTBI_ERR_INPUT (NULL sim or out, a wrong
 * out->size). */
TTBI_API ttbi_status ttbi_sim_deck_filter(const ttbi_sim *sim, ttbi_deck_filter *out,
                                          ttbi_error *err);

/* ---- parametric studies -------------------------------------------------------------------- */

/* A study file (cases/README.md, "Study files"): a base case, overrides for every point, axes of
 * values or named variants (product or zip) and an optional Monte Carlo over irregularity.seed.
 * Points are numbered from 0, the first axis varying slowest and the seed fastest; a group is a
 * point of the axes without the seed (point = group * seeds + seed index, seeds >= 1).
 * ttbi_study_load loads and validates every point (the base case with its overrides) and
 * reports a bad value at the line and column of the study file that gave it.  A loaded study is
 * read-only: its functions may be called from several threads at once.  Strings are owned by
 * the study; for a NULL study the string getters give NULL and the counts 0. */
typedef struct ttbi_study ttbi_study;

/* Load a study file into *out (owned by the caller: ttbi_study_free).  Errors: TTBI_ERR_INPUT
 * (NULL path or out, an invalid study or point), TTBI_ERR_IO, TTBI_ERR_NOMEM. */
TTBI_API ttbi_status ttbi_study_load(const char *path, ttbi_study **out, ttbi_error *err);
/* Free a study (NULL is harmless). */
TTBI_API void ttbi_study_free(ttbi_study *s);
TTBI_API const char *ttbi_study_name(const ttbi_study *s);
/* The base case's path as it is opened (relative to the working directory). */
TTBI_API const char *ttbi_study_base(const ttbi_study *s);
TTBI_API size_t ttbi_study_point_count(const ttbi_study *s);
TTBI_API size_t ttbi_study_group_count(const ttbi_study *s);
/* The number of seeds of the Monte Carlo, 0 when the study has no seeds block. */
TTBI_API size_t ttbi_study_seed_count(const ttbi_study *s);
TTBI_API size_t ttbi_study_axis_count(const ttbi_study *s);
/* The axis's name (its `name`, else its key); NULL beyond the count. */
TTBI_API const char *ttbi_study_axis_name(const ttbi_study *s, size_t axis);
/* The point's value on an axis as written in the file, or its variant's name; NULL when point
 * or axis is beyond its count. */
TTBI_API const char *ttbi_study_point_label(const ttbi_study *s, size_t point, size_t axis);
/* The irregularity seed the point runs with; -1 when its irregularity is not a PSD sample, for a
 * NULL study and for a point beyond the count. */
TTBI_API long ttbi_study_point_seed(const ttbi_study *s, size_t point);
/* A traffic study (one with a traffic block; cases/README.md, "Traffic"): the point's trains per
 * day, the product of its variants' per_day (1 for a variant without; axes of values count 1),
 * and the damage its details have used already (traffic.damage_used).  NAN for a study without
 * a traffic block, a NULL study and a point beyond the count. */
TTBI_API double ttbi_study_point_per_day(const ttbi_study *s, size_t point);
TTBI_API double ttbi_study_damage_used(const ttbi_study *s);
/* The point's overrides ("key.path=value", owned by the study): the first min(max, their
 * number) into texts (which may be NULL when max is 0) and their number (at most
 * TTBI_MAX_OVERRIDES) into *n_out.  Errors: TTBI_ERR_INPUT (NULL s or n_out, NULL texts with
 * max > 0, point >= the count). */
TTBI_API ttbi_status ttbi_study_point_overrides(const ttbi_study *s, size_t point,
                                                const char **texts, size_t max, size_t *n_out,
                                                ttbi_error *err);
/* The point's case, to run like any other; free it with ttbi_case_free.  Errors: TTBI_ERR_INPUT
 * (NULL s or out, point >= the count), those of ttbi_case_load. */
TTBI_API ttbi_status ttbi_study_point_case(const ttbi_study *s, size_t point, ttbi_case **out,
                                           ttbi_error *err);

/* ---- track irregularity ------------------------------------------------------------------- */

/* Write the irregularity of the case's run to dir/irregularity.csv (x_m, r_m; r positive down,
 * a dip) and, for a PSD sample, dir/irregularity_psd.csv (Omega_rad_m, the sample's Welch
 * estimate and the analytic one-sided spectrum in m²/(rad/m), in_band).  dir must exist.
 * Only the meshes and the train's positions are built, not a simulation.  Holds dir's lock
 * while it writes, as ttbi_sim_run does.
 * Errors: TTBI_ERR_INPUT (c or dir NULL, a profile file that cannot be read), TTBI_ERR_IO,
 * TTBI_ERR_NOMEM, TTBI_ERR_BUSY (another writer holds dir).  Thread-safe. */
TTBI_API ttbi_status ttbi_irregularity_write(const ttbi_case *c, const char *dir, ttbi_error *err);

/* ---- bridge modes --------------------------------------------------------------------------- */

/* Natural frequencies of the bridge alone (no track, no train), ascending, in Hz.
 * Writes min(n, available) values to freq_Hz (and, if vertical is not NULL, 1 for a mode whose
 * kinetic energy is mostly vertical) and returns the count in *n_out.  If dir is not NULL, writes
 * dir/mode_shapes.csv: x_m along the girder and the vertical displacement of each mode
 * (mass-normalised, m·kg^-1/2), and dir/modal.yaml: the bridge.modal block that reads it, per
 * column the frequency, the case's damping ratio at it and the generalised mass φᵀMφ of the
 * whole mode (README "Commands"), holding dir's lock as ttbi_sim_run does.  A bridge of more
 * than TTBI_DECK_FILTER_MAX_BRIDGE_DOFS DOFs gets its lowest n modes from the sparse solver.
 * freq_Hz has n elements, vertical (if not NULL) n.
 * Errors: TTBI_ERR_INPUT (NULL c or n_out, NULL freq_Hz with n > 0, a bridge the modes cannot be
 * computed for), TTBI_ERR_NOMEM, TTBI_ERR_SOLVER (the eigensolver failed), TTBI_ERR_IO,
 * TTBI_ERR_BUSY (another writer holds dir).
 * Thread-safe. */
TTBI_API ttbi_status ttbi_bridge_modes(const ttbi_case *c, size_t n, double *freq_Hz, int *vertical,
                                       size_t *n_out, const char *dir, ttbi_error *err);

/* ---- filters ------------------------------------------------------------------------------- */

/* Low-pass x[0], x[stride], … (n samples, dt_s apart) in place at cutoff_Hz without phase shift:
 * the second-order Butterworth section of the filtered probes (bilinear transform, cut-off
 * pre-warped) run forward and then backward, each pass starting from the steady state of its
 * first sample, so the magnitude is the section's |H|² (½ at the cut-off, −24 dB per octave
 * beyond) and a constant stays that constant.  A cut-off at or above the Nyquist frequency
 * 1 / (2 dt_s), or n < 2, leaves x unchanged.  Errors: TTBI_ERR_INPUT for x NULL with n > 0,
 * stride 0, cutoff_Hz or dt_s not positive and finite.  Thread-safe. */
TTBI_API ttbi_status ttbi_lowpass_zero_phase(double *x, size_t n, size_t stride, double cutoff_Hz,
                                             double dt_s, ttbi_error *err);

/* ---- calibration ---------------------------------------------------------------------------- */

/*
 * Calibration: the values of a few numeric keys of a case that make its runs match a
 * measured record (histories with an unknown time origin) or measured peaks, by nonlinear least
 * squares (GSL's trust-region Levenberg–Marquardt, gsl_multifit_nlinear).  Every evaluation is a
 * run of the case in memory with the keys set as overrides; the finite-difference Jacobian's
 * runs (one per key) go in parallel threads.  Loading libttbi.so (or linking any of libttbi.a's
 * objects that call GSL: calibration, the modal bridge, ...) turns GSL's abort-on-error handler
 * off (gsl_set_error_handler_off, from a constructor), so a GSL failure is a status, never an
 * abort.
 *
 * Bounds: GSL has none, so each key x in [lo, hi] is fitted as p with
 *     x = lo + (hi − lo) (1 + sin p) / 2,
 * smooth, onto the bounds, and its standard error is reported in the key's unit as
 * |dx/dp| · σ_p.  σ_p comes from the covariance (JᵀJ)⁻¹ · χ² / (n − m) at the solution (n
 * residuals, m fitted parameters); it is NaN when n = m (one peak per key: no redundancy).
 *
 * A record: each sample at record time t is compared with the model at t + time_shift_s (the
 * shift is fitted too; its derivative comes from the model history, no extra run), linearly
 * interpolated between output steps and held at its first and last values beyond the run (the
 * shift is bounded, by the same transform, to the shifts at which the record overlaps it).  A
 * column's residuals are divided by the column's standard deviation (so each weighs by its own
 * scale); the initial shift minimises the same misfit scanned over every shift at which the
 * record overlaps the initial run (a cross-correlation that keeps the amplitudes).
 * Peaks: the residual of each is (|model|max − value) / value; no shift.
 * rms_residual is sqrt(mean of the squared residuals), dimensionless.  The method stops
 * when a step moves every parameter by less than 1e-5 of itself, or an iteration lowers the
 * misfit by less than 1e-7 of itself; the fit has converged when it stopped so and no value is
 * at a bound (ttbi_fit_value.at_bound).  Its quality (fit_quality_ok) is judged apart.  A run
 * that fails (diverges) fails the fit with its status.
 */
enum { TTBI_FIT_MAX_KEYS = 8, TTBI_FIT_MAX_COLUMNS = 16 };

/* A measured record: sample times (s, increasing; any origin) and, per sample, one value per
 * column in the unit of the column (history.csv's names: "bridge_midspan_disp_m", …).  A host
 * may fill one itself (arrays it owns) or load one from a CSV file.  Frozen. */
typedef struct {
    const char *name;            /* for messages: the file, or NULL */
    size_t n_columns, n_samples;
    const char *const *columns;  /* n_columns names */
    const double *t_s;           /* n_samples times */
    const double *values;        /* n_samples × n_columns, row by row */
} ttbi_record;

/* Read a CSV record: a header `t_s,COLUMN,…` (t_s anywhere) and rows of numbers; at most
 * TTBI_FIT_MAX_COLUMNS columns besides t_s.  *out is owned by the caller (ttbi_record_free).
 * Errors: TTBI_ERR_IO (cannot be opened), TTBI_ERR_INPUT (FILE:LINE:COLUMN of a bad header,
 * value, row length, a time not increasing, fewer than 2 rows), TTBI_ERR_NOMEM.  Thread-safe. */
TTBI_API ttbi_status ttbi_record_load(const char *path, ttbi_record **out, ttbi_error *err);
/* Free a record of ttbi_record_load (NULL is harmless; never one the host filled). */
TTBI_API void ttbi_record_free(ttbi_record *r);

/* A key to fit.  lo < hi bound it (the key's unit); both NaN: from half to twice the case's
 * value (which must then be nonzero).  The fit starts from the case's value (the file's, the
 * overrides', or the default), or from the middle of the bounds when that is outside them.
 * Frozen. */
typedef struct {
    const char *key;             /* as --set names it: "bridge.stiffness_factor" */
    double lo, hi;
} ttbi_fit_key;

/* A measured peak: the absolute maximum of a probe (its name, "bridge_midspan_disp", or its
 * history.csv column, "bridge_midspan_disp_m"), in the probe's unit, positive.  Frozen. */
typedef struct {
    const char *probe;
    double value;
} ttbi_fit_peak;

/* After the initial runs (iteration 0) and after every iteration: the runs so far and the rms
 * residual at the current point; nonzero stops the fit with TTBI_ERR_CANCELLED.  Runs on the
 * calling thread. */
typedef int (*ttbi_fit_progress_fn)(void *user, long iteration, long runs, double rms_residual);

/* What to fit and how.  Growable (a member added later is 0 for its default). */
typedef struct {
    size_t size;                 /* sizeof(ttbi_calibration_spec), set by the caller */
    const char *case_path;       /* the case file, or (with case_yaml) its name in messages */
    const char *case_yaml;       /* NULL, or the case's text in memory (case_yaml_len bytes) */
    size_t case_yaml_len;
    const char *const *overrides;  /* n_overrides "key=value" applied to every run (may be NULL) */
    size_t n_overrides;            /* with the fitted keys, at most TTBI_MAX_OVERRIDES in all */
    const ttbi_fit_key *keys;      /* 1 .. TTBI_FIT_MAX_KEYS keys */
    size_t n_keys;
    const ttbi_record *record;     /* either a record (columns naming probes of the case) … */
    const ttbi_fit_peak *peaks;    /* … or n_peaks >= n_keys peaks (record NULL) */
    size_t n_peaks;
    int jobs;                    /* runs at once (threads), >= 1 */
    int max_iterations;          /* of the trust-region method; 0: 50 */
    ttbi_fit_progress_fn progress;  /* may be NULL */
    void *user;
} ttbi_calibration_spec;

/* A fitted key.  Frozen. */
typedef struct {
    char key[128];
    double lo, hi;               /* the bounds used */
    double initial, value;       /* the starting and the fitted value, in the key's unit */
    double standard_error;       /* in the key's unit; NaN when not determined (n = m) */
    /* 1: the value lies within 1e-3 · (hi − lo) of a bound — the fit was driven against it (the
     * model matches better beyond), so the value is not a fit and its standard error, which
     * dx/dp → 0 shrinks there, means nothing; widen the bounds or question the model. */
    int at_bound;
} ttbi_fit_value;

/* The outcome.  The comparison table has n_rows rows of n_columns columns (the record's, or the
 * peaks' probes as history.csv columns): for a record, the record's times and values beside
 * the initial and the fitted model at t + shift; for peaks, the initial run's output times, the
 * peak values (the same on every row) and the initial and fitted model histories.  Growable. */
typedef struct {
    size_t size;                 /* sizeof(ttbi_calibration_result), set by the caller */
    size_t n_keys;
    ttbi_fit_value fitted[TTBI_FIT_MAX_KEYS];
    int has_time_shift;          /* 1 for a record */
    double initial_time_shift_s, time_shift_s, time_shift_standard_error_s;
    double initial_rms_residual, rms_residual;
    long runs;                   /* runs of the case the fit took */
    long iterations;
    int converged;               /* 1: the method stopped on its tolerances and no value (nor the
                                  * shift) is at a bound; 0: stopped at max_iterations (the
                                  * values are the last ones) or a value at a bound */
    double wall_time_s;
    size_t n_rows, n_columns;
    char (*column_names)[80];    /* n_columns */
    double *t_s;                 /* n_rows */
    double *measured, *initial_model, *fitted_model;  /* n_rows × n_columns each */
    /* The shift within 1e-3 of its range from a bound (the record barely overlaps the run). */
    int time_shift_at_bound;
    /* Whether the fitted model explains the measurement.  fit_quality_misfit is what is judged:
     * for a record the rms residual (in units of each column's σ: a model that explains nothing,
     * the record's mean, scores 1; a fit at the noise level scores the noise's σ / the column's σ),
     * against fit_quality_threshold 0.5 (the model leaves at most a quarter of the record's
     * variance unexplained); for peaks the largest |relative residual|, against 0.05 (at least
     * as many peaks as keys: a model that can reach the peaks matches them far closer than 5 %,
     * the scatter of a measured peak).  fit_quality_ok: misfit <= threshold. */
    double fit_quality_misfit, fit_quality_threshold;
    int fit_quality_ok;
} ttbi_calibration_result;

/* Fit spec->keys (see above) into *out (to be released with ttbi_calibration_result_free, also
 * after an error; out set up as {.size = sizeof r}).  Errors: TTBI_ERR_INPUT (NULL spec or
 * out, a wrong size, no or too many keys, a key that is not a number of the case, a key
 * outside the sections that describe the system — only bridge, track, train and irregularity
 * keys may be fitted, not solver, outputs, checks or reference ones —, bounds not lo < hi or
 * not finite, a record column or peak probe that is not a probe of the case, a peak value not
 * positive, fewer peaks than keys, both or neither of record and peaks, jobs < 1), found
 * before any run (out->runs 0); the errors of ttbi_case_load and of the runs, TTBI_ERR_NOMEM,
 * TTBI_ERR_CANCELLED.  TTBI_OK is a finished fit, not a trusted one: trust it when converged
 * and fit_quality_ok are both 1.  Thread-safe: uses only the spec and its own threads. */
TTBI_API ttbi_status ttbi_calibrate(const ttbi_calibration_spec *spec,
                                    ttbi_calibration_result *out, ttbi_error *err);
/* Release the arrays of a result and zero it but its size, so that it can be given to
 * ttbi_calibrate again (NULL and a zeroed result are harmless). */
TTBI_API void ttbi_calibration_result_free(ttbi_calibration_result *r);

/* ---- monitoring campaigns: one passage at a time ------------------------------------------ */

/* A campaign follows fitted keys (bridge.stiffness_factor, …) from one train passage to the
 * next (README "Monitoring: the passage runner").  Per passage it runs ttbi_calibrate on the
 * base case with the passage's axles and speed applied as overrides, warm-started during the
 * reference period from the previous passage's fitted values, after it from each key's law
 * ŷ(T) at the passage's temperature, clamped into the key's bounds (the first passage, or every
 * one with cold_start, from the case's).  The first n_reference passages are the reference period: when it is complete, each
 * key's law in temperature is fitted (linear, or bilinear with a knee at 0 °C when the F-test at
 * 1 % says so; or the law asked for); every later passage is charted: z = (y − ŷ(T)) / σ_ref,
 * the two-sided EWMA (λ 0.2) with limits set for an in-control average run length of 500
 * passages.  The base case is read once, at ttbi_campaign_create.  The handle is used by one
 * thread at a time, except by ttbi_campaign_fit, which only reads it: several threads may fit
 * passages with one handle at once, but not while a call that changes it (ttbi_campaign_record,
 * _add_passage) runs — a host that records while it fits fits with a copy (ttbi_campaign_save,
 * then _restore).  Once the fits no longer depend on one another
 * (ttbi_campaign_fits_independent), recording their results in the passages' order gives bit for
 * bit what ttbi_campaign_add_passage of each in turn gives.  Two campaigns do not interfere. */
typedef struct ttbi_campaign ttbi_campaign;

/* The temperature law of the reference period. */
enum {
    TTBI_TEMPERATURE_LAW_CHOOSE = 0,   /* linear, or bilinear when the F-test says so */
    TTBI_TEMPERATURE_LAW_NONE = 1,     /* y = a: no temperature compensation */
    TTBI_TEMPERATURE_LAW_LINEAR = 2,   /* y = a + b T */
    TTBI_TEMPERATURE_LAW_BILINEAR = 3  /* y = a + b T + c min(T, 0) */
};

/* What a campaign fits and charts.  The strings and arrays are copied.  Growable. */
typedef struct {
    size_t size;                 /* sizeof(ttbi_campaign_spec), set by the caller */
    const char *case_path;       /* the base case file, or (with case_yaml) its name in messages */
    const char *case_yaml;       /* NULL, or the base case's text (case_yaml_len bytes) */
    size_t case_yaml_len;
    const char *const *overrides;  /* applied to every passage (may be NULL when n is 0) */
    size_t n_overrides;
    const ttbi_fit_key *keys;      /* 1 .. TTBI_FIT_MAX_KEYS; NaN bounds: half to twice the
                                    * base case's value, fixed for the whole campaign */
    size_t n_keys;
    size_t n_reference;          /* passages of the reference period (>= what the law needs) */
    int temperature_law;         /* TTBI_TEMPERATURE_LAW_… */
    int cold_start;              /* 1: every passage's fit starts from the case's values */
    int jobs;                    /* runs at once per fit; 0: 1 */
    int max_iterations;          /* per fit; 0: 50 */
    int previous_start;          /* 1: after the reference period too, start from the previous
                                    passage's values rather than the law's ŷ(T) */
} ttbi_campaign_spec;

/* One passage.  With n_axles > 0 the passage's train is its axles, moving forces
 * (cases/README.md, "A train as its axles"): they replace the base case's train (its axles or
 * its vehicle types and consist) whatever it is, and are checked as a case's.  With
 * n_speed_points > 0 its speed is a profile (cases/README.md, "Speeds that change"): speed_v_m_s
 * against time (speed_t_s) or against the front axle's x (speed_x_m, as a profile file's x_m),
 * exactly one of the two non-NULL and speed_m_s 0; it replaces the base case's speed (constant,
 * accelerating or a profile) and is checked as a case's train.speed_profile.  Growable. */
typedef struct {
    size_t size;                 /* sizeof(ttbi_passage), set by the caller */
    const char *id;              /* for messages (may be NULL) */
    double time;                 /* when it passed, in the host's unit (reported back only) */
    double temperature_C;
    size_t n_axles;              /* 0: the base case's train */
    const double *axle_x_m, *axle_load_N;  /* n_axles each, front first */
    double speed_m_s;            /* 0: the base case's speed */
    const ttbi_record *record;   /* the measured record (as ttbi_calibrate takes it) */
    size_t n_speed_points;       /* 0: the speed is speed_m_s (or the base case's) */
    const double *speed_t_s, *speed_x_m, *speed_v_m_s;  /* n_speed_points each */
    const char *consist;         /* NULL: not given; else "TYPE*COUNT[+TYPE*COUNT...]", front
                                  * first, TYPE a name of the base case's train.vehicle_types
                                  * (which it must have), COUNT >= 1, no spaces: e.g.
                                  * "loco*2+c80*50"; not with n_axles > 0 */
} ttbi_passage;

/* What a passage gave.  Growable. */
typedef struct {
    size_t size;                 /* sizeof(ttbi_passage_result), set by the caller */
    size_t index;                /* 1-based, in the campaign */
    size_t n_keys;
    ttbi_fit_value fitted[TTBI_FIT_MAX_KEYS];  /* initial: the warm (or cold) start */
    double time_shift_s;         /* of the record against the model */
    double predicted_rms_residual;  /* the record against the prediction (the start values) */
    double rms_residual;         /* against the fitted model; both in units of each column's σ */
    size_t n_columns;
    double measured_peak[TTBI_FIT_MAX_COLUMNS];   /* |record|max per column */
    double predicted_peak[TTBI_FIT_MAX_COLUMNS];  /* |model|max at the start values */
    double fitted_peak[TTBI_FIT_MAX_COLUMNS];     /* |model|max at the fitted values */
    long runs;                   /* runs of the case the fit took */
    int converged, fit_quality_ok;  /* as ttbi_calibration_result says them */
    int charted;                 /* 1 after the reference period: the members below are set */
    double law_value[TTBI_FIT_MAX_KEYS];  /* ŷ(T) of each key's law */
    double z[TTBI_FIT_MAX_KEYS];          /* (y − ŷ(T)) / σ_ref */
    double ewma[TTBI_FIT_MAX_KEYS], limit[TTBI_FIT_MAX_KEYS];  /* the chart's w and ±limit */
    int beyond[TTBI_FIT_MAX_KEYS];        /* −1 / +1: w below / above the limits; 0 inside */
    int alarm;                   /* 1: some key's w is beyond its limits at this passage */
    size_t first_alarm;          /* index of the campaign's first alarm so far; 0: none */
    double damage;               /* with a fatigue block in the base case: the Palmgren–Miner
                                    damage of the passage at the fitted values, the largest of
                                    its fatigue probes (one more run); NaN without one */
} ttbi_passage_result;

/* A new campaign with no passage.  Errors: TTBI_ERR_INPUT (NULL spec or out, a wrong size, no
 * or too many keys, a key that is not a fittable number of the case, bad bounds, a reference
 * period shorter than the law needs: at least 10 passages and 3 per coefficient), the case
 * loader's, TTBI_ERR_NOMEM.  *out is NULL on error.  Thread-safe. */
TTBI_API ttbi_status ttbi_campaign_create(const ttbi_campaign_spec *spec, ttbi_campaign **out,
                                          ttbi_error *err);
/* Process the next passage into *out (out set up as {.size = sizeof r}).  A passage that fails
 * (its fit's errors, TTBI_ERR_INPUT for a NULL record or a non-finite temperature) leaves the
 * campaign as it was.  Errors: TTBI_ERR_INPUT (NULL c, passage or out, a wrong size) and
 * ttbi_calibrate's. */
TTBI_API ttbi_status ttbi_campaign_add_passage(ttbi_campaign *c, const ttbi_passage *passage,
                                               ttbi_passage_result *out, ttbi_error *err);
/* Fit the passage as ttbi_campaign_add_passage would fit it next, without recording it: *out
 * gets everything but index and the chart's members (index 0, charted 0).  jobs: runs at once
 * in this fit (0: the spec's).  c is only read (see above).  Errors: ttbi_campaign_add_passage's;
 * TTBI_ERR_INPUT for jobs < 0. */
TTBI_API ttbi_status ttbi_campaign_fit(const ttbi_campaign *c, const ttbi_passage *passage,
                                       int jobs, ttbi_passage_result *out, ttbi_error *err);
/* Record *result, ttbi_campaign_fit's of passage, as the campaign's next passage: sets its
 * index and chart members as ttbi_campaign_add_passage would.  Errors: TTBI_ERR_INPUT (NULL c,
 * passage or result, a wrong size, a result of other keys, or one whose fit did not start where
 * the campaign's next passage starts: a fit made ahead of its turn while the fits still depend
 * on one another); the campaign is then as it was. */
TTBI_API ttbi_status ttbi_campaign_record(ttbi_campaign *c, const ttbi_passage *passage,
                                          ttbi_passage_result *result, ttbi_error *err);
/* 1 when the next passages' fits start from values no later passage changes — after the
 * reference period with the law's start, or every passage with cold_start — so that they may
 * be fitted at once; 0 otherwise or for a NULL c. */
TTBI_API int ttbi_campaign_fits_independent(const ttbi_campaign *c);
/* The passages processed (0 for a NULL c). */
TTBI_API size_t ttbi_campaign_passage_count(const ttbi_campaign *c);
/* The index of the first alarm (0: none yet) into *first_alarm and whether the last passage is
 * beyond the limits into *alarm_now (may be NULL).  Errors: TTBI_ERR_INPUT (NULL c or
 * first_alarm). */
TTBI_API ttbi_status ttbi_campaign_alarm(const ttbi_campaign *c, size_t *first_alarm,
                                         int *alarm_now, ttbi_error *err);
/* Save the campaign's state (the keys, the warm start, the reference period's values, the
 * charts) to the small text file path, atomically; numbers exact to the last bit.
 * Errors: TTBI_ERR_INPUT (NULL c or path), TTBI_ERR_IO. */
TTBI_API ttbi_status ttbi_campaign_save(const ttbi_campaign *c, const char *path,
                                        ttbi_error *err);
/* A campaign of spec (the same keys and reference period as the saved one) continued from the
 * state at path: its next passages give bit for bit what the saved campaign's would.
 * Errors: TTBI_ERR_INPUT (NULL argument, a file that is not a state of this spec:
 * FILE:LINE:COLUMN), TTBI_ERR_IO, ttbi_campaign_create's.  Thread-safe. */
TTBI_API ttbi_status ttbi_campaign_restore(const char *path, const ttbi_campaign_spec *spec,
                                           ttbi_campaign **out, ttbi_error *err);
/* Key i's temperature law over the reference period and its chart.  Growable. */
typedef struct {
    size_t size;                 /* sizeof(ttbi_campaign_trend), set by the caller */
    const char *key;             /* owned by the campaign */
    const char *law;             /* "constant", "linear" or "bilinear" (static storage) */
    size_t n_coefficients;
    double coefficient[3];       /* a (the key's unit), b (per °C), c (per °C below 0 °C) */
    double standard_error[3];
    double sigma_ref;            /* the reference residuals' standard deviation */
    size_t n_reference;
    double temperature_min_C, temperature_max_C;  /* beyond them the law extrapolates */
    double f_statistic, f_p_value;  /* bilinear against linear; NaN when not tested */
    double lambda, arl0_passages, L, limit;  /* the EWMA: weight, in-control ARL, ±limit on w */
    double ewma;                 /* w after the last passage */
    size_t first_alarm;          /* campaign index of this key's first alarm; 0: none */
} ttbi_campaign_trend;

/* Key i's trend into *out.  Errors: TTBI_ERR_INPUT (NULL c or out, a wrong size, i >= the
 * keys, a reference period not yet complete). */
TTBI_API ttbi_status ttbi_campaign_trend_of(const ttbi_campaign *c, size_t i,
                                            ttbi_campaign_trend *out, ttbi_error *err);
/* Free a campaign (NULL is harmless). */
TTBI_API void ttbi_campaign_free(ttbi_campaign *c);

/* ---- fatigue: rainflow counting, S–N curves, Miner damage ----------------------------------- */

/* For any history (a stress in Pa for the damage below, e.g. a measured strain × E; the counting
 * itself keeps the history's unit).  None of these functions allocates except ttbi_rainflow's
 * one work array; all are thread-safe (no shared state). */

/* One counted cycle: range = |peak − valley|, mean = (peak + valley)/2, count 1 (a full cycle)
 * or 0.5 (a half cycle).  Frozen. */
typedef struct {
    double range, mean, count;
} ttbi_cycle;

/* Rainflow counting of the history x[0..n), ASTM E1049-85 §5.4.4 (the three-point method), on
 * its turning points (peaks and valleys; repeated equal values count once).  The residue (the
 * ranges left unclosed at the end) is counted as half cycles, as the standard's last step
 * says.  residue_closed = 1 counts x as one period of a periodic history (x[n−1] is followed by
 * x[0]): the period is started and ended at its largest |value|, so every cycle closes, all
 * cycles are full and none is left over; the result does not depend on where the period was cut.
 * Writes the first max_cycles cycles into cycles (NULL with max_cycles 0 only counts, so a host
 * can size its array) and the number of cycles of the history into *n_cycles: at most n − 1
 * (0 for n < 2) in either mode.
 * Errors: TTBI_ERR_INPUT (x NULL with n > 0, n_cycles NULL, cycles NULL with max_cycles > 0, a
 * NaN or infinite value in x, more cycles than max_cycles when cycles is not NULL: the first max_cycles are
 * written and *n_cycles says how many there are), TTBI_ERR_NOMEM (the work array of n + 1
 * doubles). */
TTBI_API ttbi_status ttbi_rainflow(const double *x, size_t n, int residue_closed,
                                   ttbi_cycle *cycles, size_t max_cycles, size_t *n_cycles,
                                   ttbi_error *err);

/* The range–mean histogram (the rainflow matrix) of n cycles: counts[i·n_mean_bins + j]
 * (n_range_bins × n_mean_bins values, overwritten) is the sum of the counts of the cycles with
 * range in [i·range_width, (i+1)·range_width) and mean in [mean_origin + j·mean_width,
 * mean_origin + (j+1)·mean_width).  n_mean_bins = 1 bins by range only (every mean in bin 0;
 * mean_origin and mean_width are then not used).  The counts of the cycles off the grid are
 * summed into *off_grid (may be NULL).
 * Errors: TTBI_ERR_INPUT (cycles NULL with n > 0, counts NULL, range_width or (with more than
 * one mean bin) mean_width not > 0 and finite, mean_origin not finite, no bins). */
TTBI_API ttbi_status ttbi_rainflow_histogram(const ttbi_cycle *cycles, size_t n,
                                             double range_width, double mean_origin,
                                             double mean_width, size_t n_range_bins,
                                             size_t n_mean_bins, double *counts,
                                             double *off_grid, ttbi_error *err);

/* An S–N curve of EN 1993-1-9 (§7.1, Fig. 7.1) for direct stress ranges: the detail category
 * delta_sigma_C_Pa at N_C = TTBI_SN_N_C cycles, slope m1 down to the constant-amplitude fatigue
 * limit Δσ_D = Δσ_C (N_C/N_D)^(1/m1) at N_D cycles, slope m2 down to the cut-off limit
 * Δσ_L = Δσ_D (N_D/N_L)^(1/m2) at N_L cycles, no damage below (N_L = INFINITY: no cut-off).
 * The partial factors gamma_Ff (on the stress range) and gamma_Mf (on the resistance) make the
 * range γ_Ff Δσ count against the curve Δσ_C/γ_Mf:
 *   N = N_C (Δσ_C / (γ_Mf γ_Ff Δσ))^m1   for γ_Ff Δσ >= Δσ_D/γ_Mf,
 *   N = N_D (Δσ_D / (γ_Mf γ_Ff Δσ))^m2   for Δσ_L/γ_Mf <= γ_Ff Δσ < Δσ_D/γ_Mf,
 *   N = INFINITY                          below.
 * A host may fill one itself (a user curve: any Δσ_C > 0, m1, m2 > 0, 0 < N_D < N_L, γ >= 1).
 * Frozen. */
#define TTBI_SN_N_C 2e6
typedef struct {
    double delta_sigma_C_Pa;     /* the detail category, the range at N_C cycles */
    double m1, m2;               /* the slopes above and below the knee at N_D */
    double N_D, N_L;             /* cycles at the constant-amplitude limit and at the cut-off */
    double gamma_Ff, gamma_Mf;   /* partial factors (EN 1993-1-9 §3), >= 1 */
} ttbi_sn_curve;

/* The EN 1993-1-9 curve of detail category detail_category_MPa (e.g. 71 for "71"; any positive
 * value is accepted): m1 = 3, m2 = 5, N_D = 5·10⁶, N_L = 10⁸, so Δσ_D = (2/5)^(1/3) Δσ_C ≈
 * 0.737 Δσ_C and Δσ_L = (5/100)^(1/5) Δσ_D ≈ 0.549 Δσ_D; into *out.
 * Errors: TTBI_ERR_INPUT (out NULL, the category not > 0 and finite, a γ not >= 1 and finite). */
TTBI_API ttbi_status ttbi_sn_curve_en1993(double detail_category_MPa, double gamma_Ff,
                                          double gamma_Mf, ttbi_sn_curve *out, ttbi_error *err);

/* The cycles to failure *N_out of the stress range range_Pa (>= 0) on curve c: INFINITY below
 * the cut-off (and for a zero range).  Errors: TTBI_ERR_INPUT (c or N_out NULL, a curve that is
 * not valid (see above), range_Pa negative or not finite). */
TTBI_API ttbi_status ttbi_sn_cycles_to_failure(const ttbi_sn_curve *c, double range_Pa,
                                               double *N_out, ttbi_error *err);

/* The Palmgren–Miner damage *damage = Σ count_i / N(range_i) of n cycles (ranges in Pa, e.g. of
 * ttbi_rainflow on a stress history) on curve c; the means are not used.  Summed with
 * compensation, so the order of the cycles changes the result only by rounding.  Damage per
 * year: the damage of one passage times the passages per year.
 * Errors: TTBI_ERR_INPUT (c or damage NULL, cycles NULL with n > 0, a curve that is not valid,
 * a range negative or not finite, a count negative or not finite). */
TTBI_API ttbi_status ttbi_miner_damage(const ttbi_sn_curve *c, const ttbi_cycle *cycles,
                                       size_t n, double *damage, ttbi_error *err);

/* The fatigue of one stress probe of the case's fatigue block, after a complete ttbi_sim_run:
 * the rainflow cycles of the probe's history (its values at the output steps; the residue as
 * half cycles), the largest range and the Palmgren–Miner damage of the passage on the block's
 * curve (as ttbi_rainflow and ttbi_miner_damage give them on that history).  Growable. */
typedef struct {
    size_t size;            /* sizeof(ttbi_fatigue_result), set by the caller */
    const char *probe;      /* the probe's name (owned by sim) */
    size_t n_cycles;        /* cycles counted, full and half */
    double full_cycles, half_cycles;
    double max_range_Pa;
    double damage;
    ttbi_sn_curve curve;    /* the block's curve, Δσ_C in Pa */
} ttbi_fatigue_result;

/* The number of fatigue probes (0 for a NULL sim, a case without a fatigue block, and before a
 * complete run); probe i's result.
 * Errors: TTBI_ERR_INPUT (NULL sim or out, i >= the count, a wrong out->size). */
TTBI_API size_t ttbi_sim_fatigue_count(const ttbi_sim *sim);
TTBI_API ttbi_status ttbi_sim_fatigue_result(const ttbi_sim *sim, size_t i,
                                             ttbi_fatigue_result *out, ttbi_error *err);

#ifdef __cplusplus
}
#endif
#endif /* TTBI_H */
