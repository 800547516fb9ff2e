/*
 * host_locale.h — the comma-decimal locale of the locale tests (de_DE.UTF-8), generated when the
 * system lacks it.
 */
#ifndef TTBI_HOST_LOCALE_H
#define TTBI_HOST_LOCALE_H

#define HOST_LOCALE "de_DE.UTF-8"

/* Make HOST_LOCALE loadable (setlocale, newlocale): if the system has none, generate it with
 * localedef (Debian's locales package) into build/tests/locale and point LOCPATH there, for this
 * process and the programs it starts.  Fails the test with what to install if it cannot. */
void host_locale_prepare(void);

#endif
