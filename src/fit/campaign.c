/*
 * campaign.c — a passage campaign (ttbi.h, "monitoring campaigns"; README "Monitoring: the
 * passage runner"): per passage, ttbi_calibrate on the base case (its text, read once) with the
 * passage's axles in place of its train (campaign_train.c), its speed as an override, and the
 * keys started where the previous passage's fit ended during the reference period, after it at
 * the law's ŷ(T) for the passage's temperature (or always at the case's values); with a fatigue
 * block, the passage's damage at the fitted values (campaign_damage.c).  The fit only reads the
 * campaign (ttbi_campaign_fit); recording it (ttbi_campaign_record) checks that it started where
 * the campaign's next passage starts, collects the reference period's fitted values, fits each
 * key's temperature law when the period is complete and charts every later passage
 * (campaign_state.c).  ttbi_campaign_add_passage is the one and then the other.
 */
#include "fit/campaign.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <errno.h>

#include "base/api_struct.h"
#include "base/c_numeric.h"
#include "base/error.h"
#include "case/case.h"

enum { OVERRIDE_TEXT_MAX = 160 };

static char *copy_text(const char *s, size_t len)
{
    char *t = malloc(len + 1);
    if (t != NULL) {
        memcpy(t, s, len);
        t[len] = '\0';
    }
    return t;
}

void ttbi_campaign_free(ttbi_campaign *c)
{
    if (c == NULL) return;
    free(c->case_path);
    free(c->case_yaml);
    for (size_t i = 0; i < c->n_overrides; i++) free(c->overrides[i]);
    free(c->overrides);
    for (size_t k = 0; k < c->n_keys; k++) free(c->keys[k]);
    free(c->reference_T);
    free(c->reference_y);
    free(c);
}

static ttbi_status spec_error(ttbi_error *err, const char *what)
{
    error_set(err, NULL, 0, 0, "ttbi_campaign_create: %s", what);
    return TTBI_ERR_INPUT;
}

static temperature_law law_of(int law)
{
    switch (law) {
    case TTBI_TEMPERATURE_LAW_NONE: return TEMPERATURE_LAW_CONSTANT;
    case TTBI_TEMPERATURE_LAW_LINEAR: return TEMPERATURE_LAW_LINEAR;
    case TTBI_TEMPERATURE_LAW_BILINEAR: return TEMPERATURE_LAW_BILINEAR;
    default: return TEMPERATURE_LAW_CHOOSE;
    }
}

/* The fewest reference passages the law needs (temperature_regression_fit's rule). */
static size_t reference_needed(temperature_law law)
{
    size_t p = law == TEMPERATURE_LAW_CONSTANT ? 1 : law == TEMPERATURE_LAW_LINEAR ? 2 : 3;
    size_t n = TEMPERATURE_REGRESSION_MIN_PER_COEFFICIENT * p;
    return n > TEMPERATURE_REGRESSION_MIN_PASSAGES ? n : TEMPERATURE_REGRESSION_MIN_PASSAGES;
}

static ttbi_status check_spec(const ttbi_campaign_spec *s, ttbi_error *err)
{
    if (s->case_path == NULL && s->case_yaml == NULL) return spec_error(err, "no case");
    if (s->n_keys < 1 || s->n_keys > TTBI_FIT_MAX_KEYS || s->keys == NULL)
        return spec_error(err, "expected 1 to 8 keys to fit");
    if (s->n_overrides > 0 && s->overrides == NULL)
        return spec_error(err, "overrides is NULL with n_overrides > 0");
    if (s->n_overrides + s->n_keys + 1 > TTBI_MAX_OVERRIDES)
        return spec_error(err, "too many overrides and keys (at most 64 in all, with the speed)");
    if (s->temperature_law < TTBI_TEMPERATURE_LAW_CHOOSE ||
        s->temperature_law > TTBI_TEMPERATURE_LAW_BILINEAR)
        return spec_error(err, "temperature_law is not a TTBI_TEMPERATURE_LAW_ value");
    if (s->jobs < 0 || s->max_iterations < 0)
        return spec_error(err, "jobs and max_iterations must not be negative");
    size_t needed = reference_needed(law_of(s->temperature_law));
    if (s->n_reference < needed) {
        error_set(err, NULL, 0, 0, "ttbi_campaign_create: a reference period of %zu passages; "
                  "the %s temperature law needs at least %zu", s->n_reference,
                  temperature_law_name(law_of(s->temperature_law)), needed);
        return TTBI_ERR_INPUT;
    }
    return TTBI_OK;
}

