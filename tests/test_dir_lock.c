/*
 * test_dir_lock.c — one writer per output directory (README "Commands", the exit status):
 * temporary files of one name never collide (base/safe_file.h), and the lock of a directory
 * (base/dir_lock.h) refuses a second writer — another process, or another lock in this process —
 * with TTBI_ERR_BUSY and the holder's pid, and is free again once its holder is killed (SIGKILL
 * included).  Through the library, ttbi_sim_run into a directory in use is refused before its
 * first step and touches nothing; on the command line, of two `ttbi run` or two `ttbi sweep`
 * into one directory one completes with the results of a single run and the other exits 2 at
 * once.  The second command is started while the first, stopped by SIGSTOP, holds the lock, so
 * the order does not depend on the machine's load.
 */
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "assert_close.h"
#include "base/dir_lock.h"
#include "base/safe_file.h"
#include "cli_run.h"
#include "scratch_dir.h"
#include "text_file.h"
#include "ttbi.h"

static void make_dir(const char *name, char *path, size_t n)
{
    snprintf(path, n, "%s/%s", scratch_dir(), name);
    assert_int_equal(mkdir(path, 0777), 0);
}

static void read_text(const char *dir, const char *name, char *buf, size_t n)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    if (cli_read_file(path, buf, n) != 0) fail_msg("cannot read %s", path);
}

static int same_file(const char *dir_a, const char *dir_b, const char *name)
{
    static char a[1 << 20], b[1 << 20];
    read_text(dir_a, name, a, sizeof a);
    read_text(dir_b, name, b, sizeof b);
    return strlen(a) > 0 && strlen(a) < sizeof a - 1 && !strcmp(a, b);
}

/* ---- temporary names ----------------------------------------------------------------------- */

/* Lines "WHO k" for k < 20000 (about 200 KB: more than one stdio buffer). */
static void write_lines(FILE *f, const char *who)
{
    for (int k = 0; k < 20000; k++) fprintf(f, "%s %d\n", who, k);
}

/* Two writers of one name in one directory, both open before either commits (two runs into one
 * directory before the lock, or a host writing twice): each has its own temporary file, both
 * commit, the file is the complete content of the one renamed last, and no temporary file is
 * left.  The file has the mode fopen would give (0666 less the umask), not mkstemp's 0600. */
static void test_two_writers_of_one_name_both_commit(void **state)
{
    (void)state;
    static char text[1 << 19];
    char dir[256];
    make_dir("writers", dir, sizeof dir);
    safe_file a, b;
    ttbi_error err;
    assert_int_equal(safe_file_open(&a, dir, "table.csv", &err), TTBI_OK);
    assert_int_equal(safe_file_open(&b, dir, "table.csv", &err), TTBI_OK);
    assert_string_not_equal(a.tmp_path, b.tmp_path);
    write_lines(a.file, "first");
    write_lines(b.file, "second");
    assert_int_equal(safe_file_commit(&a, &err), TTBI_OK);
    assert_int_equal(safe_file_commit(&b, &err), TTBI_OK);
    read_text(dir, "table.csv", text, sizeof text);
    static char want[1 << 19];
    size_t n = 0;
    for (int k = 0; k < 20000; k++)
        n += (size_t)snprintf(want + n, sizeof want - n, "second %d\n", k);
    assert_string_equal(text, want);
    assert_false(cli_temp_file(dir, "table.csv", NULL, 0));
    mode_t mask = umask(0); /* read it back at once: this test program has one thread */
    umask(mask);
    char path[512];
    struct stat st;
    snprintf(path, sizeof path, "%s/table.csv", dir);
    assert_int_equal(stat(path, &st), 0);
    assert_int_equal(st.st_mode & 0777, 0666 & ~mask);
}

/* A discarded file leaves neither its temporary nor a final file. */
static void test_discarded_file_leaves_nothing(void **state)
{
    (void)state;
    char dir[256];
    make_dir("discarded", dir, sizeof dir);
    safe_file f;
    ttbi_error err;
    assert_int_equal(safe_file_open(&f, dir, "summary.yaml", &err), TTBI_OK);
    assert_true(cli_temp_file(dir, "summary.yaml", NULL, 0));
    fputs("complete: true\n", f.file);
    safe_file_discard(&f);
    assert_false(cli_temp_file(dir, "summary.yaml", NULL, 0));
    assert_false(cli_file_exists(dir, "summary.yaml"));
}

/* ---- the lock ------------------------------------------------------------------------------ */

/* A child process that takes dir's lock and then waits to be killed; its pid once it holds the
 * lock. */
