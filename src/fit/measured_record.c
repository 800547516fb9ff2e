/*
 * measured_record.c — a measured record from CSV (ttbi.h, ttbi_record_load): a header naming
 * t_s and the columns (history.csv's names), then one row of numbers per sample, times
 * increasing.  Read by the one CSV reader (base/csv_table.h): comments and blank lines skipped,
 * numbers in the C locale whatever the host's.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/api_struct.h"
#include "base/csv_table.h"
#include "base/error.h"
#include "fit/fit.h"

enum { NAME_MAX_LEN = 80, FIELDS_MAX = TTBI_FIT_MAX_COLUMNS + 1 };

typedef struct {
    ttbi_record pub; /* first: a ttbi_record * of ttbi_record_load is one of these */
    char names[TTBI_FIT_MAX_COLUMNS][NAME_MAX_LEN];
    const char *name_list[TTBI_FIT_MAX_COLUMNS];
    char file[512];
    double *t_s, *values;
    size_t capacity;
    size_t time_field; /* the field of t_s */
} owned_record;

static ttbi_status read_header(const csv_table *in, owned_record *r, ttbi_error *err)
{
    size_t n = in->n_columns, n_time = 0;
    if (n == 0) {
        error_set(err, in->path, 0, 0, "the record is empty; expected a header t_s,COLUMN,...");
        return TTBI_ERR_INPUT;
    }
    if (n > FIELDS_MAX) {
        error_set(err, in->path, in->line, 1, "more than %d columns besides t_s",
                  TTBI_FIT_MAX_COLUMNS);
        return TTBI_ERR_INPUT;
    }
    for (size_t i = 0; i < n; i++) {
        const char *name = in->names[i];
        if (strcmp(name, "t_s") == 0) {
            r->time_field = i;
            n_time++;
            continue;
        }
        if (name[0] == '\0' || strlen(name) >= NAME_MAX_LEN) {
            error_set(err, in->path, in->line, in->name_column[i], "column %zu has %s name; "
                      "expected a history.csv column name (below %d characters)", i + 1,
                      name[0] ? "too long a" : "no", NAME_MAX_LEN);
            return TTBI_ERR_INPUT;
        }
        snprintf(r->names[r->pub.n_columns], NAME_MAX_LEN, "%s", name);
        r->name_list[r->pub.n_columns] = r->names[r->pub.n_columns];
        r->pub.n_columns++;
    }
    if (n_time != 1 || r->pub.n_columns == 0) {
        error_set(err, in->path, in->line, 1, "the header has %s; expected t_s once and at "
                  "least one column named as in history.csv (bridge_midspan_disp_m, ...)",
                  n_time == 0 ? "no t_s column" : n_time > 1 ? "t_s twice" : "no other column");
        return TTBI_ERR_INPUT;
    }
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

/* The current row of the table as sample j of the record. */
static ttbi_status read_row(const csv_table *in, owned_record *r, ttbi_error *err)
{
    size_t j = r->pub.n_samples, k = 0;
    if (j == r->capacity) TRY(grow(r, err));
    for (size_t i = 0; i < in->n_columns; i++) {
        if (i == r->time_field) r->t_s[j] = in->row[i];
        else r->values[j * r->pub.n_columns + k++] = in->row[i];
    }
    if (j > 0 && !(r->t_s[j] > r->t_s[j - 1])) {
        error_set(err, in->path, in->line, in->row_column[r->time_field], "t_s %g is not after "
                  "the previous row's %g; expected increasing times", r->t_s[j], r->t_s[j - 1]);
        return TTBI_ERR_INPUT;
    }
    r->pub.n_samples++;
    return TTBI_OK;
}

static ttbi_status read_record(csv_table *in, owned_record *r, ttbi_error *err)
{
    TRY(read_header(in, r, err));
    for (;;) {
        int got_row;
        TRY(csv_table_next_row(in, &got_row, err));
        if (!got_row) break;
        TRY(read_row(in, r, err));
    }
    if (r->pub.n_samples < 2) {
        error_set(err, in->path, in->line, 0, "the record has %zu rows; expected at least 2",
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
    FILE *f = fopen(path, "r");
    if (f == NULL) {
        error_set(err, path, 0, 0, "cannot open the record");
        return TTBI_ERR_IO;
    }
    csv_table in;
    ttbi_status status = csv_table_open(&in, f, path, err);
    if (status == TTBI_OK) status = read_record(&in, r, err);
    csv_table_close(&in);
    fclose(f);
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
