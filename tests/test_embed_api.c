/*
 * test_embed_api.c — the embedding API of ttbi.h: version and status names, a case
 * from memory, the observer against history.csv, ttbi_sim_advance in slices against one run,
 * what a second run and mixed calls start from, cancellation by the observer, the last error in
 * the handle, the IDA integrator observed, two simulations in two threads, and a library that
 * prints nothing.
 */
#include <fcntl.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "assert_close.h"
#include "assert_ok.h"
#include "run_dir.h"
#include "scratch_dir.h"
#include "ttbi.h"

static const char *const case_path = "cases/small-system.yaml";

/* What an observer received: times and rows of values, one row per output step. */
typedef struct {
    double *t_s, *values;
    size_t n_rows, cap, n_values;
    size_t stop_at_row; /* return nonzero after this many rows (0: never) */
} series;

static int observe(void *user, double t_s, const double *values, size_t n_values)
{
    series *s = user;
    if (s->n_rows == s->cap) {
        s->cap = s->cap ? 2 * s->cap : 1024;
        s->t_s = realloc(s->t_s, s->cap * sizeof *s->t_s);
        s->values = realloc(s->values, s->cap * n_values * sizeof *s->values);
        assert_non_null(s->t_s);
        assert_non_null(s->values);
    }
    s->n_values = n_values;
    s->t_s[s->n_rows] = t_s;
    memcpy(s->values + s->n_rows * n_values, values, n_values * sizeof *values);
    s->n_rows++;
    return s->stop_at_row != 0 && s->n_rows >= s->stop_at_row;
}

static void series_free(series *s)
{
    free(s->t_s);
    free(s->values);
    memset(s, 0, sizeof *s);
}

static void assert_series_equal(const series *a, const series *b)
{
    assert_int_equal(a->n_rows, b->n_rows);
    assert_int_equal(a->n_values, b->n_values);
    assert_memory_equal(a->t_s, b->t_s, a->n_rows * sizeof *a->t_s);
    assert_memory_equal(a->values, b->values, a->n_rows * a->n_values * sizeof *a->values);
}

static ttbi_case *load(const char *const *overrides, size_t n)
{
    ttbi_case *c;
    ttbi_error err;
    assert_ok(ttbi_case_load(case_path, overrides, n, &c, &err), &err);
    return c;
}

static ttbi_sim *create(const ttbi_case *c, series *s)
{
    ttbi_sim *sim;
    ttbi_error err;
    assert_ok(ttbi_sim_create(c, &sim, &err), &err);
    assert_int_equal(ttbi_sim_set_observer(sim, observe, s, NULL), TTBI_OK);
    return sim;
}

/* One whole run without files, observed into s. */
static void run_observed(const ttbi_case *c, series *s)
{
    ttbi_sim *sim = create(c, s);
    ttbi_error err;
    assert_ok(ttbi_sim_run(sim, NULL, NULL, 0, NULL, NULL, &err), &err);
    ttbi_sim_free(sim);
}

static char *read_file(const char *path, size_t *size)
{
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    fseek(f, 0, SEEK_END);
    *size = (size_t)ftell(f);
    rewind(f);
    char *text = malloc(*size + 1);
    assert_non_null(text);
    assert_int_equal(fread(text, 1, *size, f), *size);
    text[*size] = '\0';
    fclose(f);
    return text;
}