static pid_t hold_in_child(const char *dir)
{
    int ready[2];
    assert_int_equal(pipe(ready), 0);
    pid_t pid = fork();
    if (pid == 0) {
        dir_lock lock;
        char held = dir_lock_take(&lock, dir, NULL) == TTBI_OK;
        if (write(ready[1], &held, 1) != 1 || !held) _exit(1);
        for (;;) pause();
    }
    assert_true(pid > 0);
    close(ready[1]);
    char held = 0;
    assert_int_equal(read(ready[0], &held, 1), 1);
    close(ready[0]);
    assert_true(held);
    return pid;
}

static void kill_child(pid_t pid)
{
    int status;
    assert_int_equal(kill(pid, SIGKILL), 0);
    assert_int_equal(waitpid(pid, &status, 0), pid);
    assert_true(WIFSIGNALED(status));
}

static void assert_names_holder(const ttbi_error *err, const char *dir, pid_t pid)
{
    char want[128];
    snprintf(want, sizeof want, "in use by another ttbi process (pid %ld); wait for it or choose "
             "another directory", (long)pid);
    if (strstr(err->message, want) == NULL)
        fail_msg("expected '%s' in: %s", want, err->message);
    assert_string_equal(err->file, dir);
}

/* Held by another process: TTBI_ERR_BUSY naming it; free once it is killed by SIGKILL (its lock
 * file stays, and is no obstacle); then held by this process, whose second attempt on the same
 * directory fails too. */
static void test_lock_refuses_a_second_holder(void **state)
{
    (void)state;
    char dir[256], text[64];
    make_dir("locked", dir, sizeof dir);
    pid_t holder = hold_in_child(dir);
    dir_lock lock, second;
    ttbi_error err;
    assert_int_equal(dir_lock_take(&lock, dir, &err), TTBI_ERR_BUSY);
    assert_int_equal(lock.fd, -1);
    assert_names_holder(&err, dir, holder);
    kill_child(holder);
    assert_true(cli_file_exists(dir, ".ttbi.lock"));
    assert_int_equal(dir_lock_take(&lock, dir, &err), TTBI_OK);
    read_text(dir, ".ttbi.lock", text, sizeof text);
    assert_int_equal(strtol(text, NULL, 10), (long)getpid());
    assert_int_equal(dir_lock_take(&second, dir, &err), TTBI_ERR_BUSY);
    char want[128];
    snprintf(want, sizeof want, "in use by another simulation of this process (pid %ld)",
             (long)getpid());
    if (strstr(err.message, want) == NULL) fail_msg("expected '%s' in: %s", want, err.message);
    dir_lock_release(&lock);
    assert_int_equal(lock.fd, -1);
    dir_lock_release(&lock); /* harmless */
    assert_int_equal(dir_lock_take(&second, dir, &err), TTBI_OK);
    dir_lock_release(&second);
}

/* A directory that cannot hold a lock file: TTBI_ERR_IO naming the file and the cause. */
static void test_lock_in_a_missing_directory(void **state)
{
    (void)state;
    char dir[256], want[512];
    snprintf(dir, sizeof dir, "%s/no-such-dir", scratch_dir());
    dir_lock lock;
    ttbi_error err;
    assert_int_equal(dir_lock_take(&lock, dir, &err), TTBI_ERR_IO);
    snprintf(want, sizeof want, "%s/.ttbi.lock", dir);
    assert_string_equal(err.file, want);
    assert_string_equal(err.message, "cannot lock the directory: No such file or directory");
}

/* ---- through the library ------------------------------------------------------------------- */

static int count_progress(void *user, double fraction)
{
    (void)fraction;
    ++*(int *)user;
    return 0;
}

/* The library's other writers refuse a held directory too, and write once it is free. */
static void test_other_writers_respect_the_lock(void **state)
{
    (void)state;
    char dir[256];
    make_dir("other_writers", dir, sizeof dir);
    ttbi_case *c = NULL;
    ttbi_error err;
    assert_int_equal(ttbi_case_load("cases/small-system.yaml", NULL, 0, &c, &err), TTBI_OK);
    pid_t holder = hold_in_child(dir);
    double f_Hz[3];
    size_t n = 0;
    assert_int_equal(ttbi_irregularity_write(c, dir, &err), TTBI_ERR_BUSY);
    assert_names_holder(&err, dir, holder);
    assert_int_equal(ttbi_bridge_modes(c, 3, f_Hz, NULL, &n, dir, &err), TTBI_ERR_BUSY);
    assert_names_holder(&err, dir, holder);
    assert_int_equal(ttbi_bridge_modes(c, 3, f_Hz, NULL, &n, NULL, &err), TTBI_OK); /* no files */
    assert_false(cli_file_exists(dir, "irregularity.csv"));
    assert_false(cli_file_exists(dir, "mode_shapes.csv"));
    kill_child(holder);
    assert_int_equal(ttbi_irregularity_write(c, dir, &err), TTBI_OK);
    assert_int_equal(ttbi_bridge_modes(c, 3, f_Hz, NULL, &n, dir, &err), TTBI_OK);
    assert_true(cli_file_exists(dir, "irregularity.csv"));
    assert_true(cli_file_exists(dir, "mode_shapes.csv"));
    ttbi_case_free(c);
}

