/*
 * bench.c — the benchmark suite of ttbi (tests/bench/README.md): `make bench`.
 *
 * Runs, each in its own child process pinned to one CPU (so that each peak RSS is its own and
 * the run uses one core), each through ttbi_sim_run:
 *   - the small system and the full Yellow River case;
 *   - the Yellow River case over half its steps (is the memory flat in the number of steps?);
 *   - the Yellow River case again, capturing 8 matrices along the run (with b = A x of their
 *     step) through the progress callback, and again with KLU's own Common.scale = 2;
 *   - scaled variants of the Yellow River case for a fixed number of steps with the front of the
 *     train on the bridge: track length ×1, ×2, ×4 (approaches lengthened, 30 wagons),
 *     10, 30, 60, 120 wagons (track ×1), and contact windows of 1, 2.5, 5, 10 m.
 * For every run: model size, the per-step split of ttbi_stats, and the overhead factor
 *   time per step / (one klu_l_refactor + one klu_l_solve of the run's final matrix),
 * both timed in the same process.  On the captured matrices the linear solvers and their options
 * are timed side by side (solver_options.c); the matrices are exported in Matrix Market format
 * and, when Octave is installed, timed with A\b (octave_backslash.m).  Then the cost per step is
 * fitted against DOFs and wheels (least squares in log-log), and the targets are printed
 * as met / not met.  Nothing asserts: the exit status is 0 whenever the report was written.
 *
 *   build/bench/ttbi_bench [-o REPORT] [--cases DIR] [--steps N] [--quick] [--keep]
 *                          [--octave-script PATH]
 */
#define _GNU_SOURCE /* sched_setaffinity, CPU_SET */
#include <errno.h>
#include <ftw.h>
#include <math.h>
#include <sched.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/utsname.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cholmod.h>
#include <klu.h>

#include "bench.h"
#include "case/case.h"
#include "output/matrix_market.h"
#include "solve/newmark.h"
#include "solve/simulation.h"
#include "assemble/system.h"
#include "ttbi.h"

enum {
    MAX_OVERRIDES = 16,
    MAX_CAPTURE = 8,
    MAX_VARIANTS = 24,
    ISOLATED_REPS = 201,  /* repetitions of each isolated timing (median) */
    OPTION_REPS = 40      /* per matrix and operation in the side-by-side table */
};

/* The performance targets (README "Performance"). */
static const double target_overhead = 1.3;
static const double target_exponent = 1.1;
static const double target_naive_ratio = 2.0;
static const double target_octave_ratio = 5.0;
static const double target_wall_s = 60.0;
static const double target_rss_mb = 200.0;
static const double target_rss_growth = 0.05; /* "flat": < 5 % more with twice the steps */

typedef struct {
    char label[48];
    char case_path[256];
    char overrides[MAX_OVERRIDES][128];
    int n_overrides;
    int capture;           /* capture matrices, time the solver options, export them */
    int klu_scale;         /* ≠ 0: set Common.scale of the run's KLU to this after creation */
} variant;

typedef struct {
    int ok;
    char error[1200];
    ttbi_stats st;
    double dt_s;
    double create_s;             /* ttbi_case_load + ttbi_sim_create */
    double run_cpu_s;            /* user + system CPU time of ttbi_sim_run */
    long rss_created_kb;         /* peak RSS of the child after ttbi_sim_create (kB) */
    long rss_now_created_kb;     /* its resident set then (/proc/self/statm) */
    long rss_run_kb;             /* peak RSS of the child right after ttbi_sim_run */
    long rss_now_run_kb;         /* its resident set then */
    long rss_process_kb;         /* peak RSS of the whole child (wait4), comparisons included */
    int cpu;                     /* the CPU the child was pinned to (−1: not pinned) */
    /* isolated timings on the run's final matrix and state, µs (medians) */
    double iso_analyze_us, iso_factor_us, iso_refactor_us, iso_solve_us, iso_rcond_us;
    double iso_history_us, iso_multiply_us, iso_fused_us, iso_fill_us, iso_pattern_us;
    long final_nnz, final_nnz_lu;
    /* matrices captured during the run and the solver table on them */
    int n_captured;
    long captured_step[MAX_CAPTURE], captured_n[MAX_CAPTURE], captured_nnz[MAX_CAPTURE];
    int n_rows;
    solver_row rows[BENCH_MAX_SOLVER_ROWS];
    int n_probes;
    double probe_abs_max[CASE_MAX_PROBES]; /* per-probe |max| of the run, to compare runs */
    int exported;                /* Matrix Market files written */
    char export_error[256];
} variant_result;

typedef struct {
    double build_us, solve_us, max_residual;
    double sym_solve_us, sym_max_residual;   /* on (A + A')/2 */
    int n, n_sym, ran;
    char type[64], sym_type[64];             /* what backslash detected */
    char version[64];
    char why_not[256];
} octave_result;

/* snprintf that may truncate quietly (the messages here are bounded by their buffers). */
#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
static void format_into(char *buf, size_t size, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, size, fmt, ap);
    va_end(ap);
}

/* ---- the report: the terminal and build/bench/report.txt ------------------------------------ */

static FILE *report_file;

#if defined(__GNUC__)
__attribute__((format(printf, 1, 2)))
#endif
static void out(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vprintf(fmt, ap);
    va_end(ap);
    if (report_file) {
        va_start(ap, fmt);
        vfprintf(report_file, fmt, ap);
        va_end(ap);
    }
}

static double per_step(double total, long steps)
{
    return steps > 0 ? total / (double)steps : NAN;
}

/* ---- the child: one run --------------------------------------------------------------------- */

typedef struct {
    ttbi_sim *sim;
    bench_matrix *m;
    int n, max;
} capture;

static void bench_matrix_free(bench_matrix *m)
{
    free(m->P.Ap);
    free(m->P.Ai);
    free(m->Ax);
    free(m->x);
    free(m->b);
    memset(m, 0, sizeof *m);
}

/* Progress callback of ttbi_sim_run: at fractions (k + ½)/max of the run, copy the matrix that
 * was just factored and the step's solution (b = A x is computed after the run). */
static int capture_progress(void *user, double fraction)
{
    capture *cap = user;
    if (cap->n >= cap->max || fraction < ((double)cap->n + 0.5) / (double)cap->max) return 0;
    coupled_system *s = sim_system(cap->sim);
    bench_matrix *m = &cap->m[cap->n];
    const size_t n = (size_t)s->n, nnz = (size_t)s->P.nnz;
    m->P.n = s->P.n;
    m->P.nnz = s->P.nnz;
    m->P.Ap = malloc((n + 1) * sizeof *m->P.Ap);
    m->P.Ai = malloc((nnz ? nnz : 1) * sizeof *m->P.Ai);
    m->Ax = malloc((nnz ? nnz : 1) * sizeof *m->Ax);
    m->x = malloc((n ? n : 1) * sizeof *m->x);
    m->b = malloc((n ? n : 1) * sizeof *m->b);
    if (!m->P.Ap || !m->P.Ai || !m->Ax || !m->x || !m->b) {
        bench_matrix_free(m);
        cap->max = cap->n; /* out of memory: stop capturing */
        return 0;
    }
    memcpy(m->P.Ap, s->P.Ap, (n + 1) * sizeof *m->P.Ap);
    memcpy(m->P.Ai, s->P.Ai, nnz * sizeof *m->P.Ai);
    memcpy(m->Ax, s->Ax, nnz * sizeof *m->Ax);
    memcpy(m->x, sim_displacement(cap->sim), n * sizeof *m->x);
    m->step = lround(fraction * (double)s->n_steps);
    cap->n++;
    return 0;
}

