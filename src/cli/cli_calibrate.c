/*
 * cli_calibrate.c — `ttbi calibrate CASE.yaml (--measured FILE.csv | --peak PROBE=VALUE...)
 * --fit KEY[=LO:HI]... -o DIR [-j N] [--set k=v]... [--max-iterations N] [--force]` (README,
 * "Calibration"): the keys that make the case match a measured record or measured peaks
 * (ttbi_calibrate).  Bad input (exit 2; a case beyond the default size limits, a key that is
 * not a property of the system, a peak not positive included) is found before any run and
 * leaves nothing; a directory holding another calibration is refused without --force.  The fit
 * writes DIR/calibration.yaml (printed too), DIR/calibration.csv (measured, initial and fitted
 * histories side by side), DIR/fig_calibration.png and DIR/fitted/ (the fitted run's
 * history.csv and summary.yaml), each file by the library's atomic writer.  Exit 0 for a
 * trusted fit (converged, no value at a bound, fit quality good); exit 3 when the fit finished
 * and its files are written but it is not to be trusted (not converged within
 * --max-iterations, a value at a bound, or a poor fit quality: each said as a warning on stderr
 * and under warnings: in calibration.yaml); exit 1 when a run or a file failed.  Progress on
 * stderr: a live line on a terminal, a plain line per iteration otherwise.
 */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "base/safe_file.h"
#include "cli/cli.h"

enum { MAX_SETS = 64, COMMAND_MAX = 4096, MAX_WARNINGS = TTBI_FIT_MAX_KEYS + 3 };
/* The exit status of a fit that finished and wrote its files but is not to be trusted. */
enum { EXIT_NOT_TRUSTED = 3 };

typedef struct {
    const char *case_path, *measured, *out_dir;
    const char *sets[MAX_SETS];
    size_t n_sets;
    ttbi_fit_key keys[TTBI_FIT_MAX_KEYS];
    char key_names[TTBI_FIT_MAX_KEYS][128];
    size_t n_keys;
    ttbi_fit_peak peaks[TTBI_FIT_MAX_COLUMNS];
    char peak_names[TTBI_FIT_MAX_COLUMNS][128];
    size_t n_peaks;
    long jobs, max_iterations;
    int force;
    char command[COMMAND_MAX];
} calibrate_args;

__attribute__((format(printf, 1, 2))) static int bad(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "ttbi: ");
    vfprintf(stderr, fmt, ap);
    fprintf(stderr, "\n");
    va_end(ap);
    return -1;
}

/* "KEY" or "KEY=LO:HI". */
static int parse_fit(const char *text, calibrate_args *a)
{
    if (a->n_keys == TTBI_FIT_MAX_KEYS) return bad("at most %d --fit keys", TTBI_FIT_MAX_KEYS);
    size_t len = strcspn(text, "=");
    if (len == 0 || len >= sizeof a->key_names[0])
        return bad("--fit %s: expected KEY or KEY=LO:HI", text);
    ttbi_fit_key *k = &a->keys[a->n_keys];
    memcpy(a->key_names[a->n_keys], text, len);
    a->key_names[a->n_keys][len] = '\0';
    *k = (ttbi_fit_key){.key = a->key_names[a->n_keys], .lo = NAN, .hi = NAN};
    if (text[len] == '=') {
        char *end;
        k->lo = strtod(text + len + 1, &end);
        if (end == text + len + 1 || *end != ':') return bad("--fit %s: expected KEY=LO:HI", text);
        const char *hi = end + 1;
        k->hi = strtod(hi, &end);
        if (end == hi || *end != '\0' || !isfinite(k->lo) || !isfinite(k->hi) || !(k->lo < k->hi))
            return bad("--fit %s: expected KEY=LO:HI with finite numbers LO < HI", text);
    }
    a->n_keys++;
    return 0;
}