/* The base case file's text, kept: every passage's case is made from it. */
static ttbi_status read_case_file(ttbi_campaign *c, ttbi_error *err)
{
    FILE *f = fopen(c->case_path, "rb");
    if (f == NULL) {
        error_set(err, c->case_path, 0, 0, "cannot open the case: %s", strerror(errno));
        return TTBI_ERR_IO;
    }
    size_t capacity = 0;
    ttbi_status st = TTBI_OK;
    for (;;) {
        if (c->case_yaml_len + 4096 > capacity) {
            capacity = 2 * capacity + 4096;
            char *t = realloc(c->case_yaml, capacity);
            if (t == NULL) {
                st = error_nomem(err, "a campaign's case");
                break;
            }
            c->case_yaml = t;
        }
        size_t got = fread(c->case_yaml + c->case_yaml_len, 1, capacity - c->case_yaml_len, f);
        c->case_yaml_len += got;
        if (got == 0) break;
    }
    if (st == TTBI_OK && ferror(f)) {
        error_set(err, c->case_path, 0, 0, "cannot read the case");
        st = TTBI_ERR_IO;
    }
    fclose(f);
    return st;
}

static ttbi_status copy_strings(ttbi_campaign *c, const ttbi_campaign_spec *s, ttbi_error *err)
{
    if (s->case_path != NULL) {
        c->case_path = copy_text(s->case_path, strlen(s->case_path));
        if (c->case_path == NULL) return error_nomem(err, "a campaign's case name");
    }
    if (s->case_yaml != NULL) {
        c->case_yaml = copy_text(s->case_yaml, s->case_yaml_len);
        c->case_yaml_len = s->case_yaml_len;
        if (c->case_yaml == NULL) return error_nomem(err, "a campaign's case");
    } else {
        TRY(read_case_file(c, err));
    }
    c->overrides = calloc(s->n_overrides + 1, sizeof *c->overrides);
    if (c->overrides == NULL) return error_nomem(err, "a campaign's overrides");
    for (size_t i = 0; i < s->n_overrides; i++, c->n_overrides++) {
        if (s->overrides[i] == NULL) return spec_error(err, "an override is NULL");
        c->overrides[i] = copy_text(s->overrides[i], strlen(s->overrides[i]));
        if (c->overrides[i] == NULL) return error_nomem(err, "a campaign's overrides");
    }
    return TTBI_OK;
}

/* Key k: its name, its value in the base case (the cold start), its bounds. */
static ttbi_status read_key(ttbi_campaign *c, const ttbi_fit_key *key, size_t k, ttbi_error *err)
{
    if (key->key == NULL || key->key[0] == '\0') return spec_error(err, "a key is NULL or empty");
    for (size_t i = 0; i < k; i++)
        if (strcmp(key->key, c->keys[i]) == 0) {
            error_set(err, NULL, 0, 0, "fit key %s: the key is given twice", key->key);
            return TTBI_ERR_INPUT;
        }
    c->keys[k] = copy_text(key->key, strlen(key->key));
    if (c->keys[k] == NULL) return error_nomem(err, "a campaign's keys");
    c->n_keys = k + 1;
    double x;
    TRY(case_key_number(c->case_path, c->case_yaml, c->case_yaml_len,
                        (const char *const *)c->overrides, c->n_overrides, key->key, &x, err));
    if (isnan(key->lo) && isnan(key->hi)) {
        c->lo[k] = fmin(0.5 * x, 2.0 * x);
        c->hi[k] = fmax(0.5 * x, 2.0 * x);
    } else {
        c->lo[k] = key->lo;
        c->hi[k] = key->hi;
    }
    if (!isfinite(c->lo[k]) || !isfinite(c->hi[k]) || !(c->lo[k] < c->hi[k])) {
        error_set(err, NULL, 0, 0, "fit key %s=%g:%g: expected finite bounds LO < HI (the "
                  "case's value is %g)", key->key, c->lo[k], c->hi[k], x);
        return TTBI_ERR_INPUT;
    }
    c->cold[k] = x > c->lo[k] && x < c->hi[k] ? x : 0.5 * (c->lo[k] + c->hi[k]);
    c->start[k] = c->cold[k];
    return TTBI_OK;
}