/* Pin the calling process to cpu; returns the CPU or −1. */
static int pin_to(int cpu)
{
    if (cpu < 0) return -1;
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET((size_t)cpu, &set);
    return sched_setaffinity(0, sizeof set, &set) == 0 ? cpu : -1;
}

/* The last CPU this process may run on (the children are pinned to it), −1 if unknown. */
static int last_allowed_cpu(void)
{
    cpu_set_t set;
    if (sched_getaffinity(0, sizeof set, &set) != 0) return -1;
    int last = -1;
    for (int i = 0; i < CPU_SETSIZE; i++)
        if (CPU_ISSET((size_t)i, &set)) last = i;
    return last;
}

/* y = M u + C w in one pass over P0 (a candidate for the library: one sweep of the pattern
 * instead of two). */
static void fused_multiply(const coupled_system *s, const double *u, const double *w, double *y)
{
    const csc_pattern *p = &s->P0;
    memset(y, 0, (size_t)p->n * sizeof *y);
    for (idx_t j = 0; j < p->n; j++) {
        const double uj = u[j], wj = w[j];
        for (idx_t q = p->Ap[j]; q < p->Ap[j + 1]; q++)
            y[p->Ai[q]] += s->M0x[q] * uj + s->C0x[q] * wj;
    }
}

/* Timings on the final matrix and state of a finished run (µs, medians of ISOLATED_REPS). */
static void isolated_timings(ttbi_sim *sim, const ttbi_case *c, variant_result *r)
{
    coupled_system *s = sim_system(sim);
    const size_t n = (size_t)s->n;
    const int R = ISOLATED_REPS;
    double *t = malloc((size_t)R * sizeof *t);
    double *b = calloc(n, sizeof *b), *rhs = calloc(n, sizeof *rhs);
    double *u = calloc(n, sizeof *u), *w = calloc(n, sizeof *w), *y = calloc(n, sizeof *y);
    klu_l_common common;
    klu_l_defaults(&common);
    common.ordering = 0; /* as klu_solver_init: AMD, no row scaling, BTF */
    common.scale = -1;
    klu_l_symbolic *sym = NULL;
    klu_l_numeric *num = NULL;
    if (!t || !b || !rhs || !u || !w || !y) goto done;
    r->final_nnz = (long)s->P.nnz;
    for (int k = 0; k < R; k++) {
        double t0 = bench_now_s();
        sym = klu_l_analyze(s->P.n, s->P.Ap, s->P.Ai, &common);
        t[k] = bench_now_s() - t0;
        if (sym == NULL) goto done;
        klu_l_free_symbolic(&sym, &common);
    }
    r->iso_analyze_us = 1e6 * bench_median(t, R);
    if ((sym = klu_l_analyze(s->P.n, s->P.Ap, s->P.Ai, &common)) == NULL) goto done;
    for (int k = 0; k < R; k++) {
        if (num) klu_l_free_numeric(&num, &common);
        double t0 = bench_now_s();
        num = klu_l_factor(s->P.Ap, s->P.Ai, s->Ax, sym, &common);
        t[k] = bench_now_s() - t0;
        if (num == NULL) goto done;
    }
    r->iso_factor_us = 1e6 * bench_median(t, R);
    r->final_nnz_lu = (long)(num->lnz + num->unz + num->nzoff);
    for (int k = 0; k < R; k++) {
        double t0 = bench_now_s();
        klu_l_refactor(s->P.Ap, s->P.Ai, s->Ax, sym, num, &common);
        t[k] = bench_now_s() - t0;
    }
    r->iso_refactor_us = 1e6 * bench_median(t, R);
    csc_multiply(&s->P, s->Ax, sim_displacement(sim), b);
    for (int k = 0; k < R; k++) {
        memcpy(rhs, b, n * sizeof *rhs);
        double t0 = bench_now_s();
        klu_l_solve(sym, num, s->P.n, 1, rhs, &common);
        t[k] = bench_now_s() - t0;
    }
    r->iso_solve_us = 1e6 * bench_median(t, R);
    for (int k = 0; k < R; k++) {
        double t0 = bench_now_s();
        klu_l_rcond(sym, num, &common);
        t[k] = bench_now_s() - t0;
    }
    r->iso_rcond_us = 1e6 * bench_median(t, R);
    /* the pieces of "refill": Newmark history vectors, M u + C w, system_fill */
    newmark nm;
    newmark_init(&nm, c->solver.dt_s, c->solver.beta, c->solver.gamma);
    for (int k = 0; k < R; k++) {
        double t0 = bench_now_s();
        newmark_history(&nm, (long)n, sim_displacement(sim), sim_velocity(sim),
                        sim_acceleration(sim), u, w);
        t[k] = bench_now_s() - t0;
    }
    r->iso_history_us = 1e6 * bench_median(t, R);
    for (int k = 0; k < R; k++) {
        double t0 = bench_now_s();
        csc_multiply(&s->P0, s->M0x, u, y);
        csc_multiply(&s->P0, s->C0x, w, rhs);
        t[k] = bench_now_s() - t0;
    }
    r->iso_multiply_us = 1e6 * bench_median(t, R);
    for (int k = 0; k < R; k++) {
        double t0 = bench_now_s();
        fused_multiply(s, u, w, y);
        t[k] = bench_now_s() - t0;
    }
    r->iso_fused_us = 1e6 * bench_median(t, R);
    for (int k = 0; k < R; k++) {
        double t0 = bench_now_s();
        system_fill(s, nm.a0, nm.a1, y); /* the same values again: the wheels have not moved */
        t[k] = bench_now_s() - t0;
    }
    r->iso_fill_us = 1e6 * bench_median(t, R);
    /* last, as it resets the values: a pattern update (windows, pattern, klu_analyze) */
    const int R_pattern = 21;
    ttbi_error err;
    for (int k = 0; k < R_pattern; k++) {
        double t0 = bench_now_s();
        ttbi_status st = system_pattern_update(s, &err);
        if (st == TTBI_OK) st = klu_solver_analyze(sim_klu(sim), &s->P, &err);
        t[k] = bench_now_s() - t0;
        if (st != TTBI_OK) goto done;
    }
    r->iso_pattern_us = 1e6 * bench_median(t, R_pattern);
done:
    if (num) klu_l_free_numeric(&num, &common);
    if (sym) klu_l_free_symbolic(&sym, &common);
    free(t);
    free(b);
    free(rhs);
    free(u);
    free(w);
    free(y);
}