/* "PROBE=VALUE". */
static int parse_peak(const char *text, calibrate_args *a)
{
    if (a->n_peaks == TTBI_FIT_MAX_COLUMNS) return bad("at most %d --peak values", TTBI_FIT_MAX_COLUMNS);
    size_t len = strcspn(text, "=");
    char *end;
    if (len == 0 || len >= sizeof a->peak_names[0] || text[len] != '=')
        return bad("--peak %s: expected PROBE=VALUE", text);
    double v = strtod(text + len + 1, &end); /* its sign is judged by ttbi_calibrate */
    if (end == text + len + 1 || *end != '\0' || !isfinite(v))
        return bad("--peak %s: expected PROBE=VALUE with a finite VALUE", text);
    memcpy(a->peak_names[a->n_peaks], text, len);
    a->peak_names[a->n_peaks][len] = '\0';
    a->peaks[a->n_peaks] = (ttbi_fit_peak){.probe = a->peak_names[a->n_peaks], .value = v};
    a->n_peaks++;
    return 0;
}

static int parse_count(const char *opt, const char *text, long max, long *out)
{
    char *end;
    long v = strtol(text, &end, 10);
    if (end == text || *end || v < 1 || v > max)
        return bad("%s expects a positive integer (at most the limit), got '%s'", opt, text);
    *out = v;
    return 0;
}

static int parse_option(int argc, char **argv, int *i, calibrate_args *a)
{
    const char *arg = argv[*i];
    if (!strcmp(arg, "--force")) return a->force = 1, 0;
    if (*i + 1 >= argc) return bad("%s needs a value", arg);
    const char *v = argv[++*i];
    if (!strcmp(arg, "-o")) a->out_dir = v;
    else if (!strcmp(arg, "--measured")) a->measured = v;
    else if (!strcmp(arg, "--fit")) return parse_fit(v, a);
    else if (!strcmp(arg, "--peak")) return parse_peak(v, a);
    else if (!strcmp(arg, "-j")) return parse_count("-j", v, 4096, &a->jobs);
    else if (!strcmp(arg, "--max-iterations")) return parse_count(arg, v, 100000, &a->max_iterations);
    else if (!strcmp(arg, "--set")) {
        if (a->n_sets == MAX_SETS) return bad("at most %d --set options", MAX_SETS);
        a->sets[a->n_sets++] = v;
    } else return bad("unknown option '%s' for calibrate", arg);
    return 0;
}

static void record_command(int argc, char **argv, calibrate_args *a)
{
    size_t n = (size_t)snprintf(a->command, sizeof a->command, "ttbi calibrate");
    for (int i = 0; i < argc && n < sizeof a->command; i++)
        n += (size_t)snprintf(a->command + n, sizeof a->command - n, " %s", argv[i]);
}

static int parse(int argc, char **argv, calibrate_args *a)
{
    memset(a, 0, sizeof *a);
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    a->jobs = cores > 0 ? cores : 1;
    for (int i = 0; i < argc; i++) {
        if (argv[i][0] == '-' && argv[i][1] != '\0') {
            if (parse_option(argc, argv, &i, a) != 0) return -1;
        } else if (a->case_path == NULL) a->case_path = argv[i];
        else return bad("unexpected argument '%s'", argv[i]);
    }
    if (a->case_path == NULL) return bad("calibrate needs a case file");
    if (a->out_dir == NULL) return bad("calibrate needs -o DIR");
    if (a->n_keys == 0) return bad("calibrate needs at least one --fit KEY[=LO:HI]");
    if ((a->measured != NULL) == (a->n_peaks > 0))
        return bad("calibrate needs either --measured FILE.csv or --peak PROBE=VALUE");
    record_command(argc, argv, a);
    return 0;
}