static void test_version_and_status_names(void **state)
{
    (void)state;
    char expected[32];
    snprintf(expected, sizeof expected, "%d.%d.%d", TTBI_VERSION_MAJOR, TTBI_VERSION_MINOR,
             TTBI_VERSION_PATCH);
    assert_string_equal(TTBI_VERSION, expected);
    assert_string_equal(ttbi_version(), expected);
    static const ttbi_status all[] = {TTBI_OK, TTBI_ERR_INPUT, TTBI_ERR_NOMEM, TTBI_ERR_SOLVER,
                                      TTBI_ERR_DIVERGED, TTBI_ERR_IO, TTBI_ERR_CANCELLED};
    for (size_t i = 0; i < sizeof all / sizeof *all; i++) {
        assert_string_not_equal(ttbi_status_name(all[i]), "unknown status");
        for (size_t j = 0; j < i; j++)
            assert_string_not_equal(ttbi_status_name(all[i]), ttbi_status_name(all[j]));
    }
    assert_string_equal(ttbi_status_name(TTBI_ERR_CANCELLED), "cancelled");
    assert_string_equal(ttbi_status_name((ttbi_status)-99), "unknown status");
}

/* The same text from memory and from the file: the same case, the same run bit for bit. */
static void test_case_from_memory_runs_as_from_file(void **state)
{
    (void)state;
    size_t size;
    char *text = read_file(case_path, &size);
    const char *sets[] = {"train.consist.0.count=2"};
    ttbi_case *from_file = load(sets, 1), *from_memory;
    ttbi_error err;
    /* not NUL-terminated: one byte more than the text is never read */
    text[size] = 'X';
    assert_ok(ttbi_case_load_buffer(text, size, "memory.yaml", sets, 1, &from_memory, &err), &err);
    assert_string_equal(ttbi_case_name(from_memory), "small-system");
    series a = {0}, b = {0};
    run_observed(from_file, &a);
    run_observed(from_memory, &b);
    assert_true(a.n_rows > 100);
    assert_series_equal(&a, &b);
    series_free(&a);
    series_free(&b);
    ttbi_case_free(from_file);
    ttbi_case_free(from_memory);
    free(text);
}

static void test_case_from_memory_reports_its_name_and_line(void **state)
{
    (void)state;
    static const char text[] = "name: x\nbridge:\n  spans_m: [32.0\n  girder: {}\n";
    ttbi_case *c = (ttbi_case *)1;
    ttbi_error err;
    ttbi_status st = ttbi_case_load_buffer(text, strlen(text), "host-record-17", NULL, 0, &c, &err);
    assert_int_equal(st, TTBI_ERR_INPUT);
    assert_null(c);
    assert_string_equal(err.file, "host-record-17");
    assert_true(err.line >= 3);
    st = ttbi_case_load_buffer(text, strlen(text), NULL, NULL, 0, &c, &err);
    assert_string_equal(err.file, "<buffer>");
    assert_int_equal(ttbi_case_load_buffer(NULL, 0, NULL, NULL, 0, &c, &err), TTBI_ERR_INPUT);
    assert_string_equal(err.message, "ttbi_case_load_buffer: yaml is NULL");
}

/* The observer receives exactly the rows of history.csv (printed as the file prints them). */
static void test_observer_sees_the_history_rows(void **state)
{
    (void)state;
    char dir[128];
    snprintf(dir, sizeof dir, "%s/embed_api_run", scratch_dir());
    mkdir(dir, 0777);
    ttbi_case *c = load(NULL, 0);
    series s = {0};
    ttbi_sim *sim = create(c, &s);
    ttbi_error err;
    assert_ok(ttbi_sim_run(sim, dir, NULL, 0, NULL, NULL, &err), &err);
    size_t size, n_probes = ttbi_sim_probe_count(sim);
    assert_int_equal(s.n_values, n_probes);
    char path[256];
    snprintf(path, sizeof path, "%s/history.csv", dir);
    char *file = read_file(path, &size);
    char *text = malloc(size + 1), *p = text;
    assert_non_null(text);
    p += sprintf(p, "t_s");
    for (size_t i = 0; i < n_probes; i++) {
        const char *unit = ttbi_sim_probe_unit(sim, i);
        p += sprintf(p, ",%s_%s", ttbi_sim_probe_name(sim, i),
                     !strcmp(unit, "m/s^2") ? "m_s2" : unit);
    }
    p += sprintf(p, "\n");
    for (size_t r = 0; r < s.n_rows && (size_t)(p - text) < size; r++) {
        p += sprintf(p, "%.6f", s.t_s[r]);
        for (size_t i = 0; i < n_probes; i++) p += sprintf(p, ",%.9e", s.values[r * n_probes + i]);
        p += sprintf(p, "\n");
    }
    assert_int_equal((size_t)(p - text), size);
    assert_memory_equal(text, file, size);
    double last[64];
    assert_int_equal(ttbi_sim_probe_values(sim, last, n_probes, NULL), TTBI_OK);
    assert_memory_equal(last, s.values + (s.n_rows - 1) * n_probes, n_probes * sizeof *last);
    assert_int_equal(ttbi_sim_probe_values(sim, last, n_probes + 1, NULL), TTBI_ERR_INPUT);
    assert_null(ttbi_sim_probe_name(sim, n_probes));
    assert_null(ttbi_sim_probe_unit(sim, n_probes));
    free(text);
    free(file);
    series_free(&s);
    ttbi_sim_free(sim);
    ttbi_case_free(c);
    run_dir_remove(dir);
}