static ttbi_status fill(ttbi_campaign *c, const ttbi_campaign_spec *s, ttbi_error *err)
{
    TRY(check_spec(s, err));
    TRY(copy_strings(c, s, err));
    for (size_t k = 0; k < s->n_keys; k++) TRY(read_key(c, &s->keys[k], k, err));
    c->n_reference = s->n_reference;
    c->law = law_of(s->temperature_law);
    c->cold_start = s->cold_start != 0;
    c->previous_start = s->previous_start != 0;
    c->jobs = s->jobs > 0 ? s->jobs : 1;
    c->max_iterations = s->max_iterations;
    c->reference_T = malloc(c->n_reference * sizeof *c->reference_T);
    c->reference_y = malloc(c->n_reference * c->n_keys * sizeof *c->reference_y);
    if (c->reference_T == NULL || c->reference_y == NULL)
        return error_nomem(err, "a campaign's reference period");
    return TTBI_OK;
}

ttbi_status ttbi_campaign_create(const ttbi_campaign_spec *spec, ttbi_campaign **out,
                                 ttbi_error *err)
{
    error_clear(err);
    TRY(API_STRUCT_CHECK(ttbi_campaign_spec, spec, "ttbi_campaign_create", err));
    TRY(api_require(out, "ttbi_campaign_create", "out", err));
    *out = NULL;
    ttbi_campaign_spec s;
    api_struct_copy_in(&s, sizeof s, spec);
    ttbi_campaign *c = calloc(1, sizeof *c);
    if (c == NULL) return error_nomem(err, "a campaign");
    ttbi_status status = fill(c, &s, err);
    if (status != TTBI_OK) {
        ttbi_campaign_free(c);
        return status;
    }
    *out = c;
    return TTBI_OK;
}

ttbi_status campaign_start_charts(ttbi_campaign *c, ttbi_error *err)
{
    for (size_t k = 0; k < c->n_keys; k++) {
        ttbi_status st = campaign_state_start(&c->state[k], c->reference_T,
                                              c->reference_y + k * c->n_reference,
                                              c->n_reference, c->law, ALARM_CHART_LAMBDA,
                                              ALARM_CHART_ARL0_PASSAGES, err);
        if (st != TTBI_OK) {
            char why[sizeof err->message];
            snprintf(why, sizeof why, "%s", err ? err->message : "");
            error_set(err, NULL, 0, 0, "key %s: %s", c->keys[k], why);
            return st;
        }
    }
    return TTBI_OK;
}

/* The passage's overrides: the campaign's, its speed, the keys' starting values. */
typedef struct {
    char text[TTBI_MAX_OVERRIDES][OVERRIDE_TEXT_MAX];
    const char *all[TTBI_MAX_OVERRIDES];
    size_t n;
} passage_overrides;

static void add_override(passage_overrides *o, const char *key, double value)
{
    snprintf(o->text[o->n], OVERRIDE_TEXT_MAX, "%s=%.17g", key, value);
    o->all[o->n] = o->text[o->n];
    o->n++;
}

