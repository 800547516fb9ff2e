/*
 * cli_gnuplot.c — running one gnuplot script of plots/ (cli.h, cli_gnuplot), for the figures of
 * a run (cli_plot.c) and of a study (cli_plot_study.c).  The scripts are found in
 * $TTBI_PLOTS_DIR, else in the directory the command line was built with; gnuplot is
 * $TTBI_GNUPLOT, else the one on the PATH.
 */
#include <errno.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/wait.h>

#include "cli/cli.h"

extern char **environ;

#ifndef TTBI_PLOTS_DIR
#define TTBI_PLOTS_DIR "plots"
#endif

const char *cli_plots_dir(void)
{
    const char *env = getenv("TTBI_PLOTS_DIR");
    return env && *env ? env : TTBI_PLOTS_DIR;
}

int cli_gnuplot(const char *dir, const char *script, const char *extra_vars)
{
    char vars[8192], path[1200];
    snprintf(vars, sizeof vars, "dir='%s'; plots='%s'; %s", dir, cli_plots_dir(), extra_vars);
    snprintf(path, sizeof path, "%s/%s.gp", cli_plots_dir(), script);
    const char *gnuplot = getenv("TTBI_GNUPLOT") ? getenv("TTBI_GNUPLOT") : "gnuplot";
    char *argv[] = {(char *)gnuplot, "-e", vars, path, NULL};
    pid_t pid;
    int rc = posix_spawnp(&pid, gnuplot, NULL, NULL, argv, environ);
    if (rc == ENOENT) return -1;
    if (rc != 0) return 1;
    int status;
    if (waitpid(pid, &status, 0) < 0) return 1;
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127) return -1;
    return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? 0 : 1;
}
