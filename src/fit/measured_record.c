/*
 * measured_record.c — a measured record from CSV (ttbi.h, ttbi_record_load): a header naming
 * t_s and the columns (history.csv's names), then one row of numbers per sample, times
 * increasing.  Lines starting with '#' and blank lines are skipped; numbers are read in the C
 * locale whatever the host's.
 */
#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/api_struct.h"
#include "base/error.h"
#include "fit/fit.h"

enum { NAME_MAX_LEN = 80, LINE_MAX_LEN = 8192, FIELDS_MAX = TTBI_FIT_MAX_COLUMNS + 1 };

typedef struct {
    ttbi_record pub; /* first: a ttbi_record * of ttbi_record_load is one of these */
    char names[TTBI_FIT_MAX_COLUMNS][NAME_MAX_LEN];
    const char *name_list[TTBI_FIT_MAX_COLUMNS];
    char file[512];
    double *t_s, *values;
    size_t capacity;
    size_t time_field; /* the field of t_s */
    size_t n_fields;
} owned_record;

typedef struct {
    FILE *f;
    const char *path;
    long line;
    char text[LINE_MAX_LEN];
    locale_t c_numeric;
    ttbi_error *err;
} csv_reader;

/* The next line that is neither blank nor a comment; 0 at the end of the file. */
static int next_line(csv_reader *in)
{
    while (fgets(in->text, sizeof in->text, in->f) != NULL) {
        in->line++;
        in->text[strcspn(in->text, "\r\n")] = '\0';
        const char *p = in->text + strspn(in->text, " \t");
        if (*p != '\0' && *p != '#') return 1;
    }
    return 0;
}

/* Split the line at commas in place, fields trimmed; their count, or FIELDS_MAX + 1 beyond. */
static size_t split(char *line, char **fields, size_t *columns)
{
    size_t n = 0;
    for (char *p = line;; p++) {
        char *end = p + strcspn(p, ",");
        int last = *end == '\0';
        *end = '\0';
        while (*p == ' ' || *p == '\t') p++;
        for (char *q = end; q > p && (q[-1] == ' ' || q[-1] == '\t');) *--q = '\0';
        if (n == FIELDS_MAX) return FIELDS_MAX + 1;
        columns[n] = (size_t)(p - line) + 1;
        fields[n++] = p;
        if (last) return n;
        p = end;
    }
}

static ttbi_status read_header(csv_reader *in, owned_record *r)
{
    char *fields[FIELDS_MAX + 1];
    size_t columns[FIELDS_MAX + 1], n_time = 0;
    if (!next_line(in)) {
        error_set(in->err, in->path, 0, 0, "the record is empty; expected a header t_s,COLUMN,...");
        return TTBI_ERR_INPUT;
    }
    size_t n = split(in->text, fields, columns);
    if (n > FIELDS_MAX) {
        error_set(in->err, in->path, in->line, 1, "more than %d columns besides t_s",
                  TTBI_FIT_MAX_COLUMNS);
        return TTBI_ERR_INPUT;
    }
    for (size_t i = 0; i < n; i++) {
        if (strcmp(fields[i], "t_s") == 0) {
            r->time_field = i;
            n_time++;
            continue;
        }
        if (fields[i][0] == '\0' || strlen(fields[i]) >= NAME_MAX_LEN) {
            error_set(in->err, in->path, in->line, (long)columns[i], "column %zu has %s name; "
                      "expected a history.csv column name (below %d characters)", i + 1,
                      fields[i][0] ? "too long a" : "no", NAME_MAX_LEN);
            return TTBI_ERR_INPUT;
        }
        snprintf(r->names[r->pub.n_columns], NAME_MAX_LEN, "%s", fields[i]);
        r->name_list[r->pub.n_columns] = r->names[r->pub.n_columns];
        r->pub.n_columns++;
    }
    if (n_time != 1 || r->pub.n_columns == 0) {
        error_set(in->err, in->path, in->line, 1, "the header has %s; expected t_s once and at "
                  "least one column named as in history.csv (bridge_midspan_disp_m, ...)",
                  n_time == 0 ? "no t_s column" : n_time > 1 ? "t_s twice" : "no other column");
        return TTBI_ERR_INPUT;
    }
    r->n_fields = n;
    return TTBI_OK;
}