/* A passage's error from fn; index 0: not known yet (a fit made ahead of its turn). */
static ttbi_status passage_error(const char *fn, const ttbi_passage *p, size_t index,
                                 ttbi_error *err, const char *what)
{
    char number[32] = "";
    if (index > 0) snprintf(number, sizeof number, " %zu", index);
    error_set(err, NULL, 0, 0, "%s: passage%s%s%s%s: %s", fn, number, p->id ? " (" : "",
              p->id ? p->id : "", p->id ? ")" : "", what);
    return TTBI_ERR_INPUT;
}

/* Where key k's fit of a passage at temperature_C starts: the case's value (cold start), the
 * previous passage's fitted value (during the reference period), or the law's ŷ(T) clamped into
 * the bounds — the temperature swings the key between passages far more than a passage's fit
 * moves it, and the law removes most of that swing. */
static double start_value(const ttbi_campaign *c, size_t k, double temperature_C)
{
    if (c->cold_start) return c->cold[k];
    if (c->previous_start || c->n_passages < c->n_reference) return c->start[k];
    double y = temperature_regression_predict(&c->state[k].regression, temperature_C);
    return fmin(fmax(y, c->lo[k]), c->hi[k]);
}

static void build_overrides(const ttbi_campaign *c, const ttbi_passage *p,
                            passage_overrides *o)
{
    o->n = 0;
    for (size_t i = 0; i < c->n_overrides; i++) o->all[o->n++] = c->overrides[i];
    if (p->speed_m_s != 0) add_override(o, "train.speed_m_s", p->speed_m_s);
    /* the warm start: the keys' values in the case the fit starts from */
    for (size_t k = 0; k < c->n_keys; k++)
        add_override(o, c->keys[k], start_value(c, k, p->temperature_C));
}

/* |column|max of a result's n_rows × n_columns table. */
static double column_peak(const double *table, size_t n_rows, size_t n_columns, size_t col)
{
    double m = 0.0;
    for (size_t j = 0; j < n_rows; j++) m = fmax(m, fabs(table[j * n_columns + col]));
    return m;
}

static void fill_fit(const ttbi_calibration_result *r, ttbi_passage_result *out)
{
    out->n_keys = r->n_keys;
    memcpy(out->fitted, r->fitted, sizeof out->fitted);
    out->time_shift_s = r->time_shift_s;
    out->predicted_rms_residual = r->initial_rms_residual;
    out->rms_residual = r->rms_residual;
    out->n_columns = r->n_columns;
    for (size_t k = 0; k < r->n_columns && k < TTBI_FIT_MAX_COLUMNS; k++) {
        out->measured_peak[k] = column_peak(r->measured, r->n_rows, r->n_columns, k);
        out->predicted_peak[k] = column_peak(r->initial_model, r->n_rows, r->n_columns, k);
        out->fitted_peak[k] = column_peak(r->fitted_model, r->n_rows, r->n_columns, k);
    }
    out->runs = r->runs;
    out->converged = r->converged;
    out->fit_quality_ok = r->fit_quality_ok;
}

/* The fitted passage into the reference period or onto the charts (all keys or none). */
static ttbi_status chart_passage(ttbi_campaign *c, double temperature_C,
                                 ttbi_passage_result *out, ttbi_error *err)
{
    size_t i = c->n_passages;
    if (i < c->n_reference) {
        c->reference_T[i] = temperature_C;
        for (size_t k = 0; k < c->n_keys; k++)
            c->reference_y[k * c->n_reference + i] = out->fitted[k].value;
        if (i + 1 == c->n_reference) {
            c->n_passages++;
            ttbi_status st = campaign_start_charts(c, err);
            if (st != TTBI_OK) c->n_passages--;
            return st;
        }
        c->n_passages++;
        return TTBI_OK;
    }
    campaign_state next[TTBI_FIT_MAX_KEYS];
    memcpy(next, c->state, sizeof next);
    size_t first = 0;
    for (size_t k = 0; k < c->n_keys; k++) {
        passage_trend t;
        TRY(campaign_state_add(&next[k], temperature_C, out->fitted[k].value, &t, err));
        out->law_value[k] = t.predicted;
        out->z[k] = t.z;
        out->ewma[k] = t.ewma;
        out->limit[k] = t.limit;
        out->beyond[k] = t.beyond;
        out->alarm |= t.beyond != 0;
        if (t.first_alarm && (first == 0 || t.first_alarm < first)) first = t.first_alarm;
    }
    memcpy(c->state, next, sizeof next);
    out->charted = 1;
    out->first_alarm = first;
    c->n_passages++;
    return TTBI_OK;
}

