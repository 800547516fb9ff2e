/*
 * c_numeric.h — numbers read and written with a '.' decimal point whatever the host's locale
 * (internal; the command line uses it too).  A host may call setlocale(LC_ALL, "de_DE.UTF-8");
 * strtod and printf then read and write "0,5".  The library switches the calling thread alone
 * (uselocale) to the C numeric locale while it parses a number of a case, a profile or a record,
 * and while a function that writes files runs; the process's locale and other threads are never
 * touched, and the thread's own is restored on return.
 */
#ifndef TTBI_C_NUMERIC_H
#define TTBI_C_NUMERIC_H

#include <locale.h>

#include "ttbi.h"

/* The C numeric locale, made once by its owner (newlocale) and freed with c_numeric_close. */
typedef struct {
    locale_t c;
} c_numeric;

/* Make the locale; TTBI_ERR_NOMEM if the C library cannot. */
ttbi_status c_numeric_open(c_numeric *n, ttbi_error *err);
/* Free it (harmless on a zeroed or failed c_numeric). */
void c_numeric_close(c_numeric *n);
/* Switch the calling thread to it; returns the thread's locale, for c_numeric_leave. */
locale_t c_numeric_enter(const c_numeric *n);
void c_numeric_leave(locale_t previous);

/* A scope of one call that writes files: opens the locale and enters it; leave restores the
 * thread's and frees it.  Scopes nest (each restores what it found). */
typedef struct {
    c_numeric n;
    locale_t previous;
} c_numeric_scope;

ttbi_status c_numeric_scope_enter(c_numeric_scope *s, ttbi_error *err);
void c_numeric_scope_leave(c_numeric_scope *s);

#endif