/* The resident set now, kB (0 if unknown). */
static long resident_kb(void)
{
    FILE *f = fopen("/proc/self/statm", "r");
    long size = 0, resident = 0;
    if (f == NULL) return 0;
    if (fscanf(f, "%ld %ld", &size, &resident) != 2) resident = 0;
    fclose(f);
    return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

static double cpu_time_s(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return (double)ru.ru_utime.tv_sec + 1e-6 * (double)ru.ru_utime.tv_usec +
           (double)ru.ru_stime.tv_sec + 1e-6 * (double)ru.ru_stime.tv_usec;
}

static long peak_kb(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return ru.ru_maxrss; /* kB on Linux */
}

/* A_<k>.mtx and b_<k>.mtx for every captured matrix, in dir. */
static int export_matrices(const bench_matrix *m, int n, const char *dir, char *why, size_t size)
{
    if (mkdir(dir, 0700) != 0 && errno != EEXIST) {
        format_into(why, size, "%s: %s", dir, strerror(errno));
        return 0;
    }
    for (int k = 0; k < n; k++) {
        char path[1200];
        ttbi_error err;
        format_into(path, sizeof path, "%s/A_%02d.mtx", dir, k);
        ttbi_status st = matrix_market_write_csc(path, &m[k].P, m[k].Ax, &err);
        if (st == TTBI_OK) {
            format_into(path, sizeof path, "%s/b_%02d.mtx", dir, k);
            st = matrix_market_write_vector(path, m[k].P.n, m[k].b, &err);
        }
        if (st != TTBI_OK) {
            ttbi_error_format(&err, why, size);
            return 0;
        }
    }
    return 1;
}

static void child_run(const variant *v, int index, const char *work_dir, int cpu,
                      variant_result *r)
{
    memset(r, 0, sizeof *r);
    r->cpu = pin_to(cpu);
    const char *ov[MAX_OVERRIDES];
    for (int i = 0; i < v->n_overrides; i++) ov[i] = v->overrides[i];
    ttbi_case *c = NULL;
    ttbi_sim *sim = NULL;
    ttbi_error err;
    bench_matrix m[MAX_CAPTURE];
    memset(m, 0, sizeof m);
    capture cap = {NULL, m, 0, v->capture ? MAX_CAPTURE : 0};
    char dir[1100];
    format_into(dir, sizeof dir, "%s/run-%02d", work_dir, index);
    double t0 = bench_now_s();
    ttbi_status st = ttbi_case_load(v->case_path, ov, (size_t)v->n_overrides, &c, &err);
    if (st == TTBI_OK) st = ttbi_sim_create(c, &sim, &err);
    r->create_s = bench_now_s() - t0;
    r->rss_created_kb = peak_kb();
    r->rss_now_created_kb = resident_kb();
    if (st == TTBI_OK && mkdir(dir, 0700) != 0) {
        format_into(r->error, sizeof r->error, "%s: %s", dir, strerror(errno));
        goto done;
    }
    cap.sim = sim;
    if (st == TTBI_OK && v->klu_scale != 0) sim_klu(sim)->common.scale = v->klu_scale;
    double cpu0 = cpu_time_s();
    if (st == TTBI_OK)
        st = ttbi_sim_run(sim, dir, ov, (size_t)v->n_overrides, capture_progress, &cap, &err);
    r->run_cpu_s = cpu_time_s() - cpu0;
    if (st != TTBI_OK) {
        char msg[1200];
        ttbi_error_format(&err, msg, sizeof msg);
        format_into(r->error, sizeof r->error, "%s: %s", ttbi_status_name(st), msg);
        goto done;
    }
    r->st.size = sizeof r->st;
    ttbi_sim_stats(sim, &r->st, NULL);
    r->rss_run_kb = peak_kb();
    r->rss_now_run_kb = resident_kb();
    size_t n_probes = ttbi_sim_probe_count(sim);
    for (size_t i = 0; i < n_probes && i < CASE_MAX_PROBES; i++) {
        ttbi_probe_result pr = {.size = sizeof pr};
        if (ttbi_sim_probe_result(sim, i, &pr, NULL) == TTBI_OK)
            r->probe_abs_max[r->n_probes++] = pr.abs_max;
    }
    r->dt_s = c->solver.dt_s;
    isolated_timings(sim, c, r);
    if (v->capture && cap.n > 0) {
        r->n_captured = cap.n;
        for (int k = 0; k < cap.n; k++) {
            csc_multiply(&m[k].P, m[k].Ax, m[k].x, m[k].b);
            r->captured_step[k] = m[k].step;
            r->captured_n[k] = (long)m[k].P.n;
            r->captured_nnz[k] = (long)m[k].P.nnz;
        }
        r->n_rows = solver_options_run(m, cap.n, OPTION_REPS, r->rows);
        char mm_dir[1100];
        format_into(mm_dir, sizeof mm_dir, "%s/matrices", work_dir);
        r->exported = export_matrices(m, cap.n, mm_dir, r->export_error, sizeof r->export_error);
    }
    r->ok = 1;
done:
    for (int k = 0; k < MAX_CAPTURE; k++) bench_matrix_free(&m[k]);
    ttbi_sim_free(sim);
    ttbi_case_free(c);
}

/* ---- the parent: one child per run ---------------------------------------------------------- */

static int write_all(int fd, const void *buf, size_t size)
{
    const char *p = buf;
    while (size > 0) {
        ssize_t k = write(fd, p, size);
        if (k < 0 && errno == EINTR) continue;
        if (k <= 0) return 0;
        p += k;
        size -= (size_t)k;
    }
    return 1;
}

static size_t read_all(int fd, void *buf, size_t size)
{
    char *p = buf;
    size_t got = 0;
    while (got < size) {
        ssize_t k = read(fd, p + got, size - got);
        if (k < 0 && errno == EINTR) continue;
        if (k <= 0) break;
        got += (size_t)k;
    }
    return got;
}

static void run_variant(const variant *v, int index, const char *work_dir, int cpu,
                        variant_result *r)
{
    memset(r, 0, sizeof *r);
    int fd[2];
    if (pipe(fd) != 0) {
        format_into(r->error, sizeof r->error, "pipe: %s", strerror(errno));
        return;
    }
    fflush(stdout);
    if (report_file) fflush(report_file);
    pid_t pid = fork();
    if (pid < 0) {
        format_into(r->error, sizeof r->error, "fork: %s", strerror(errno));
        close(fd[0]);
        close(fd[1]);
        return;
    }
    if (pid == 0) {
        close(fd[0]);
        variant_result *res = malloc(sizeof *res);
        if (res == NULL) _exit(3);
        child_run(v, index, work_dir, cpu, res);
        int ok = write_all(fd[1], res, sizeof *res);
        _exit(ok ? 0 : 4);
    }
    close(fd[1]);
    size_t got = read_all(fd[0], r, sizeof *r);
    close(fd[0]);
    int status = 0;
    struct rusage ru;
    memset(&ru, 0, sizeof ru);
    while (wait4(pid, &status, 0, &ru) < 0 && errno == EINTR) {}
    if (got != sizeof *r) {
        memset(r, 0, sizeof *r);
        if (WIFSIGNALED(status))
            format_into(r->error, sizeof r->error, "the child process was killed by signal %d",
                     WTERMSIG(status));
        else
            format_into(r->error, sizeof r->error, "the child process ended without a result "
                     "(exit status %d)", WIFEXITED(status) ? WEXITSTATUS(status) : -1);
    }
    r->rss_process_kb = ru.ru_maxrss;
}

/* ---- Octave ---------------------------------------------------------------------------------- */

static int find_program(const char *name, char *path, size_t size)
{
    const char *env = getenv("PATH");
    if (env == NULL) return 0;
    char list[4096];
    format_into(list, sizeof list, "%s", env);
    char *save = NULL;
    for (char *dir = strtok_r(list, ":", &save); dir; dir = strtok_r(NULL, ":", &save)) {
        format_into(path, size, "%s/%s", *dir ? dir : ".", name);
        if (access(path, X_OK) == 0) return 1;
    }
    return 0;
}

static void run_octave(const char *script, const char *mm_dir, int n_matrices, octave_result *o)
{
    memset(o, 0, sizeof *o);
    char prog[1024], cmd[4096];
    int cli = find_program("octave-cli", prog, sizeof prog);
    if (!cli && !find_program("octave", prog, sizeof prog)) {
        format_into(o->why_not, sizeof o->why_not, "Octave is not installed (apt-get install -y "
                 "octave to include it)");
        return;
    }
    if (access(script, R_OK) != 0) {
        format_into(o->why_not, sizeof o->why_not, "%s: %s", script, strerror(errno));
        return;
    }
    format_into(cmd, sizeof cmd, "'%s' --norc --quiet %s '%s' '%s' 7 2>&1", prog,
             cli ? "" : "--no-gui", script, mm_dir);
    FILE *p = popen(cmd, "r");
    if (p == NULL) {
        format_into(o->why_not, sizeof o->why_not, "cannot run %s: %s", prog, strerror(errno));
        return;
    }
    char line[1024], last[256] = "";
    double build = 0.0, solve = 0.0, sym = 0.0;
    while (fgets(line, sizeof line, p)) {
        char key[64];
        long n, nnz;
        double b_us, s_us, res;
        if (sscanf(line, "octave_version %63s", o->version) == 1) continue;
        if (sscanf(line, "octave_backslash %63s %ld %ld %lf %lf %lf %63s", key, &n, &nnz, &b_us,
                   &s_us, &res, o->type) == 7) {
            build += b_us;
            solve += s_us;
            o->max_residual = fmax(o->max_residual, res);
            o->n++;
        } else if (sscanf(line, "octave_symmetric %63s %lf %lf %63s", key, &s_us, &res,
                          o->sym_type) == 4) {
            sym += s_us;
            o->sym_max_residual = fmax(o->sym_max_residual, res);
            o->n_sym++;
        } else if (strncmp(line, "error: ignoring const execution_exception", 41) != 0) {
            format_into(last, sizeof last, "%s", line);
        }
    }
    int status = pclose(p);
    if (o->n > 0) {
        o->build_us = build / o->n;
        o->solve_us = solve / o->n;
        o->ran = o->n == n_matrices;
    }
    if (o->n_sym > 0) o->sym_solve_us = sym / o->n_sym;
    if (!o->ran) {
        last[strcspn(last, "\n")] = '\0';
        format_into(o->why_not, sizeof o->why_not, "Octave timed %d of %d matrices (status %d)%s%s",
                 o->n, n_matrices, status, last[0] ? ": " : "", last);
    }
}

/* ---- helpers of the report ------------------------------------------------------------------ */

/* Least-squares slope of log y against log x. */
static double loglog_slope(const double *x, const double *y, int n)
{
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (int i = 0; i < n; i++) {
        double lx = log(x[i]), ly = log(y[i]);
        sx += lx;
        sy += ly;
        sxx += lx * lx;
        sxy += lx * ly;
    }
    double d = n * sxx - sx * sx;
    return n >= 2 && d != 0.0 ? (n * sxy - sx * sy) / d : NAN;
}

static void cpu_model(char *buf, size_t size)
{
    format_into(buf, size, "unknown");
    FILE *f = fopen("/proc/cpuinfo", "r");
    if (f == NULL) return;
    char line[512];
    while (fgets(line, sizeof line, f))
        if (strncmp(line, "model name", 10) == 0) {
            char *colon = strchr(line, ':');
            if (colon) {
                colon++;
                while (*colon == ' ' || *colon == '\t') colon++;
                colon[strcspn(colon, "\n")] = '\0';
                format_into(buf, size, "%s", colon);
            }
            break;
        }
    fclose(f);
}

static void load_average(char *buf, size_t size)
{
    format_into(buf, size, "unknown");
    FILE *f = fopen("/proc/loadavg", "r");
    if (f == NULL) return;
    double a, b, c;
    if (fscanf(f, "%lf %lf %lf", &a, &b, &c) == 3)
        format_into(buf, size, "%.2f %.2f %.2f", a, b, c);
    fclose(f);
}

static const char *verdict(int met)
{
    return met ? "met" : "not met";
}

static double step_total_us(const variant_result *r)
{
    return 1e6 * per_step(r->st.wall_time_s, r->st.n_steps_done);
}

static double overhead_factor(const variant_result *r)
{
    return step_total_us(r) / (r->iso_refactor_us + r->iso_solve_us);
}

static int remove_entry(const char *path, const struct stat *sb, int flag, struct FTW *ftw)
{
    (void)sb;
    (void)flag;
    (void)ftw;
    return remove(path);
}

/* ---- the runs ------------------------------------------------------------------------------- */

typedef struct {
    const char *report_path;
    const char *cases_dir;
    const char *octave_script;
    long steps;        /* of each scaled variant */
    int quick, keep;
} options;

static void usage(void)
{
    fprintf(stderr, "usage: ttbi_bench [-o REPORT] [--cases DIR] [--steps N] [--quick] [--keep] "
                    "[--octave-script PATH]\n");
}

static int parse_options(int argc, char **argv, options *o)
{
    *o = (options){"build/bench/report.txt", "cases", "tests/bench/octave_backslash.m", 4000, 0, 0};
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "-o") && i + 1 < argc) o->report_path = argv[++i];
        else if (!strcmp(a, "--cases") && i + 1 < argc) o->cases_dir = argv[++i];
        else if (!strcmp(a, "--octave-script") && i + 1 < argc) o->octave_script = argv[++i];
        else if (!strcmp(a, "--steps") && i + 1 < argc) o->steps = atol(argv[++i]);
        else if (!strcmp(a, "--quick")) o->quick = 1;
        else if (!strcmp(a, "--keep")) o->keep = 1;
        else return 0;
    }
    if (o->quick && o->steps == 4000) o->steps = 400;
    return o->steps > 0;
}