static void assert_results_equal(const ttbi_sim *a, const ttbi_sim *b)
{
    ttbi_stats sa = {.size = sizeof sa}, sb = {.size = sizeof sb};
    ttbi_sim_stats(a, &sa, NULL);
    ttbi_sim_stats(b, &sb, NULL);
    assert_int_equal(sa.n_steps_done, sb.n_steps_done);
    assert_int_equal(sa.n_analyses, sb.n_analyses);
    assert_int_equal(sa.n_contact_losses, sb.n_contact_losses);
    for (size_t i = 0; i < ttbi_sim_probe_count(a); i++) {
        ttbi_probe_result ra = {.size = sizeof ra}, rb = {.size = sizeof rb};
        assert_int_equal(ttbi_sim_probe_result(a, i, &ra, NULL), TTBI_OK);
        assert_int_equal(ttbi_sim_probe_result(b, i, &rb, NULL), TTBI_OK);
        assert_memory_equal(&ra.max, &rb.max, 4 * sizeof(double));
    }
}

/* 100 slices of the host's clock (not on step boundaries; outputs every 7 steps, the last step
 * off that grid) give the run's output steps, values and extremes bit for bit. */
static void test_advance_in_slices_equals_one_run(void **state)
{
    (void)state;
    const char *sets[] = {"outputs.every=7"};
    ttbi_case *c = load(sets, 1);
    series whole = {0}, sliced = {0};
    ttbi_sim *a = create(c, &whole), *b = create(c, &sliced);
    ttbi_error err;
    assert_ok(ttbi_sim_run(a, NULL, NULL, 0, NULL, NULL, &err), &err);
    const double t_end_s = ttbi_sim_end_time_s(b);
    assert_close(t_end_s, ttbi_sim_end_time_s(a), 0, 0);
    for (int i = 1; i <= 100; i++) {
        assert_ok(ttbi_sim_advance(b, t_end_s * i / 100.0, &err), &err);
        assert_true(ttbi_sim_time_s(b) <= t_end_s * i / 100.0 + 1e-3);
        assert_true(ttbi_sim_time_s(b) > t_end_s * i / 100.0 - 1e-3 - 1e-12);
    }
    assert_true(whole.n_rows > 500);
    assert_close(whole.t_s[0], 0.0, 0, 0);
    assert_series_equal(&whole, &sliced);
    assert_results_equal(a, b);
    /* beyond the end, or back in time: nothing more */
    assert_ok(ttbi_sim_advance(b, 2 * t_end_s, &err), &err);
    assert_ok(ttbi_sim_advance(b, 1.0, &err), &err);
    assert_int_equal(sliced.n_rows, whole.n_rows);
    series_free(&whole);
    series_free(&sliced);
    ttbi_sim_free(a);
    ttbi_sim_free(b);
    ttbi_case_free(c);
}