/* The passage's fit from the campaign's start for it, the damage at the fitted values; c only
 * read.  fn and index for messages. */
static ttbi_status fit_passage(const ttbi_campaign *c, const ttbi_passage *p, int jobs,
                               const char *fn, size_t index, ttbi_passage_result *out,
                               ttbi_calibration_result *r, ttbi_error *err)
{
    passage_overrides o;
    if (p->record == NULL) return passage_error(fn, p, index, err, "record is NULL");
    if (!isfinite(p->temperature_C))
        return passage_error(fn, p, index, err, "the temperature is not finite");
    if (p->n_axles > 0 && (p->axle_x_m == NULL || p->axle_load_N == NULL))
        return passage_error(fn, p, index, err, "axle_x_m or axle_load_N is NULL");
    build_overrides(c, p, &o);
    ttbi_fit_key keys[TTBI_FIT_MAX_KEYS];
    for (size_t k = 0; k < c->n_keys; k++)
        keys[k] = (ttbi_fit_key){.key = c->keys[k], .lo = c->lo[k], .hi = c->hi[k]};
    ttbi_calibration_spec spec = {.size = sizeof spec, .case_path = c->case_path,
                                  .case_yaml = c->case_yaml, .case_yaml_len = c->case_yaml_len,
                                  .overrides = o.all, .n_overrides = o.n, .keys = keys,
                                  .n_keys = c->n_keys, .record = p->record,
                                  .jobs = jobs > 0 ? jobs : c->jobs,
                                  .max_iterations = c->max_iterations};
    char *train_yaml = NULL;
    if (p->n_axles > 0 || p->n_speed_points > 0 || p->consist != NULL) {
        TRY(campaign_train_yaml(c->case_yaml, c->case_yaml_len, c->case_path, p, &train_yaml,
                                &spec.case_yaml_len, err));
        spec.case_yaml = train_yaml;
    }
    ttbi_status st = ttbi_calibrate(&spec, r, err);
    if (st == TTBI_OK) { /* the damage at the fitted values */
        o.n -= c->n_keys;
        for (size_t k = 0; k < c->n_keys; k++) add_override(&o, c->keys[k], r->fitted[k].value);
        st = campaign_passage_damage(spec.case_yaml, spec.case_yaml_len, c->case_path, o.all,
                                     o.n, &out->damage, err);
    }
    free(train_yaml);
    TRY(st);
    fill_fit(r, out);
    return TTBI_OK;
}

/* The fit of p (from fit_passage) as the campaign's next passage: refused when it did not
 * start where the campaign's next passage starts (a fit made ahead of its turn during the
 * reference period), so that recording gives what fitting in turn would. */