static void add_override(variant *v, const char *fmt, double value)
{
    if (v->n_overrides >= MAX_OVERRIDES) return;
    format_into(v->overrides[v->n_overrides++], sizeof v->overrides[0], fmt, value);
}

typedef struct {
    double girder_m, left_m, right_m, dt_s, contact_window_m;
    int wagons;
    int wagon_probe[CASE_MAX_PROBES], n_wagon_probes; /* probes that name a wagon */
} base_case;

static int read_base(const char *path, base_case *b, char *why, size_t size)
{
    ttbi_case *c = NULL;
    ttbi_error err;
    if (ttbi_case_load(path, NULL, 0, &c, &err) != TTBI_OK) {
        ttbi_error_format(&err, why, size);
        return 0;
    }
    b->girder_m = case_girder_length_m(c);
    b->left_m = c->track.approach_left_m;
    b->right_m = c->track.approach_right_m;
    b->dt_s = c->solver.dt_s;
    b->contact_window_m = c->solver.contact_window_m;
    b->wagons = c->train.n_consist > 0 ? c->train.consist[0].count : 0;
    b->n_wagon_probes = 0;
    for (int i = 0; i < c->outputs.n_probes; i++) {
        case_probe_kind k = c->outputs.probes[i].kind;
        if (k == PROBE_CONTACT_FORCE || k == PROBE_CAR_BODY || k == PROBE_BOGIE)
            b->wagon_probe[b->n_wagon_probes++] = i;
    }
    ttbi_case_free(c);
    return 1;
}

/* A scaled Yellow River variant: track × factor (both approaches lengthened in proportion),
 * `wagons` wagons, the front wheel at 0.6 L, `steps` steps; the wagon probes on the middle
 * wagon. */
static variant scaled_variant(const char *path, const base_case *b, double factor, int wagons,
                              long steps)
{
    variant v;
    memset(&v, 0, sizeof v);
    format_into(v.label, sizeof v.label, "YR track x%g, %d wagons", factor, wagons);
    format_into(v.case_path, sizeof v.case_path, "%s", path);
    double track = b->left_m + b->girder_m + b->right_m;
    double extra = (factor - 1.0) * track, share = b->left_m / (b->left_m + b->right_m);
    add_override(&v, "track.approach_left_m=%.6f", b->left_m + share * extra);
    add_override(&v, "track.approach_right_m=%.6f", b->right_m + (1.0 - share) * extra);
    add_override(&v, "train.consist.0.count=%.0f", (double)wagons);
    add_override(&v, "train.start_x_m=%.6f", 0.6 * b->girder_m);
    add_override(&v, "solver.t_end_s=%.9g", (double)steps * b->dt_s);
    for (int i = 0; i < b->n_wagon_probes; i++) { /* the case's probes watch wagon 15 */
        char fmt[64];
        format_into(fmt, sizeof fmt, "outputs.probes.%d.wagon=%%.0f", b->wagon_probe[i]);
        add_override(&v, fmt, (double)(wagons + 1) / 2);
    }
    return v;
}

