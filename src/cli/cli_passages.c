/*
 * cli_passages.c — `ttbi passages CAMPAIGN.yaml -o DIR` (README "Monitoring: the passage
 * runner"): the campaign file (base case, keys with bounds, reference period, index CSV) read
 * and checked before any run (exit 2, FILE:LINE:COLUMN); then every passage of the index, one
 * after the other (each fit warm-started: from the one before, after the reference period from
 * the temperature law's prediction), through ttbi_campaign: a row
 * of DIR/passages.csv per passage and the state DIR/campaign.state after it, so that a second
 * call skips the passages already in passages.csv and continues bit for bit; a passage whose
 * axle or record file is missing or malformed, or whose fit fails, is reported on its row and
 * stderr, the others go on, and the exit is 1.  At the end DIR/trend.yaml: each key's law, the
 * chart's limits and the first alarm.
 */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <yaml.h>

#include "base/csv_table.h"
#include "base/safe_file.h"
#include "cli/cli.h"

enum { MAX_PASSAGES = 100000, FIELD_MAX = 512, MAX_AXLES = 2048 };

#define INDEX_HEADER "id,time,temperature_C,axles_file,speed_km_h,record_file"

typedef struct {
    char id[FIELD_MAX], axles_file[FIELD_MAX], record_file[FIELD_MAX];
    double time, temperature_C, speed_km_h;
    char speed_file[FIELD_MAX]; /* the speed_km_h field naming a speed-profile file, or "" */
} index_row;

typedef struct {
    char path[1024], dir[1024];
    char case_path[FIELD_MAX], index_path[FIELD_MAX], law[32];
    char key_names[TTBI_FIT_MAX_KEYS][128];
    ttbi_fit_key keys[TTBI_FIT_MAX_KEYS];
    size_t n_keys;
    long n_reference;
    int cold_start;
    int jobs;               /* -j: runs of a passage's fit at once (1 without -j) */
    index_row *rows;
    size_t n_rows;
} campaign_file;

__attribute__((format(printf, 4, 5))) static int located(const char *file, size_t line,
                                                        size_t column, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "%s:%zu:%zu: ", file, line, column);
    vfprintf(stderr, fmt, ap);
    fprintf(stderr, "\n");
    va_end(ap);
    return EXIT_BAD_INPUT;
}

/* A path of the campaign file relative to its directory. */
static void relative(const campaign_file *c, const char *name, char *out, size_t size)
{
    if (name[0] == '/' || c->dir[0] == '\0') snprintf(out, size, "%s", name);
    else snprintf(out, size, "%s/%s", c->dir, name);
}

/* ---- the campaign file --------------------------------------------------------------------- */

static yaml_node_t *value_of(yaml_document_t *d, yaml_node_t *map, const char *key)
{
    for (yaml_node_pair_t *p = map->data.mapping.pairs.start; p < map->data.mapping.pairs.top;
         p++) {
        yaml_node_t *k = yaml_document_get_node(d, p->key);
        if (k->type == YAML_SCALAR_NODE && !strcmp((char *)k->data.scalar.value, key))
            return yaml_document_get_node(d, p->value);
    }
    return NULL;
}

static int node_error(const campaign_file *c, const yaml_node_t *n, const char *what)
{
    return located(c->path, n->start_mark.line + 1, n->start_mark.column + 1, "%s", what);
}

static int scalar(const campaign_file *c, yaml_node_t *n, const char *key, char *out,
                  size_t size)
{
    char what[256];
    snprintf(what, sizeof what, "%s: expected a text", key);
    if (n->type != YAML_SCALAR_NODE || n->data.scalar.length == 0 ||
        n->data.scalar.length >= size)
        return node_error(c, n, what);
    snprintf(out, size, "%s", (char *)n->data.scalar.value);
    return 0;
}

static int number(const campaign_file *c, yaml_node_t *n, const char *key, double *out)
{
    char text[64], *end, what[256];
    snprintf(what, sizeof what, "%s: expected a number", key);
    if (scalar(c, n, key, text, sizeof text)) return EXIT_BAD_INPUT;
    *out = strtod(text, &end);
    if (end == text || *end != '\0' || !isfinite(*out)) return node_error(c, n, what);
    return 0;
}

