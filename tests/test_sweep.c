/*
 * test_sweep.c — `ttbi sweep` as a script sees it: -j 1, -j 2 and
 * mpirun -np 2 --mpi give byte-identical tables; the statistics over seeds agree with the rows
 * they summarise; a complete point is not run again and an interrupted study resumes; a failing
 * point is reported while the others run; a bad study writes nothing.  On the small PSD case,
 * in seconds.  The physics: a 20 % softer girder raises the mid-span displacement by 1/0.8.
 */
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "assert_close.h"
#include "cli_run.h"
#include "scratch_dir.h"

/* DIR/name holding a study of the small PSD case: stiffness 1.0 and 0.8, seeds 1–3, the train
 * until t_end_s (its front wheel reaches the 32 m girder at 0.9 s, its last leaves at 3.9 s). */
static void write_study(const char *name, double t_end_s, char *path, size_t size)
{
    char top[512];
    assert_non_null(getcwd(top, sizeof top));
    snprintf(path, size, "%s/%s", scratch_dir(), name);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fprintf(f, "base: %s/tests/data/case_psd.yaml\n"
               "set: {solver.t_end_s: %g}\n"
               "axes:\n"
               "  - {key: bridge.stiffness_factor, values: [1.0, 0.8], name: stiffness}\n"
               "seeds: {count: 3, first: 1}\n", top, t_end_s);
    fclose(f);
}

