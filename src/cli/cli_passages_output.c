/*
 * cli_passages_output.c — the outputs of `ttbi passages` (README "Monitoring: the passage
 * runner"): the campaign created, or restored from DIR/campaign.state when DIR has it and
 * DIR/passages.csv (a resumed campaign skips the passages already in passages.csv and continues
 * bit for bit); each passage recorded in the index's order: its row of passages.csv, then the
 * state, so that a crash between the two drops only that passage on resume; at the end
 * DIR/trend.yaml (each key's law, the chart's limits and the first alarm).
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "base/safe_file.h"
#include "cli/cli_passages.h"

void passages_relative(const campaign_file *c, const char *name, char *out, size_t size)
{
    if (name[0] == '/' || c->dir[0] == '\0') snprintf(out, size, "%s", name);
    else snprintf(out, size, "%s/%s", c->dir, name);
}

ttbi_campaign_spec passages_spec(const campaign_file *c, char *base, size_t size)
{
    passages_relative(c, c->case_path, base, size);
    const int law = !strcmp(c->law, "none") ? TTBI_TEMPERATURE_LAW_NONE
                  : !strcmp(c->law, "linear") ? TTBI_TEMPERATURE_LAW_LINEAR
                  : !strcmp(c->law, "bilinear") ? TTBI_TEMPERATURE_LAW_BILINEAR
                                                : TTBI_TEMPERATURE_LAW_CHOOSE;
    return (ttbi_campaign_spec){.size = sizeof(ttbi_campaign_spec), .case_path = base,
                                .keys = c->keys, .n_keys = c->n_keys,
                                .n_reference = (size_t)c->n_reference, .temperature_law = law,
                                .cold_start = c->cold_start, .jobs = c->jobs};
}

static void print_number(FILE *f, double v)
{
    if (isfinite(v)) fprintf(f, "%.10g", v);
    else fputs("nan", f);
}

static void write_header(FILE *f, const campaign_file *c)
{
    fputs("id,time,temperature_C,speed_km_h,status,runs,time_shift_s,predicted_rms_residual,"
          "rms_residual,fit_quality_ok", f);
    for (size_t k = 0; k < c->n_keys; k++)
        fprintf(f, ",%s,%s_se,%s_law,%s_z,%s_ewma,%s_limit", c->key_names[k], c->key_names[k],
                c->key_names[k], c->key_names[k], c->key_names[k], c->key_names[k]);
    for (size_t j = 0; j < c->n_columns; j++)
        fprintf(f, ",measured_peak_%s,predicted_peak_%s,fitted_peak_%s,peak_ratio_%s",
                c->columns[j], c->columns[j], c->columns[j], c->columns[j]);
    fputs(",alarm,first_alarm,damage\n", f);
}

static void write_row(FILE *f, const campaign_file *c, const index_row *r, double speed_km_h,
                      const ttbi_passage_result *p, const char *status)
{
    fprintf(f, "%s,", r->id);
    print_number(f, r->time);
    fputc(',', f);
    print_number(f, r->temperature_C);
    fputc(',', f);
    print_number(f, speed_km_h);
    fprintf(f, ",%s,%ld,", status, p ? p->runs : 0L);
    double v[] = {p ? p->time_shift_s : NAN, p ? p->predicted_rms_residual : NAN,
                  p ? p->rms_residual : NAN};
    for (int i = 0; i < 3; i++) print_number(f, v[i]), fputc(',', f);
    fprintf(f, "%d", p ? p->fit_quality_ok : 0);
    for (size_t k = 0; k < c->n_keys; k++) {
        int ch = p && p->charted;
        double w[] = {p ? p->fitted[k].value : NAN, p ? p->fitted[k].standard_error : NAN,
                      ch ? p->law_value[k] : NAN, ch ? p->z[k] : NAN, ch ? p->ewma[k] : NAN,
                      ch ? p->limit[k] : NAN};
        for (int i = 0; i < 6; i++) fputc(',', f), print_number(f, w[i]);
    }
    for (size_t j = 0; j < c->n_columns; j++) {
        double peaks[] = {p ? p->measured_peak[j] : NAN, p ? p->predicted_peak[j] : NAN,
                          p ? p->fitted_peak[j] : NAN,
                          p ? p->measured_peak[j] / p->predicted_peak[j] : NAN};
        for (int i = 0; i < 4; i++) fputc(',', f), print_number(f, peaks[i]);
    }
    fprintf(f, ",%d,%zu,", p ? p->alarm : 0, p ? p->first_alarm : (size_t)0);
    print_number(f, p ? p->damage : NAN);
    fputc('\n', f);
}

static int cmp_text(const void *a, const void *b)
{
    return strcmp(*(const char *const *)a, *(const char *const *)b);
}

/* The ids of DIR/passages.csv's rows (a resumed campaign's passages done), sorted, into
 * *ids (malloc'd, each a malloc'd string) and *n: 0, or −1 when it cannot be read whole. */
