/*
 * cli_run.c — running the CLI from a test (cli_run.h).
 */
#include "cli_run.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

const char *cli_binary(void)
{
    const char *bin = getenv("TTBI_CLI");
    return bin != NULL && bin[0] != '\0' ? bin : "./build/ttbi";
}

/* Run `PREFIX CLI ARGS` with the redirections given (%s: the capture file). */
static int run_captured(const char *prefix, const char *args, const char *redirect, char *buf,
                        size_t n)
{
    char cmd[2048], path[] = "/tmp/ttbi_cli_err_XXXXXX", tail[128];
    int fd = mkstemp(path);
    if (fd < 0) return -1;
    close(fd);
    snprintf(tail, sizeof tail, redirect, path);
    snprintf(cmd, sizeof cmd, "%s %s %s %s", prefix, cli_binary(), args, tail);
    int status = system(cmd);
    if (cli_read_file(path, buf, n) != 0 && n > 0) buf[0] = '\0';
    remove(path);
    if (status == -1) return -1;
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : -1;
}

int cli_run(const char *args, char *err, size_t n)
{
    return run_captured("", args, ">/dev/null 2>'%s'", err, n);
}

int cli_run_output(const char *args, char *out, size_t n)
{
    return run_captured("", args, ">'%s' 2>&1", out, n);
}

int cli_run_mpi(int n_ranks, const char *args, char *out, size_t n)
{
    char prefix[512];
    /* under make asan the ranks run the instrumented CLI without leak checking: Open MPI's
     * plugins leak at exit */
    snprintf(prefix, sizeof prefix, "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "
             "ASAN_OPTIONS=\"${ASAN_OPTIONS:-}:detect_leaks=0\" OMPI_MCA_btl=self,vader "
             "mpirun --oversubscribe -np %d", n_ranks);
    return run_captured(prefix, args, ">'%s' 2>&1", out, n);
}

int cli_read_file(const char *path, char *buf, size_t n)
{
    FILE *f = fopen(path, "r");
    if (f == NULL || n == 0) {
        if (f) fclose(f);
        return -1;
    }
    size_t got = fread(buf, 1, n - 1, f);
    buf[got] = '\0';
    fclose(f);
    return 0;
}

int cli_file_exists(const char *dir, const char *name)
{
    char path[1200];
    struct stat st;
    snprintf(path, sizeof path, "%s/%s", dir, name);
    return stat(path, &st) == 0;
}

int cli_temp_file(const char *dir, const char *name, char *path, size_t n)
{
    char prefix[256];
    int len = snprintf(prefix, sizeof prefix, ".%s.", name);
    DIR *d = opendir(dir);
    int found = 0;
    for (struct dirent *e; d != NULL && !found && (e = readdir(d)) != NULL;) {
        found = !strncmp(e->d_name, prefix, (size_t)len) && strlen(e->d_name) == (size_t)len + 6;
        if (found && n > 0) snprintf(path, n, "%s/%s", dir, e->d_name);
    }
    if (d != NULL) closedir(d);
    return found;
}
