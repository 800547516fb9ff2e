/*
 * fit.h — the calibration layer (internal; README "Calibration"): runs of a case at given values of
 * the fitted keys, their probe histories, the residuals against a measured record or peaks, and the
 * bounds transform.  ttbi.h ("calibration") documents the method; calibrate.c drives GSL.
 */
#ifndef TTBI_FIT_H
#define TTBI_FIT_H

#include "ttbi.h"

/* What every run of a fit shares: the case source, the overrides of every run, the fitted keys
 * and the probes whose histories are kept. */
typedef struct {
    const char *case_path, *case_yaml;
    size_t case_yaml_len;
    const char *const *overrides;
    size_t n_overrides;
    const char *keys[TTBI_FIT_MAX_KEYS];
    size_t n_keys;
    size_t probes[TTBI_FIT_MAX_COLUMNS]; /* probe indices of the case, one per history column */
    size_t n_probes;
} fit_source;

/* The histories of the kept probes at every output step of one run. */
typedef struct {
    size_t n_steps, capacity, n_columns;
    double *t_s;     /* n_steps */
    double *values;  /* n_steps × n_columns, step by step */
    double abs_max[TTBI_FIT_MAX_COLUMNS];
} model_history;

/* Load the case with the base overrides and the keys at x[0 .. n_keys) (model_run.c). */
ttbi_status fit_case_load(const fit_source *src, const double *x, ttbi_case **out, ttbi_error *err);
/* One run in memory (no files) at key values x, its histories into *h (model_history_free). */
ttbi_status model_run(const fit_source *src, const double *x, model_history *h, ttbi_error *err);
/* n_runs runs, run i at x + i·n_keys, into h[i], at most jobs at once in threads; the error of
 * the first failed run (model_batch.c). */
ttbi_status model_run_batch(const fit_source *src, const double *x, size_t n_runs, int jobs,
                            model_history *h, ttbi_error *err);
void model_history_free(model_history *h);

/* Column col of h at time t_s, linear between output steps and held beyond the run; *slope
 * (may be NULL) its derivative in time, 0 beyond (time_shift.c). */
double history_at(const model_history *h, size_t col, double t_s, double *slope);

/* What the runs are compared with: a record (residual (model(t + shift) − value) / scale per
 * sample and column, sample by sample) or peaks ((|model|max − value) / value). */
typedef struct {
    const ttbi_record *record;           /* NULL for peaks */
    size_t record_column[TTBI_FIT_MAX_COLUMNS]; /* history column k is record column … */
    double scale[TTBI_FIT_MAX_COLUMNS];  /* the record column's standard deviation */
    const ttbi_fit_peak *peaks;
    size_t n_columns;                    /* history columns compared */
    char column_names[TTBI_FIT_MAX_COLUMNS][80]; /* their history.csv names */
    size_t n_residuals;
} fit_target;

/* The residuals of a run (target->n_residuals of them) at the time shift (residuals.c). */
void target_residuals(const fit_target *t, const model_history *h, double shift_s, double *r);
/* Their derivative in the shift (record only), from the history's slope. */
void target_shift_derivative(const fit_target *t, const model_history *h, double shift_s,
                             double *dr);
/* sqrt(mean r²). */
double rms_of(const double *r, size_t n);
/* The shift minimising the misfit over every shift at which the record overlaps the run: a
 * coarse scan on a subsample, then the output step around the best (time_shift.c). */
double target_initial_shift(const fit_target *t, const model_history *h);
/* The shifts at which the record overlaps the run: [t_0 − t_last of the record, t_end − t_first]. */
void target_shift_range(const fit_target *t, const model_history *h, double *lo, double *hi);

/* A calibration made ready from its spec (fit_problem.c): the runs' source, the target, the
 * keys' bounds and starting values. */
typedef struct {
    fit_source src;
    fit_target target;
    double lo[TTBI_FIT_MAX_KEYS], hi[TTBI_FIT_MAX_KEYS], x0[TTBI_FIT_MAX_KEYS];
} fit_problem;

/* Check the spec, read the keys' values in the case, load the case at them, find the probes of
 * the record's columns or peaks, the columns' scales.  Errors: TTBI_ERR_INPUT and the loader's. */
ttbi_status fit_problem_init(const ttbi_calibration_spec *spec, fit_problem *p, ttbi_error *err);

/* The bounds transform x = lo + (hi − lo)(1 + sin p)/2, its derivative and inverse (bounds.c). */
double bounded_value(double p, double lo, double hi);
double bounded_derivative(double p, double lo, double hi);
double bounded_parameter(double x, double lo, double hi);

#endif