/* ttbi_sim_run into a directory another process holds: TTBI_ERR_BUSY before any step (no
 * progress), nothing in the directory touched (an earlier run's files stay as they were); once
 * the holder is gone the same simulation runs (the refusal did not spoil it) and replaces the
 * earlier run's files, a stale PSD file included. */
static void test_run_into_a_directory_in_use(void **state)
{
    (void)state;
    char dir[256], text[4096];
    make_dir("library", dir, sizeof dir);
    write_text_file_in(dir, "summary.yaml", "case: \"an earlier run\"\ncomplete: true\n");
    write_text_file_in(dir, "irregularity_psd.csv", "omega_rad_m,S\n");
    const char *sets[] = {"solver.t_end_s=0.5"};
    ttbi_case *c = NULL;
    ttbi_sim *sim = NULL;
    ttbi_error err;
    assert_int_equal(ttbi_case_load("cases/small-system.yaml", sets, 1, &c, &err), TTBI_OK);
    assert_int_equal(ttbi_sim_create(c, &sim, &err), TTBI_OK);
    pid_t holder = hold_in_child(dir);
    int calls = 0;
    assert_int_equal(ttbi_sim_run(sim, dir, sets, 1, count_progress, &calls, &err), TTBI_ERR_BUSY);
    assert_names_holder(&err, dir, holder);
    assert_int_equal(calls, 0);
    assert_false(cli_file_exists(dir, "history.csv"));
    assert_false(cli_temp_file(dir, "history.csv", NULL, 0));
    read_text(dir, "summary.yaml", text, sizeof text);
    assert_string_equal(text, "case: \"an earlier run\"\ncomplete: true\n");
    assert_true(cli_file_exists(dir, "irregularity_psd.csv"));
    kill_child(holder);
    assert_int_equal(ttbi_sim_run(sim, dir, sets, 1, count_progress, &calls, &err), TTBI_OK);
    assert_true(calls > 0);
    read_text(dir, "summary.yaml", text, sizeof text);
    assert_non_null(strstr(text, "\ncase: \"small-system\"\ncomplete: true\n"));
    assert_true(cli_file_exists(dir, "history.csv"));
    assert_false(cli_file_exists(dir, "irregularity_psd.csv")); /* a sine run writes none */
    ttbi_sim_free(sim);
    ttbi_case_free(c);
}

/* ---- on the command line ------------------------------------------------------------------- */

/* `CLI ARGV...` in the background, its output discarded; its pid. */
static pid_t start_cli(const char *const *argv)
{
    char *args[16];
    int n = 0;
    args[n++] = (char *)cli_binary();
    for (; argv[n - 1] != NULL && n < 15; n++) args[n] = (char *)argv[n - 1];
    args[n] = NULL;
    fflush(NULL);
    pid_t pid = fork();
    if (pid == 0) {
        int null = open("/dev/null", O_WRONLY);
        dup2(null, STDOUT_FILENO);
        dup2(null, STDERR_FILENO);
        execv(args[0], args);
        _exit(127);
    }
    assert_true(pid > 0);
    return pid;
}

/* Wait until pid holds dir's lock (its pid in the lock file), then stop it there with SIGSTOP;
 * the lock must still be held then (else the command ended first: the test is void). */
static void stop_once_it_holds(const char *dir, pid_t pid)
{
    char path[512], text[64];
    snprintf(path, sizeof path, "%s/.ttbi.lock", dir);
    const struct timespec ms = {0, 1000000};
    for (int i = 0; i < 60000; i++) {
        if (cli_read_file(path, text, sizeof text) == 0 && strtol(text, NULL, 10) == (long)pid)
            break;
        nanosleep(&ms, NULL);
    }
    assert_int_equal(kill(pid, SIGSTOP), 0);
    dir_lock probe;
    ttbi_status st = dir_lock_take(&probe, dir, NULL);
    dir_lock_release(&probe);
    if (st != TTBI_ERR_BUSY) fail_msg("%s: the first command no longer holds the lock", dir);
}