static ttbi_status grow(owned_record *r, ttbi_error *err)
{
    size_t capacity = r->capacity ? 2 * r->capacity : 1024;
    double *t = realloc(r->t_s, capacity * sizeof *t);
    if (t != NULL) r->t_s = t;
    double *v = t ? realloc(r->values, capacity * r->pub.n_columns * sizeof *v) : NULL;
    if (v == NULL) return error_nomem(err, "the samples of a record");
    r->values = v;
    r->capacity = capacity;
    return TTBI_OK;
}

static ttbi_status read_number(csv_reader *in, const char *field, size_t column, double *out)
{
    char *end;
    locale_t previous = uselocale(in->c_numeric);
    *out = strtod(field, &end);
    uselocale(previous);
    if (end == field || *end != '\0' || !isfinite(*out)) {
        error_set(in->err, in->path, in->line, (long)column, "'%s' is not a finite number", field);
        return TTBI_ERR_INPUT;
    }
    return TTBI_OK;
}

static ttbi_status read_row(csv_reader *in, owned_record *r)
{
    char *fields[FIELDS_MAX + 1];
    size_t columns[FIELDS_MAX + 1];
    size_t n = split(in->text, fields, columns), j = r->pub.n_samples, k = 0;
    if (n != r->n_fields) {
        error_set(in->err, in->path, in->line, 1, "%zu fields; expected %zu as in the header", n,
                  r->n_fields);
        return TTBI_ERR_INPUT;
    }
    if (j == r->capacity) TRY(grow(r, in->err));
    for (size_t i = 0; i < n; i++) {
        double *to = i == r->time_field ? &r->t_s[j] : &r->values[j * r->pub.n_columns + k++];
        TRY(read_number(in, fields[i], columns[i], to));
    }
    if (j > 0 && !(r->t_s[j] > r->t_s[j - 1])) {
        error_set(in->err, in->path, in->line, (long)columns[r->time_field], "t_s %g is not after "
                  "the previous row's %g; expected increasing times", r->t_s[j], r->t_s[j - 1]);
        return TTBI_ERR_INPUT;
    }
    r->pub.n_samples++;
    return TTBI_OK;
}

static ttbi_status read_record(csv_reader *in, owned_record *r)
{
    TRY(read_header(in, r));
    while (next_line(in)) TRY(read_row(in, r));
    if (r->pub.n_samples < 2) {
        error_set(in->err, in->path, in->line, 0, "the record has %zu rows; expected at least 2",
                  r->pub.n_samples);
        return TTBI_ERR_INPUT;
    }
    r->pub.columns = r->name_list;
    r->pub.t_s = r->t_s;
    r->pub.values = r->values;
    r->pub.name = r->file;
    return TTBI_OK;
}

static ttbi_status read_file(const char *path, owned_record *r, ttbi_error *err)
{
    csv_reader in = {.path = path, .err = err};
    in.f = fopen(path, "r");
    if (in.f == NULL) {
        error_set(err, path, 0, 0, "cannot open the record");
        return TTBI_ERR_IO;
    }
    in.c_numeric = newlocale(LC_NUMERIC_MASK, "C", (locale_t)0);
    ttbi_status status = in.c_numeric == (locale_t)0 ? error_nomem(err, "a locale for a record")
                                                     : read_record(&in, r);
    if (in.c_numeric != (locale_t)0) freelocale(in.c_numeric);
    fclose(in.f);
    return status;
}

ttbi_status ttbi_record_load(const char *path, ttbi_record **out, ttbi_error *err)
{
    error_clear(err);
    TRY(api_require(out, "ttbi_record_load", "out", err));
    *out = NULL;
    TRY(api_require(path, "ttbi_record_load", "path", err));
    owned_record *r = calloc(1, sizeof *r);
    if (r == NULL) return error_nomem(err, "a record");
    snprintf(r->file, sizeof r->file, "%s", path);
    ttbi_status status = read_file(path, r, err);
    if (status != TTBI_OK) {
        ttbi_record_free(&r->pub);
        return status;
    }
    *out = &r->pub;
    return TTBI_OK;
}

void ttbi_record_free(ttbi_record *rec)
{
    owned_record *r = (owned_record *)rec;
    if (r == NULL) return;
    free(r->t_s);
    free(r->values);
    free(r);
}