static int read_fit(campaign_file *c, yaml_document_t *d, yaml_node_t *list)
{
    if (list->type != YAML_SEQUENCE_NODE ||
        list->data.sequence.items.top == list->data.sequence.items.start)
        return node_error(c, list, "fit: expected a list of {key, lo, hi}");
    for (yaml_node_item_t *i = list->data.sequence.items.start; i < list->data.sequence.items.top;
         i++) {
        yaml_node_t *item = yaml_document_get_node(d, *i);
        if (c->n_keys == TTBI_FIT_MAX_KEYS) return node_error(c, item, "fit: at most 8 keys");
        if (item->type != YAML_MAPPING_NODE)
            return node_error(c, item, "fit: expected {key: KEY, lo: LO, hi: HI}");
        yaml_node_t *key = value_of(d, item, "key"), *lo = value_of(d, item, "lo"),
                    *hi = value_of(d, item, "hi");
        ttbi_fit_key *k = &c->keys[c->n_keys];
        if (key == NULL) return node_error(c, item, "fit: an item without key");
        if (scalar(c, key, "key", c->key_names[c->n_keys], sizeof c->key_names[0]))
            return EXIT_BAD_INPUT;
        *k = (ttbi_fit_key){.key = c->key_names[c->n_keys], .lo = NAN, .hi = NAN};
        if ((lo == NULL) != (hi == NULL))
            return node_error(c, item, "fit: expected both lo and hi, or neither");
        if (lo != NULL && (number(c, lo, "lo", &k->lo) || number(c, hi, "hi", &k->hi)))
            return EXIT_BAD_INPUT;
        c->n_keys++;
    }
    return 0;
}

static int read_root(campaign_file *c, yaml_document_t *d, yaml_node_t *root)
{
    static const char *const known[] = {"case", "fit", "reference_passages", "temperature_law",
                                        "passages", "cold_start", NULL};
    if (root == NULL || root->type != YAML_MAPPING_NODE)
        return located(c->path, 1, 1, "expected a mapping with case, fit, reference_passages "
                       "and passages");
    for (yaml_node_pair_t *p = root->data.mapping.pairs.start; p < root->data.mapping.pairs.top;
         p++) {
        yaml_node_t *k = yaml_document_get_node(d, p->key);
        int ok = 0;
        for (int i = 0; known[i] && k->type == YAML_SCALAR_NODE; i++)
            ok |= !strcmp((char *)k->data.scalar.value, known[i]);
        if (!ok)
            return node_error(c, k, "unknown key; expected one of: case, fit, "
                              "reference_passages, temperature_law, passages, cold_start");
    }
    const char *required[] = {"case", "fit", "reference_passages", "passages"};
    for (int i = 0; i < 4; i++)
        if (value_of(d, root, required[i]) == NULL) {
            fprintf(stderr, "%s:1:1: missing key %s; expected case, fit, reference_passages "
                    "and passages\n", c->path, required[i]);
            return EXIT_BAD_INPUT;
        }
    double n_ref;
    if (scalar(c, value_of(d, root, "case"), "case", c->case_path, sizeof c->case_path) ||
        scalar(c, value_of(d, root, "passages"), "passages", c->index_path,
               sizeof c->index_path) ||
        read_fit(c, d, value_of(d, root, "fit")) ||
        number(c, value_of(d, root, "reference_passages"), "reference_passages", &n_ref))
        return EXIT_BAD_INPUT;
    if (n_ref < 1 || n_ref != floor(n_ref) || n_ref > MAX_PASSAGES)
        return node_error(c, value_of(d, root, "reference_passages"),
                          "reference_passages: expected a whole number of passages");
    c->n_reference = (long)n_ref;
    snprintf(c->law, sizeof c->law, "choose");
    yaml_node_t *law = value_of(d, root, "temperature_law"), *cold = value_of(d, root, "cold_start");
    if (law != NULL && scalar(c, law, "temperature_law", c->law, sizeof c->law))
        return EXIT_BAD_INPUT;
    if (strcmp(c->law, "choose") && strcmp(c->law, "none") && strcmp(c->law, "linear") &&
        strcmp(c->law, "bilinear"))
        return node_error(c, law, "temperature_law: expected choose, none, linear or bilinear");
    char text[16] = "false";
    if (cold != NULL && scalar(c, cold, "cold_start", text, sizeof text)) return EXIT_BAD_INPUT;
    if (strcmp(text, "true") && strcmp(text, "false"))
        return node_error(c, cold, "cold_start: expected true or false");
    c->cold_start = !strcmp(text, "true");
    return 0;
}