static ttbi_status record_passage(ttbi_campaign *c, const ttbi_passage *p, const char *fn,
                                  ttbi_passage_result *out, ttbi_error *err)
{
    size_t index = c->n_passages + 1;
    if (!isfinite(p->temperature_C))
        return passage_error(fn, p, index, err, "the temperature is not finite");
    if (out->n_keys != c->n_keys)
        return passage_error(fn, p, index, err, "the result is not a fit of this campaign's "
                             "keys (from ttbi_campaign_fit)");
    for (size_t k = 0; k < c->n_keys; k++) {
        double start = start_value(c, k, p->temperature_C);
        if (out->fitted[k].initial != start) {
            char what[320];
            snprintf(what, sizeof what, "its fit started %s at %.17g, but the campaign's next "
                     "passage starts at %.17g; expected its fit made after the passages before "
                     "it were recorded (during the reference period each fit starts from the "
                     "previous one's)", c->keys[k], out->fitted[k].initial, start);
            return passage_error(fn, p, index, err, what);
        }
    }
    out->index = index;
    memset(out->law_value, 0, sizeof out->law_value);
    memset(out->z, 0, sizeof out->z);
    memset(out->ewma, 0, sizeof out->ewma);
    memset(out->limit, 0, sizeof out->limit);
    memset(out->beyond, 0, sizeof out->beyond);
    out->charted = out->alarm = 0;
    out->first_alarm = 0;
    TRY(chart_passage(c, p->temperature_C, out, err));
    for (size_t k = 0; k < c->n_keys; k++) c->start[k] = out->fitted[k].value;
    /* the first alarm of the campaign so far, also during a passage inside the limits */
    if (out->charted) TRY(ttbi_campaign_alarm(c, &out->first_alarm, NULL, err));
    return TTBI_OK;
}

/* ttbi_campaign_fit and ttbi_campaign_add_passage: the checks of the call, the result set up. */
static ttbi_status passage_call(const ttbi_campaign *c, const ttbi_passage *passage,
                                const ttbi_passage_result *out, const char *out_name,
                                const char *fn, ttbi_passage *p, ttbi_passage_result *result,
                                ttbi_error *err)
{
    error_clear(err);
    TRY(api_require(c, fn, "c", err));
    TRY(API_STRUCT_CHECK(ttbi_passage, passage, fn, err));
    TRY(api_struct_check(out, API_MIN_ttbi_passage_result, sizeof(ttbi_passage_result), fn,
                         out_name, "ttbi_passage_result", err));
    api_struct_copy_in(p, sizeof *p, passage);
    memset(result, 0, sizeof *result);
    result->size = sizeof *result;
    return TTBI_OK;
}

/* fit_passage in the C numeric locale (the numbers of the passage's case and overrides). */
static ttbi_status fit_in_c_locale(const ttbi_campaign *c, const ttbi_passage *p, int jobs,
                                   const char *fn, size_t index, ttbi_passage_result *result,
                                   ttbi_error *err)
{
    ttbi_calibration_result r = {.size = sizeof r};
    c_numeric_scope scope;
    TRY(c_numeric_scope_enter(&scope, err));
    ttbi_status status = fit_passage(c, p, jobs, fn, index, result, &r, err);
    c_numeric_scope_leave(&scope);
    ttbi_calibration_result_free(&r);
    return status;
}

ttbi_status ttbi_campaign_fit(const ttbi_campaign *c, const ttbi_passage *passage, int jobs,
                              ttbi_passage_result *out, ttbi_error *err)
{
    const char *fn = "ttbi_campaign_fit";
    ttbi_passage p;
    ttbi_passage_result result;
    TRY(passage_call(c, passage, out, "out", fn, &p, &result, err));
    if (jobs < 0) {
        error_set(err, NULL, 0, 0, "%s: jobs is %d; expected 0 (the campaign's) or more", fn,
                  jobs);
        return TTBI_ERR_INPUT;
    }
    ttbi_status status = fit_in_c_locale(c, &p, jobs, fn, 0, &result, err);
    api_struct_copy_out(out, &result, out->size);
    return status;
}

ttbi_status ttbi_campaign_record(ttbi_campaign *c, const ttbi_passage *passage,
                                 ttbi_passage_result *result, ttbi_error *err)
{
    const char *fn = "ttbi_campaign_record";
    ttbi_passage p;
    ttbi_passage_result r;
    TRY(passage_call(c, passage, result, "result", fn, &p, &r, err));
    api_struct_copy_in(&r, sizeof r, result);
    ttbi_status status = record_passage(c, &p, fn, &r, err);
    if (status == TTBI_OK) api_struct_copy_out(result, &r, result->size);
    return status;
}

