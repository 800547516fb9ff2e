/*
 * test_run_faults.c — a run that stops keeps what it had.  A diverging
 * and a singular run exit 1 with one message (time, subsystem, DOF, value) and leave the history
 * up to their last good step and a summary saying complete: false and why; SIGINT and SIGTERM
 * stop a running CLI at the end of a step (exit 130, 143) with the same partial outputs; a full
 * disk (a 64 KB tmpfs, and a file-size limit where mounting is not allowed) exits 1 naming the
 * file and the cause and leaves no file under a final name; an output path that is a file, and a
 * directory of another run's results, are refused.
 */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "assert_close.h"
#include "cli_run.h"
#include "scratch_dir.h"

static void read_in(const char *dir, const char *name, char *buf, size_t n)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    if (cli_read_file(path, buf, n) != 0) fail_msg("cannot read %s", path);
}

/* summary.yaml of a stopped run: complete: false on the line after case:, the reason, the time;
 * no temporary file left. */
static double check_stopped_summary(const char *dir, const char *reason)
{
    static char text[65536];
    read_in(dir, "summary.yaml", text, sizeof text);
    const char *c = strstr(text, "\ncase: ");
    assert_non_null(c);
    const char *next = strchr(c + 1, '\n');
    assert_non_null(next);
    if (strncmp(next, "\ncomplete: false\nreason: ", 25) != 0)
        fail_msg("summary.yaml: expected complete: false, reason: after case:\n%s", text);
    if (strstr(next, reason) == NULL) fail_msg("summary.yaml: no reason '%s':\n%s", reason, text);
    const char *at = strstr(text, "\nstopped_at_s: ");
    assert_non_null(at);
    assert_false(cli_temp_file(dir, "history.csv", NULL, 0));
    assert_false(cli_temp_file(dir, "summary.yaml", NULL, 0));
    return strtod(at + 15, NULL);
}

/* Rows of history.csv after its header, and the time of the last. */
static long history_rows(const char *dir, double *t_last_s)
{
    char path[512], line[4096];
    snprintf(path, sizeof path, "%s/history.csv", dir);
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    long rows = -1;
    *t_last_s = -1.0;
    while (fgets(line, sizeof line, f)) {
        if (rows >= 0) *t_last_s = strtod(line, NULL);
        rows++;
    }
    fclose(f);
    return rows;
}

static void test_divergence_keeps_the_history_and_says_why(void **state)
{
    (void)state;
    char out[16384], args[512], dir[256];
    snprintf(dir, sizeof dir, "%s/diverged", scratch_dir());
    snprintf(args, sizeof args, "run cases/small-system.yaml -o %s --set solver.beta=0.05 "
                                "--set solver.dt_s=0.005", dir);
    assert_int_equal(cli_run_output(args, out, sizeof out), 1);
    assert_non_null(strstr(out, "ttbi: diverged at t = 0.035000 s: rail node 15 (x = -22.500 m) "
                                "theta = 244.346"));
    assert_null(strstr(out, "inf")); /* no report of infinite extremes */
    assert_null(strstr(out, "probes (")); /* and no report at all: one message */
    double t_stop = check_stopped_summary(dir, "diverged at t = 0.035000 s: rail node 15");
    assert_close(t_stop, 0.030, 0, 1e-9);
    double t_last;
    assert_int_equal(history_rows(dir, &t_last), 7); /* t = 0, 0.005, ..., 0.030 */
    assert_close(t_last, 0.030, 0, 1e-9);
}

static void test_singular_matrix_stops_at_once(void **state)
{
    (void)state;
    char out[16384], args[512], dir[256];
    snprintf(dir, sizeof dir, "%s/singular", scratch_dir());
    snprintf(args, sizeof args, "run tests/data/faults/unsupported_beam.yaml -o %s", dir);
    assert_int_equal(cli_run_output(args, out, sizeof out), 1);
    assert_non_null(strstr(out, "singular at t = 0.000000 s, first zero pivot at bridge node"));
    assert_null(strstr(out, "inf"));
    check_stopped_summary(dir, "klu_factor: the effective stiffness matrix is singular");
    double t_last;
    assert_int_equal(history_rows(dir, &t_last), 0); /* stopped in the static solve */
}

static long file_size(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 ? (long)st.st_size : -1;
}