static int read_campaign(const char *path, campaign_file *c)
{
    snprintf(c->path, sizeof c->path, "%s", path);
    snprintf(c->dir, sizeof c->dir, "%s", path);
    char *slash = strrchr(c->dir, '/');
    if (slash != NULL) *slash = '\0';
    else c->dir[0] = '\0';
    FILE *f = fopen(path, "rb");
    if (f == NULL) {
        fprintf(stderr, "ttbi: cannot open %s: %s\n", path, strerror(errno));
        return EXIT_BAD_INPUT;
    }
    yaml_parser_t parser;
    yaml_document_t doc;
    yaml_parser_initialize(&parser);
    yaml_parser_set_input_file(&parser, f);
    int code;
    if (!yaml_parser_load(&parser, &doc)) {
        code = located(path, parser.problem_mark.line + 1, parser.problem_mark.column + 1,
                       "%s; expected a YAML campaign file", parser.problem);
    } else {
        code = read_root(c, &doc, yaml_document_get_root_node(&doc));
        yaml_document_delete(&doc);
    }
    yaml_parser_delete(&parser);
    fclose(f);
    return code;
}

/* ---- the index ----------------------------------------------------------------------------- */

/* Split line at commas into n fields, trimmed; the 1-based column of each. */
static size_t split(char *line, char **fields, size_t *columns, size_t max)
{
    size_t n = 0;
    char *at = line;
    for (;;) {
        char *comma = strchr(at, ',');
        if (comma) *comma = '\0';
        while (*at == ' ' || *at == '\t') at++;
        char *end = at + strlen(at);
        while (end > at && (end[-1] == ' ' || end[-1] == '\t')) *--end = '\0';
        if (n < max) fields[n] = at, columns[n] = (size_t)(at - line) + 1;
        n++;
        if (!comma) return n;
        at = comma + 1;
    }
}

static int index_number(const char *path, size_t line, size_t column, const char *name,
                        const char *text, int empty_ok, double *out)
{
    char *end;
    if (empty_ok && text[0] == '\0') return *out = 0.0, 0;
    *out = strtod(text, &end);
    if (end == text || *end != '\0' || !isfinite(*out))
        return located(path, line, column, "%s '%s': expected a number", name, text);
    return 0;
}

/* The speed_km_h field: a number (empty: the case's), or else the name of a speed-profile file
 * (its first speed, read with the passage, in *r's speed_km_h; NaN until then). */
static int index_speed(const char *path, size_t line, size_t column, const char *text,
                       index_row *r)
{
    char *end;
    strtod(text, &end);
    r->speed_file[0] = '\0';
    if (text[0] != '\0' && (end == text || *end != '\0')) {
        snprintf(r->speed_file, sizeof r->speed_file, "%s", text);
        r->speed_km_h = NAN;
        return 0;
    }
    if (index_number(path, line, column, "speed_km_h", text, 1, &r->speed_km_h))
        return EXIT_BAD_INPUT;
    if (r->speed_km_h < 0)
        return located(path, line, column, "speed_km_h %g: expected > 0 (empty: the case's)",
                       r->speed_km_h);
    return 0;
}

static int read_row(const char *path, size_t line_no, char *line, index_row *r)
{
    char *f[6];
    size_t col[6];
    size_t n = split(line, f, col, 6);
    if (n != 6)
        return located(path, line_no, 1, "%zu fields; expected 6 (" INDEX_HEADER ")", n);
    if (f[0][0] == '\0') return located(path, line_no, 1, "an empty id; expected a passage id");
    if (f[5][0] == '\0')
        return located(path, line_no, col[5], "no record_file; expected the passage's record");
    snprintf(r->id, sizeof r->id, "%s", f[0]);
    snprintf(r->axles_file, sizeof r->axles_file, "%s", f[3]);
    snprintf(r->record_file, sizeof r->record_file, "%s", f[5]);
    if (index_number(path, line_no, col[1], "time", f[1], 0, &r->time) ||
        index_number(path, line_no, col[2], "temperature_C", f[2], 0, &r->temperature_C))
        return EXIT_BAD_INPUT;
    return index_speed(path, line_no, col[4], f[4], r);
}

