/*
 * model_record.c — a noiseless record made by a run of a case (model_record.h).
 */
#include "model_record.h"

#include <stdio.h>
#include <stdlib.h>

#include "assert_close.h"

typedef struct {
    model_record *r;
    size_t n, capacity;
} collector;

static int keep(void *user, double t_s, const double *values, size_t n_values)
{
    collector *c = user;
    if (c->n == c->capacity || n_values < 1) return 1;
    c->r->t_s[c->n] = t_s;
    c->r->values[c->n++] = values[0];
    return 0;
}

static int write_csv(const model_record *r, const char *path)
{
    FILE *f = fopen(path, "w");
    if (f == NULL) return -1;
    fprintf(f, "t_s,%s\n", r->column);
    for (size_t j = 0; j < r->record.n_samples; j++)
        fprintf(f, "%.17g,%.17g\n", r->t_s[j], r->values[j]);
    return fclose(f) == 0 ? 0 : -1;
}

int model_record_make(const char *case_path, double stiffness, const char *name,
                      const char *column, const char *csv_path, model_record *out)
{
    char set[64];
    snprintf(set, sizeof set, "bridge.stiffness_factor=%.17g", stiffness);
    const char *sets[] = {set};
    ttbi_error err;
    ttbi_case *c = NULL;
    ttbi_sim *sim = NULL;
    ttbi_stats st = {.size = sizeof st};
    *out = (model_record){.column = column};
    int ok = ttbi_case_load(case_path, sets, 1, &c, &err) == TTBI_OK &&
             ttbi_sim_create(c, &sim, &err) == TTBI_OK &&
             ttbi_sim_stats(sim, &st, &err) == TTBI_OK;
    collector col = {.r = out, .capacity = ok ? (size_t)st.n_steps_planned + 2 : 0};
    if (ok) {
        out->t_s = malloc(col.capacity * sizeof *out->t_s);
        out->values = malloc(col.capacity * sizeof *out->values);
        ok = out->t_s != NULL && out->values != NULL &&
             ttbi_sim_set_observer(sim, keep, &col, &err) == TTBI_OK &&
             ttbi_sim_run(sim, NULL, NULL, 0, NULL, NULL, &err) == TTBI_OK;
    }
    ttbi_sim_free(sim);
    ttbi_case_free(c);
    if (!ok) {
        fprintf(stderr, "%s: %s\n", case_path, err.message);
        return -1;
    }
    out->record = (ttbi_record){.name = name, .n_columns = 1, .n_samples = col.n,
                                .columns = &out->column, .t_s = out->t_s,
                                .values = out->values};
    return write_csv(out, csv_path);
}

void model_record_free(model_record *r)
{
    free(r->t_s);
    free(r->values);
    *r = (model_record){0};
}

double model_record_calibrated(const model_record *r, const char *case_path,
                               const ttbi_fit_key *key)
{
    ttbi_calibration_spec spec = {.size = sizeof spec, .case_path = case_path, .keys = key,
                                  .n_keys = 1, .record = &r->record, .jobs = 1};
    ttbi_calibration_result result = {.size = sizeof result};
    ttbi_error err;
    if (ttbi_calibrate(&spec, &result, &err) != TTBI_OK)
        fail_msg("ttbi_calibrate of %s: %s", case_path, err.message);
    double value = result.fitted[0].value;
    ttbi_calibration_result_free(&result);
    return value;
}
