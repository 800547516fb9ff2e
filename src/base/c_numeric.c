/*
 * c_numeric.c — the C numeric locale of the calling thread (c_numeric.h).
 */
#include "base/c_numeric.h"

#include "base/error.h"

ttbi_status c_numeric_open(c_numeric *n, ttbi_error *err)
{
    n->c = newlocale(LC_NUMERIC_MASK, "C", (locale_t)0);
    if (n->c == (locale_t)0) return error_nomem(err, "the C locale for numbers");
    return TTBI_OK;
}

void c_numeric_close(c_numeric *n)
{
    if (n->c != (locale_t)0) freelocale(n->c);
    n->c = (locale_t)0;
}

locale_t c_numeric_enter(const c_numeric *n)
{
    return uselocale(n->c);
}

void c_numeric_leave(locale_t previous)
{
    uselocale(previous);
}

ttbi_status c_numeric_scope_enter(c_numeric_scope *s, ttbi_error *err)
{
    s->previous = (locale_t)0;
    TRY(c_numeric_open(&s->n, err));
    s->previous = c_numeric_enter(&s->n);
    return TTBI_OK;
}

void c_numeric_scope_leave(c_numeric_scope *s)
{
    if (s->previous != (locale_t)0) c_numeric_leave(s->previous);
    s->previous = (locale_t)0;
    c_numeric_close(&s->n);
}