static int read_index(campaign_file *c)
{
    char path[1600], line[4 * FIELD_MAX];
    relative(c, c->index_path, path, sizeof path);
    FILE *f = fopen(path, "r");
    if (f == NULL) {
        fprintf(stderr, "%s: cannot open the passages index %s: %s\n", c->path, path,
                strerror(errno));
        return EXIT_BAD_INPUT;
    }
    int code = 0, header = 0;
    for (size_t line_no = 1; code == 0 && fgets(line, sizeof line, f); line_no++) {
        line[strcspn(line, "\r\n")] = '\0';
        if (line[0] == '\0' || line[0] == '#') continue;
        if (!header) {
            header = 1;
            if (strcmp(line, INDEX_HEADER))
                code = located(path, line_no, 1, "expected the header " INDEX_HEADER);
            continue;
        }
        if (c->n_rows == MAX_PASSAGES) {
            code = located(path, line_no, 1, "more than %d passages", MAX_PASSAGES);
            break;
        }
        index_row *rows = realloc(c->rows, (c->n_rows + 1) * sizeof *rows);
        if (rows == NULL) {
            code = EXIT_RUN_FAILED;
            break;
        }
        c->rows = rows;
        code = read_row(path, line_no, line, &c->rows[c->n_rows]);
        for (size_t i = 0; code == 0 && i < c->n_rows; i++)
            if (!strcmp(c->rows[i].id, c->rows[c->n_rows].id))
                code = located(path, line_no, 1, "id %s is given twice", c->rows[i].id);
        if (code == 0) c->n_rows++;
    }
    fclose(f);
    if (code == 0 && !header) code = located(path, 1, 1, "expected the header " INDEX_HEADER);
    return code;
}

/* ---- a passage ----------------------------------------------------------------------------- */

typedef struct {
    double x_m[MAX_AXLES], load_N[MAX_AXLES];
    size_t n;
} axle_table;

static ttbi_status read_axles(const char *path, axle_table *a, ttbi_error *err)
{
    FILE *f = fopen(path, "r");
    if (f == NULL) {
        snprintf(err->message, sizeof err->message, "%.500s: cannot open the axles file: %s", path,
                 strerror(errno));
        return TTBI_ERR_IO;
    }
    csv_table t;
    ttbi_status st = csv_table_open(&t, f, path, err);
    if (st == TTBI_OK && (t.n_columns != 2 || strcmp(t.names[0], "x_m") ||
                          strcmp(t.names[1], "load_N"))) {
        snprintf(err->message, sizeof err->message, "%.500s:%ld:1: expected the header x_m,load_N",
                 path, t.line);
        st = TTBI_ERR_INPUT;
    }
    int got = 1;
    a->n = 0;
    while (st == TTBI_OK && (st = csv_table_next_row(&t, &got, err)) == TTBI_OK && got) {
        if (a->n == MAX_AXLES) {
            snprintf(err->message, sizeof err->message, "%.500s:%ld:1: more than %d axles", path,
                     t.line, MAX_AXLES);
            st = TTBI_ERR_INPUT;
            break;
        }
        a->x_m[a->n] = t.row[0];
        a->load_N[a->n++] = t.row[1];
    }
    if (st == TTBI_OK && a->n == 0) {
        snprintf(err->message, sizeof err->message, "%.500s: no axles", path);
        st = TTBI_ERR_INPUT;
    }
    csv_table_close(&t);
    fclose(f);
    return st;
}

/* A passage's speed profile: v against t (by_position 0) or against x, n rows. */
typedef struct {
    double *u, *v_m_s;
    size_t n, capacity;
    int by_position;
} speed_table;

static ttbi_status read_speed_rows(const char *path, csv_table *t, speed_table *s,
                                   ttbi_error *err)
{
    int got = 1;
    ttbi_status st;
    s->by_position = t->n_columns == 2 && !strcmp(t->names[0], "x_m");
    if (t->n_columns != 2 || (strcmp(t->names[0], "t_s") && !s->by_position) ||
        strcmp(t->names[1], "v_m_s")) {
        snprintf(err->message, sizeof err->message, "%.500s:%ld:1: expected the header t_s,v_m_s "
                 "or x_m,v_m_s", path, t->line);
        return TTBI_ERR_INPUT;
    }
    while ((st = csv_table_next_row(t, &got, err)) == TTBI_OK && got) {
        if (s->n == s->capacity) {
            size_t capacity = 2 * s->capacity + 16;
            double *u = realloc(s->u, capacity * sizeof *u);
            if (u != NULL) s->u = u;
            double *v = u != NULL ? realloc(s->v_m_s, capacity * sizeof *v) : NULL;
            if (v == NULL) {
                snprintf(err->message, sizeof err->message, "out of memory: the speed profile");
                return TTBI_ERR_NOMEM;
            }
            s->v_m_s = v;
            s->capacity = capacity;
        }
        s->u[s->n] = t->row[0];
        s->v_m_s[s->n++] = t->row[1];
    }
    if (st == TTBI_OK && s->n == 0) {
        snprintf(err->message, sizeof err->message, "%.500s: no speeds", path);
        st = TTBI_ERR_INPUT;
    }
    return st;
}

