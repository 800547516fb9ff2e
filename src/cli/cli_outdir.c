/*
 * cli_outdir.c — the output directory of a command (README "Commands"): created with its
 * parents; refused when the path is not a directory; and never silently overwritten.  A
 * directory holding results (summary.yaml or history.csv) is reused only if its summary.yaml is
 * of the same case with the same --set overrides — running the same command again gives the
 * same numbers, and a study can redo an interrupted point — or with --force.
 *
 * One writer per directory: the check here only reads, and `ttbi run` removes nothing itself.
 * The library's run takes the directory's lock (base/dir_lock.h) before its first step and only
 * then removes the previous run's files, so a second `ttbi run` into a directory in use stops
 * with exit 2 before it has touched anything.  (The command cannot hold the lock itself: a
 * second lock on one directory fails inside one process too.)  The commands that write DIR
 * themselves — sweep, calibrate — lock it with cli_lock_output_dir.
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli/cli.h"

enum { LINE_MAX_LEN = 2048 };

int cli_make_directory(const char *path)
{
    char buf[1024];
    struct stat st;
    if (snprintf(buf, sizeof buf, "%s", path) >= (int)sizeof buf) {
        errno = ENAMETOOLONG;
        return -1;
    }
    for (char *p = buf + 1; *p; p++) {
        if (*p != '/') continue;
        *p = '\0';
        if (mkdir(buf, 0777) != 0 && errno != EEXIST) return -1;
        *p = '/';
    }
    if (mkdir(buf, 0777) != 0 && errno != EEXIST) return -1;
    if (stat(buf, &st) != 0) return -1;
    if (!S_ISDIR(st.st_mode)) {
        errno = ENOTDIR;
        return -1;
    }
    return 0;
}

static int file_exists(const char *dir, const char *name)
{
    char path[1200];
    struct stat st;
    snprintf(path, sizeof path, "%s/%s", dir, name);
    return stat(path, &st) == 0;
}

/* `"text"` as output.c writes a YAML string. */
static void quoted(const char *s, char *buf, size_t size)
{
    size_t n = 0;
    if (size < 3) return;
    buf[n++] = '"';
    for (; *s && n + 3 < size; s++) {
        if (*s == '"' || *s == '\\') buf[n++] = '\\';
        buf[n++] = *s;
    }
    buf[n++] = '"';
    buf[n] = '\0';
}

/* Does DIR/summary.yaml name this case and exactly these overrides? */
static int same_run(const char *dir, const char *case_name, const char *const *sets, size_t n_sets)
{
    char path[1200], line[LINE_MAX_LEN], want[LINE_MAX_LEN];
    snprintf(path, sizeof path, "%s/summary.yaml", dir);
    FILE *f = fopen(path, "r");
    if (f == NULL) return 0;
    int case_ok = 0, in_overrides = 0;
    size_t n_seen = 0, n_match = 0;
    while (fgets(line, sizeof line, f)) {
        line[strcspn(line, "\n")] = '\0';
        if (!strncmp(line, "case: ", 6)) {
            quoted(case_name, want, sizeof want);
            case_ok = !strcmp(line + 6, want);
        }
        if (in_overrides && !strncmp(line, "  - ", 4)) {
            if (n_seen < n_sets) {
                quoted(sets[n_seen], want, sizeof want);
                n_match += !strcmp(line + 4, want);
            }
            n_seen++;
        } else in_overrides = !strncmp(line, "overrides:", 10);
    }
    fclose(f);
    return case_ok && n_seen == n_sets && n_match == n_sets;
}

int cli_prepare_output_dir(const char *dir, const char *case_name, const char *const *sets,
                           size_t n_sets, int force)
{
    int holds = file_exists(dir, "summary.yaml") || file_exists(dir, "history.csv");
    if (holds && !force && !same_run(dir, case_name, sets, n_sets)) {
        fprintf(stderr, "ttbi: %s already holds the results of another case or other --set "
                "overrides (its summary.yaml); expected a new directory, or --force to "
                "overwrite them\n", dir);
        return EXIT_BAD_INPUT;
    }
    if (cli_make_directory(dir) != 0) {
        fprintf(stderr, "ttbi: cannot create the output directory '%s': %s\n", dir,
                strerror(errno));
        return EXIT_RUN_FAILED;
    }
    return EXIT_OK;
}

int cli_lock_output_dir(const char *dir, dir_lock *lock)
{
    lock->fd = -1;
    if (cli_make_directory(dir) != 0) {
        fprintf(stderr, "ttbi: cannot create the output directory '%s': %s\n", dir,
                strerror(errno));
        return EXIT_RUN_FAILED;
    }
    ttbi_error err;
    ttbi_status st = dir_lock_take(lock, dir, &err);
    if (st != TTBI_OK) cli_print_error(&err);
    return cli_exit_code(st);
}

void cli_unlock_new_output_dir(const char *dir, dir_lock *lock)
{
    char path[1200];
    snprintf(path, sizeof path, "%s/.ttbi.lock", dir);
    remove(path);
    dir_lock_release(lock);
    rmdir(dir); /* only if nothing else is there */
}
