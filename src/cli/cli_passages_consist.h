/*
 * cli_passages_consist.h — a passage's consist in the index of `ttbi passages` (README
 * "Monitoring: the passage runner"): the axles_file field holds a consist
 * `TYPE*COUNT[+TYPE*COUNT...]` (base/consist_text.h) when it contains '*', else an axles CSV.
 */
#ifndef TTBI_CLI_PASSAGES_CONSIST_H
#define TTBI_CLI_PASSAGES_CONSIST_H

#include "cli/cli_passages.h"

/* Row r's axles_file field (read at path:line:column) taken as a consist when it contains '*':
 * its syntax checked, moved to r->consist (axles_file then ""); else r->consist "".  0, or
 * EXIT_BAD_INPUT after a located message on stderr (the column of the character that is
 * wrong).  Whether the types exist is the library's check, per passage. */
int passages_index_consist(const char *path, size_t line, size_t column, index_row *r);

/* Row r's consist (or none) given to the passage p. */
void passages_consist_of(const index_row *r, ttbi_passage *p);

#endif