/* A run starts over from t = 0, after a run or in the middle of advancing; advancing after a
 * complete run has nothing left to do. */
static void test_second_run_and_mixed_calls_start_over(void **state)
{
    (void)state;
    ttbi_case *c = load(NULL, 0);
    series first = {0}, s = {0};
    run_observed(c, &first);
    ttbi_sim *sim = create(c, &s);
    ttbi_error err;
    assert_ok(ttbi_sim_advance(sim, 1.5, &err), &err);
    assert_close(ttbi_sim_time_s(sim), 1.5, 0, 1e-9);
    size_t rows_advanced = s.n_rows;
    assert_int_equal(rows_advanced, 1501);
    s.n_rows = 0;
    assert_ok(ttbi_sim_run(sim, NULL, NULL, 0, NULL, NULL, &err), &err);
    assert_series_equal(&first, &s);
    s.n_rows = 0;
    assert_ok(ttbi_sim_run(sim, NULL, NULL, 0, NULL, NULL, &err), &err);
    assert_series_equal(&first, &s);
    double t_after_run = ttbi_sim_time_s(sim);
    assert_true(t_after_run >= ttbi_sim_end_time_s(sim));
    assert_ok(ttbi_sim_advance(sim, t_after_run, &err), &err);
    assert_int_equal(s.n_rows, first.n_rows);
    series_free(&first);
    series_free(&s);
    ttbi_sim_free(sim);
    ttbi_case_free(c);
}

/* The observer stops the run at the output step it said stop, with no step after; a later
 * advance continues from there to the run's own results. */
static void test_cancel_from_the_observer(void **state)
{
    (void)state;
    const char *sets[] = {"outputs.every=5"};
    ttbi_case *c = load(sets, 1);
    series whole = {0}, s = {.stop_at_row = 40};
    run_observed(c, &whole);
    ttbi_sim *sim = create(c, &s);
    ttbi_error err;
    assert_int_equal(ttbi_sim_run(sim, NULL, NULL, 0, NULL, NULL, &err), TTBI_ERR_CANCELLED);
    assert_int_equal(s.n_rows, 40);
    ttbi_stats st = {.size = sizeof st};
    ttbi_sim_stats(sim, &st, NULL);
    assert_int_equal(st.n_steps_done, 39 * 5); /* rows at steps 0, 5, …, 195 */
    assert_close(ttbi_sim_time_s(sim), 0.195, 0, 1e-12);
    assert_non_null(strstr(err.message, "cancelled by the observer at t = 0.195"));
    assert_string_equal(ttbi_sim_last_error(sim)->message, err.message);
    s.stop_at_row = 0;
    assert_ok(ttbi_sim_advance(sim, ttbi_sim_end_time_s(sim), &err), &err);
    assert_string_equal(ttbi_sim_last_error(sim)->message, "");
    assert_series_equal(&whole, &s);
    /* cancelled in the static equilibrium's output step: no step at all */
    series first = {.stop_at_row = 1};
    ttbi_sim *early = create(c, &first);
    assert_int_equal(ttbi_sim_advance(early, 1.0, &err), TTBI_ERR_CANCELLED);
    ttbi_sim_stats(early, &st, NULL);
    assert_int_equal(st.n_steps_done, 0);
    ttbi_sim_free(early);
    series_free(&first);
    series_free(&whole);
    series_free(&s);
    ttbi_sim_free(sim);
    ttbi_case_free(c);
}