/* A DIR that is a file, or holds another calibration (its command differs), is refused. */
static int check_out_dir(const calibrate_args *a)
{
    char path[1200], line[COMMAND_MAX + 16], want[COMMAND_MAX + 16];
    struct stat st;
    if (stat(a->out_dir, &st) == 0 && !S_ISDIR(st.st_mode))
        return fprintf(stderr, "ttbi: -o %s is not a directory\n", a->out_dir), EXIT_BAD_INPUT;
    snprintf(path, sizeof path, "%s/calibration.yaml", a->out_dir);
    FILE *f = a->force ? NULL : fopen(path, "r");
    if (f == NULL) return EXIT_OK; /* a new directory, or --force */
    int same = 0;
    snprintf(want, sizeof want, "command: \"%s\"\n", a->command);
    while (!same && fgets(line, sizeof line, f)) same = !strcmp(line, want);
    fclose(f);
    if (same) return EXIT_OK;
    fprintf(stderr, "ttbi: %s already holds another calibration (its calibration.yaml); expected "
            "a new directory, or --force to overwrite it\n", a->out_dir);
    return EXIT_BAD_INPUT;
}

/* ---- progress ------------------------------------------------------------------------------ */

static int progress(void *user, long iteration, long runs, double rms)
{
    int tty = *(const int *)user;
    fprintf(stderr, "%scalibrate: iteration %ld, %ld runs, rms residual %.6g%s", tty ? "\r" : "",
            iteration, runs, rms, tty ? "   " : "\n");
    fflush(stderr);
    return 0;
}

/* ---- outputs ------------------------------------------------------------------------------- */

static void print_number(FILE *f, double v)
{
    if (isnan(v)) fprintf(f, ".nan");
    else fprintf(f, "%.9g", v);
}

/* The absolute maximum of column k of a table (peaks: the model's peak). */
static double column_peak(const ttbi_calibration_result *r, const double *table, size_t k)
{
    double m = 0.0;
    for (size_t j = 0; j < r->n_rows; j++) m = fmax(m, fabs(table[j * r->n_columns + k]));
    return m;
}

/* s as a YAML double-quoted string, then a newline. */
static void write_string(FILE *f, const char *s)
{
    fprintf(f, "\"");
    for (; *s; s++) fprintf(f, *s == '"' || *s == '\\' ? "\\%c" : "%c", *s);
    fprintf(f, "\"\n");
}

static void write_quoted(FILE *f, const char *key, const char *s)
{
    fprintf(f, "%s: ", key);
    write_string(f, s);
}

/* Why a finished fit is not to be trusted, a sentence each (none: trusted). */
typedef struct {
    char text[MAX_WARNINGS][400];
    size_t n;
} fit_warnings;

__attribute__((format(printf, 2, 3))) static void warn(fit_warnings *w, const char *fmt, ...)
{
    if (w->n == MAX_WARNINGS) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(w->text[w->n++], sizeof w->text[0], fmt, ap);
    va_end(ap);
}

static void judge(const calibrate_args *a, const ttbi_calibration_result *r, fit_warnings *w)
{
    int at_bound = r->time_shift_at_bound;
    w->n = 0;
    for (size_t k = 0; k < r->n_keys; k++) {
        const ttbi_fit_value *v = &r->fitted[k];
        if (!v->at_bound) continue;
        at_bound = 1;
        warn(w, "%s = %.9g is at a bound of [%.9g, %.9g]: the measurement asks for a value "
             "beyond it (widen the bounds, or the model misses something); not a fitted value",
             v->key, v->value, v->lo, v->hi);
    }
    if (r->time_shift_at_bound)
        warn(w, "the time shift %.9g s is at a bound of the shifts at which the record overlaps "
             "the run", r->time_shift_s);
    if (!r->converged && !at_bound)
        warn(w, "the fit did not converge in %ld iterations (the last values are written)",
             r->iterations);
    if (!r->fit_quality_ok && a->measured != NULL)
        warn(w, "poor fit: the rms residual %.3g (in units of each record column's standard "
             "deviation; 1 explains nothing) is above %g", r->fit_quality_misfit,
             r->fit_quality_threshold);
    else if (!r->fit_quality_ok)
        warn(w, "poor fit: a fitted peak is %.3g %% from its measured value, more than %g %%",
             100 * r->fit_quality_misfit, 100 * r->fit_quality_threshold);
}