/* ---- the report ----------------------------------------------------------------------------- */

static void report_header(int cpu)
{
    struct utsname u;
    char model[256];
    cpu_model(model, sizeof model);
    time_t now = time(NULL);
    char date[64];
    strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S %Z", localtime(&now));
    out("ttbi benchmark (make bench) — %s\n", date);
    out("machine: %s, CPU %s, %ld cores online; each run in its own process", 
        uname(&u) == 0 ? u.machine : "unknown", model, sysconf(_SC_NPROCESSORS_ONLN));
    if (cpu >= 0) out(" pinned to CPU %d (one core)\n", cpu);
    else out(" (not pinned)\n");
    char load[64];
    load_average(load, sizeof load);
    out("load average at the start: %s (1, 5, 15 min)\n", load);
    out("libraries: KLU %d.%d.%d, CHOLMOD %d.%d.%d (SuiteSparse headers); compiler %s\n",
        KLU_MAIN_VERSION, KLU_SUB_VERSION, KLU_SUBSUB_VERSION, CHOLMOD_MAIN_VERSION,
        CHOLMOD_SUB_VERSION, CHOLMOD_SUBSUB_VERSION, __VERSION__);
}

static void report_runs(const variant *v, const variant_result *r, int n, long steps)
{
    out("\n1. Runs (ttbi_sim_run; the scaled variants run %ld steps with the front wheel at "
        "x = 0.6 L,\n   on the bridge, by solver.t_end_s instead of past_bridge_m)\n", steps);
    out("  %-36s %7s %6s %8s %9s %7s %8s %8s %7s %8s\n", "case", "DOFs", "wheels", "nnz(A)",
        "nnz(L+U)", "steps", "analyses", "wall s", "cpu s", "peak MB");
    for (int i = 0; i < n; i++) {
        if (!r[i].ok) {
            out("  %-36s failed: %s\n", v[i].label, r[i].error);
            continue;
        }
        const ttbi_stats *s = &r[i].st;
        out("  %-36s %7ld %6ld %8ld %9ld %7ld %8ld %8.3f %7.3f %8.1f\n", v[i].label,
            s->n_dof_total, s->n_wheels, s->nnz_matrix, s->nnz_lu, s->n_steps_done,
            s->n_analyses, s->wall_time_s, r[i].run_cpu_s, (double)r[i].rss_run_kb / 1024.0);
    }
    out("  nnz(A), nnz(L+U): of the final pattern; nnz(L+U) includes KLU's off-diagonal blocks.\n"
        "  cpu s: user + system time of the run (if well below wall s, the process waited for the "
        "CPU);\n  peak MB: ru_maxrss of the child after the run (1 MB = 1024 kB)\n");
    out("\n2. Time per step, us (wall / steps; other = wall − the five parts: Newmark update, "
        "divergence check,\n   pattern updates, static solve, files); isolated = one klu_refactor "
        "+ one klu_solve of the run's\n   final matrix (medians of %d), timed in the same "
        "process; overhead = total / isolated\n", ISOLATED_REPS);
    out("  %-36s %8s %7s %8s %7s %7s %7s %7s %9s %8s\n", "case", "total", "refill", "refactor",
        "solve", "contact", "output", "other", "isolated", "overhead");
    for (int i = 0; i < n; i++) {
        if (!r[i].ok) continue;
        const ttbi_stats *s = &r[i].st;
        long k = s->n_steps_done;
        double tot = step_total_us(&r[i]);
        double parts[5] = {s->time_refill_s, s->time_refactor_s, s->time_solve_s,
                           s->time_contact_s, s->time_output_s};
        double sum = 0;
        for (int j = 0; j < 5; j++) sum += (parts[j] = 1e6 * per_step(parts[j], k));
        out("  %-36s %8.1f %7.1f %8.1f %7.1f %7.1f %7.1f %7.1f %9.1f %8.2f\n", v[i].label, tot,
            parts[0], parts[1], parts[2], parts[3], parts[4], tot - sum,
            r[i].iso_refactor_us + r[i].iso_solve_us, overhead_factor(&r[i]));
    }
}

static void report_refill(const variant *v, const variant_result *r)
{
    if (!r->ok) return;
    const ttbi_stats *s = &r->st;
    out("\n3. The parts of the step, %s, isolated on its final state (us, medians of %d)\n",
        v->label, ISOLATED_REPS);
    out("  refill = Newmark history %.1f + M u + C w on P0 %.1f + system_fill %.1f = %.1f "
        "(in the loop %.1f)\n", r->iso_history_us, r->iso_multiply_us, r->iso_fill_us,
        r->iso_history_us + r->iso_multiply_us + r->iso_fill_us,
        1e6 * per_step(s->time_refill_s, s->n_steps_done));
    out("  M u + C w fused into one pass over P0 (written here, not in the library): %.1f\n",
        r->iso_fused_us);
    out("  refactor %.1f + klu_rcond %.1f = %.1f (in the loop %.1f); solve %.1f (in the loop "
        "%.1f)\n", r->iso_refactor_us, r->iso_rcond_us, r->iso_refactor_us + r->iso_rcond_us,
        1e6 * per_step(s->time_refactor_s, s->n_steps_done), r->iso_solve_us,
        1e6 * per_step(s->time_solve_s, s->n_steps_done));
    out("  klu_analyze %.1f, klu_factor %.1f; %ld analyses + factorisations over %ld steps add "
        "%.1f per step\n", r->iso_analyze_us, r->iso_factor_us, s->n_analyses, s->n_steps_done,
        (r->iso_analyze_us + r->iso_factor_us) * per_step((double)s->n_analyses,
                                                          s->n_steps_done));
    out("  system_pattern_update (windows, pattern from triplets, klu_analyze) %.1f: %.1f per "
        "step\n", r->iso_pattern_us,
        r->iso_pattern_us * per_step((double)s->n_analyses, s->n_steps_done));
}

static double kept_us(const solver_row *row)
{
    return row->refactor_us + row->solve_us;
}