static int ids_done(const char *csv, char ***ids, size_t *n)
{
    FILE *f = fopen(csv, "r");
    char line[8192];
    size_t capacity = 0;
    *ids = NULL;
    *n = 0;
    if (f == NULL) return 0;
    for (int header = 1; fgets(line, sizeof line, f); header = 0) {
        if (header) continue;
        line[strcspn(line, ",\r\n")] = '\0';
        if (*n == capacity) {
            capacity = 2 * capacity + 256;
            char **more = realloc(*ids, capacity * sizeof *more);
            if (more == NULL) break;
            *ids = more;
        }
        if (*n < capacity && ((*ids)[*n] = strdup(line)) != NULL) (*n)++;
        else break;
    }
    int ok = feof(f);
    fclose(f);
    if (*n > 1) qsort(*ids, *n, sizeof **ids, cmp_text);
    return ok ? 0 : -1;
}

static void free_ids(char **ids, size_t n)
{
    for (size_t i = 0; i < n; i++) free(ids[i]);
    free(ids);
}

int passages_open(const campaign_file *c, const char *dir, passages_output *o, size_t **todo,
                  size_t *n_todo)
{
    char base[1600];
    ttbi_campaign_spec spec = passages_spec(c, base, sizeof base);
    snprintf(o->state_path, sizeof o->state_path, "%s/campaign.state", dir);
    snprintf(o->csv_path, sizeof o->csv_path, "%s/passages.csv", dir);
    o->campaign = NULL;
    o->csv = NULL;
    o->failed = 0;
    *todo = NULL;
    *n_todo = 0;
    ttbi_error err = {0};
    struct stat st;
    int resumed = stat(o->state_path, &st) == 0 && stat(o->csv_path, &st) == 0;
    ttbi_status s = resumed ? ttbi_campaign_restore(o->state_path, &spec, &o->campaign, &err)
                            : ttbi_campaign_create(&spec, &o->campaign, &err);
    if (s != TTBI_OK) {
        char msg[PASSAGES_MESSAGE_MAX];
        ttbi_error_format(&err, msg, sizeof msg);
        fprintf(stderr, "%s: %s\n", c->path, msg);
        return EXIT_BAD_INPUT;
    }
    *todo = malloc((c->n_rows ? c->n_rows : 1) * sizeof **todo);
    if (*todo == NULL) {
        fprintf(stderr, "ttbi: out of memory for the campaign's %zu passages\n", c->n_rows);
        return EXIT_RUN_FAILED;
    }
    char **done = NULL;
    size_t n_done = 0;
    if (resumed && ids_done(o->csv_path, &done, &n_done) != 0) {
        free_ids(done, n_done);
        fprintf(stderr, "ttbi: cannot read the passages done in %s\n", o->csv_path);
        return EXIT_RUN_FAILED;
    }
    for (size_t i = 0; i < c->n_rows; i++) {
        const char *id = c->rows[i].id;
        if (n_done == 0 || !bsearch(&id, done, n_done, sizeof *done, cmp_text))
            (*todo)[(*n_todo)++] = i;
    }
    free_ids(done, n_done);
    o->csv = fopen(o->csv_path, resumed ? "a" : "w");
    if (o->csv == NULL) {
        fprintf(stderr, "ttbi: cannot write %s: %s\n", o->csv_path, strerror(errno));
        return EXIT_RUN_FAILED;
    }
    if (!resumed) write_header(o->csv, c);
    return EXIT_OK;
}

int passages_commit(const campaign_file *c, passages_output *o, const index_row *r,
                    passage_fit *fit)
{
    ttbi_error err = {0};
    if (fit->status == TTBI_OK) {
        ttbi_passage p = {.size = sizeof p, .id = r->id, .time = r->time,
                          .temperature_C = r->temperature_C};
        fit->status = ttbi_campaign_record(o->campaign, &p, &fit->result, &err);
        if (fit->status != TTBI_OK) ttbi_error_format(&err, fit->message, sizeof fit->message);
    }
    if (fit->status != TTBI_OK) {
        fprintf(stderr, "ttbi: passage %s failed: %s\n", r->id, fit->message);
        write_row(o->csv, c, r, fit->speed_km_h, NULL, "failed");
        o->failed = 1;
    } else {
        write_row(o->csv, c, r, fit->speed_km_h, &fit->result, "ok");
        fprintf(stderr, "passage %s: %s = %.6g, %ld runs%s\n", r->id, c->key_names[0],
                fit->result.fitted[0].value, fit->result.runs, fit->result.alarm ? ", ALARM" : "");
    }
    if (fflush(o->csv) != 0) {
        fprintf(stderr, "ttbi: cannot write %s: %s\n", o->csv_path, strerror(errno));
        return EXIT_RUN_FAILED;
    }
    if (ttbi_campaign_save(o->campaign, o->state_path, &err) != TTBI_OK) {
        fprintf(stderr, "ttbi: %s\n", err.message);
        return EXIT_RUN_FAILED;
    }
    return EXIT_OK;
}

