/*
 * cli_passages_consist.c — a passage's consist in the index of `ttbi passages`
 * (cli_passages_consist.h; README "Monitoring: the passage runner"): the syntax checked when
 * the index is read, before anything runs; the types by the library with the passage.
 */
#include <stdio.h>
#include <string.h>

#include "base/consist_text.h"
#include "cli/cli_passages_consist.h"

int passages_index_consist(const char *path, size_t line, size_t column, index_row *r)
{
    r->consist[0] = '\0';
    if (strchr(r->axles_file, '*') == NULL) return 0;
    consist_text_item item;
    const char *expected;
    size_t at = 0;
    int got;
    while ((got = consist_text_next(r->axles_file, &at, &item, &expected)) == 1) continue;
    if (got < 0) {
        fprintf(stderr, "%s:%zu:%zu: axles_file '%s' is taken as a consist (it has a '*'): "
                "expected %s (a consist is TYPE*COUNT[+TYPE*COUNT...], e.g. loco*2+c80*50)\n",
                path, line, column + at, r->axles_file, expected);
        return EXIT_BAD_INPUT;
    }
    memcpy(r->consist, r->axles_file, sizeof r->consist);
    r->axles_file[0] = '\0';
    return 0;
}

void passages_consist_of(const index_row *r, ttbi_passage *p)
{
    p->consist = r->consist[0] != '\0' ? r->consist : NULL;
}