static void write_yaml(FILE *f, const calibrate_args *a, const ttbi_calibration_result *r,
                       const char *case_name, const fit_warnings *w)
{
    write_quoted(f, "case", case_name);
    write_quoted(f, "command", a->command);
    if (a->measured) write_quoted(f, "measured", a->measured);
    else {
        fprintf(f, "peaks:\n");
        for (size_t k = 0; k < a->n_peaks; k++) {
            fprintf(f, "  %s: {measured: ", r->column_names[k]);
            print_number(f, a->peaks[k].value);
            fprintf(f, ", initial: ");
            print_number(f, column_peak(r, r->initial_model, k));
            fprintf(f, ", fitted: ");
            print_number(f, column_peak(r, r->fitted_model, k));
            fprintf(f, "}\n");
        }
    }
    fprintf(f, "fitted:\n");
    for (size_t k = 0; k < r->n_keys; k++) {
        const ttbi_fit_value *v = &r->fitted[k];
        fprintf(f, "  %s: {value: ", v->key);
        print_number(f, v->value);
        fprintf(f, ", standard_error: ");
        print_number(f, v->standard_error);
        fprintf(f, ", initial: %.9g, lo: %.9g, hi: %.9g, at_bound: %s}\n", v->initial, v->lo,
                v->hi, v->at_bound ? "true" : "false");
    }
    if (r->has_time_shift) {
        fprintf(f, "time_shift_s: %.9g\ntime_shift_standard_error_s: ", r->time_shift_s);
        print_number(f, r->time_shift_standard_error_s);
        fprintf(f, "\ninitial_time_shift_s: %.9g\n", r->initial_time_shift_s);
        fprintf(f, "time_shift_at_bound: %s\n", r->time_shift_at_bound ? "true" : "false");
    }
    fprintf(f, "rms_residual: %.9g\ninitial_rms_residual: %.9g\n", r->rms_residual,
            r->initial_rms_residual);
    fprintf(f, "fit_quality:\n  judged: %s\n  value: %.9g\n  threshold: %.9g\n  verdict: %s\n",
            a->measured != NULL ? "rms_residual" : "largest_relative_peak_residual",
            r->fit_quality_misfit, r->fit_quality_threshold, r->fit_quality_ok ? "good" : "poor");
    fprintf(f, "runs: %ld\niterations: %ld\nconverged: %s\n", r->runs, r->iterations,
            r->converged ? "true" : "false");
    fprintf(f, "trusted: %s\n", w->n == 0 ? "true" : "false");
    if (w->n > 0) fprintf(f, "warnings:\n");
    for (size_t i = 0; i < w->n; i++) {
        fprintf(f, "  - ");
        write_string(f, w->text[i]);
    }
    fprintf(f, "wall_time_s: %.3f\n", r->wall_time_s);
}

static void write_table(FILE *f, const ttbi_calibration_result *r)
{
    fprintf(f, "t_s");
    for (size_t k = 0; k < r->n_columns; k++)
        fprintf(f, ",%s_measured,%s_initial,%s_fitted", r->column_names[k], r->column_names[k],
                r->column_names[k]);
    fprintf(f, "\n");
    for (size_t j = 0; j < r->n_rows; j++) {
        fprintf(f, "%.9g", r->t_s[j]);
        for (size_t k = 0; k < r->n_columns; k++) {
            size_t i = j * r->n_columns + k;
            fprintf(f, ",%.9g,%.9g,%.9g", r->measured[i], r->initial_model[i],
                    r->fitted_model[i]);
        }
        fprintf(f, "\n");
    }
}

