/*
 * fit_problem.c — a calibration spec made ready (ttbi.h, "calibration"): the spec's arguments
 * checked (a peak, an absolute maximum, is positive); each key's starting value read in the case
 * (case_key_number), the key refused unless its section describes the system (the schema's
 * fittable sections: not the solver's or the outputs' settings), and its bounds (given,
 * or half to twice that value); the case loaded once at the starting values (so every key and
 * value is validated before the first run); the record's columns or the peaks' probes found
 * among the case's probes, by name or history.csv column (name + "_" + unit, "m/s^2" → "m_s2",
 * "N m" → "N_m"); each record column's scale, its standard deviation.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "base/error.h"
#include "case/case.h"
#include "fit/fit.h"

static ttbi_status spec_error(ttbi_error *err, const char *what)
{
    error_set(err, NULL, 0, 0, "ttbi_calibrate: %s", what);
    return TTBI_ERR_INPUT;
}

static ttbi_status check_spec(const ttbi_calibration_spec *s, ttbi_error *err)
{
    if (s->case_path == NULL && s->case_yaml == NULL) return spec_error(err, "no case");
    if (s->n_keys < 1 || s->n_keys > TTBI_FIT_MAX_KEYS || s->keys == NULL)
        return spec_error(err, "expected 1 to 8 keys to fit");
    if ((s->record == NULL) == (s->n_peaks == 0))
        return spec_error(err, "expected either a measured record or peaks");
    if (s->record != NULL && (s->record->n_columns < 1 || s->record->n_columns >
                              TTBI_FIT_MAX_COLUMNS || s->record->n_samples < 2))
        return spec_error(err, "the record needs 1 to 16 columns and at least 2 samples");
    if (s->n_peaks > TTBI_FIT_MAX_COLUMNS || (s->n_peaks > 0 && s->peaks == NULL))
        return spec_error(err, "at most 16 peaks");
    if (s->n_peaks > 0 && s->n_peaks < s->n_keys) {
        error_set(err, NULL, 0, 0, "%zu peaks for %zu keys; expected at least one measured "
                  "peak per fitted key", s->n_peaks, s->n_keys);
        return TTBI_ERR_INPUT;
    }
    if (s->jobs < 1) return spec_error(err, "jobs must be at least 1");
    if (s->max_iterations < 0) return spec_error(err, "max_iterations must not be negative");
    for (size_t i = 0; i < s->n_peaks; i++)
        if (s->peaks[i].probe == NULL || !isfinite(s->peaks[i].value) ||
            !(s->peaks[i].value > 0)) {
            error_set(err, NULL, 0, 0, "peak %s=%g: a measured peak is an absolute maximum; "
                      "expected a finite, positive value",
                      s->peaks[i].probe ? s->peaks[i].probe : "(null)", s->peaks[i].value);
            return TTBI_ERR_INPUT;
        }
    return TTBI_OK;
}

/* The bounds of key k: given (finite, lo < hi) or half and twice its value. */
static ttbi_status key_bounds(const ttbi_fit_key *key, double x, double *lo, double *hi,
                              ttbi_error *err)
{
    if (isnan(key->lo) && isnan(key->hi)) {
        if (x == 0) {
            error_set(err, NULL, 0, 0, "fit key %s: the case's value is 0, so half and twice it "
                      "bound nothing; expected bounds %s=LO:HI", key->key, key->key);
            return TTBI_ERR_INPUT;
        }
        *lo = fmin(0.5 * x, 2.0 * x);
        *hi = fmax(0.5 * x, 2.0 * x);
        return TTBI_OK;
    }
    if (!isfinite(key->lo) || !isfinite(key->hi) || !(key->lo < key->hi)) {
        error_set(err, NULL, 0, 0, "fit key %s=%g:%g: expected finite bounds LO < HI", key->key,
                  key->lo, key->hi);
        return TTBI_ERR_INPUT;
    }
    *lo = key->lo;
    *hi = key->hi;
    return TTBI_OK;
}

/* Only a key of the system (not a setting of the computation: solver, outputs, ...). */
static ttbi_status check_fittable(const char *key, ttbi_error *err)
{
    char sections[128];
    if (case_key_fittable(key, sections, sizeof sections)) return TTBI_OK;
    error_set(err, NULL, 0, 0, "fit key %s: section %.*s does not describe the system (it sets "
              "up the computation, its outputs or checks) and cannot be fitted; expected a key of "
              "the sections that may be fitted: %s", key, (int)strcspn(key, "."), key, sections);
    return TTBI_ERR_INPUT;
}