static void test_errors_are_kept_in_the_handle(void **state)
{
    (void)state;
    ttbi_case *c = load(NULL, 0);
    series s = {0};
    ttbi_sim *sim = create(c, &s);
    ttbi_error err;
    assert_int_equal(ttbi_sim_advance(sim, -1.0, &err), TTBI_ERR_INPUT);
    assert_non_null(strstr(err.message, "t_s = -1"));
    assert_string_equal(ttbi_sim_last_error(sim)->message, err.message);
    assert_int_equal(ttbi_sim_advance(sim, 0.01, NULL), TTBI_OK);
    assert_string_equal(ttbi_sim_last_error(sim)->message, "");
    assert_int_equal(ttbi_sim_advance(NULL, 0.01, &err), TTBI_ERR_INPUT);
    assert_int_equal(ttbi_sim_run(NULL, NULL, NULL, 0, NULL, NULL, &err), TTBI_ERR_INPUT);
    assert_int_equal(ttbi_sim_set_observer(NULL, observe, &s, NULL), TTBI_ERR_INPUT);
    assert_null(ttbi_sim_last_error(NULL));
    ttbi_sim *none = sim;
    assert_int_equal(ttbi_sim_create(NULL, &none, &err), TTBI_ERR_INPUT);
    assert_null(none); /* *out is NULL on error */
    ttbi_sim_free(sim);
    /* the IDA integrator runs whole only */
    const char *ida[] = {"solver.integrator=ida"};
    ttbi_case *c_ida = load(ida, 1);
    sim = create(c_ida, &s);
    assert_int_equal(ttbi_sim_advance(sim, 0.01, &err), TTBI_ERR_INPUT);
    assert_non_null(strstr(err.message, "Newmark only"));
    ttbi_sim_free(sim);
    ttbi_case_free(c_ida);
    series_free(&s);
    ttbi_case_free(c);
}

/* The IDA integrator (whole runs only) reaches the observer too, at the same output times. */
static void test_ida_run_is_observed(void **state)
{
    (void)state;
    const char *newmark[] = {"solver.t_end_s=0.2", "outputs.every=10"};
    const char *ida[] = {"solver.t_end_s=0.2", "outputs.every=10", "solver.integrator=ida"};
    ttbi_case *c_newmark = load(newmark, 2), *c_ida = load(ida, 3);
    series a = {0}, b = {0};
    run_observed(c_newmark, &a);
    run_observed(c_ida, &b);
    assert_int_equal(a.n_rows, 21);
    assert_int_equal(b.n_rows, a.n_rows);
    for (size_t r = 0; r < a.n_rows; r++) {
        assert_close(b.t_s[r], a.t_s[r], 0, 1e-9);
        assert_close(b.values[r * b.n_values], a.values[r * a.n_values], 1e-2, 1e-6);
    }
    series_free(&a);
    series_free(&b);
    ttbi_case_free(c_newmark);
    ttbi_case_free(c_ida);
}

typedef struct {
    const ttbi_case *c;
    series s;
} job;

static void *run_job(void *arg)
{
    job *j = arg;
    ttbi_sim *sim;
    if (ttbi_sim_create(j->c, &sim, NULL) != TTBI_OK) return NULL;
    ttbi_sim_set_observer(sim, observe, &j->s, NULL);
    if (ttbi_sim_run(sim, NULL, NULL, 0, NULL, NULL, NULL) != TTBI_OK) j->s.n_rows = 0;
    ttbi_sim_free(sim);
    return NULL;
}

/* Two simulations (one PSD irregularity each, from one shared case) in two threads at once
 * give the results of the same runs one after the other, bit for bit. */
static void test_two_threads_match_one_after_the_other(void **state)
{
    (void)state;
    ttbi_case *c;
    ttbi_error err;
    assert_ok(ttbi_case_load("tests/data/case_psd.yaml", NULL, 0, &c, &err), &err);
    job alone = {.c = c}, again = {.c = c}, a = {.c = c}, b = {.c = c};
    run_job(&alone);
    run_job(&again);
    pthread_t ta, tb;
    assert_int_equal(pthread_create(&ta, NULL, run_job, &a), 0);
    assert_int_equal(pthread_create(&tb, NULL, run_job, &b), 0);
    pthread_join(ta, NULL);
    pthread_join(tb, NULL);
    assert_true(alone.s.n_rows > 100);
    assert_series_equal(&alone.s, &again.s);
    assert_series_equal(&alone.s, &a.s);
    assert_series_equal(&alone.s, &b.s);
    series_free(&alone.s);
    series_free(&again.s);
    series_free(&a.s);
    series_free(&b.s);
    ttbi_case_free(c);
}