static int resume_and_wait(pid_t pid)
{
    int status;
    assert_int_equal(kill(pid, SIGCONT), 0);
    assert_int_equal(waitpid(pid, &status, 0), pid);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

static void assert_busy_message(const char *err, const char *dir, pid_t holder)
{
    char want[512];
    snprintf(want, sizeof want, "ttbi: %s: in use by another ttbi process (pid %ld); wait for it "
             "or choose another directory", dir, (long)holder);
    if (strstr(err, want) == NULL) fail_msg("expected '%s' in:\n%s", want, err);
}

/* Two `ttbi run` of one case into one directory: the second, started while the first holds the
 * directory, exits 2 naming the first's pid; the first completes with the history of a single
 * run, byte for byte, and no temporary file is left. */
static void test_two_runs_into_one_directory(void **state)
{
    (void)state;
    char single[256], dir[256], args[600], err[8192];
    snprintf(single, sizeof single, "%s/run-single", scratch_dir());
    snprintf(dir, sizeof dir, "%s/run-shared", scratch_dir());
    snprintf(args, sizeof args, "run cases/small-system.yaml -o %s --set solver.t_end_s=3", single);
    assert_int_equal(cli_run(args, err, sizeof err), 0);
    assert_int_equal(mkdir(dir, 0777), 0);
    const char *argv[] = {"run", "cases/small-system.yaml", "-o", dir, "--set",
                          "solver.t_end_s=3", NULL};
    pid_t first = start_cli(argv);
    stop_once_it_holds(dir, first);
    snprintf(args, sizeof args, "run cases/small-system.yaml -o %s --set solver.t_end_s=3", dir);
    int second = cli_run(args, err, sizeof err);
    int first_code = resume_and_wait(first);
    assert_int_equal(second, 2);
    assert_busy_message(err, dir, first);
    assert_null(strstr(err, "progress:")); /* refused before its first step */
    assert_int_equal(first_code, 0);
    assert_true(same_file(single, dir, "history.csv"));
    assert_false(cli_temp_file(dir, "history.csv", NULL, 0));
    assert_false(cli_temp_file(dir, "summary.yaml", NULL, 0));
}

/* Two `ttbi sweep` of one study into one directory: the second exits 2 at once (no point run,
 * none failed); the first's sweep.csv is a single sweep's. */
static void test_two_sweeps_into_one_directory(void **state)
{
    (void)state;
    char top[512], study[256], single[256], dir[256], args[800], out[16384];
    assert_non_null(getcwd(top, sizeof top));
    snprintf(study, sizeof study, "%s/study.yaml", scratch_dir());
    FILE *f = fopen(study, "w");
    assert_non_null(f);
    fprintf(f, "base: %s/cases/small-system.yaml\n"
               "set: {solver.t_end_s: 2.0}\n"
               "axes:\n"
               "  - {key: train.speed_km_h, values: [60, 80], name: speed}\n", top);
    fclose(f);
    snprintf(single, sizeof single, "%s/sweep-single", scratch_dir());
    snprintf(dir, sizeof dir, "%s/sweep-shared", scratch_dir());
    snprintf(args, sizeof args, "sweep %s -o %s -j 1", study, single);
    assert_int_equal(cli_run_output(args, out, sizeof out), 0);
    assert_int_equal(mkdir(dir, 0777), 0);
    const char *argv[] = {"sweep", study, "-o", dir, "-j", "1", NULL};
    pid_t first = start_cli(argv);
    stop_once_it_holds(dir, first);
    snprintf(args, sizeof args, "sweep %s -o %s -j 1", study, dir);
    int second = cli_run_output(args, out, sizeof out);
    int first_code = resume_and_wait(first);
    assert_int_equal(second, 2);
    assert_busy_message(out, dir, first);
    assert_null(strstr(out, "failed"));
    assert_null(strstr(out, "points run"));
    assert_int_equal(first_code, 0);
    assert_true(same_file(single, dir, "sweep.csv"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_two_writers_of_one_name_both_commit),
        cmocka_unit_test(test_discarded_file_leaves_nothing),
        cmocka_unit_test(test_lock_refuses_a_second_holder),
        cmocka_unit_test(test_lock_in_a_missing_directory),
        cmocka_unit_test(test_other_writers_respect_the_lock),
        cmocka_unit_test(test_run_into_a_directory_in_use),
        cmocka_unit_test(test_two_runs_into_one_directory),
        cmocka_unit_test(test_two_sweeps_into_one_directory),
    };
    return cmocka_run_group_tests_name("dir_lock", tests, scratch_dir_create, scratch_dir_remove);
}
