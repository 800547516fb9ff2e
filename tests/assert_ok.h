/*
 * assert_ok.h — a library call that must succeed, for cmocka tests: assert_ok(status, &err)
 * fails the test at the caller's line with the status's name and the error's FILE:LINE:COLUMN
 * and message.
 */
#ifndef TTBI_ASSERT_OK_H
#define TTBI_ASSERT_OK_H

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "ttbi.h"

#define assert_ok(status, err) assert_ok_at((status), (err), __FILE__, __LINE__)

static inline void assert_ok_at(ttbi_status st, const ttbi_error *err, const char *file,
                                int line)
{
    if (st == TTBI_OK) return;
    print_error("%s:%d: %s: %s:%ld:%ld: %s\n", file, line, ttbi_status_name(st), err->file,
                err->line, err->column, err->message);
    _fail(file, line);
}

#endif
