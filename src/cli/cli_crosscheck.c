/*
 * cli_crosscheck.c — `ttbi crosscheck CASE -o DIR`: the same case integrated by Newmark and by
 * SUNDIALS IDA (README "Verification"); per probe the peak of each, the difference of the peaks and
 * the RMS difference of the histories relative to the peak.  Exit 1 if a tolerance is exceeded.
 * Each run writes its files (DIR/newmark, DIR/ida) as `ttbi run` does; the histories are compared
 * as the observer (ttbi_sim_set_observer) received them, in full precision, not read back.
 *
 * Accelerations are judged low-passed: average-acceleration Newmark does not damp the
 * content near its Nyquist frequency, IDA's BDF does, so their raw peaks differ by the content
 * neither resolves (−15.6 % on the moving force over a beam).  Both histories are filtered at
 * f_c = 1 / (60 Δt), Δt the output step — 16.7 Hz at 1 ms, where Newmark's period error
 * (ωΔt)²/12 is 0.09 %, so that an undamped mode at f_c drifts by less than 0.1 % of a period per
 * period — zero-phase (ttbi_lowpass_zero_phase); the raw rows are printed beside them.  At
 * 1 / (20 Δt) (50 Hz) the moving force's third mode (43 Hz), undamped, drifts 84° over the
 * crossing and the RMS difference was 9.5 %.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"

enum { MAX_COLUMNS = 80 };

/* The probe histories of one run, collected by its observer: one row per output step. */
typedef struct {
    int n_columns;                  /* probes */
    char names[MAX_COLUMNS][96];    /* history.csv's column names: the probe with its unit */
    double *values;                 /* row-major, n_rows × n_columns */
    double *t_s;                    /* n_rows */
    long n_rows, cap;
    int out_of_memory;
} history;

static void history_free(history *h)
{
    free(h->values);
    free(h->t_s);
    memset(h, 0, sizeof *h);
}

/* "deck_acc" in "m/s^2" → "deck_acc_m_s2" ("N m" → "N_m"), as history.csv names it. */
static void column_name(const char *probe, const char *unit, char *out, size_t size)
{
    size_t k = (size_t)snprintf(out, size, "%s_", probe);
    for (const char *u = unit; *u && k + 1 < size; u++)
        if (*u != '^') out[k++] = *u == '/' || *u == ' ' ? '_' : *u;
    out[k < size ? k : size - 1] = '\0';
}

static int history_grow(history *h)
{
    long cap = h->cap ? 2 * h->cap : 4096;
    double *v = realloc(h->values, (size_t)cap * (size_t)(h->n_columns ? h->n_columns : 1) * sizeof *v);
    if (v == NULL) return -1;
    h->values = v;
    double *t = realloc(h->t_s, (size_t)cap * sizeof *t);
    if (t == NULL) return -1;
    h->t_s = t;
    h->cap = cap;
    return 0;
}

/* The observer: keep the row (stop the run if there is no room for it). */
static int collect_row(void *user, double t_s, const double *values, size_t n_values)
{
    history *h = user;
    if (h->n_rows == h->cap && history_grow(h) != 0) {
        h->out_of_memory = 1;
        return 1;
    }
    memcpy(h->values + h->n_rows * h->n_columns, values,
           (size_t)h->n_columns * sizeof *values);
    (void)n_values; /* n_columns of them: the probes of the same simulation */
    h->t_s[h->n_rows++] = t_s;
    return 0;
}

static void history_columns(const ttbi_sim *sim, history *h)
{
    size_t n = ttbi_sim_probe_count(sim);
    h->n_columns = n < MAX_COLUMNS ? (int)n : MAX_COLUMNS;
    for (int i = 0; i < h->n_columns; i++)
        column_name(ttbi_sim_probe_name(sim, (size_t)i), ttbi_sim_probe_unit(sim, (size_t)i),
                    h->names[i], sizeof h->names[i]);
}

#define LOWPASS_STEPS_PER_PERIOD 60.0

static int is_acceleration(const char *name)
{
    size_t len = strlen(name);
    return len > 5 && !strcmp(name + len - 5, "_m_s2");
}

/* Compare column c of a and b; print a row; return 1 if a tolerance is exceeded.  Raw
 * accelerations are printed, not judged (their low-passed row is). */