/* The passage's speed: row r's number, or the profile of its speed file (relative to the
 * campaign file), read into s and given to p, its first speed into r->speed_km_h.  The library
 * checks the profile as a case's train.speed_profile. */
static ttbi_status passage_speed(const campaign_file *c, index_row *r, speed_table *s,
                                 ttbi_passage *p, ttbi_error *err)
{
    char path[1600];
    p->speed_m_s = r->speed_km_h / 3.6;
    if (r->speed_file[0] == '\0') return TTBI_OK;
    relative(c, r->speed_file, path, sizeof path);
    FILE *f = fopen(path, "r");
    if (f == NULL) {
        snprintf(err->message, sizeof err->message, "%.500s: cannot open the speed-profile "
                 "file: %s", path, strerror(errno));
        return TTBI_ERR_IO;
    }
    csv_table t;
    ttbi_status st = csv_table_open(&t, f, path, err);
    if (st == TTBI_OK) st = read_speed_rows(path, &t, s, err);
    csv_table_close(&t);
    fclose(f);
    if (st != TTBI_OK) return st;
    r->speed_km_h = 3.6 * s->v_m_s[0];
    p->speed_m_s = 0.0;
    p->n_speed_points = s->n;
    p->speed_t_s = s->by_position ? NULL : s->u;
    p->speed_x_m = s->by_position ? s->u : NULL;
    p->speed_v_m_s = s->v_m_s;
    return TTBI_OK;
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
    fputs(",measured_peak_0,predicted_peak_0,fitted_peak_0,alarm,first_alarm,damage\n", f);
}

static void write_row(FILE *f, const campaign_file *c, const index_row *r,
                      const ttbi_passage_result *p, const char *status)
{
    fprintf(f, "%s,", r->id);
    print_number(f, r->time);
    fputc(',', f);
    print_number(f, r->temperature_C);
    fputc(',', f);
    print_number(f, r->speed_km_h);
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
    double peaks[] = {p ? p->measured_peak[0] : NAN, p ? p->predicted_peak[0] : NAN,
                      p ? p->fitted_peak[0] : NAN};
    for (int i = 0; i < 3; i++) fputc(',', f), print_number(f, peaks[i]);
    fprintf(f, ",%d,%zu,", p ? p->alarm : 0, p ? p->first_alarm : (size_t)0);
    print_number(f, p ? p->damage : NAN);
    fputc('\n', f);
}

/* One passage: its files read, its fit; *failed set when it could not be processed. */
static void process(const campaign_file *c, ttbi_campaign *campaign, const index_row *r,
                    FILE *out, int *failed)
{
    char path[1600];
    ttbi_error err = {0};
    axle_table *axles = calloc(1, sizeof *axles);
    ttbi_record *record = NULL;
    index_row row = *r; /* with a speed profile's first speed */
    speed_table speeds = {0};
    ttbi_status st = axles == NULL ? TTBI_ERR_NOMEM : TTBI_OK;
    if (axles == NULL) snprintf(err.message, sizeof err.message, "out of memory: the axles");
    if (st == TTBI_OK && r->axles_file[0] != '\0') {
        relative(c, r->axles_file, path, sizeof path);
        st = read_axles(path, axles, &err);
    }
    if (st == TTBI_OK) {
        relative(c, r->record_file, path, sizeof path);
        st = ttbi_record_load(path, &record, &err);
    }
    ttbi_passage_result res = {.size = sizeof res};
    if (st == TTBI_OK) {
        ttbi_passage p = {.size = sizeof p, .id = r->id, .time = r->time,
                          .temperature_C = r->temperature_C, .n_axles = axles->n,
                          .axle_x_m = axles->x_m, .axle_load_N = axles->load_N,
                          .record = record};
        st = passage_speed(c, &row, &speeds, &p, &err);
        if (st == TTBI_OK) st = ttbi_campaign_add_passage(campaign, &p, &res, &err);
    }
    ttbi_record_free(record);
    free(axles);
    free(speeds.u);
    free(speeds.v_m_s);
    if (st != TTBI_OK) {
        char msg[1700];
        ttbi_error_format(&err, msg, sizeof msg);
        fprintf(stderr, "ttbi: passage %s failed: %s\n", r->id, msg);
        write_row(out, c, &row, NULL, "failed");
        *failed = 1;
        return;
    }
    write_row(out, c, &row, &res, "ok");
    fprintf(stderr, "passage %s: %s = %.6g, %ld runs%s\n", r->id, c->key_names[0],
            res.fitted[0].value, res.runs, res.alarm ? ", ALARM" : "");
}

