/*
 * cli_data_dir.c — where the program finds its plot scripts and shipped cases (README,
 * "Install"), looked up at run time so that the checkout's build/ttbi and the installed ttbi are
 * the same objects: the environment variable (TTBI_PLOTS_DIR, TTBI_CASES_DIR) if set, else beside
 * the executable (/proc/self/exe): PREFIX/bin/ttbi finds PREFIX/share/ttbi/NAME, a checkout's
 * build/ttbi (or build-asan/ttbi) the checkout's NAME/; else NAME/ of the working directory.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli/cli.h"

static int is_directory(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISDIR(st.st_mode);
}

/* The directory of the running executable, without a trailing slash; 0 on success. */
static int executable_dir(char *buf, size_t size)
{
    ssize_t n = readlink("/proc/self/exe", buf, size - 1);
    if (n <= 0 || (size_t)n >= size - 1) return -1;
    buf[n] = '\0';
    char *slash = strrchr(buf, '/');
    if (slash == NULL) return -1;
    *slash = '\0';
    return 0;
}

const char *cli_data_dir(const char *name, const char *env_name, char *buf, size_t size)
{
    const char *env = getenv(env_name);
    if (env != NULL && *env) return env;
    char exe_dir[1024];
    if (executable_dir(exe_dir, sizeof exe_dir) == 0) {
        static const char *const beside[] = {"/../share/ttbi/", "/../"};
        for (size_t i = 0; i < sizeof beside / sizeof beside[0]; i++) {
            char candidate[1200];
            int n = snprintf(candidate, sizeof candidate, "%s%s%s", exe_dir, beside[i], name);
            if (n <= 0 || (size_t)n >= sizeof candidate || !is_directory(candidate)) continue;
            char *resolved = realpath(candidate, NULL); /* without the ".." */
            n = snprintf(buf, size, "%s", resolved ? resolved : candidate);
            free(resolved);
            if (n > 0 && (size_t)n < size) return buf;
        }
    }
    return name;
}
