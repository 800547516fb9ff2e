/*
 * csv_table.h — the one reader of CSV tables of numbers (internal; the command line may use it):
 * the measured irregularity profile and the measured record go through it.
 *
 * Format: a header line of names, then one row of numbers per line with as many fields as the
 * header has names.  Fields are separated by commas (no quoting) and trimmed of spaces and tabs;
 * blank lines, lines whose first non-blank character is '#', CRLF line ends and a UTF-8
 * byte-order mark are accepted.  Numbers have strtod's syntax in the C locale whatever the
 * process's or the thread's locale is (the thread's is switched only while a row is parsed, and
 * restored); a number must be finite.
 *
 * Errors are TTBI_ERR_INPUT with FILE:LINE:COLUMN (1-based; the column of the offending field)
 * and what was expected, TTBI_ERR_NOMEM for allocation.  A table is used by one thread at a
 * time; tables in different threads do not interfere (no global state).
 */
#ifndef TTBI_CSV_TABLE_H
#define TTBI_CSV_TABLE_H

#include <stdio.h>

#include "base/c_numeric.h"
#include "ttbi.h"

typedef struct {
    /* Read by the caller. */
    size_t n_columns;   /* names in the header; 0 when the file has no header (no content) */
    char **names;       /* n_columns names, trimmed */
    long *name_column;  /* the 1-based column of each name */
    double *row;        /* the n_columns numbers of the current row */
    long *row_column;   /* the 1-based column of each */
    long line;          /* the 1-based line of the header or the current row (the last read) */
    /* Private. */
    FILE *file;
    const char *path;
    char *buffer, *header, *header_text;
    size_t buffer_size;
    long lines_read;
    int read_errno;
    char **fields;
    c_numeric c_numeric;
} csv_table;

/* Read the header of file (opened by the caller, who also closes it; path names it in errors):
 * the first line that is neither blank nor a comment.  An empty file is no error: n_columns is 0
 * and the caller says what it expected.  Call csv_table_close whatever the status. */
ttbi_status csv_table_open(csv_table *t, FILE *file, const char *path, ttbi_error *err);
/* The next row into t->row, t->row_column and t->line; *got_row is 0 at the end of the file
 * (t->line is then the last line with content).  A row with another number of fields than the
 * header, or a field that is not a finite number, is an error at its line and column. */
ttbi_status csv_table_next_row(csv_table *t, int *got_row, ttbi_error *err);
/* Free what the table holds (not the file). */
void csv_table_close(csv_table *t);

#endif