/* ---- the outputs --------------------------------------------------------------------------- */

static int write_trend(const campaign_file *c, ttbi_campaign *campaign, const char *dir)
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
    if (first > 0 && first <= c->n_rows)
        fprintf(f.file, "first_alarm_id: \"%s\"\n", c->rows[first - 1].id);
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

/* Whether passage id has its row in DIR/passages.csv already (a resumed campaign). */
static int already_done(const char *csv, const char *id)
{
    FILE *f = fopen(csv, "r");
    char line[8192];
    int found = 0;
    size_t len = strlen(id);
    if (f == NULL) return 0;
    while (!found && fgets(line, sizeof line, f)) found = !strncmp(line, id, len) && line[len] == ',';
    fclose(f);
    return found;
}

/* The campaign's spec (base: room for the case's path). */
static ttbi_campaign_spec spec_of(const campaign_file *c, char *base, size_t size)
{
    relative(c, c->case_path, base, size);
    const int law = !strcmp(c->law, "none") ? TTBI_TEMPERATURE_LAW_NONE
                  : !strcmp(c->law, "linear") ? TTBI_TEMPERATURE_LAW_LINEAR
                  : !strcmp(c->law, "bilinear") ? TTBI_TEMPERATURE_LAW_BILINEAR
                                                : TTBI_TEMPERATURE_LAW_CHOOSE;
    return (ttbi_campaign_spec){.size = sizeof(ttbi_campaign_spec), .case_path = base,
                                .keys = c->keys, .n_keys = c->n_keys,
                                .n_reference = (size_t)c->n_reference, .temperature_law = law,
                                .cold_start = c->cold_start, .jobs = c->jobs};
}

/* The campaign made once before the output directory is touched: its errors (keys, bounds, a
 * reference period too short for the law) are bad input found up front. */
static int check_spec(const campaign_file *c)
{
    char base[1600];
    ttbi_campaign_spec spec = spec_of(c, base, sizeof base);
    ttbi_campaign *campaign = NULL;
    ttbi_error err = {0};
    if (ttbi_campaign_create(&spec, &campaign, &err) == TTBI_OK) {
        ttbi_campaign_free(campaign);
        return EXIT_OK;
    }
    char msg[1700];
    ttbi_error_format(&err, msg, sizeof msg);
    fprintf(stderr, "%s: %s\n", c->path, msg);
    return EXIT_BAD_INPUT;
}

static int run_campaign(const campaign_file *c, const char *dir)
{
    char base[1600], state[1200], csv[1200];
    ttbi_campaign_spec spec = spec_of(c, base, sizeof base);
    snprintf(state, sizeof state, "%s/campaign.state", dir);
    snprintf(csv, sizeof csv, "%s/passages.csv", dir);
    ttbi_campaign *campaign = NULL;
    ttbi_error err = {0};
    struct stat st;
    int resumed = stat(state, &st) == 0 && stat(csv, &st) == 0;
    ttbi_status s = resumed ? ttbi_campaign_restore(state, &spec, &campaign, &err)
                            : ttbi_campaign_create(&spec, &campaign, &err);
    if (s != TTBI_OK) {
        char msg[1700];
        ttbi_error_format(&err, msg, sizeof msg);
        fprintf(stderr, "%s: %s\n", c->path, msg);
        return EXIT_BAD_INPUT;
    }
    FILE *out = fopen(csv, resumed ? "a" : "w");
    if (out == NULL) {
        fprintf(stderr, "ttbi: cannot write %s: %s\n", csv, strerror(errno));
        ttbi_campaign_free(campaign);
        return EXIT_RUN_FAILED;
    }
    if (!resumed) write_header(out, c);
    int failed = 0, code = EXIT_OK;
    for (size_t i = 0; i < c->n_rows && code == EXIT_OK; i++) {
        if (resumed && already_done(csv, c->rows[i].id)) continue;
        process(c, campaign, &c->rows[i], out, &failed);
        fflush(out);
        if (ttbi_campaign_save(campaign, state, &err) != TTBI_OK) {
            fprintf(stderr, "ttbi: %s\n", err.message);
            code = EXIT_RUN_FAILED;
        }
    }
    if (fclose(out) != 0) code = EXIT_RUN_FAILED;
    if (code == EXIT_OK) code = write_trend(c, campaign, dir);
    ttbi_campaign_free(campaign);
    return code == EXIT_OK && failed ? EXIT_RUN_FAILED : code;
}