static void report_solvers(const variant_result *r, const octave_result *o)
{
    if (!r->ok || r->n_captured == 0) {
        out("\n4. Linear solvers side by side: not run (no matrices captured)\n");
        return;
    }
    out("\n4. Linear solvers side by side on the same %d matrices, captured during the Yellow "
        "River run at steps", r->n_captured);
    for (int k = 0; k < r->n_captured; k++) out(" %ld", r->captured_step[k]);
    out("\n   (n = %ld, nnz = %ld .. %ld; b = A x of the step).  us: mean over the matrices of "
        "each one's median of %d.\n", r->captured_n[0], r->captured_nnz[0],
        r->captured_nnz[r->n_captured - 1], OPTION_REPS);
    out("   kept = refactor + solve on the kept analysis; naive = analyse + factor + solve every "
        "step.\n");
    out("  %-26s %9s %6s %8s %8s %9s %7s %8s %8s %6s %9s\n", "solver / option", "nnz(L+U)",
        "Mflop", "analyze", "factor", "refactor", "solve", "kept", "naive", "n/k", "residual");
    for (int i = 0; i < r->n_rows; i++) {
        const solver_row *row = &r->rows[i];
        if (!row->ok) {
            out("  %-26s failed\n", row->name);
            continue;
        }
        out("  %-26s %9.0f %6.2f %8.1f %8.1f %9.1f %7.1f %8.1f %8.1f %6.2f %9.1e  %s\n",
            row->name, row->nnz_lu, 1e-6 * row->flops, row->analyze_us, row->factor_us,
            row->refactor_us, row->solve_us,
            kept_us(row), row->naive_us, row->naive_us / kept_us(row), row->max_rel_residual,
            row->note);
    }
    out("  CHOLMOD: nnz(L+U) is 2 nnz(L) - n (supernodal: L as stored); factor = first "
        "cholmod_factorize of a\n  fresh analysis, refactor = cholmod_factorize again on it; "
        "solve = cholmod_solve2 with kept workspace\n");
    if (o->ran)
        out("  %-26s %9s %6s %8s %8s %9s %7.1f %8s %8.1f %6s %9.1e  Octave %s; + sparse() "
            "build %.1f\n", "Octave A\\b (paper's way)", "-", "-", "-", "-", "-", o->solve_us, "-",
            o->solve_us, "-", o->max_residual, o->version, o->build_us);
    else
        out("  %-26s not run: %s\n", "Octave A\\b (paper's way)", o->why_not);
    if (o->ran && o->n_sym > 0)
        out("  %-26s %9s %6s %8s %8s %9s %7.1f %8s %8.1f %6s %9.1e  backslash saw: %s\n",
            "Octave A\\b on (A+A')/2", "-", "-", "-", "-", "-", o->sym_solve_us, "-",
            o->sym_solve_us, "-", o->sym_max_residual, o->sym_type);
    if (o->ran)
        out("  Octave: backslash saw the matrix as exported as %s (it is symmetric only to "
            "round-off), so it\n  factored it by LU; (A+A')/2 is exactly symmetric and takes the "
            "Cholesky path.  Octave's sparse()\n  drops the stored zeros of the pattern window.\n",
            o->type);
    const solver_row *d = &r->rows[0];
    for (int i = 1; i < r->n_rows; i++) {
        const solver_row *row = &r->rows[i];
        if (!row->ok) continue;
        out("  vs the design: %-26s refactor %+6.1f %%, kept step %+6.1f %%, fill %+6.1f %%\n",
            row->name, 100.0 * (row->refactor_us / d->refactor_us - 1.0),
            100.0 * (kept_us(row) / kept_us(d) - 1.0), 100.0 * (row->nnz_lu / d->nnz_lu - 1.0));
    }
    /* the solver: KLU (the design) against the best other solver; then KLU's options */
    int best_other = -1, best_klu = 0;
    for (int i = 1; i < r->n_rows; i++) {
        const solver_row *row = &r->rows[i];
        if (!row->ok) continue;
        if (row->kind != SOLVER_KLU &&
            (best_other < 0 || kept_us(row) < kept_us(&r->rows[best_other])))
            best_other = i;
        if (row->kind == SOLVER_KLU && kept_us(row) < kept_us(&r->rows[best_klu])) best_klu = i;
    }
    if (best_other >= 0) {
        const solver_row *alt = &r->rows[best_other];
        double gain = 1.0 - kept_us(alt) / kept_us(d);
        out("  solver: the best other one, %s, %s the kept step by %.0f %% (%.1f vs %.1f us): %s\n",
            alt->name, gain > 0 ? "shortens" : "lengthens", 100.0 * fabs(gain), kept_us(alt),
            kept_us(d), gain >= 0.25 ? "it wins clearly" : "no clear win, keep KLU");
    }
    if (best_klu > 0) {
        const solver_row *k = &r->rows[best_klu];
        double gain = 1.0 - kept_us(k) / kept_us(d);
        out("  KLU options: the fastest is %s, %.0f %% shorter kept step (%.1f vs %.1f us)%s\n",
            k->name, 100.0 * gain, kept_us(k), kept_us(d),
            gain >= 0.25 ? ": a clear win" : ": under 25 %, not a clear win");
    } else {
        out("  KLU options: the design's options are the fastest measured\n");
    }
}

typedef struct {
    double exponent_dofs, exponent_wheels, exponent_dofs_solver, exponent_wheels_solver;
    int n_track, n_wagons;
} fits;

static void report_scaling(const variant *v, const variant_result *r, const int *track,
                           int n_track, const int *wagons, int n_wagons, fits *f)
{
    double x[MAX_VARIANTS], y[MAX_VARIANTS], z[MAX_VARIANTS];
    int m = 0;
    out("\n5. Cost per step against model size (least squares of log t against log size)\n");
    out("  %-30s %7s %6s %9s %10s %14s\n", "variant", "DOFs", "wheels", "nnz(L+U)", "us/step",
        "refactor+solve");
    for (int i = 0; i < n_track; i++) {
        const variant_result *q = &r[track[i]];
        if (!q->ok) continue;
        x[m] = (double)q->st.n_dof_total;
        y[m] = step_total_us(q);
        z[m] = 1e6 * per_step(q->st.time_refactor_s + q->st.time_solve_s, q->st.n_steps_done);
        out("  %-30s %7ld %6ld %9ld %10.1f %14.1f\n", v[track[i]].label, q->st.n_dof_total,
            q->st.n_wheels, q->st.nnz_lu, y[m], z[m]);
        m++;
    }
    f->n_track = m;
    f->exponent_dofs = loglog_slope(x, y, m);
    f->exponent_dofs_solver = loglog_slope(x, z, m);
    out("  track length x1, x2, x4: t/step ~ DOFs^%.3f (refactor+solve alone: DOFs^%.3f), "
        "%d points\n", f->exponent_dofs, f->exponent_dofs_solver, m);
    m = 0;
    for (int i = 0; i < n_wagons; i++) {
        const variant_result *q = &r[wagons[i]];
        if (!q->ok) continue;
        x[m] = (double)q->st.n_wheels;
        y[m] = step_total_us(q);
        z[m] = 1e6 * per_step(q->st.time_refactor_s + q->st.time_solve_s, q->st.n_steps_done);
        out("  %-30s %7ld %6ld %9ld %10.1f %14.1f\n", v[wagons[i]].label, q->st.n_dof_total,
            q->st.n_wheels, q->st.nnz_lu, y[m], z[m]);
        m++;
    }
    f->n_wagons = m;
    f->exponent_wheels = loglog_slope(x, y, m);
    f->exponent_wheels_solver = loglog_slope(x, z, m);
    out("  10, 30, 60, 120 wagons: t/step ~ wheels^%.3f (refactor+solve alone: wheels^%.3f), "
        "%d points\n", f->exponent_wheels, f->exponent_wheels_solver, m);
}

