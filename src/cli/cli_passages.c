/*
 * cli_passages.c — `ttbi passages CAMPAIGN.yaml -o DIR [-j N] [--mpi]` (README "Monitoring: the
 * passage runner"): the campaign file (base case, keys with bounds, reference period, index
 * CSV) read and checked before any run (exit 2, FILE:LINE:COLUMN); then every passage of the
 * index through ttbi_campaign, each fit warm-started (from the one before, after the reference
 * period from the temperature law's prediction): in turn, on -j threads (cli_passages_run.c) or
 * on MPI ranks (cli_passages_mpi.c); the outputs and their resumption in cli_passages_output.c.
 * A passage whose axle or record file is missing or malformed, or whose fit fails, is reported
 * on its row and stderr, the others go on, and the exit is 1.  And `ttbi plot` of a campaign's
 * DIR: fig_passages.png.
 */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

#include "cli/cli_passages.h"
#include "cli/cli_passages_consist.h"

enum { MAX_PASSAGES = 100000 };

#define INDEX_HEADER "id,time,temperature_C,axles_file,speed_km_h,record_file"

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
    if (passages_index_consist(path, line_no, col[3], r)) return EXIT_BAD_INPUT;
    if (index_number(path, line_no, col[1], "time", f[1], 0, &r->time) ||
        index_number(path, line_no, col[2], "temperature_C", f[2], 0, &r->temperature_C))
        return EXIT_BAD_INPUT;
    return index_speed(path, line_no, col[4], f[4], r);
}

/* The rows of the index at path into c->rows (*capacity of them allocated). */
static int read_rows(campaign_file *c, const char *path, size_t *capacity)
{
    char line[4 * PASSAGES_FIELD_MAX];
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
        if (c->n_rows == *capacity) {
            size_t more = 2 * *capacity + 64;
            index_row *rows = realloc(c->rows, more * sizeof *rows);
            if (rows == NULL) {
                fprintf(stderr, "ttbi: out of memory for the index's %zu passages\n", more);
                code = EXIT_RUN_FAILED;
                break;
            }
            c->rows = rows;
            *capacity = more;
        }
        code = read_row(path, line_no, line, &c->rows[c->n_rows]);
        c->rows[c->n_rows].line = line_no;
        if (code == 0) c->n_rows++;
    }
    fclose(f);
    if (code == 0 && !header) code = located(path, 1, 1, "expected the header " INDEX_HEADER);
    return code;
}

/* Rows in the order of their ids, then of their lines. */
static int by_id(const void *a, const void *b)
{
    const index_row *x = *(const index_row *const *)a, *y = *(const index_row *const *)b;
    int order = strcmp(x->id, y->id);
    return order ? order : (x->line > y->line) - (x->line < y->line);
}

/* Every id once: the second row of an id given twice is bad input at its line. */
static int check_unique_ids(const campaign_file *c, const char *path)
{
    if (c->n_rows < 2) return EXIT_OK;
    const index_row **sorted = malloc(c->n_rows * sizeof *sorted);
    if (sorted == NULL) {
        fprintf(stderr, "ttbi: out of memory for the index's %zu ids\n", c->n_rows);
        return EXIT_RUN_FAILED;
    }
    for (size_t i = 0; i < c->n_rows; i++) sorted[i] = &c->rows[i];
    qsort(sorted, c->n_rows, sizeof *sorted, by_id);
    const index_row *twice = NULL; /* the earliest line that repeats an id */
    for (size_t i = 1; i < c->n_rows; i++)
        if (!strcmp(sorted[i]->id, sorted[i - 1]->id) && (!twice || sorted[i]->line < twice->line))
            twice = sorted[i];
    int code = twice ? located(path, twice->line, 1, "id %s is given twice", twice->id) : EXIT_OK;
    free(sorted);
    return code;
}

static int read_index(campaign_file *c)
{
    char path[1600];
    size_t capacity = 0;
    passages_relative(c, c->index_path, path, sizeof path);
    int code = read_rows(c, path, &capacity);
    return code == EXIT_OK ? check_unique_ids(c, path) : code;
}

/* The campaign made once before the output directory is touched: its errors (keys, bounds, a
 * reference period too short for the law) are bad input found up front. */
static int check_spec(const campaign_file *c)
{
    char base[1600];
    ttbi_campaign_spec spec = passages_spec(c, base, sizeof base);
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

/* The campaign into DIR (locked), passage after passage or -j fits at once. */
static int run_campaign(const campaign_file *c, const char *dir)
{
    passages_output o;
    size_t *todo = NULL, n_todo = 0;
    int code = passages_open(c, dir, &o, &todo, &n_todo);
    if (code == EXIT_OK) code = passages_run_local(c, &o, todo, n_todo);
    free(todo);
    return passages_close(c, dir, &o, code);
}

/* ---- the figures -------------------------------------------------------------------------- */

int cli_plot_passages(const char *dir)
{
    char path[1200], header[8192], vars[400];
    snprintf(path, sizeof path, "%s/passages.csv", dir);
    FILE *f = fopen(path, "r");
    char *fields[16];
    size_t columns[16];
    int ok = f != NULL && fgets(header, sizeof header, f) != NULL;
    if (f != NULL) fclose(f);
    header[strcspn(header, "\r\n")] = '\0';
    /* the first key's column follows the ten of every campaign (write_header) */
    if (!ok || split(header, fields, columns, 16) < 13 || strchr(fields[10], '\'') != NULL) {
        fprintf(stderr, "ttbi: %s is not a passages.csv of ttbi passages\n", path);
        return EXIT_BAD_INPUT;
    }
    /* its KEY_law column, two after it (write_header), 1-based for gnuplot's valid() */
    snprintf(vars, sizeof vars, "key='%.300s'; lawcol=13", fields[10]);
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
    int mpi = 0;
    for (int i = 0; i < argc; i++) {
        char *end = NULL;
        if (!strcmp(argv[i], "-o") && i + 1 < argc) dir = argv[++i];
        else if (!strcmp(argv[i], "--mpi")) mpi = 1;
        else if (!strcmp(argv[i], "-j") && i + 1 < argc) {
            jobs = strtol(argv[++i], &end, 10);
            if (*end != '\0' || jobs < 1 || jobs > 4096)
                return fprintf(stderr, "ttbi passages: -j %s: expected a whole number of fits "
                               "or runs at once, 1 to 4096\n", argv[i]), EXIT_BAD_INPUT;
        } else if (path == NULL && argv[i][0] != '-') path = argv[i];
        else return fprintf(stderr, "ttbi passages: unexpected argument %s; expected "
                            "CAMPAIGN.yaml -o DIR [-j N] [--mpi]\n", argv[i]), EXIT_BAD_INPUT;
    }
    if (path == NULL || dir == NULL)
        return fprintf(stderr, "usage: ttbi passages CAMPAIGN.yaml -o DIR [-j N] [--mpi]\n"),
               EXIT_BAD_INPUT;
    campaign_file c = {.jobs = (int)jobs};
    int code = read_campaign(path, &c);
    if (code == EXIT_OK) code = read_index(&c);
    if (code == EXIT_OK) passages_read_columns(&c);
    if (code == EXIT_OK) code = check_spec(&c);
    if (code == EXIT_OK && mpi) code = passages_run_mpi(&c, dir);
    else if (code == EXIT_OK) {
        dir_lock lock;
        code = cli_lock_output_dir(dir, &lock);
        if (code == EXIT_OK) {
            code = run_campaign(&c, dir);
            dir_lock_release(&lock);
        }
    }
    free(c.rows);
    return code;
}
