/*
 * cli_gnuplot.c — running one gnuplot script of plots/ (cli.h, cli_gnuplot), for the figures of
 * a run (cli_plot.c) and of a study (cli_plot_study.c).  The scripts are found in
 * $TTBI_PLOTS_DIR, else beside the executable (cli_data_dir.c); gnuplot is $TTBI_GNUPLOT, else
 * the one on the PATH.
 */
#include <errno.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/wait.h>

#include "cli/cli.h"

extern char **environ;

const char *cli_plots_dir(char *buf, size_t size)
{
    return cli_data_dir("plots", "TTBI_PLOTS_DIR", buf, size);
}

int cli_gnuplot(const char *dir, const char *script, const char *extra_vars)
{
    char vars[8192], path[1200], plots_buf[1024];
    const char *plots_path = cli_plots_dir(plots_buf, sizeof plots_buf);
    snprintf(vars, sizeof vars, "dir='%s'; plots='%s'; %s", dir, plots_path, extra_vars);
    snprintf(path, sizeof path, "%s/%s.gp", plots_path, script);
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