static void report_what_if(const variant *v, const variant_result *r, const int pair[2][2],
                           const int window[2][4], const double *windows_m)
{
    out("\n6. What-if runs (the library as it is, a setting changed through internal access or "
        "an override)\n");
    out("  KLU Common.scale = 2 (KLU's own default) in the loop, the full Yellow River run, in "
        "turns with the library's scale = -1 (A B A B):\n");
    out("  %-36s %8s %9s %8s %9s %9s\n", "run", "us/step", "refactor", "wall s", "min rcond",
        "B/A step");
    for (int k = 0; k < 2; k++) {
        const variant_result *a = &r[pair[k][0]], *b = &r[pair[k][1]];
        if (!a->ok || !b->ok) {
            out("  pair %d: failed\n", k + 1);
            continue;
        }
        double diff = 0.0;
        for (int i = 0; i < a->n_probes && i < b->n_probes; i++)
            diff = fmax(diff, fabs(b->probe_abs_max[i] - a->probe_abs_max[i]) /
                                  fmax(fabs(a->probe_abs_max[i]), 1e-300));
        for (int j = 0; j < 2; j++) {
            const variant_result *q = j ? b : a;
            out("  %-36s %8.1f %9.1f %8.2f %9.2e", v[pair[k][j]].label, step_total_us(q),
                1e6 * per_step(q->st.time_refactor_s, q->st.n_steps_done), q->st.wall_time_s,
                q->st.min_rcond);
            if (j) out(" %9.3f\n", step_total_us(b) / step_total_us(a));
            else out("\n");
        }
        out("    refactor B/A %.3f; factorisations %ld vs %ld; largest relative change of a "
            "probe's |max|: %.1e\n", b->st.time_refactor_s / a->st.time_refactor_s,
            b->st.n_factorisations, a->st.n_factorisations, diff);
    }
    out("  min rcond is klu_rcond, min/max |U_kk|: a pivot ratio that depends on the scaling, "
        "not a condition number\n");
    out("  contact window (solver.contact_window_m), track x1, 30 wagons, the same steps; best of "
        "2 passes:\n");
    out("  %-10s %9s %9s %8s %9s %8s %8s %8s\n", "window m", "nnz(A)", "nnz(L+U)", "analyses",
        "us/step", "refactor", "refill", "other");
    for (int i = 0; i < 4; i++) {
        const variant_result *q = &r[window[0][i]], *q2 = &r[window[1][i]];
        if (q2->ok && (!q->ok || step_total_us(q2) < step_total_us(q))) q = q2;
        if (!q->ok) {
            out("  %-10g failed: %s\n", windows_m[i], q->error);
            continue;
        }
        const ttbi_stats *s = &q->st;
        double other = s->wall_time_s - s->time_refill_s - s->time_refactor_s - s->time_solve_s -
                       s->time_contact_s - s->time_output_s;
        out("  %-10g %9ld %9ld %8ld %9.1f %8.1f %8.1f %8.1f\n", windows_m[i], s->nnz_matrix,
            s->nnz_lu, s->n_analyses, step_total_us(q),
            1e6 * per_step(s->time_refactor_s, s->n_steps_done),
            1e6 * per_step(s->time_refill_s, s->n_steps_done),
            1e6 * per_step(other, s->n_steps_done));
    }
}

static void report_memory(const variant *v, const variant_result *r, int n, int i_capture)
{
    out("\n7. Memory (kB / 1024; peak = ru_maxrss, resident = /proc/self/statm)\n");
    out("  %-36s %9s %9s %12s %12s %9s\n", "case", "peak MB", "peak MB", "resident MB",
        "resident MB", "process");
    out("  %-36s %9s %9s %12s %12s %9s\n", "", "created", "after run", "created", "after run",
        "peak MB");
    for (int i = 0; i < n; i++)
        if (r[i].ok)
            out("  %-36s %9.1f %9.1f %12.1f %12.1f %9.1f\n", v[i].label,
                (double)r[i].rss_created_kb / 1024.0, (double)r[i].rss_run_kb / 1024.0,
                (double)r[i].rss_now_created_kb / 1024.0, (double)r[i].rss_now_run_kb / 1024.0,
                (double)r[i].rss_process_kb / 1024.0);
    const variant_result *c = &r[i_capture];
    out("  process peak: the whole child, with the timings after the run; \"%s\" also holds "
        "the %d\n  captured matrices (about %.1f MB)\n", v[i_capture].label, c->n_captured,
        c->ok ? (double)c->n_captured * (double)(c->final_nnz * 16 + c->st.n_dof_total * 32) /
                    1048576.0 : 0.0);
}

static void report_targets(const variant_result *full, const variant_result *half,
                           const variant_result *cap, const octave_result *o, const fits *f,
                           int quick)
{
    out("\n8. Targets (measured in this run; nothing is asserted)\n");
    if (full->ok && cap->ok && cap->n_rows > 0 && cap->rows[0].ok) {
        /* the denominator: one refactor + one solve of the matrices the steps factored, captured
         * along the run (the final matrix alone is lighter: most wheels have left the track) */
        double of = step_total_us(cap) / kept_us(&cap->rows[0]);
        out("  overhead factor, Yellow River      %.2f (%.1f us / %.1f us: refactor + solve of the "
            "%d matrices\n    captured along the run)%*s target <= %.1f   %s\n", of,
            step_total_us(cap), kept_us(&cap->rows[0]), cap->n_captured, 14, "", target_overhead,
            verdict(of <= target_overhead));
        out("    against the final matrix only (fewer wheels on the track, hot cache): %.2f "
            "(%.1f us / (%.1f + %.1f us))\n", overhead_factor(full), step_total_us(full),
            full->iso_refactor_us, full->iso_solve_us);
        const ttbi_stats *s = &full->st;
        out("    against the loop's own refactor + solve time: %.2f (%.1f us / %.1f us)\n",
            s->wall_time_s / (s->time_refactor_s + s->time_solve_s), step_total_us(full),
            1e6 * per_step(s->time_refactor_s + s->time_solve_s, s->n_steps_done));
    } else {
        out("  overhead factor, Yellow River      not run\n");
    }
    if (f->n_track >= 2 && f->n_wagons >= 2) {
        int met = f->exponent_dofs <= target_exponent && f->exponent_wheels <= target_exponent;
        out("  linear growth: exponent vs DOFs    %.3f, vs wheels %.3f               target <= %.1f"
            "   %s\n", f->exponent_dofs, f->exponent_wheels, target_exponent, verdict(met));
    } else {
        out("  linear growth                      not run (too few variants finished)\n");
    }
    if (cap->ok && cap->n_rows > 0 && cap->rows[0].ok) {
        const solver_row *d = &cap->rows[0];
        double ratio = d->naive_us / kept_us(d);
        out("  kept analysis vs re-analysing      %.2fx (%.1f vs %.1f us per step)      target >= "
            "%.0fx   %s\n", ratio, kept_us(d), d->naive_us, target_naive_ratio,
            verdict(ratio >= target_naive_ratio));
        if (o->ran) {
            double q = o->solve_us / kept_us(d);
            out("  kept KLU vs Octave A\\b             %.2fx (%.1f vs %.1f us per step)     "
                "target >= %.0fx   %s\n", q, kept_us(d), o->solve_us, target_octave_ratio,
                verdict(q >= target_octave_ratio));
            out("    (the whole ttbi step, %.1f us, vs A\\b alone: %.2fx; vs sparse() + A\\b: "
                "%.2fx;\n    kept KLU vs A\\b on (A+A')/2, Cholesky: %.2fx)\n",
                step_total_us(full), o->solve_us / step_total_us(full),
                (o->solve_us + o->build_us) / step_total_us(full), o->sym_solve_us / kept_us(d));
        } else {
            out("  kept KLU vs Octave A\\b             not run: %s\n", o->why_not);
        }
    } else {
        out("  kept analysis vs re-analysing      not run\n  kept KLU vs Octave A\\b             "
            "not run\n");
    }
    if (full->ok) {
        out("  full Yellow River run, one core    %.2f s (%ld steps)%s                 target <= "
            "%.0f s   %s\n", full->st.wall_time_s, full->st.n_steps_done,
            quick ? " QUICK: not the full run" : "", target_wall_s,
            quick ? "not run" : verdict(full->st.wall_time_s <= target_wall_s));
        double mb = (double)full->rss_run_kb / 1024.0;
        if (half->ok) {
            double growth = (double)full->rss_run_kb / (double)half->rss_run_kb - 1.0;
            int met = mb < target_rss_mb && growth <= target_rss_growth;
            out("  peak memory, flat in steps         %.1f MB (%ld steps) vs %.1f MB (%ld steps): "
                "%+.1f %%   target < %.0f MB, < +%.0f %%   %s\n", mb, full->st.n_steps_done,
                (double)half->rss_run_kb / 1024.0, half->st.n_steps_done, 100.0 * growth,
                target_rss_mb, 100.0 * target_rss_growth, verdict(met));
        } else {
            out("  peak memory                        %.1f MB; flatness not run\n", mb);
        }
    }
}