/* DIR/NAME by the library's atomic writer (never seen half-written). */
static int write_file(const char *name, const calibrate_args *a, const ttbi_calibration_result *r,
                      const char *case_name, const fit_warnings *w)
{
    safe_file f;
    ttbi_error err;
    ttbi_status st = safe_file_open(&f, a->out_dir, name, &err);
    if (st == TTBI_OK) {
        if (strstr(name, ".yaml")) write_yaml(f.file, a, r, case_name, w);
        else write_table(f.file, r);
        st = safe_file_commit(&f, &err);
    }
    if (st != TTBI_OK) cli_print_error(&err);
    return st == TTBI_OK ? 0 : -1;
}

/* The fitted case run again with files into DIR/fitted (for `ttbi plot DIR/fitted`). */
static int run_fitted(const calibrate_args *a, const ttbi_calibration_result *r)
{
    char texts[TTBI_FIT_MAX_KEYS][320], dir[1200];
    const char *sets[MAX_SETS + TTBI_FIT_MAX_KEYS];
    size_t n = 0;
    for (size_t i = 0; i < a->n_sets; i++) sets[n++] = a->sets[i];
    for (size_t k = 0; k < r->n_keys; k++) {
        snprintf(texts[k], sizeof texts[k], "%s=%.17g", r->fitted[k].key, r->fitted[k].value);
        sets[n++] = texts[k];
    }
    snprintf(dir, sizeof dir, "%s/fitted", a->out_dir);
    ttbi_case *c = NULL;
    ttbi_sim *sim = NULL;
    ttbi_error err;
    ttbi_status st = ttbi_case_load(a->case_path, sets, n, &c, &err);
    if (st == TTBI_OK) st = ttbi_sim_create(c, &sim, &err);
    int code = st == TTBI_OK ? cli_prepare_output_dir(dir, ttbi_case_name(c), sets, n, 1) : 0;
    if (st == TTBI_OK && code == EXIT_OK) st = ttbi_sim_run(sim, dir, sets, n, NULL, NULL, &err);
    if (st != TTBI_OK) cli_print_error(&err);
    ttbi_sim_free(sim);
    ttbi_case_free(c);
    return st != TTBI_OK ? cli_exit_code(st) : code;
}

static int write_outputs(const calibrate_args *a, const ttbi_calibration_result *r,
                         const char *case_name, const fit_warnings *w)
{
    if (cli_make_directory(a->out_dir) != 0) {
        fprintf(stderr, "ttbi: cannot create the output directory '%s': %s\n", a->out_dir,
                strerror(errno));
        return EXIT_RUN_FAILED;
    }
    if (write_file("calibration.csv", a, r, case_name, w) != 0 ||
        write_file("calibration.yaml", a, r, case_name, w) != 0)
        return EXIT_RUN_FAILED;
    int code = run_fitted(a, r);
    if (code != EXIT_OK) return code;
    char vars[4096];
    size_t n = (size_t)snprintf(vars, sizeof vars, "names='");
    for (size_t k = 0; k < r->n_columns && n < sizeof vars; k++)
        n += (size_t)snprintf(vars + n, sizeof vars - n, "%s%s", k ? " " : "", r->column_names[k]);
    if (n < sizeof vars) snprintf(vars + n, sizeof vars - n, "'; peaks=%d", a->measured == NULL);
    int rc = cli_gnuplot(a->out_dir, "calibration", vars);
    if (rc != 0) fprintf(stderr, "ttbi: %s\n", rc < 0 ? "gnuplot not found: no fig_calibration.png"
                                                      : "gnuplot failed on calibration.gp");
    write_yaml(stdout, a, r, case_name, w);
    printf("wrote %s/calibration.yaml, calibration.csv, %sfitted/\n", a->out_dir,
           rc == 0 ? "fig_calibration.png, " : "");
    return rc == 0 ? EXIT_OK : EXIT_RUN_FAILED;
}

/* ---- the command --------------------------------------------------------------------------- */