/* The id of the campaign's passage `index` (1-based among the passages recorded: the rows of
 * passages.csv whose status is ok; a failed passage has a row but no index) into id; 0, or −1
 * if there is none. */
static int recorded_id(const char *csv, size_t index, char *id, size_t size)
{
    FILE *f = fopen(csv, "r");
    char line[8192];
    size_t n = 0;
    int found = -1;
    for (int header = 1; f != NULL && found != 0 && fgets(line, sizeof line, f); header = 0) {
        char *status = strchr(line, ',');
        for (int field = 1; status != NULL && field < 4; field++) status = strchr(status + 1, ',');
        if (header || status == NULL || strncmp(status + 1, "ok,", 3) || ++n != index) continue;
        snprintf(id, size, "%.*s", (int)(strchr(line, ',') - line), line);
        found = 0;
    }
    if (f != NULL) fclose(f);
    return found;
}

static int write_trend(const campaign_file *c, ttbi_campaign *campaign, const char *dir,
                       const char *csv)
{
    ttbi_error err = {0};
    safe_file f;
    if (safe_file_open(&f, dir, "trend.yaml", &err) != TTBI_OK) {
        fprintf(stderr, "ttbi: %s\n", err.message);
        return EXIT_RUN_FAILED;
    }
    size_t first = 0;
    ttbi_campaign_alarm(campaign, &first, NULL, &err);
    fprintf(f.file, "campaign: %s\npassages: %zu\nreference_passages: %ld\n", c->path,
            ttbi_campaign_passage_count(campaign), c->n_reference);
    fprintf(f.file, "first_alarm: %zu\n", first);
    char id[PASSAGES_FIELD_MAX];
    if (first > 0 && recorded_id(csv, first, id, sizeof id) == 0)
        fprintf(f.file, "first_alarm_id: \"%s\"\n", id);
    fprintf(f.file, "keys:\n");
    for (size_t k = 0; k < c->n_keys; k++) {
        ttbi_campaign_trend t = {.size = sizeof t};
        if (ttbi_campaign_trend_of(campaign, k, &t, &err) != TTBI_OK) {
            fprintf(f.file, "  - {key: %s, law: none yet}\n", c->key_names[k]);
            continue;
        }
        fprintf(f.file, "  - key: %s\n    law: %s\n    coefficients: [%.10g, %.10g, %.10g]\n"
                "    standard_errors: [%.6g, %.6g, %.6g]\n    sigma_ref: %.6g\n"
                "    reference_temperature_C: [%.6g, %.6g]\n    f_p_value: %.6g\n"
                "    ewma: {lambda: %g, arl0_passages: %g, L: %.6g, limit: %.6g, last: %.6g}\n"
                "    first_alarm: %zu\n", t.key, t.law, t.coefficient[0], t.coefficient[1],
                t.coefficient[2], t.standard_error[0], t.standard_error[1], t.standard_error[2],
                t.sigma_ref, t.temperature_min_C, t.temperature_max_C, t.f_p_value, t.lambda,
                t.arl0_passages, t.L, t.limit, t.ewma, t.first_alarm);
    }
    if (safe_file_commit(&f, &err) != TTBI_OK) {
        fprintf(stderr, "ttbi: %s\n", err.message);
        return EXIT_RUN_FAILED;
    }
    return EXIT_OK;
}

int passages_close(const campaign_file *c, const char *dir, passages_output *o, int code)
{
    if (o->csv != NULL && fclose(o->csv) != 0 && code == EXIT_OK) code = EXIT_RUN_FAILED;
    o->csv = NULL;
    if (code == EXIT_OK && o->campaign != NULL) code = write_trend(c, o->campaign, dir, o->csv_path);
    ttbi_campaign_free(o->campaign);
    o->campaign = NULL;
    return code == EXIT_OK && o->failed ? EXIT_RUN_FAILED : code;
}