static int compare_column(const history *a, const history *b, int c,
                          const crosscheck_tolerances *tol, int lowpassed)
{
    long n = a->n_rows < b->n_rows ? a->n_rows : b->n_rows;
    double peak_a = 0, peak_b = 0, sum_sq = 0;
    for (long r = 0; r < n; r++) {
        double va = a->values[r * a->n_columns + c], vb = b->values[r * b->n_columns + c];
        peak_a = fmax(peak_a, fabs(va));
        peak_b = fmax(peak_b, fabs(vb));
        sum_sq += (va - vb) * (va - vb);
    }
    char label[128];
    snprintf(label, sizeof label, "%s%s", a->names[c], lowpassed ? " low-passed" : "");
    const char *name = a->names[c];
    size_t len = strlen(name);
    int is_disp = len > 2 && !strcmp(name + len - 2, "_m");
    double peak_diff_pct = peak_a > 0 ? 100.0 * (peak_b - peak_a) / peak_a : 0.0;
    double rms_pct = peak_a > 0 ? 100.0 * sqrt(sum_sq / (double)(n ? n : 1)) / peak_a : 0.0;
    double peak_tol = is_disp ? tol->disp_pct : tol->other_pct;
    /* the rail's acceleration does not converge with mesh or dt (src/MODEL.md, "Integration") */
    int rail_acc = strncmp(name, "rail_", 5) == 0 && is_acceleration(name);
    int raw_acc = is_acceleration(name) && !lowpassed;
    int judged = !rail_acc && !raw_acc;
    int bad = judged && !(fabs(peak_diff_pct) <= peak_tol && rms_pct <= tol->rms_pct);
    printf("  %-43s %14.6e %14.6e %9.3f %9.3f  %s\n", label, peak_a, peak_b, peak_diff_pct,
           rms_pct, rail_acc ? "not judged (rail acceleration)"
                    : raw_acc ? "raw, judged low-passed"
                    : bad     ? "EXCEEDS"
                              : "ok");
    return bad;
}

static int run_one(const char *case_path, const char *const *sets, size_t n_sets,
                   const char *integrator, const char *dir, ttbi_stats *stats, history *h)
{
    const char *all[70];
    char override[64];
    size_t n = 0;
    for (size_t i = 0; i < n_sets && n < 68; i++) all[n++] = sets[i];
    snprintf(override, sizeof override, "solver.integrator=%s", integrator);
    all[n++] = override;
    ttbi_case *c;
    ttbi_error err;
    ttbi_status status = ttbi_case_load(case_path, all, n, &c, &err);
    if (status != TTBI_OK) {
        cli_print_error(&err);
        return status == TTBI_ERR_INPUT ? EXIT_BAD_INPUT : EXIT_RUN_FAILED;
    }
    ttbi_sim *sim = NULL;
    cli_progress prog;
    cli_progress_init(&prog);
    fprintf(stderr, "%s:\n", integrator);
    if ((status = ttbi_sim_create(c, &sim, &err)) == TTBI_OK) {
        history_columns(sim, h);
        status = ttbi_sim_set_observer(sim, collect_row, h, &err);
        if (status == TTBI_OK)
            status = ttbi_sim_run(sim, dir, all, n, cli_progress_update, &prog, &err);
    }
    cli_progress_finish(&prog);
    if (h->out_of_memory) fprintf(stderr, "ttbi: out of memory for the %s history\n", integrator);
    else if (status != TTBI_OK) cli_print_error(&err);
    else status = ttbi_sim_stats(sim, stats, &err);
    ttbi_sim_free(sim);
    ttbi_case_free(c);
    if (h->out_of_memory) return EXIT_RUN_FAILED;
    return status == TTBI_ERR_CANCELLED && cli_signal_received() ? cli_signal_exit_code()
                                                                  : cli_exit_code(status);
}

/* The table of the two runs' histories (low-passing their accelerations in place); an exit
 * code. */
/* Column c of h low-passed in place, zero-phase; unchanged without an output step (fc_Hz 0).
 * 1 if the filter refused it (said on stderr), else 0. */
