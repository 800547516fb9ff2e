/*
 * text_file.c — a whole file read into memory, a text written to a file, a case's text with
 * another train, and a named column of a CSV line, for the tests (text_file.h).
 */
#include "text_file.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "assert_close.h"

char *read_text_file(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (f == NULL) fail_msg("cannot open %s", path);
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *text = calloc((size_t)n + 1, 1);
    assert_non_null(text);
    assert_int_equal(fread(text, 1, (size_t)n, f), (size_t)n);
    fclose(f);
    return text;
}

void write_text_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (f == NULL) fail_msg("cannot create %s", path);
    fputs(text, f);
    assert_int_equal(fclose(f), 0);
}

void write_text_file_in(const char *dir, const char *name, const char *text)
{
    char path[4096];
    int n = snprintf(path, sizeof path, "%s/%s", dir, name);
    assert_true(n > 0 && (size_t)n < sizeof path);
    write_text_file(path, text);
}

double csv_column_value(const char *header, const char *line, const char *name)
{
    char h[4096], l[4096];
    snprintf(h, sizeof h, "%.4095s", header);
    snprintf(l, sizeof l, "%.4095s", line);
    char *hs, *ls, *hn = strtok_r(h, ",\n", &hs), *ln = strtok_r(l, ",\n", &ls);
    while (hn != NULL && ln != NULL && strcmp(hn, name) != 0) {
        hn = strtok_r(NULL, ",\n", &hs);
        ln = strtok_r(NULL, ",\n", &ls);
    }
    if (hn == NULL || ln == NULL) fail_msg("no column %s", name);
    return strtod(ln, NULL);
}

char *case_text_with_train(const char *path, const char *train)
{
    char *base = read_text_file(path);
    char *train_at = strstr(base, "\ntrain:\n"), *solver_at = strstr(base, "\nsolver:\n");
    if (train_at == NULL || solver_at == NULL || solver_at < train_at)
        fail_msg("%s: no train block before its solver block", path);
    size_t size = strlen(base) + strlen(train) + 2;
    char *text = malloc(size);
    assert_non_null(text);
    snprintf(text, size, "%.*s\n%s%s", (int)(train_at - base), base, train, solver_at);
    free(base);
    return text;
}