/* stdout and stderr sent to files around everything the library does, then put back. */
static void test_the_library_prints_nothing(void **state)
{
    (void)state;
    char dir[128], out_path[128], err_path[128];
    snprintf(dir, sizeof dir, "%s/embed_api_quiet", scratch_dir());
    snprintf(out_path, sizeof out_path, "%s/embed_api_stdout.txt", scratch_dir());
    snprintf(err_path, sizeof err_path, "%s/embed_api_stderr.txt", scratch_dir());
    mkdir(dir, 0777);
    fflush(stdout);
    fflush(stderr);
    int saved_out = dup(1), saved_err = dup(2);
    int out = open(out_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    int err_fd = open(err_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    assert_true(saved_out >= 0 && saved_err >= 0 && out >= 0 && err_fd >= 0);
    dup2(out, 1);
    dup2(err_fd, 2);
    ttbi_case *c = NULL, *bad = NULL;
    ttbi_sim *sim = NULL;
    ttbi_error err;
    double f_Hz[3];
    size_t n_modes = 0;
    ttbi_status st = ttbi_case_load(case_path, NULL, 0, &c, &err);
    ttbi_status st_bad = ttbi_case_load_buffer("name: [", 7, "bad", NULL, 0, &bad, &err);
    if (st == TTBI_OK) st = ttbi_sim_create(c, &sim, &err);
    if (st == TTBI_OK) st = ttbi_sim_run(sim, dir, NULL, 0, NULL, NULL, &err);
    if (st == TTBI_OK) st = ttbi_sim_run(sim, NULL, NULL, 0, NULL, NULL, &err);
    ttbi_status st_neg = sim ? ttbi_sim_advance(sim, -1.0, &err) : TTBI_OK;
    if (st == TTBI_OK) st = ttbi_irregularity_write(c, dir, &err);
    if (st == TTBI_OK) st = ttbi_bridge_modes(c, 3, f_Hz, NULL, &n_modes, dir, &err);
    ttbi_sim_free(sim);
    ttbi_case_free(c);
    fflush(stdout);
    fflush(stderr);
    dup2(saved_out, 1);
    dup2(saved_err, 2);
    close(saved_out);
    close(saved_err);
    close(out);
    close(err_fd);
    assert_ok(st, &err);
    assert_int_equal(st_bad, TTBI_ERR_INPUT);
    assert_int_equal(st_neg, TTBI_ERR_INPUT);
    assert_int_equal(n_modes, 3);
    struct stat so, se;
    assert_int_equal(stat(out_path, &so), 0);
    assert_int_equal(stat(err_path, &se), 0);
    assert_int_equal(so.st_size, 0);
    assert_int_equal(se.st_size, 0);
    char path[256];
    snprintf(path, sizeof path, "%s/mode_shapes.csv", dir);
    remove(path);
    run_dir_remove(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_version_and_status_names),
        cmocka_unit_test(test_case_from_memory_runs_as_from_file),
        cmocka_unit_test(test_case_from_memory_reports_its_name_and_line),
        cmocka_unit_test(test_observer_sees_the_history_rows),
        cmocka_unit_test(test_advance_in_slices_equals_one_run),
        cmocka_unit_test(test_second_run_and_mixed_calls_start_over),
        cmocka_unit_test(test_cancel_from_the_observer),
        cmocka_unit_test(test_errors_are_kept_in_the_handle),
        cmocka_unit_test(test_ida_run_is_observed),
        cmocka_unit_test(test_two_threads_match_one_after_the_other),
        cmocka_unit_test(test_the_library_prints_nothing),
    };
    return cmocka_run_group_tests_name("embed_api", tests, scratch_dir_create, scratch_dir_remove);
}
