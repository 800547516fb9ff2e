/*
 * text_file.h — a whole file read into memory, a text written to a file, and a named column of
 * a CSV line, for the tests (cmocka assertion on failure).
 */
#ifndef TTBI_TEST_TEXT_FILE_H
#define TTBI_TEST_TEXT_FILE_H

/* The file's content, malloc'd and NUL-terminated; the caller frees it. */
char *read_text_file(const char *path);
/* The file at path made (or replaced) with the text. */
void write_text_file(const char *path, const char *text);
/* The same for the file dir/name. */
void write_text_file_in(const char *dir, const char *name, const char *text);

/* The number in column name of a CSV line whose header is header (no quoted fields). */
double csv_column_value(const char *header, const char *line, const char *name);

#endif