/* Start `ttbi run CASE -o DIR` in the background; wait until its history has grown past
 * min_bytes (it is stepping), then send signo; the exit status. */
static int interrupt_run(const char *dir, int signo, long min_bytes)
{
    char tmp[512] = "";
    pid_t pid = fork();
    if (pid == 0) {
        freopen("/dev/null", "w", stdout);
        freopen("/dev/null", "w", stderr);
        execl(cli_binary(), "ttbi", "run", "cases/yellow-river.yaml", "-o", dir, (char *)NULL);
        _exit(127);
    }
    assert_true(pid > 0);
    struct timespec pause = {0, 20000000};
    for (int i = 0; i < 6000 && !(cli_temp_file(dir, "history.csv", tmp, sizeof tmp) &&
                                  file_size(tmp) >= min_bytes); i++)
        nanosleep(&pause, NULL);
    kill(pid, signo);
    int status;
    assert_int_equal(waitpid(pid, &status, 0), pid);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

static void check_interrupted(const char *dir)
{
    double t_stop = check_stopped_summary(dir, "reason: \"interrupted\"");
    double t_last;
    long rows = history_rows(dir, &t_last);
    assert_true(rows > 100 && rows < 33050); /* stopped during the run, not at its end */
    assert_close(t_last, t_stop, 0, 1e-9);  /* the history is flushed to the last step */
    assert_int_equal(rows, lround(t_stop / 1e-3) + 1);
    assert_true(cli_file_exists(dir, "irregularity.csv"));
}

static void test_sigint_stops_at_the_end_of_a_step(void **state)
{
    (void)state;
    char dir[256];
    snprintf(dir, sizeof dir, "%s/sigint", scratch_dir());
    assert_int_equal(interrupt_run(dir, SIGINT, 200000), 130);
    check_interrupted(dir);
}

static void test_sigterm_stops_at_the_end_of_a_step(void **state)
{
    (void)state;
    char dir[256];
    snprintf(dir, sizeof dir, "%s/sigterm", scratch_dir());
    assert_int_equal(interrupt_run(dir, SIGTERM, 200000), 143);
    check_interrupted(dir);
}

static void check_nothing_final(const char *dir)
{
    const char *names[] = {"history.csv", "summary.yaml", "irregularity.csv"};
    for (size_t i = 0; i < sizeof names / sizeof *names; i++) {
        if (cli_file_exists(dir, names[i])) fail_msg("%s/%s exists", dir, names[i]);
        if (cli_temp_file(dir, names[i], NULL, 0)) fail_msg("%s/.%s.* exists", dir, names[i]);
    }
}

static void test_full_disk_names_the_file_and_leaves_nothing(void **state)
{
    (void)state;
    char mnt[256], dir[300], args[512], err[8192];
    snprintf(mnt, sizeof mnt, "%s/tmpfs", scratch_dir());
    assert_int_equal(mkdir(mnt, 0777), 0);
    if (mount("tmpfs", mnt, "tmpfs", 0, "size=64k") != 0) {
        rmdir(mnt);
        skip(); /* no permission to mount here: the file-size limit test below covers it */
    }
    snprintf(dir, sizeof dir, "%s/run", mnt);
    snprintf(args, sizeof args, "run cases/small-system.yaml -o %s", dir);
    int rc = cli_run(args, err, sizeof err);
    char want[512];
    snprintf(want, sizeof want, "ttbi: %s/history.csv: cannot write: No space left on device", dir);
    int found = strstr(err, want) != NULL;
    check_nothing_final(dir);
    umount(mnt);
    rmdir(mnt);
    assert_int_equal(rc, 1);
    if (!found) fail_msg("expected '%s', got: %s", want, err);
}

static void test_file_size_limit_names_the_file_and_leaves_nothing(void **state)
{
    (void)state;
    char dir[256], err_path[300], err[8192];
    snprintf(dir, sizeof dir, "%s/fsize", scratch_dir());
    snprintf(err_path, sizeof err_path, "%s/fsize.err", scratch_dir());
    pid_t pid = fork();
    if (pid == 0) {
        struct rlimit lim = {65536, 65536};
        signal(SIGXFSZ, SIG_IGN); /* a write beyond the limit fails with EFBIG instead */
        setrlimit(RLIMIT_FSIZE, &lim);
        freopen("/dev/null", "w", stdout);
        freopen(err_path, "w", stderr);
        execl(cli_binary(), "ttbi", "run", "cases/small-system.yaml", "-o", dir, (char *)NULL);
        _exit(127);
    }
    int status;
    assert_int_equal(waitpid(pid, &status, 0), pid);
    assert_true(WIFEXITED(status));
    assert_int_equal(WEXITSTATUS(status), 1);
    assert_int_equal(cli_read_file(err_path, err, sizeof err), 0);
    assert_non_null(strstr(err, "/fsize/history.csv: cannot write: File too large"));
    check_nothing_final(dir);
}

static void test_output_path_that_is_a_file(void **state)
{
    (void)state;
    char path[256], args[512], err[4096];
    snprintf(path, sizeof path, "%s/a_file", scratch_dir());
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fclose(f);
    snprintf(args, sizeof args, "run cases/small-system.yaml -o %s", path);
    assert_int_equal(cli_run(args, err, sizeof err), 1);
    assert_non_null(strstr(err, "cannot create the output directory"));
    assert_non_null(strstr(err, "a_file': Not a directory"));
    snprintf(args, sizeof args, "run cases/small-system.yaml -o %s/below", path);
    assert_int_equal(cli_run(args, err, sizeof err), 1);
    assert_non_null(strstr(err, "a_file/below': Not a directory"));
    assert_int_equal(cli_run("run cases/small-system.yaml -o /proc/ttbi_out", err, sizeof err), 1);
    assert_non_null(strstr(err, "cannot create the output directory '/proc/ttbi_out': "));
}

static void test_results_of_another_run_are_not_overwritten(void **state)
{
    (void)state;
    char dir[256], args[512], err[4096], before[65536], after[65536];
    snprintf(dir, sizeof dir, "%s/kept", scratch_dir());
    snprintf(args, sizeof args, "run cases/small-system.yaml -o %s --set solver.t_end_s=0.2", dir);
    assert_int_equal(cli_run(args, err, sizeof err), 0);
    read_in(dir, "summary.yaml", before, sizeof before);
    assert_non_null(strstr(before, "\ncomplete: true\n"));
    /* another case, or other overrides: refused, nothing touched */
    snprintf(args, sizeof args, "run cases/beam-moving-force.yaml -o %s", dir);
    assert_int_equal(cli_run(args, err, sizeof err), 2);
    assert_non_null(strstr(err, "already holds the results of another case or other --set "
                                "overrides"));
    assert_non_null(strstr(err, "--force"));
    snprintf(args, sizeof args, "run cases/small-system.yaml -o %s --set solver.t_end_s=0.3", dir);
    assert_int_equal(cli_run(args, err, sizeof err), 2);
    read_in(dir, "summary.yaml", after, sizeof after);
    assert_string_equal(after, before);
    /* the same command again replaces them (the same numbers); --force replaces anything */
    snprintf(args, sizeof args, "run cases/small-system.yaml -o %s --set solver.t_end_s=0.2", dir);
    assert_int_equal(cli_run(args, err, sizeof err), 0);
    snprintf(args, sizeof args, "run cases/beam-moving-force.yaml -o %s --force", dir);
    assert_int_equal(cli_run(args, err, sizeof err), 0);
    read_in(dir, "summary.yaml", after, sizeof after);
    assert_non_null(strstr(after, "case: \"beam-moving-force\"\ncomplete: true\n"));
    assert_false(cli_file_exists(dir, "irregularity_psd.csv"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_divergence_keeps_the_history_and_says_why),
        cmocka_unit_test(test_singular_matrix_stops_at_once),
        cmocka_unit_test(test_sigint_stops_at_the_end_of_a_step),
        cmocka_unit_test(test_sigterm_stops_at_the_end_of_a_step),
        cmocka_unit_test(test_full_disk_names_the_file_and_leaves_nothing),
        cmocka_unit_test(test_file_size_limit_names_the_file_and_leaves_nothing),
        cmocka_unit_test(test_output_path_that_is_a_file),
        cmocka_unit_test(test_results_of_another_run_are_not_overwritten),
    };
    return cmocka_run_group_tests_name("run_faults", tests, scratch_dir_create, scratch_dir_remove);
}