static ttbi_status read_keys(const ttbi_calibration_spec *s, fit_problem *p, ttbi_error *err)
{
    for (size_t k = 0; k < s->n_keys; k++) {
        const char *key = s->keys[k].key;
        if (key == NULL || key[0] == '\0') return spec_error(err, "a key is NULL or empty");
        for (size_t i = 0; i < k; i++)
            if (strcmp(key, s->keys[i].key) == 0) {
                error_set(err, NULL, 0, 0, "fit key %s: the key is given twice", key);
                return TTBI_ERR_INPUT;
            }
        double x;
        TRY(case_key_number(s->case_path, s->case_yaml, s->case_yaml_len, s->overrides,
                            s->n_overrides, key, &x, err));
        TRY(check_fittable(key, err));
        TRY(key_bounds(&s->keys[k], x, &p->lo[k], &p->hi[k], err));
        p->x0[k] = x > p->lo[k] && x < p->hi[k] ? x : 0.5 * (p->lo[k] + p->hi[k]);
        p->src.keys[k] = key;
    }
    p->src.n_keys = s->n_keys;
    return TTBI_OK;
}

/* Probe i's history.csv column: its name, '_', its unit with '/' and ' ' → '_' and no '^'. */
static void column_of(const ttbi_sim *sim, size_t i, char column[80])
{
    size_t n = (size_t)snprintf(column, 80, "%s_", ttbi_sim_probe_name(sim, i));
    for (const char *u = ttbi_sim_probe_unit(sim, i); *u && n + 1 < 80; u++)
        if (*u != '^') column[n++] = *u == '/' || *u == ' ' ? '_' : *u;
    column[n < 80 ? n : 79] = '\0';
}

static ttbi_status find_probe(const ttbi_sim *sim, const char *name, const char *where,
                              size_t *out, char column[80], ttbi_error *err)
{
    size_t n = ttbi_sim_probe_count(sim);
    for (size_t i = 0; i < n; i++) {
        column_of(sim, i, column);
        if (strcmp(name, ttbi_sim_probe_name(sim, i)) == 0 || strcmp(name, column) == 0)
            return *out = i, TTBI_OK;
    }
    char list[1024];
    size_t len = 0;
    for (size_t i = 0; i < n && len + 2 < sizeof list; i++)
        len += (size_t)snprintf(list + len, sizeof list - len, "%s%s", i ? ", " : "",
                                ttbi_sim_probe_name(sim, i));
    error_set(err, where, 0, 0, "'%s' is not a probe of the case (nor its history.csv column); "
              "expected one of: %s", name, n ? list : "(the case has no probes)");
    return TTBI_ERR_INPUT;
}

static ttbi_status find_probes(const ttbi_calibration_spec *s, const ttbi_sim *sim,
                               fit_problem *p, ttbi_error *err)
{
    const ttbi_record *r = s->record;
    size_t n = r != NULL ? r->n_columns : s->n_peaks;
    const char *where = r != NULL ? (r->name ? r->name : "record") : "peaks";
    for (size_t k = 0; k < n; k++) {
        const char *name = r != NULL ? r->columns[k] : s->peaks[k].probe;
        TRY(find_probe(sim, name, where, &p->src.probes[k], p->target.column_names[k], err));
        p->target.record_column[k] = k;
    }
    p->src.n_probes = p->target.n_columns = n;
    return TTBI_OK;
}

static ttbi_status load_and_find(const ttbi_calibration_spec *s, fit_problem *p, ttbi_error *err)
{
    ttbi_case *c = NULL;
    ttbi_sim *sim = NULL;
    ttbi_status status = fit_case_load(&p->src, p->x0, &c, err);
    if (status == TTBI_OK) status = ttbi_sim_create(c, &sim, err);
    if (status == TTBI_OK) status = find_probes(s, sim, p, err);
    ttbi_sim_free(sim);
    ttbi_case_free(c);
    return status;
}

/* σ of each record column; a constant column has nothing to fit. */
static ttbi_status column_scales(const ttbi_record *r, fit_target *t, ttbi_error *err)
{
    for (size_t k = 0; k < t->n_columns; k++) {
        double sum = 0.0, sum2 = 0.0, n = (double)r->n_samples;
        for (size_t j = 0; j < r->n_samples; j++) sum += r->values[j * r->n_columns + k];
        for (size_t j = 0; j < r->n_samples; j++) {
            double d = r->values[j * r->n_columns + k] - sum / n;
            sum2 += d * d;
        }
        t->scale[k] = sqrt(sum2 / n);
        if (!(t->scale[k] > 0)) {
            error_set(err, r->name, 0, 0, "column %s is constant; expected a varying record",
                      r->columns[k]);
            return TTBI_ERR_INPUT;
        }
    }
    return TTBI_OK;
}

ttbi_status fit_problem_init(const ttbi_calibration_spec *s, fit_problem *p, ttbi_error *err)
{
    memset(p, 0, sizeof *p);
    TRY(check_spec(s, err));
    p->src.case_path = s->case_path;
    p->src.case_yaml = s->case_yaml;
    p->src.case_yaml_len = s->case_yaml_len;
    p->src.overrides = s->overrides;
    p->src.n_overrides = s->n_overrides;
    TRY(read_keys(s, p, err));
    TRY(load_and_find(s, p, err));
    p->target.record = s->record;
    p->target.peaks = s->peaks;
    if (s->record == NULL) {
        p->target.n_residuals = s->n_peaks;
        return TTBI_OK;
    }
    p->target.n_residuals = s->record->n_samples * s->record->n_columns;
    return column_scales(s->record, &p->target, err);
}
