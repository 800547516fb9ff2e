/*
 * csv_table.c — the one reader of CSV tables of numbers (format and errors in csv_table.h).
 */
#include "base/csv_table.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/error.h"

static int is_blank(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

/* Split line (modified in place) at commas into trimmed fields; stores at most max of them (the
 * text and the 1-based column of its first character) and returns how many there are. */
static size_t split(char *line, char **text, long *column, size_t max)
{
    size_t count = 0;
    char *p = line;
    for (;;) {
        while (*p == ' ' || *p == '\t') p++;
        char *start = p;
        while (*p != ',' && *p != '\0') p++;
        char *end = p;
        while (end > start && is_blank(end[-1])) end--;
        int last = (*p == '\0');
        *end = '\0';
        if (count < max) {
            text[count] = start;
            column[count] = (long)(start - line) + 1;
        }
        count++;
        if (last) return count;
        p++;
    }
}

/* The next line that is neither blank nor a comment into *content (past a byte-order mark on
 * line 1): 1, or 0 at the end of the file or a read error (t->read_errno then says which). */
static int next_line(csv_table *t, char **content)
{
    for (;;) {
        errno = 0;
        if (getline(&t->buffer, &t->buffer_size, t->file) == -1) {
            t->read_errno = errno;
            return 0;
        }
        t->lines_read++;
        char *text = t->buffer;
        if (t->lines_read == 1 && strncmp(text, "\xEF\xBB\xBF", 3) == 0) text += 3;
        const char *first = text;
        while (is_blank(*first)) first++;
        if (*first == '\0' || *first == '#') continue;
        t->line = t->lines_read;
        *content = text;
        return 1;
    }
}

/* After the last line: a read error is a failure (getline's ENOMEM leaves no end-of-file). */
static ttbi_status end_of_file(const csv_table *t, ttbi_error *err)
{
    if (feof(t->file)) return TTBI_OK;
    int nomem = t->read_errno == ENOMEM;
    error_set(err, t->path, t->lines_read + 1, 0, "cannot read the file: %s",
              nomem ? "out of memory" : "read error");
    return nomem ? TTBI_ERR_NOMEM : TTBI_ERR_INPUT;
}

/* The arrays for n names (and one field more, to report a row that has too many). */
static ttbi_status columns_allocate(csv_table *t, size_t n, ttbi_error *err)
{
    t->names = malloc(n * sizeof *t->names);
    t->name_column = malloc(n * sizeof *t->name_column);
    t->row = malloc(n * sizeof *t->row);
    t->row_column = malloc((n + 1) * sizeof *t->row_column);
    t->fields = malloc((n + 1) * sizeof *t->fields);
    if (t->names == NULL || t->name_column == NULL || t->row == NULL || t->row_column == NULL ||
        t->fields == NULL)
        return error_nomem(err, "the columns of a CSV table");
    return TTBI_OK;
}

/* The header's names, and "name,name,…" for messages. */
static ttbi_status header_read(csv_table *t, const char *line, ttbi_error *err)
{
    size_t n = 1;
    for (const char *p = line; *p != '\0'; p++) n += *p == ',';
    t->header = strdup(line);
    t->header_text = malloc(strlen(line) + 1);
    if (t->header == NULL || t->header_text == NULL) return error_nomem(err, "a CSV header");
    TRY(columns_allocate(t, n, err));
    t->n_columns = split(t->header, t->names, t->name_column, n);
    char *text = t->header_text;
    for (size_t i = 0; i < n; i++) {
        if (i > 0) *text++ = ',';
        size_t len = strlen(t->names[i]);
        memcpy(text, t->names[i], len);
        text += len;
    }
    *text = '\0';
    return TTBI_OK;
}

ttbi_status csv_table_open(csv_table *t, FILE *file, const char *path, ttbi_error *err)
{
    memset(t, 0, sizeof *t);
    t->file = file;
    t->path = path;
    TRY(c_numeric_open(&t->c_numeric, err));
    char *line;
    if (!next_line(t, &line)) return end_of_file(t, err);
    return header_read(t, line, err);
}

/* Field i of the current row as a number (in the C locale, switched by the caller). */
static ttbi_status field_number(csv_table *t, size_t i, ttbi_error *err)
{
    const char *text = t->fields[i];
    char *end;
    t->row[i] = strtod(text, &end);
    if (end == text || *end != '\0') {
        error_set(err, t->path, t->line, t->row_column[i], "expected a number for %s, got \"%s\"",
                  t->names[i], text);
        return TTBI_ERR_INPUT;
    }
    if (!isfinite(t->row[i])) {
        error_set(err, t->path, t->line, t->row_column[i], "%s = %s is not a finite number",
                  t->names[i], text);
        return TTBI_ERR_INPUT;
    }
    return TTBI_OK;
}

ttbi_status csv_table_next_row(csv_table *t, int *got_row, ttbi_error *err)
{
    *got_row = 0;
    char *line;
    if (!next_line(t, &line)) return end_of_file(t, err);
    size_t n = t->n_columns, count = split(line, t->fields, t->row_column, n + 1);
    if (count != n) {
        error_set(err, t->path, t->line, count > n ? t->row_column[n] : 1,
                  "expected %zu fields \"%s\" as in the header, got %zu", n, t->header_text,
                  count);
        return TTBI_ERR_INPUT;
    }
    locale_t previous = c_numeric_enter(&t->c_numeric);
    ttbi_status status = TTBI_OK;
    for (size_t i = 0; i < n && status == TTBI_OK; i++) status = field_number(t, i, err);
    c_numeric_leave(previous);
    TRY(status);
    *got_row = 1;
    return TTBI_OK;
}

void csv_table_close(csv_table *t)
{
    free(t->buffer);
    free(t->header);
    free(t->header_text);
    free(t->names);
    free(t->name_column);
    free(t->row);
    free(t->row_column);
    free(t->fields);
    c_numeric_close(&t->c_numeric);
    memset(t, 0, sizeof *t);
}
