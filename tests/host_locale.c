/*
 * host_locale.c — the comma-decimal locale of the locale tests, generated if missing
 * (host_locale.h).
 */
#include "host_locale.h"

#include <locale.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>
#include <cmocka.h>

#define LOCALE_DIR "build/tests/locale"

static int loadable(void)
{
    locale_t l = newlocale(LC_ALL_MASK, HOST_LOCALE, (locale_t)0);
    if (l == (locale_t)0) return 0;
    freelocale(l);
    return 1;
}

void host_locale_prepare(void)
{
    if (loadable()) return;
    char cwd[900], locpath[1000];
    if (getcwd(cwd, sizeof cwd) == NULL) fail_msg("getcwd failed");
    snprintf(locpath, sizeof locpath, "%s/%s", cwd, LOCALE_DIR);
    /* generated before LOCPATH points there: the C library remembers a locale it failed to find */
    if (access(LOCALE_DIR "/" HOST_LOCALE "/LC_NUMERIC", R_OK) != 0) {
        int rc = system("mkdir -p " LOCALE_DIR " && localedef -i de_DE -f UTF-8 " LOCALE_DIR
                        "/" HOST_LOCALE " >/dev/null 2>&1");
        (void)rc; /* localedef exits 1 on warnings too: whether it worked is newlocale's say */
    }
    setenv("LOCPATH", locpath, 1);
    if (!loadable())
        fail_msg("the locale " HOST_LOCALE " is missing and could not be generated with "
                 "`localedef -i de_DE -f UTF-8` into " LOCALE_DIR " (install the Debian package "
                 "locales: make deps)");
}