static int lowpass_column(history *h, int c, double fc_Hz, double dt_s)
{
    if (!(fc_Hz > 0.0)) return 0;
    ttbi_error err;
    if (ttbi_lowpass_zero_phase(h->values + c, (size_t)h->n_rows, (size_t)h->n_columns, fc_Hz,
                                dt_s, &err) == TTBI_OK)
        return 0;
    cli_print_error(&err);
    return 1;
}

static int compare(history *a, history *b, const ttbi_stats *s_newmark, const ttbi_stats *s_ida,
                   const crosscheck_tolerances *tol)
{
    if (a->n_columns != b->n_columns) {
        fprintf(stderr, "ttbi: the two runs have different probes\n");
        return EXIT_RUN_FAILED;
    }
    printf("crosscheck: Newmark (dt %ld steps, %.2f s) vs IDA (%ld steps, %ld contact roots, "
           "%.2f s): time ratio %.1f\n", s_newmark->n_steps_done, s_newmark->wall_time_s,
           s_ida->n_ida_steps, s_ida->n_ida_roots, s_ida->wall_time_s,
           s_ida->wall_time_s / fmax(s_newmark->wall_time_s, 1e-9));
    printf("  tolerances: peak %.2f %% (displacements), %.2f %% (others); RMS %.2f %% of the peak\n",
           tol->disp_pct, tol->other_pct, tol->rms_pct);
    double dt_s = a->n_rows > 1 ? a->t_s[1] - a->t_s[0] : 0.0;
    double fc_Hz = dt_s > 0.0 ? 1.0 / (LOWPASS_STEPS_PER_PERIOD * dt_s) : 0.0;
    printf("  accelerations judged low-passed at %.4g Hz (1 / (%.0f x the output step %.4g s); "
           "zero-phase Butterworth, both histories)\n", fc_Hz, LOWPASS_STEPS_PER_PERIOD, dt_s);
    printf("  %-43s %14s %14s %9s %9s\n", "column", "peak newmark", "peak ida", "diff %", "RMS %");
    int bad = 0;
    for (int c = 0; c < a->n_columns; c++) {
        bad += compare_column(a, b, c, tol, 0);
        if (!is_acceleration(a->names[c])) continue;
        bad += lowpass_column(a, c, fc_Hz, dt_s) + lowpass_column(b, c, fc_Hz, dt_s);
        bad += compare_column(a, b, c, tol, 1);
    }
    printf("%s\n", bad ? "crosscheck: FAILED" : "crosscheck: the two integrators agree");
    return bad ? EXIT_RUN_FAILED : EXIT_OK;
}

int cli_crosscheck(const char *case_path, const char *const *sets, size_t n_sets, const char *dir,
                   const crosscheck_tolerances *tol, const ttbi_limits *limits)
{
    char dir_newmark[1024], dir_ida[1024];
    snprintf(dir_newmark, sizeof dir_newmark, "%s/newmark", dir);
    snprintf(dir_ida, sizeof dir_ida, "%s/ida", dir);
    ttbi_case *probe_load;
    ttbi_error err;
    ttbi_status status = ttbi_case_load(case_path, sets, n_sets, &probe_load, &err);
    if (status == TTBI_OK) status = ttbi_case_check_limits(probe_load, limits, NULL, &err);
    ttbi_case_free(probe_load);
    if (status != TTBI_OK) { /* bad input: nothing written */
        cli_print_error(&err);
        return cli_exit_code(status);
    }
    if (cli_make_directory(dir_newmark) != 0 || cli_make_directory(dir_ida) != 0) {
        fprintf(stderr, "ttbi: cannot create %s/newmark and %s/ida: %s\n", dir, dir,
                strerror(errno));
        return EXIT_RUN_FAILED;
    }
    cli_signals_install();
    ttbi_stats s_newmark = {.size = sizeof s_newmark}, s_ida = {.size = sizeof s_ida};
    history a = {0}, b = {0};
    int code = run_one(case_path, sets, n_sets, "newmark", dir_newmark, &s_newmark, &a);
    if (code == EXIT_OK) code = run_one(case_path, sets, n_sets, "ida", dir_ida, &s_ida, &b);
    if (code == EXIT_OK) code = compare(&a, &b, &s_newmark, &s_ida, tol);
    history_free(&a);
    history_free(&b);
    return code;
}
