/*
 * text_file.h — a whole file read into memory, a text written to a file, a case's text with
 * another train, and a named column of a CSV line, for the tests (cmocka assertion on failure).
 */
#ifndef TTBI_TEST_TEXT_FILE_H
#define TTBI_TEST_TEXT_FILE_H

/* The file's content, malloc'd and NUL-terminated; the caller frees it. */
char *read_text_file(const char *path);
/* The file at path made (or replaced) with the text. */
void write_text_file(const char *path, const char *text);
/* The same for the file dir/name. */
void write_text_file_in(const char *dir, const char *name, const char *text);

/* The text of the case file at path with its train block (from "train:" to the line before
 * "solver:") replaced by train (a block "train:\n  ..."), malloc'd; the caller frees it. */
char *case_text_with_train(const char *path, const char *train);
/* The number in column name of a CSV line whose header is header (no quoted fields). */
double csv_column_value(const char *header, const char *line, const char *name);

#endif