static int fit_and_write(const calibrate_args *a, const ttbi_record *record)
{
    int tty = isatty(STDERR_FILENO);
    ttbi_calibration_spec spec = {
        .size = sizeof spec, .case_path = a->case_path, .overrides = a->sets, .n_overrides = a->n_sets,
        .keys = a->keys, .n_keys = a->n_keys, .record = record, .peaks = a->peaks,
        .n_peaks = a->n_peaks, .jobs = (int)a->jobs, .max_iterations = (int)a->max_iterations,
        .progress = progress, .user = &tty};
    ttbi_calibration_result r = {.size = sizeof r};
    ttbi_error err;
    ttbi_case *c = NULL;
    ttbi_limits limits = {.size = sizeof limits};
    ttbi_status st = ttbi_limits_default(&limits, &err);
    if (st == TTBI_OK) st = ttbi_case_load(a->case_path, a->sets, a->n_sets, &c, &err);
    if (st == TTBI_OK) st = ttbi_case_check_limits(c, &limits, NULL, &err);
    dir_lock lock = {.fd = -1}; /* one calibration per directory, locked before the fit */
    int existed = access(a->out_dir, F_OK) == 0;
    int locked = st == TTBI_OK ? cli_lock_output_dir(a->out_dir, &lock) : EXIT_OK;
    if (locked != EXIT_OK) { /* DIR in use (exit 2, the holder's pid printed) */
        ttbi_case_free(c);
        return locked;
    }
    if (st == TTBI_OK) st = ttbi_calibrate(&spec, &r, &err);
    if (st != TTBI_OK && lock.fd >= 0 && !existed) /* nothing was written into it */
        cli_unlock_new_output_dir(a->out_dir, &lock);
    if (tty) fprintf(stderr, "\n");
    int code = st == TTBI_ERR_INPUT || st == TTBI_ERR_IO ? EXIT_BAD_INPUT : cli_exit_code(st);
    fit_warnings w = {.n = 0};
    if (st != TTBI_OK) cli_print_error(&err);
    else {
        judge(a, &r, &w);
        code = write_outputs(a, &r, ttbi_case_name(c), &w);
    }
    fflush(stdout); /* the warnings after the report they qualify */
    for (size_t i = 0; i < w.n; i++) fprintf(stderr, "ttbi: warning: %s\n", w.text[i]);
    if (w.n > 0) fprintf(stderr, "ttbi: the calibration is not to be trusted (exit %d)\n",
                         code == EXIT_OK ? EXIT_NOT_TRUSTED : code);
    if (code == EXIT_OK && w.n > 0) code = EXIT_NOT_TRUSTED;
    ttbi_calibration_result_free(&r);
    ttbi_case_free(c);
    dir_lock_release(&lock);
    return code;
}

int cli_calibrate(int argc, char **argv)
{
    calibrate_args a;
    if (parse(argc, argv, &a) != 0) {
        fprintf(stderr, "usage: ttbi calibrate CASE.yaml (--measured FILE.csv | --peak "
                "PROBE=VALUE...) --fit KEY[=LO:HI]... -o DIR [-j N] [--set k=v]... "
                "[--max-iterations N] [--force]\n"
                "  KEY: a number of the bridge, track, train or irregularity sections; PROBE's "
                "VALUE: a positive peak\n"
                "  exit 0: a trusted fit; 3: finished and written but not trusted (not "
                "converged, a value at a bound, or a poor fit quality); 1: a run failed; "
                "2: bad input\n");
        return EXIT_BAD_INPUT;
    }
    int code = check_out_dir(&a);
    if (code != EXIT_OK) return code;
    ttbi_record *record = NULL;
    ttbi_error err;
    if (a.measured != NULL) {
        ttbi_status st = ttbi_record_load(a.measured, &record, &err);
        if (st != TTBI_OK) {
            cli_print_error(&err);
            return st == TTBI_ERR_NOMEM ? EXIT_RUN_FAILED : EXIT_BAD_INPUT;
        }
    }
    code = fit_and_write(&a, record);
    ttbi_record_free(record);
    return code;
}
