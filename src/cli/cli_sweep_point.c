/*
 * cli_sweep_point.c — one point of a study (cli_sweep.h), shared by the local runner
 * (cli_sweep.c), the Open MPI runner (cli_sweep_mpi.c) and the tables (cli_sweep_results.c):
 * its directory DIR/points/NNNN, whether it is complete (its summary.yaml), running it there,
 * and the progress line over points.
 */
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "cli/cli_sweep.h"

void sweep_point_dir(const ttbi_study *s, const char *dir, size_t point, char *buf, size_t size)
{
    int width = 4;
    for (size_t n = ttbi_study_point_count(s) - 1; n >= 10000; n /= 10) width++;
    snprintf(buf, size, "%s/points/%0*zu", dir, width, point);
}

int sweep_point_summary(const ttbi_study *s, const char *dir, size_t point, run_summary *out)
{
    char point_dir[1100], path[1200];
    sweep_point_dir(s, dir, point, point_dir, sizeof point_dir);
    snprintf(path, sizeof path, "%s/summary.yaml", point_dir);
    return summary_read(path, out);
}

int sweep_point_complete(const ttbi_study *s, const char *dir, size_t point)
{
    run_summary summary;
    return sweep_point_summary(s, dir, point, &summary) == 0 && summary.complete;
}

/* The library's progress callback in a worker: stop at the end of a step once signalled. */
static int stop_on_signal(void *user, double fraction)
{
    (void)user;
    (void)fraction;
    return cli_signal_received() != 0;
}

int sweep_run_point(const ttbi_study *s, const char *dir, size_t point,
                    int (*make_dir)(const char *))
{
    char point_dir[1100], buf[2048];
    sweep_point_dir(s, dir, point, point_dir, sizeof point_dir);
    const char *sets[TTBI_MAX_OVERRIDES];
    size_t n_sets = 0;
    ttbi_case *c = NULL;
    ttbi_sim *sim = NULL;
    ttbi_error err;
    ttbi_limits limits = {.size = sizeof limits};
    ttbi_status st = ttbi_study_point_overrides(s, point, sets, TTBI_MAX_OVERRIDES, &n_sets, &err);
    if (st == TTBI_OK) st = ttbi_limits_default(&limits, &err);
    if (st == TTBI_OK) st = ttbi_study_point_case(s, point, &c, &err);
    if (st == TTBI_OK) st = ttbi_case_check_limits(c, &limits, NULL, &err);
    if (st == TTBI_OK && make_dir(point_dir) != 0) {
        snprintf(err.message, sizeof err.message, "cannot create directory '%.900s': %s",
                 point_dir, strerror(errno));
        err.file[0] = '\0';
        st = TTBI_ERR_IO;
    } else if (st == TTBI_OK && (st = ttbi_sim_create(c, &sim, &err)) == TTBI_OK)
        st = ttbi_sim_run(sim, point_dir, sets, n_sets, stop_on_signal, NULL, &err);
    if (st != TTBI_OK) {
        ttbi_error_format(&err, buf, sizeof buf);
        fprintf(stderr, "ttbi: point %zu: %s\n", point, buf);
    }
    ttbi_sim_free(sim);
    ttbi_case_free(c);
    if (st == TTBI_ERR_CANCELLED && cli_signal_received()) return cli_signal_exit_code();
    return cli_exit_code(st);
}

void sweep_progress(const sweep_counts *c, size_t n_to_run, int *last_step)
{
    size_t done = c->run + c->failed;
    int step = n_to_run ? (int)(20 * done / n_to_run) : 20;
    if (isatty(STDERR_FILENO))
        fprintf(stderr, "\rsweep: %zu of %zu points run, %zu failed", done, n_to_run, c->failed);
    else if (step > *last_step)
        fprintf(stderr, "sweep: %zu of %zu points run (%d %%), %zu failed\n", done, n_to_run,
                5 * step, c->failed);
    *last_step = step;
    if (isatty(STDERR_FILENO) && done == n_to_run) fputc('\n', stderr);
}
