/*
 * irregularity_file.c — a measured vertical track-irregularity profile read from CSV
 * (src/MODEL.md, "Track irregularity"; paper §4.2).  r is positive downward, in metres.
 *
 * Format: a header line "x_m,r_m", then one row "x,r" per line, x strictly increasing with a
 * uniform spacing, at least 2 rows, every value a finite number; read by the one CSV reader
 * (base/csv_table.h: strtod syntax in the C locale, comments, blank lines, CRLF and a UTF-8
 * byte-order mark accepted).
 *
 * Uniform spacing: each step x_i − x_{i−1} must equal dx₁ = x_1 − x_0 within 1e-9·dx₁ plus the
 * rounding of the x values themselves (4 ε (|x_i| + |x_1|)); steps are compared rather than
 * positions so that the rounding of dx₁ does not accumulate over a long file.  The table's dx is
 * (x_last − x_0)/(n − 1).
 *
 * Errors are TTBI_ERR_INPUT (TTBI_ERR_NOMEM for allocation) with FILE:LINE:COLUMN, 1-based, the
 * column of the offending field.
 */
#include "model/irregularity.h"

#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/csv_table.h"
#include "base/error.h"

#define SPACING_RTOL 1e-9

typedef struct {
    const char *path;
    long line;            /* 1-based number of the current row's line */
    double *r_m;          /* values read so far */
    long n, capacity;
    double x0_m, x1_m, x_prev_m;
} profile_reader;

static ttbi_status header_check(const csv_table *t, ttbi_error *err)
{
    static const char *const names[2] = {"x_m", "r_m"};
    if (t->n_columns == 0) {
        error_set(err, t->path, 1, 1, "empty profile; expected the header \"x_m,r_m\"");
        return TTBI_ERR_INPUT;
    }
    for (size_t i = 0; i < t->n_columns && i < 3; i++) {
        if (i >= 2 || strcmp(t->names[i], names[i]) != 0) {
            error_set(err, t->path, t->line, t->name_column[i],
                      "expected the header \"x_m,r_m\", got \"%s\" as field %zu", t->names[i],
                      i + 1);
            return TTBI_ERR_INPUT;
        }
    }
    if (t->n_columns < 2) {
        error_set(err, t->path, t->line, 1, "expected the header \"x_m,r_m\"");
        return TTBI_ERR_INPUT;
    }
    return TTBI_OK;
}
/* Check that x continues the uniform grid (see the top of the file). */
static ttbi_status spacing_check(const profile_reader *rd, double x_m, long column,
                                 ttbi_error *err)
{
    if (rd->n == 0) return TTBI_OK;
    double step_m = x_m - rd->x_prev_m;
    if (!(step_m > 0.0)) {
        error_set(err, rd->path, rd->line, column,
                  "x not strictly increasing: x = %.17g m after %.17g m", x_m, rd->x_prev_m);
        return TTBI_ERR_INPUT;
    }
    if (rd->n == 1) return TTBI_OK;
    double dx_m = rd->x1_m - rd->x0_m;
    double tol_m = SPACING_RTOL * dx_m + 4.0 * DBL_EPSILON * (fabs(x_m) + fabs(rd->x1_m));
    if (fabs(step_m - dx_m) > tol_m) {
        error_set(err, rd->path, rd->line, column,
                  "x not uniformly spaced; expected dx = %.17g m (from the first two rows), "
                  "got x = %.17g m, a step of %.17g m", dx_m, x_m, step_m);
        return TTBI_ERR_INPUT;
    }
    return TTBI_OK;
}

static ttbi_status row_append(profile_reader *rd, double x_m, double r_m, ttbi_error *err)
{
    if (rd->n == rd->capacity) {
        long capacity = rd->capacity == 0 ? 1024 : 2 * rd->capacity;
        double *grown = realloc(rd->r_m, (size_t)capacity * sizeof *grown);
        if (grown == NULL) {
            error_set(err, rd->path, rd->line, 0, "out of memory reading the profile (%ld rows)",
                      rd->n);
            return TTBI_ERR_NOMEM;
        }
        rd->r_m = grown;
        rd->capacity = capacity;
    }
    if (rd->n == 0) rd->x0_m = x_m;
    if (rd->n == 1) rd->x1_m = x_m;
    rd->x_prev_m = x_m;
    rd->r_m[rd->n++] = r_m;
    return TTBI_OK;
}

/* Every row of the table after its header; then fewer than two rows are a failure. */
static ttbi_status rows_read(profile_reader *rd, csv_table *t, ttbi_error *err)
{
    for (;;) {
        int got_row;
        TRY(csv_table_next_row(t, &got_row, err));
        rd->line = t->line;
        if (!got_row) break;
        TRY(spacing_check(rd, t->row[0], t->row_column[0], err));
        TRY(row_append(rd, t->row[0], t->row[1], err));
    }
    if (rd->n < 2) {
        error_set(err, rd->path, t->line, 1,
                  "the profile has %ld data row%s; at least 2 are needed", rd->n,
                  rd->n == 1 ? "" : "s");
        return TTBI_ERR_INPUT;
    }
    return TTBI_OK;
}

static ttbi_status table_read(profile_reader *rd, FILE *fp, ttbi_error *err)
{
    csv_table t;
    ttbi_status status = csv_table_open(&t, fp, rd->path, err);
    if (status == TTBI_OK) status = header_check(&t, err);
    if (status == TTBI_OK) status = rows_read(rd, &t, err);
    csv_table_close(&t);
    return status;
}

ttbi_status irregularity_file_read(const case_irregularity *spec, irregularity_table *table,
                                   ttbi_error *err)
{
    memset(table, 0, sizeof *table);
    const char *path = spec->file;
    if (path[0] == '\0') {
        error_set(err, NULL, 0, 0, "irregularity kind file needs a profile file path");
        return TTBI_ERR_INPUT;
    }
    FILE *fp = fopen(path, "r");
    if (fp == NULL) {
        char reason[256];
        if (strerror_r(errno, reason, sizeof reason) != 0) snprintf(reason, sizeof reason, "?");
        error_set(err, path, 0, 0, "cannot open the irregularity profile: %s", reason);
        return TTBI_ERR_INPUT;
    }
    profile_reader rd = {.path = path};
    ttbi_status status = table_read(&rd, fp, err);
    fclose(fp);
    if (status != TTBI_OK) {
        free(rd.r_m);
        return status;
    }
    *table = (irregularity_table){.x0_m = rd.x0_m,
                                  .dx_m = (rd.x_prev_m - rd.x0_m) / (double)(rd.n - 1),
                                  .r_m = rd.r_m,
                                  .n = rd.n};
    return TTBI_OK;
}
