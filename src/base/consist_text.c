/*
 * consist_text.c — the reader of a consist written as text, `TYPE*COUNT[+TYPE*COUNT...]`
 * (consist_text.h; README "Monitoring: the passage runner").
 */

#include "base/consist_text.h"

enum { COUNT_DIGITS_MAX = 9 };

static int is_type_char(char ch)
{
    return (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') ||
           ch == '_' || ch == '-';
}

static int malformed(size_t *at, size_t where, const char **expected, const char *what)
{
    *at = where;
    *expected = what;
    return -1;
}

int consist_text_next(const char *text, size_t *at, consist_text_item *item,
                      const char **expected)
{
    size_t i = *at;
    if (i > 0 && text[i] == '\0') return 0; /* after the last item */
    size_t type_start = i;
    while (is_type_char(text[i])) i++;
    if (i == type_start)
        return malformed(at, i, expected, "a vehicle type's name (letters, digits, _ or -) "
                         "of TYPE*COUNT");
    if (text[i] != '*')
        return malformed(at, i, expected, "'*' after the type of TYPE*COUNT");
    size_t count_start = ++i;
    long count = 0;
    while (text[i] >= '0' && text[i] <= '9' && i - count_start < COUNT_DIGITS_MAX)
        count = 10 * count + (text[i++] - '0');
    if (i == count_start || (text[i] >= '0' && text[i] <= '9') || count < 1)
        return malformed(at, count_start, expected, "a whole number of vehicles >= 1 (at most "
                         "9 digits) after the '*' of TYPE*COUNT");
    if (text[i] != '\0' && text[i] != '+')
        return malformed(at, i, expected, "'+' and the next TYPE*COUNT, or the end of the "
                         "consist");
    if (text[i] == '+' && text[i + 1] == '\0')
        return malformed(at, i + 1, expected, "TYPE*COUNT after the '+'");
    *item = (consist_text_item){.type = text + type_start, .type_len = count_start - 1 - type_start,
                                .count = count};
    *at = text[i] == '+' ? i + 1 : i;
    return 1;
}
