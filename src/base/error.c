/*
 * error.c — error messages with a location, status names (from ttbi.h's one list) and the
 * library's version.
 */
#include "base/error.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

void error_clear(ttbi_error *err)
{
    if (err == NULL) return;
    err->message[0] = '\0';
    err->file[0] = '\0';
    err->line = 0;
    err->column = 0;
}

void error_set(ttbi_error *err, const char *file, long line, long column, const char *fmt, ...)
{
    if (err == NULL) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err->message, sizeof err->message, fmt, ap);
    va_end(ap);
    snprintf(err->file, sizeof err->file, "%s", file ? file : "");
    err->line = line;
    err->column = column;
}

ttbi_status error_nomem(ttbi_error *err, const char *what)
{
    error_set(err, NULL, 0, 0, "out of memory: %s", what);
    return TTBI_ERR_NOMEM;
}

void ttbi_error_format(const ttbi_error *err, char *buf, size_t size)
{
    if (buf == NULL || size == 0) return;
    if (err == NULL) {
        buf[0] = '\0';
        return;
    }
    if (err->line == 0 && strncmp(err->message, err->file, strlen(err->file)) == 0)
        snprintf(buf, size, "%s", err->message); /* "--set k=v: ..." names its source already */
    else if (err->file[0] != '\0' && err->line > 0)
        snprintf(buf, size, "%s:%ld:%ld: %s", err->file, err->line, err->column, err->message);
    else if (err->file[0] != '\0')
        snprintf(buf, size, "%s: %s", err->file, err->message);
    else
        snprintf(buf, size, "%s", err->message);
}

const char *ttbi_status_name(ttbi_status status)
{
    switch (status) {
#define STATUS_NAME(name, value, text) \
    case name: return text;
        TTBI_STATUS_LIST(STATUS_NAME)
#undef STATUS_NAME
    }
    return "unknown status";
}

const char *ttbi_version(void)
{
    return TTBI_VERSION;
}