ttbi_status ttbi_campaign_add_passage(ttbi_campaign *c, const ttbi_passage *passage,
                                      ttbi_passage_result *out, ttbi_error *err)
{
    const char *fn = "ttbi_campaign_add_passage";
    ttbi_passage p;
    ttbi_passage_result result;
    TRY(passage_call(c, passage, out, "out", fn, &p, &result, err));
    size_t index = c->n_passages + 1;
    ttbi_status status = fit_in_c_locale(c, &p, 0, fn, index, &result, err);
    if (status == TTBI_OK) status = record_passage(c, &p, fn, &result, err);
    api_struct_copy_out(out, &result, out->size);
    return status;
}

int ttbi_campaign_fits_independent(const ttbi_campaign *c)
{
    return c != NULL && (c->cold_start || (!c->previous_start && c->n_passages >= c->n_reference));
}

size_t ttbi_campaign_passage_count(const ttbi_campaign *c)
{
    return c != NULL ? c->n_passages : 0;
}

ttbi_status ttbi_campaign_alarm(const ttbi_campaign *c, size_t *first_alarm, int *alarm_now,
                                ttbi_error *err)
{
    error_clear(err);
    TRY(api_require(c, "ttbi_campaign_alarm", "c", err));
    TRY(api_require(first_alarm, "ttbi_campaign_alarm", "first_alarm", err));
    size_t first = 0;
    int now = 0;
    if (c->n_passages > c->n_reference)
        for (size_t k = 0; k < c->n_keys; k++) {
            size_t f = c->state[k].chart.first_alarm;
            if (f && (first == 0 || c->n_reference + f < first)) first = c->n_reference + f;
            now |= c->state[k].chart.beyond != 0;
        }
    *first_alarm = first;
    if (alarm_now != NULL) *alarm_now = now;
    return TTBI_OK;
}

ttbi_status ttbi_campaign_trend_of(const ttbi_campaign *c, size_t i, ttbi_campaign_trend *out,
                                   ttbi_error *err)
{
    error_clear(err);
    TRY(api_require(c, "ttbi_campaign_trend_of", "c", err));
    TRY(API_STRUCT_CHECK(ttbi_campaign_trend, out, "ttbi_campaign_trend_of", err));
    if (i >= c->n_keys) {
        error_set(err, NULL, 0, 0, "ttbi_campaign_trend_of: i is %zu; c has %zu keys", i,
                  c->n_keys);
        return TTBI_ERR_INPUT;
    }
    if (c->n_passages < c->n_reference) {
        error_set(err, NULL, 0, 0, "ttbi_campaign_trend_of: the reference period has %zu of "
                  "its %zu passages; no law yet", c->n_passages, c->n_reference);
        return TTBI_ERR_INPUT;
    }
    const temperature_regression *r = &c->state[i].regression;
    const alarm_chart *ch = &c->state[i].chart;
    ttbi_campaign_trend t = {.size = sizeof t, .key = c->keys[i],
                             .law = temperature_law_name(r->law),
                             .n_coefficients = r->n_coefficients, .sigma_ref = r->sigma_ref,
                             .n_reference = r->n_reference,
                             .temperature_min_C = r->temperature_min_C,
                             .temperature_max_C = r->temperature_max_C,
                             .f_statistic = r->f_statistic, .f_p_value = r->f_p_value,
                             .lambda = ch->lambda, .arl0_passages = ch->arl0_passages,
                             .L = ch->L, .limit = ch->limit, .ewma = ch->ewma,
                             .first_alarm = ch->first_alarm ? c->n_reference + ch->first_alarm
                                                            : 0};
    memcpy(t.coefficient, r->coefficient, sizeof t.coefficient);
    memcpy(t.standard_error, r->standard_error, sizeof t.standard_error);
    api_struct_copy_out(out, &t, out->size);
    return TTBI_OK;
}
