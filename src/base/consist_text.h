/*
 * consist_text.h — a train's consist written as text (README "Monitoring: the passage runner";
 * ttbi_passage's consist, the index's axles_file field): `TYPE*COUNT[+TYPE*COUNT...]`, front
 * first, TYPE one or more of [A-Za-z0-9_-], COUNT a whole number >= 1 (at most 9 digits), no
 * spaces; e.g. `loco*2+c80*50`.  Only the syntax: whether TYPE names a vehicle type is the
 * case's business.  One reader for the library and the command line.
 */
#ifndef TTBI_CONSIST_TEXT_H
#define TTBI_CONSIST_TEXT_H

#include <stddef.h>

/* One item: type_len characters of the text from type, count vehicles of it. */
typedef struct {
    const char *type;
    size_t type_len;
    long count;
} consist_text_item;

/* The item of text that begins at *at (0 at the first call): 1 with *item and *at past it (and
 * its '+'), 0 at the end of the text (after its last item), -1 when the text is malformed there:
 * *at the 0-based offset of the character that is wrong and *expected what was expected there
 * (static storage).  An empty text is malformed at 0. */
int consist_text_next(const char *text, size_t *at, consist_text_item *item,
                      const char **expected);

#endif