/* Run a shell command with stdout into out (size n); the exit status. */
static int shell(const char *cmd, char *out, size_t n)
{
    char full[2048], path[128];
    snprintf(path, sizeof path, "%s/stdout.txt", scratch_dir());
    snprintf(full, sizeof full, "%s >'%s' 2>&1", cmd, path);
    int status = system(full);
    FILE *f = fopen(path, "r");
    size_t got = f ? fread(out, 1, n - 1, f) : 0;
    out[got] = '\0';
    if (f) fclose(f);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

static int sweep(const char *study, const char *out_name, const char *extra, char *out, size_t n)
{
    char cmd[1024];
    snprintf(cmd, sizeof cmd, "%s sweep '%s' -o '%s/%s' %s", cli_binary(), study, scratch_dir(),
             out_name, extra);
    return shell(cmd, out, n);
}

static int same_file(const char *a, const char *b)
{
    char cmd[1024], out[256];
    snprintf(cmd, sizeof cmd, "cmp '%s/%s' '%s/%s'", scratch_dir(), a, scratch_dir(), b);
    return shell(cmd, out, sizeof out) == 0;
}

static int exists(const char *name)
{
    char path[512];
    struct stat st;
    snprintf(path, sizeof path, "%s/%s", scratch_dir(), name);
    return stat(path, &st) == 0;
}

/* ---- reading the tables back --------------------------------------------------------------- */

typedef struct {
    char header[8192];
    double v[64][128];
    int n_rows, n_columns;
} csv;

static void csv_read(const char *name, csv *t)
{
    char path[512], line[8192];
    snprintf(path, sizeof path, "%s/%s", scratch_dir(), name);
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    assert_non_null(fgets(t->header, sizeof t->header, f));
    t->n_rows = 0;
    while (t->n_rows < 64 && fgets(line, sizeof line, f)) {
        int c = 0;
        for (char *p = line; c < 128; c++) {
            t->v[t->n_rows][c] = *p == ',' || *p == '\n' ? NAN : strtod(p, NULL);
            p = strchr(p, ',');
            if (p == NULL) break;
            p++;
        }
        t->n_columns = c + 1;
        t->n_rows++;
    }
    fclose(f);
}

/* The 0-based index of a header column, −1 if absent. */
static int column(const csv *t, const char *name)
{
    char h[8192];
    snprintf(h, sizeof h, "%s", t->header);
    h[strcspn(h, "\r\n")] = '\0';
    int i = 0;
    for (char *tok = strtok(h, ","); tok; tok = strtok(NULL, ","), i++)
        if (strcmp(tok, name) == 0) return i;
    return -1;
}

/* ---- tests --------------------------------------------------------------------------------- */

static void test_workers_and_mpi_give_identical_tables(void **state)
{
    (void)state;
    char study[256], out[16384];
    write_study("study.yaml", 1.5, study, sizeof study);
    assert_int_equal(sweep(study, "j1", "-j 1", out, sizeof out), 0);
    assert_non_null(strstr(out, "6 points run, 0 skipped"));
    assert_int_equal(sweep(study, "j2", "-j 2", out, sizeof out), 0);
    assert_true(same_file("j1/sweep.csv", "j2/sweep.csv"));
    assert_true(same_file("j1/sweep_stats.csv", "j2/sweep_stats.csv"));
    char args[1024];
    snprintf(args, sizeof args, "sweep '%s' -o '%s/mpi' --mpi", study, scratch_dir());
    int rc = cli_run_mpi(2, args, out, sizeof out);
    if (rc != 0) fail_msg("mpirun exit %d:\n%s", rc, out);
    assert_true(same_file("j1/sweep.csv", "mpi/sweep.csv"));
    assert_true(same_file("j1/sweep_stats.csv", "mpi/sweep_stats.csv"));
}

static int compare_doubles(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* sweep_stats.csv recomputed from sweep.csv's rows: mean, sample sd, linear percentiles. */
static void test_stats_summarise_the_rows(void **state)
{
    (void)state;
    csv rows, stats;
    csv_read("j1/sweep.csv", &rows);
    csv_read("j1/sweep_stats.csv", &stats);
    assert_int_equal(rows.n_rows, 6);
    assert_int_equal(stats.n_rows, 2);
    int c = column(&rows, "carbody_acc_abs_max_m_s2");
    assert_true(c > 0);
    assert_int_equal(column(&rows, "seed"), 2);
    for (int g = 0; g < 2; g++) {
        double v[3], sum = 0, sq = 0;
        for (int k = 0; k < 3; k++) {
            v[k] = rows.v[3 * g + k][c];
            assert_close(rows.v[3 * g + k][2], k + 1, 0, 0); /* seeds 1, 2, 3 */
            sum += v[k];
        }
        qsort(v, 3, sizeof *v, compare_doubles);
        double mean = sum / 3;
        for (int k = 0; k < 3; k++) sq += (v[k] - mean) * (v[k] - mean);
        const char *stat[] = {"mean", "sd", "min", "p05", "p50", "p95", "max"};
        double expected[] = {mean, sqrt(sq / 2), v[0], v[0] + 0.1 * (v[1] - v[0]), v[1],
                             v[1] + 0.9 * (v[2] - v[1]), v[2]};
        for (int s = 0; s < 7; s++) {
            char name[128];
            snprintf(name, sizeof name, "carbody_acc_abs_max_%s_m_s2", stat[s]);
            int sc = column(&stats, name);
            assert_true(sc > 0);
            assert_close(stats.v[g][sc], expected[s], 1e-8, 0);
        }
        assert_close(stats.v[g][column(&stats, "seeds_run")], 3, 0, 0);
    }
}

/* Static deflection is inversely proportional to E: the train on the bridge at t = 1.5 s sees a
 * girder 20 % softer deflect by 1/0.8 = 1.25 times more (the beam's first mode, 4.9 Hz, is far
 * above the loading rate of the crossing, so the response is quasi-static to ±2 %). */
static void test_softer_girder_deflects_more(void **state)
{
    (void)state;
    csv stats;
    csv_read("j1/sweep_stats.csv", &stats);
    int c = column(&stats, "bridge_midspan_disp_abs_max_mean_m");
    assert_true(c > 0);
    double ratio = stats.v[1][c] / stats.v[0][c];
    print_message("mid-span displacement, stiffness 0.8 / 1.0: %.4f (static 1.25)\n", ratio);
    assert_close(ratio, 1.25, 0.02, 0);
}

static int is_png(const char *name)
{
    char path[512];
    unsigned char magic[8] = {0};
    snprintf(path, sizeof path, "%s/%s", scratch_dir(), name);
    FILE *f = fopen(path, "rb");
    size_t got = f ? fread(magic, 1, 8, f) : 0;
    if (f) fclose(f);
    return got == 8 && memcmp(magic, "\x89PNG\r\n\x1a\n", 8) == 0;
}

/* ttbi plot on a study directory: the peaks per point and the overlaid histories. */
static void test_study_figures(void **state)
{
    (void)state;
    char cmd[600], out[4096];
    snprintf(cmd, sizeof cmd, "%s plot '%s/j1'", cli_binary(), scratch_dir());
    assert_int_equal(shell(cmd, out, sizeof out), 0);
    assert_true(is_png("j1/fig_study_peaks.png"));
    assert_true(is_png("j1/fig_study_histories.png"));
}

static void test_complete_points_are_skipped(void **state)
{
    (void)state;
    char study[256], out[16384], path[512];
    write_study("study.yaml", 1.5, study, sizeof study);
    struct stat before, after;
    snprintf(path, sizeof path, "%s/j1/points/0000/history.csv", scratch_dir());
    assert_int_equal(stat(path, &before), 0);
    snprintf(path, sizeof path, "%s/j1/points/0004/summary.yaml", scratch_dir());
    assert_int_equal(remove(path), 0);
    char cmd[600];
    snprintf(cmd, sizeof cmd, "cp '%s/j1/sweep.csv' '%s/j1_before.csv'", scratch_dir(), scratch_dir());
    assert_int_equal(system(cmd), 0);
    assert_int_equal(sweep(study, "j1", "-j 2", out, sizeof out), 0);
    assert_non_null(strstr(out, "1 points run, 5 skipped"));
    snprintf(path, sizeof path, "%s/j1/points/0000/history.csv", scratch_dir());
    assert_int_equal(stat(path, &after), 0);
    assert_true(before.st_mtim.tv_sec == after.st_mtim.tv_sec &&
                before.st_mtim.tv_nsec == after.st_mtim.tv_nsec);
    assert_true(same_file("j1/sweep.csv", "j1_before.csv"));
}

static int has_summary(const char *out_name, int point)
{
    char name[256];
    snprintf(name, sizeof name, "%s/points/%04d/summary.yaml", out_name, point);
    return exists(name);
}

/* The point's summary exists and does not say complete: false (a stopped point's does). */
static int is_complete(const char *out_name, int point)
{
    char path[512], text[8192];
    snprintf(path, sizeof path, "%s/%s/points/%04d/summary.yaml", scratch_dir(), out_name, point);
    FILE *f = fopen(path, "r");
    if (f == NULL) return 0;
    text[fread(text, 1, sizeof text - 1, f)] = '\0';
    fclose(f);
    return strstr(text, "\ncomplete: false") == NULL;
}

/* SIGINT once the first point is done: exit 130, no tables, the rest resumed by the same
 * command, and the tables then equal an uninterrupted study's. */
static void test_interrupted_study_resumes(void **state)
{
    (void)state;
    char study[256], out[16384], target[512];
    write_study("long.yaml", 4.0, study, sizeof study);
    snprintf(target, sizeof target, "%s/interrupted", scratch_dir());
    pid_t pid = fork();
    if (pid == 0) {
        freopen("/dev/null", "w", stdout);
        freopen("/dev/null", "w", stderr);
        char cmd[1024];
        snprintf(cmd, sizeof cmd, "exec %s sweep '%s' -o '%s' -j 1", cli_binary(), study, target);
        execl("/bin/sh", "sh", "-c", cmd, (char *)NULL);
        _exit(127);
    }
    assert_true(pid > 0);
    for (int i = 0; i < 30000 && !is_complete("interrupted", 0); i++) {
        struct timespec ms = {0, 1000000};
        nanosleep(&ms, NULL);
    }
    assert_true(is_complete("interrupted", 0));
    kill(pid, SIGINT);
    int status;
    assert_int_equal(waitpid(pid, &status, 0), pid);
    assert_true(WIFEXITED(status));
    assert_int_equal(WEXITSTATUS(status), 130);
    assert_false(exists("interrupted/sweep.csv"));
    assert_false(has_summary("interrupted", 5));
    int done = 0;
    for (int p = 0; p < 6; p++) done += is_complete("interrupted", p);
    assert_int_equal(sweep(study, "interrupted", "-j 2", out, sizeof out), 0);
    char expected[64];
    snprintf(expected, sizeof expected, "%d points run, %d skipped", 6 - done, done);
    if (strstr(out, expected) == NULL) fail_msg("expected '%s' in:\n%s", expected, out);
    assert_int_equal(sweep(study, "uninterrupted", "-j 2", out, sizeof out), 0);
    assert_true(same_file("interrupted/sweep.csv", "uninterrupted/sweep.csv"));
}

/* A point whose directory cannot be written (a file stands there) fails; the others run; exit 1
 * with the count. */
static void test_failing_point_does_not_stop_the_others(void **state)
{
    (void)state;
    char study[256], out[16384], cmd[600];
    write_study("study.yaml", 1.5, study, sizeof study);
    snprintf(cmd, sizeof cmd, "mkdir -p '%s/failing/points' && touch '%s/failing/points/0001'", scratch_dir(),
             scratch_dir());
    assert_int_equal(system(cmd), 0);
    assert_int_equal(sweep(study, "failing", "-j 2", out, sizeof out), 1);
    assert_non_null(strstr(out, "ttbi: point 1: "));
    assert_non_null(strstr(out, "5 points run, 0 skipped (complete already), 1 failed"));
    csv rows;
    csv_read("failing/sweep.csv", &rows);
    assert_int_equal(rows.n_rows, 6);
    assert_true(isnan(rows.v[1][4]));
    assert_true(isfinite(rows.v[0][4]) && isfinite(rows.v[2][4]));
}

static void test_bad_study_writes_nothing(void **state)
{
    (void)state;
    char path[256], out[4096];
    snprintf(path, sizeof path, "%s/bad.yaml", scratch_dir());
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fprintf(f, "base: ../no/such/case.yaml\naxes: [{key: solver.dt_s, values: [1e-3]}]\n");
    fclose(f);
    assert_int_equal(sweep(path, "bad_out", "", out, sizeof out), 2);
    assert_non_null(strstr(out, "no/such/case.yaml"));
    assert_false(exists("bad_out"));
    assert_int_equal(sweep(path, "bad_out", "-j 0", out, sizeof out), 2);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_workers_and_mpi_give_identical_tables),
        cmocka_unit_test(test_stats_summarise_the_rows),
        cmocka_unit_test(test_softer_girder_deflects_more),
        cmocka_unit_test(test_study_figures),
        cmocka_unit_test(test_complete_points_are_skipped),
        cmocka_unit_test(test_interrupted_study_resumes),
        cmocka_unit_test(test_failing_point_does_not_stop_the_others),
        cmocka_unit_test(test_bad_study_writes_nothing),
    };
    return cmocka_run_group_tests_name("sweep", tests, scratch_dir_create, scratch_dir_remove);
}