int main(int argc, char **argv)
{
    options opt;
    if (!parse_options(argc, argv, &opt)) {
        usage();
        return 2;
    }
    char dir_of_report[1024];
    format_into(dir_of_report, sizeof dir_of_report, "%s", opt.report_path);
    char *slash = strrchr(dir_of_report, '/');
    if (slash) {
        *slash = '\0';
        mkdir(dir_of_report, 0755);
    }
    report_file = fopen(opt.report_path, "w");
    if (report_file == NULL)
        fprintf(stderr, "ttbi_bench: cannot write %s: %s (printing only)\n", opt.report_path,
                strerror(errno));
    const char *tmp = getenv("TMPDIR");
    char work_dir[1024];
    format_into(work_dir, sizeof work_dir, "%s/ttbi-bench-XXXXXX", tmp && *tmp ? tmp : "/tmp");
    if (mkdtemp(work_dir) == NULL) {
        fprintf(stderr, "ttbi_bench: cannot create %s: %s\n", work_dir, strerror(errno));
        return 1;
    }
    char small_path[512], yr_path[512], why[1200];
    format_into(small_path, sizeof small_path, "%s/small-system.yaml", opt.cases_dir);
    format_into(yr_path, sizeof yr_path, "%s/yellow-river.yaml", opt.cases_dir);
    base_case base;
    if (!read_base(yr_path, &base, why, sizeof why)) {
        fprintf(stderr, "ttbi_bench: %s\n", why);
        return 1;
    }
    const int cpu = last_allowed_cpu();
    report_header(cpu);
    fflush(stdout);

    variant v[MAX_VARIANTS];
    memset(v, 0, sizeof v);
    int n = 0;
    const char *yr = opt.quick ? "Yellow River (QUICK: 3 s)" : "Yellow River";
    format_into(v[n].label, sizeof v[n].label, "small system");
    format_into(v[n++].case_path, sizeof v[0].case_path, "%s", small_path);
    const int i_full = n;
    format_into(v[n].label, sizeof v[n].label, "%s", yr);
    format_into(v[n].case_path, sizeof v[0].case_path, "%s", yr_path);
    if (opt.quick) add_override(&v[n], "solver.t_end_s=%g", 3.0);
    n++;
    /* the same run with KLU's own default Common.scale = 2 (row scaling), twice, in turns with
     * the library's default (scale = -1): A B A B */
    int pair[2][2];
    pair[0][0] = i_full;
    for (int k = 0; k < 2; k++) {
        if (k == 1) {
            pair[1][0] = n;
            v[n] = v[i_full];
            format_into(v[n++].label, sizeof v[0].label, "%s (2nd)", opt.quick ? "YR QUICK" : yr);
        }
        pair[k][1] = n;
        v[n] = v[i_full];
        format_into(v[n].label, sizeof v[n].label, "%s, KLU scale=2%s",
                    opt.quick ? "YR QUICK" : yr, k ? " (2nd)" : "");
        v[n++].klu_scale = 2;
    }
    const int i_half = n;
    format_into(v[n].label, sizeof v[n].label, "%s, half the steps", opt.quick ? "YR QUICK" : yr);
    format_into(v[n++].case_path, sizeof v[0].case_path, "%s", yr_path);
    const int i_capture = n;
    v[n] = v[i_full];
    format_into(v[n].label, sizeof v[n].label, "%s, capturing", opt.quick ? "YR QUICK" : yr);
    v[n++].capture = 1;
    const double factors[3] = {1.0, 2.0, 4.0};
    const int counts[4] = {10, 30, 60, 120};
    int track[3], wagons[4];
    for (int i = 0; i < 3; i++) {
        track[i] = n;
        v[n++] = scaled_variant(yr_path, &base, factors[i], 30, opt.steps);
    }
    for (int i = 0; i < 4; i++) {
        if (counts[i] == 30) {
            wagons[i] = track[0];
            continue;
        }
        wagons[i] = n;
        v[n++] = scaled_variant(yr_path, &base, 1.0, counts[i], opt.steps);
    }
    /* the contact-window sweep, two passes (the default window's first pass is track x1) */
    const double windows_m[4] = {1.0, 2.5, 5.0, 10.0};
    int window[2][4];
    for (int pass = 0; pass < 2; pass++)
        for (int i = 0; i < 4; i++) {
            if (pass == 0 && windows_m[i] == base.contact_window_m) {
                window[pass][i] = track[0];
                continue;
            }
            window[pass][i] = n;
            v[n] = scaled_variant(yr_path, &base, 1.0, 30, opt.steps);
            format_into(v[n].label, sizeof v[n].label, "YR x1, 30 wagons, window %g m%s",
                        windows_m[i], pass ? " (2)" : "");
            add_override(&v[n++], "solver.contact_window_m=%g", windows_m[i]);
        }

    variant_result *r = calloc((size_t)n, sizeof *r);
    if (r == NULL) return 1;
    for (int i = 0; i < n; i++) {
        if (i == i_half) {
            long steps = r[i_full].ok ? r[i_full].st.n_steps_done : (long)(30.0 / base.dt_s);
            add_override(&v[i], "solver.t_end_s=%.9g", 0.5 * (double)steps * base.dt_s);
        }
        fprintf(stderr, "ttbi_bench: running %s ...", v[i].label);
        double t0 = bench_now_s();
        run_variant(&v[i], i, work_dir, cpu, &r[i]);
        fprintf(stderr, " %s in %.1f s\n", r[i].ok ? "done" : "FAILED", bench_now_s() - t0);
        if (!r[i].ok) fprintf(stderr, "ttbi_bench:   %s\n", r[i].error);
    }
    octave_result oct;
    memset(&oct, 0, sizeof oct);
    char mm_dir[1100];
    format_into(mm_dir, sizeof mm_dir, "%s/matrices", work_dir);
    if (r[i_capture].ok && r[i_capture].exported) {
        fprintf(stderr, "ttbi_bench: Octave A\\b on the exported matrices ...\n");
        run_octave(opt.octave_script, mm_dir, r[i_capture].n_captured, &oct);
    } else {
        format_into(oct.why_not, sizeof oct.why_not, "no matrices exported%s%s",
                    r[i_capture].export_error[0] ? ": " : "", r[i_capture].export_error);
    }

    report_runs(v, r, n, opt.steps);
    report_refill(&v[i_full], &r[i_full]);
    report_solvers(&r[i_capture], &oct);
    fits f;
    memset(&f, 0, sizeof f);
    report_scaling(v, r, track, 3, wagons, 4, &f);
    report_what_if(v, r, pair, window, windows_m);
    report_memory(v, r, n, i_capture);
    report_targets(&r[i_full], &r[i_half], &r[i_capture], &oct, &f, opt.quick);
    char load[64];
    load_average(load, sizeof load);
    out("\nload average at the end: %s\n", load);
    if (opt.keep) out("\nkept: %s (runs and Matrix Market files)\n", work_dir);
    else nftw(work_dir, remove_entry, 16, FTW_DEPTH | FTW_PHYS);
    fflush(stdout);
    if (report_file) {
        fclose(report_file);
        fprintf(stderr, "ttbi_bench: report written to %s\n", opt.report_path);
    }
    free(r);
    return 0;
}