/* ---- the figures -------------------------------------------------------------------------- */

int cli_plot_passages(const char *dir)
{
    char path[1200], header[8192], line[256], vars[400];
    long n_ref = 0;
    snprintf(path, sizeof path, "%s/trend.yaml", dir);
    FILE *f = fopen(path, "r");
    while (f != NULL && fgets(line, sizeof line, f))
        if (sscanf(line, "reference_passages: %ld", &n_ref) == 1) break;
    if (f != NULL) fclose(f);
    snprintf(path, sizeof path, "%s/passages.csv", dir);
    f = fopen(path, "r");
    char *fields[16];
    size_t columns[16];
    int ok = f != NULL && fgets(header, sizeof header, f) != NULL;
    if (f != NULL) fclose(f);
    header[strcspn(header, "\r\n")] = '\0';
    /* the first key's column follows the ten of every campaign (write_header) */
    if (!ok || split(header, fields, columns, 16) < 11 || strchr(fields[10], '\'') != NULL) {
        fprintf(stderr, "ttbi: %s is not a passages.csv of ttbi passages\n", path);
        return EXIT_BAD_INPUT;
    }
    snprintf(vars, sizeof vars, "key='%.300s'; nref=%ld", fields[10], n_ref);
    int rc = cli_gnuplot(dir, "passages", vars);
    if (rc < 0) fprintf(stderr, "ttbi: gnuplot not found (install gnuplot-nox or set TTBI_GNUPLOT)\n");
    else if (rc > 0) fprintf(stderr, "ttbi: gnuplot failed on passages.gp\n");
    else printf("wrote %s/fig_passages.png\n", dir);
    return rc == 0 ? EXIT_OK : EXIT_RUN_FAILED;
}

int cli_passages(int argc, char **argv)
{
    const char *path = NULL, *dir = NULL;
    long jobs = 1;
    for (int i = 0; i < argc; i++) {
        char *end = NULL;
        if (!strcmp(argv[i], "-o") && i + 1 < argc) dir = argv[++i];
        else if (!strcmp(argv[i], "-j") && i + 1 < argc) {
            jobs = strtol(argv[++i], &end, 10);
            if (*end != '\0' || jobs < 1 || jobs > 4096)
                return fprintf(stderr, "ttbi passages: -j %s: expected a whole number of runs "
                               "at once, 1 to 4096\n", argv[i]), EXIT_BAD_INPUT;
        } else if (path == NULL && argv[i][0] != '-') path = argv[i];
        else return fprintf(stderr, "ttbi passages: unexpected argument %s; expected "
                            "CAMPAIGN.yaml -o DIR [-j N]\n", argv[i]), EXIT_BAD_INPUT;
    }
    if (path == NULL || dir == NULL)
        return fprintf(stderr, "usage: ttbi passages CAMPAIGN.yaml -o DIR [-j N]\n"),
               EXIT_BAD_INPUT;
    campaign_file c = {.jobs = (int)jobs};
    int code = read_campaign(path, &c);
    if (code == EXIT_OK) code = read_index(&c);
    if (code == EXIT_OK) code = check_spec(&c);
    dir_lock lock;
    if (code == EXIT_OK) code = cli_lock_output_dir(dir, &lock);
    if (code == EXIT_OK) {
        code = run_campaign(&c, dir);
        dir_lock_release(&lock);
    }
    free(c.rows);
    return code;
}
