/*
 * main.c — the `ttbi` program: --help, --version and the commands run, check, modes and
 * irregularity; crosscheck, sweep, calibrate and plot are dispatched to cli_crosscheck.c,
 * cli_sweep.c, cli_calibrate.c and cli_plot.c.  Parses the command line, loads the case (with
 * --set overrides) and checks its size against the limits (--max-memory, --max-dof-steps) before
 * touching any output directory, and maps library statuses to exit codes (cli.h); a run into a
 * directory another process writes into is refused by the library before its first step
 * (cli_outdir.c says why the command does not lock it itself).  A case (or
 * study) named without a directory that is not in the working directory is looked for among the
 * shipped ones (cli_data_dir.c: TTBI_CASES_DIR, else the checkout's cases/ or the installed ones).
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli/cli.h"

enum { MAX_SETS = 64 };

typedef struct {
    const char *command, *case_path, *out_dir;
    char shipped_case[1024]; /* CASES_DIR/NAME when the case is a shipped one */
    const char *sets[MAX_SETS];
    size_t n_sets;
    long n_modes;
    long jobs; /* sweep -j; 0 = one per core */
    int mpi;   /* sweep --mpi */
    crosscheck_tolerances tol;
    ttbi_limits limits;
    int force;
} cli_args;

static void usage(FILE *f)
{
    char cases[1024];
    fprintf(f,
            "usage: ttbi run CASE.yaml -o DIR [--force] [--set key.path=value]...\n"
            "       ttbi check CASE.yaml [--set key.path=value]...\n"
            "       ttbi modes CASE.yaml [-n N] [-o DIR] [--set key.path=value]...\n"
            "       ttbi irregularity CASE.yaml -o DIR [--set key.path=value]...\n"
            "       ttbi crosscheck CASE.yaml -o DIR [--peak-disp-pct P] [--peak-pct P] [--rms-pct P]\n"
            "                       [--set key.path=value]...\n"
            "       ttbi sweep STUDY.yaml -o DIR [-j N] [--mpi]\n"
            "       ttbi calibrate CASE.yaml (--measured FILE.csv | --peak PROBE=VALUE...)\n"
            "                      --fit KEY[=LO:HI]... -o DIR [-j N] [--max-iterations N]\n"
            "                      [--force] [--set key.path=value]...\n"
            "       ttbi passages CAMPAIGN.yaml -o DIR [-j N] [--mpi]\n"
            "       ttbi plot DIR [--measured FILE.csv]\n"
            "       ttbi --help | --version\n"
            "\n"
            "  run     integrate the coupled train-track-bridge system; writes DIR/history.csv\n"
            "          and DIR/summary.yaml and prints a report.  A DIR holding the results of\n"
            "          another case or other overrides is refused unless --force\n"
            "  check   validate the case, print the size estimate and the model size; writes\n"
            "          nothing\n"
            "  modes   the bridge's first N (default 10) natural frequencies in Hz; with -o,\n"
            "          DIR/mode_shapes.csv and DIR/modal.yaml (their frequencies, damping\n"
            "          ratios and modal masses as a case's bridge.modal block)\n"
            "  irregularity  the track irregularity the run uses: DIR/irregularity.csv and, for a\n"
            "          PSD sample, DIR/irregularity_psd.csv (sample vs analytic spectrum)\n"
            "  crosscheck  the case by Newmark and by SUNDIALS IDA (DIR/newmark, DIR/ida); per probe\n"
            "          the peaks, their difference and the RMS difference of the histories, in %% of\n"
            "          the peak; exit 1 beyond the tolerances (defaults 0.5 %% for displacement\n"
            "          peaks, 3 %% for other peaks, 2 %% RMS)\n"
            "  sweep   every point of a study file into DIR/points/NNNN with N worker processes\n"
            "          (default: one per core; --mpi: the ranks of mpirun), skipping complete\n"
            "          points; DIR/sweep.csv and, with seeds, DIR/sweep_stats.csv\n"
            "  calibrate  the values of the --fit keys (within LO:HI; default half to twice the\n"
            "          case's value) that make the case match a measured record (t_s and\n"
            "          history.csv columns, time origin unknown: the shift is fitted too) or\n"
            "          measured peaks, by nonlinear least squares (GSL), N runs at once;\n"
            "          DIR/calibration.yaml, calibration.csv, fig_calibration.png, fitted/;\n"
            "          exit 1 if it does not converge\n"
            "  passages  every passage of a monitoring campaign fitted in turn (warm-started),\n"
            "          its keys' temperature law over the reference period and the EWMA alarm;\n"
            "          DIR/passages.csv, DIR/trend.yaml, DIR/campaign.state (resumable);\n"
            "          after the reference period -j N fits at once, or --mpi on MPI ranks\n"
            "  plot    render the gnuplot scripts of plots/ to PNG files in DIR (a run's or a\n"
            "          study's output); --measured overlays a record (shifted by the\n"
            "          time_shift_s of DIR/calibration.yaml or DIR/../calibration.yaml)\n"
            "\n"
            "  run, check, crosscheck: --max-memory BYTES (suffix K, M, G, T: powers of 1000;\n"
            "          default half the physical memory) and --max-dof-steps N (default 1e12)\n"
            "          refuse a case whose estimated size exceeds them\n"
            "\n"
            "exit status: 0 success, 1 the run failed, 2 bad input or usage, or DIR in use by\n"
            "             another ttbi process (one writer per directory),\n"
            "             130 / 143 interrupted by SIGINT / SIGTERM (partial results kept)\n"
            "case format: cases/README.md; a CASE.yaml named without a directory and not in\n"
            "the working directory is taken from the shipped cases in %s\n",
            cli_data_dir("cases", "TTBI_CASES_DIR", cases, sizeof cases));
}

/* A bare file name that is not here but is one of the shipped cases stands for that case. */
static void find_shipped_case(cli_args *a)
{
    if (strchr(a->case_path, '/') != NULL || access(a->case_path, F_OK) == 0) return;
    char cases[1024];
    int n = snprintf(a->shipped_case, sizeof a->shipped_case, "%s/%s",
                     cli_data_dir("cases", "TTBI_CASES_DIR", cases, sizeof cases), a->case_path);
    if (n < (int)sizeof a->shipped_case && access(a->shipped_case, F_OK) == 0)
        a->case_path = a->shipped_case;
}

/* "8G", "500M", "1e9": a positive amount (K, M, G, T are powers of 1000). */
static int parse_amount(const char *opt, const char *text, double *out)
{
    static const char suffixes[] = "KMGT";
    char *end;
    double v = strtod(text, &end);
    const char *s = *end ? strchr(suffixes, *end) : NULL;
    if (s != NULL && end[1] == '\0') v *= pow(1e3, (double)(s - suffixes + 1));
    if ((*end && (s == NULL || end[1] != '\0')) || !(v > 0) || !isfinite(v)) {
        fprintf(stderr, "ttbi: %s expects a positive number (suffix K, M, G or T allowed), got "
                "'%s'\n", opt, text);
        return -1;
    }
    *out = v;
    return 0;
}

static int parse_args(int argc, char **argv, cli_args *a)
{
    memset(a, 0, sizeof *a);
    a->n_modes = 10;
    a->tol = (crosscheck_tolerances){0.5, 3.0, 2.0};
    a->limits.size = sizeof a->limits;
    if (ttbi_limits_default(&a->limits, NULL) != TTBI_OK) return -1;
    if (argc < 2) return -1;
    a->command = argv[1];
    for (int i = 2; i < argc; i++) {
        const char *arg = argv[i];
        double *pct = !strcmp(arg, "--peak-disp-pct") ? &a->tol.disp_pct
                      : !strcmp(arg, "--peak-pct")    ? &a->tol.other_pct
                      : !strcmp(arg, "--rms-pct")     ? &a->tol.rms_pct
                                                      : NULL;
        double *limit = !strcmp(arg, "--max-memory")    ? &a->limits.max_memory_bytes
                        : !strcmp(arg, "--max-dof-steps") ? &a->limits.max_dof_steps
                                                          : NULL;
        if ((!strcmp(arg, "-o") || !strcmp(arg, "--set") || !strcmp(arg, "-n") ||
             !strcmp(arg, "-j") || pct || limit) &&
            i + 1 >= argc) {
            fprintf(stderr, "ttbi: %s needs a value\n", arg);
            return -1;
        }
        if (limit) {
            if (parse_amount(arg, argv[++i], limit) != 0) return -1;
        } else if (!strcmp(arg, "--force")) a->force = 1;
        else if (pct) {
            char *end;
            *pct = strtod(argv[++i], &end);
            if (*end || !(*pct >= 0)) {
                fprintf(stderr, "ttbi: %s expects a percentage >= 0, got '%s'\n", arg, argv[i]);
                return -1;
            }
        } else if (!strcmp(arg, "-o")) a->out_dir = argv[++i];
        else if (!strcmp(arg, "--set")) {
            if (a->n_sets == MAX_SETS) {
                fprintf(stderr, "ttbi: at most %d --set options\n", MAX_SETS);
                return -1;
            }
            a->sets[a->n_sets++] = argv[++i];
        } else if (!strcmp(arg, "-n")) {
            char *end;
            a->n_modes = strtol(argv[++i], &end, 10);
            if (*end || a->n_modes < 1) {
                fprintf(stderr, "ttbi: -n expects a positive integer, got '%s'\n", argv[i]);
                return -1;
            }
        } else if (!strcmp(arg, "-j")) {
            char *end;
            a->jobs = strtol(argv[++i], &end, 10);
            if (*end || a->jobs < 1 || a->jobs > 4096) {
                fprintf(stderr, "ttbi: -j expects a number of worker processes from 1 to 4096, "
                                "got '%s'\n", argv[i]);
                return -1;
            }
        } else if (!strcmp(arg, "--mpi")) a->mpi = 1;
        else if (arg[0] == '-') {
            fprintf(stderr, "ttbi: unknown option '%s'\n", arg);
            return -1;
        } else if (a->case_path == NULL) a->case_path = arg;
        else {
            fprintf(stderr, "ttbi: unexpected argument '%s'\n", arg);
            return -1;
        }
    }
    if (a->case_path == NULL) {
        fprintf(stderr, "ttbi: %s needs a %s file\n", a->command,
                strcmp(a->command, "sweep") ? "case" : "study");
        return -1;
    }
    find_shipped_case(a);
    return 0;
}

static int load(const cli_args *a, ttbi_case **c)
{
    ttbi_error err;
    ttbi_status st = ttbi_case_load(a->case_path, a->sets, a->n_sets, c, &err);
    if (st != TTBI_OK) {
        cli_print_error(&err);
        return st == TTBI_ERR_NOMEM ? EXIT_RUN_FAILED : EXIT_BAD_INPUT;
    }
    return EXIT_OK;
}

/* Load the case and refuse it beyond the size limits (the estimate into est). */
static int load_within_limits(const cli_args *a, ttbi_case **c, ttbi_estimate *est)
{
    int code = load(a, c);
    if (code != EXIT_OK) return code;
    ttbi_error err;
    if (ttbi_case_check_limits(*c, &a->limits, est, &err) == TTBI_OK) return EXIT_OK;
    cli_print_error(&err);
    ttbi_case_free(*c);
    *c = NULL;
    return EXIT_BAD_INPUT;
}

static int command_check(const cli_args *a)
{
    ttbi_case *c;
    ttbi_estimate est = {.size = sizeof est};
    int code = load(a, &c);
    if (code != EXIT_OK) return code;
    ttbi_error err;
    ttbi_status st = ttbi_case_check_limits(c, &a->limits, &est, &err);
    cli_report_estimate(&est, &a->limits);
    if (st != TTBI_OK) {
        cli_print_error(&err);
        ttbi_case_free(c);
        return EXIT_BAD_INPUT;
    }
    ttbi_sim *sim;
    if ((st = ttbi_sim_create(c, &sim, &err)) == TTBI_OK) {
        ttbi_stats s = {.size = sizeof s};
        st = ttbi_sim_stats(sim, &s, &err);
        printf("case %s: valid\n", ttbi_case_name(c));
        cli_report_model(&s);
        cli_report_warnings(sim);
        ttbi_sim_free(sim);
    } else cli_print_error(&err);
    ttbi_case_free(c);
    return cli_exit_code(st);
}

/* The run itself, into an existing directory: a report when it completes; one message when it
 * stops (the partial results stay, their summary.yaml says complete: false). */
static int run_into(const cli_args *a, const ttbi_case *c, ttbi_sim *sim)
{
    ttbi_error err;
    printf("case %s%s", ttbi_case_name(c), a->n_sets ? " with" : "");
    for (size_t i = 0; i < a->n_sets; i++) printf(" --set %s", a->sets[i]);
    printf("\n");
    cli_report_warnings(sim);
    cli_progress prog;
    cli_progress_init(&prog);
    cli_signals_install();
    ttbi_status st = ttbi_sim_run(sim, a->out_dir, a->sets, a->n_sets, cli_progress_update, &prog,
                                  &err);
    cli_progress_finish(&prog);
    if (st == TTBI_ERR_BUSY) { /* refused before its first step: nothing to report */
        cli_print_error(&err);
        return EXIT_BAD_INPUT;
    }
    if (st == TTBI_OK) {
        cli_report_run(sim);
        printf("wrote %s/history.csv and %s/summary.yaml\n", a->out_dir, a->out_dir);
        return EXIT_OK;
    }
    cli_print_stopped(&err, st, a->out_dir, ttbi_sim_time_s(sim));
    return st == TTBI_ERR_CANCELLED && cli_signal_received() ? cli_signal_exit_code()
                                                              : cli_exit_code(st);
}

static int command_run(const cli_args *a)
{
    if (a->out_dir == NULL) {
        fprintf(stderr, "ttbi: run needs -o DIR\n");
        return EXIT_BAD_INPUT;
    }
    ttbi_case *c;
    ttbi_estimate est = {.size = sizeof est};
    int code = load_within_limits(a, &c, &est);
    if (code != EXIT_OK) return code;
    ttbi_sim *sim = NULL;
    ttbi_error err;
    ttbi_status st = ttbi_sim_create(c, &sim, &err);
    if (st != TTBI_OK) cli_print_error(&err);
    else code = cli_prepare_output_dir(a->out_dir, ttbi_case_name(c), a->sets, a->n_sets, a->force);
    if (st == TTBI_OK && code == EXIT_OK) code = run_into(a, c, sim);
    ttbi_sim_free(sim);
    ttbi_case_free(c);
    return st != TTBI_OK ? cli_exit_code(st) : code;
}

static int command_irregularity(const cli_args *a)
{
    if (a->out_dir == NULL) {
        fprintf(stderr, "ttbi: irregularity needs -o DIR\n");
        return EXIT_BAD_INPUT;
    }
    ttbi_case *c;
    int code = load(a, &c);
    if (code != EXIT_OK) return code;
    ttbi_error err;
    ttbi_status st = TTBI_ERR_IO;
    if (cli_make_directory(a->out_dir) != 0)
        fprintf(stderr, "ttbi: cannot create directory '%s': %s\n", a->out_dir, strerror(errno));
    else if ((st = ttbi_irregularity_write(c, a->out_dir, &err)) != TTBI_OK) cli_print_error(&err);
    else printf("wrote the irregularity files to %s\n", a->out_dir);
    ttbi_case_free(c);
    return cli_exit_code(st);
}

static int command_modes(const cli_args *a)
{
    ttbi_case *c;
    int code = load(a, &c);
    if (code != EXIT_OK) return code;
    double *f = calloc((size_t)a->n_modes, sizeof *f);
    int *vertical = calloc((size_t)a->n_modes, sizeof *vertical);
    size_t n = 0;
    ttbi_error err;
    ttbi_status st = TTBI_ERR_NOMEM;
    if (a->out_dir && cli_make_directory(a->out_dir) != 0) {
        fprintf(stderr, "ttbi: cannot create directory '%s': %s\n", a->out_dir, strerror(errno));
        st = TTBI_ERR_IO;
    } else if (f && vertical) {
        st = ttbi_bridge_modes(c, (size_t)a->n_modes, f, vertical, &n, a->out_dir, &err);
        if (st == TTBI_OK) {
            printf("bridge natural frequencies (bridge alone, no track or train)\n");
            printf("  %4s %12s  %s\n", "mode", "f (Hz)", "kind");
            for (size_t k = 0; k < n; k++)
                printf("  %4zu %12.6f  %s\n", k + 1, f[k], vertical[k] ? "vertical" : "axial/pier");
            if (a->out_dir)
                printf("wrote %s/mode_shapes.csv and %s/modal.yaml\n", a->out_dir, a->out_dir);
        } else cli_print_error(&err);
    }
    free(f);
    free(vertical);
    ttbi_case_free(c);
    return cli_exit_code(st);
}

int main(int argc, char **argv)
{
    if (argc >= 2 && (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h"))) {
        usage(stdout);
        return EXIT_OK;
    }
    if (argc >= 2 && !strcmp(argv[1], "--version")) {
        printf("ttbi %s\n", TTBI_VERSION);
        return EXIT_OK;
    }
    if (argc >= 2 && !strcmp(argv[1], "plot")) {
        int measured = argc == 5 && !strcmp(argv[3], "--measured");
        if (argc != 3 && !measured) {
            usage(stderr);
            return EXIT_BAD_INPUT;
        }
        return cli_plot(argv[2], measured ? argv[4] : NULL);
    }
    if (argc >= 2 && !strcmp(argv[1], "calibrate")) return cli_calibrate(argc - 2, argv + 2);
    if (argc >= 2 && !strcmp(argv[1], "passages")) return cli_passages(argc - 2, argv + 2);
    cli_args a;
    if (parse_args(argc, argv, &a) != 0) {
        usage(stderr);
        return EXIT_BAD_INPUT;
    }
    if (!strcmp(a.command, "run")) return command_run(&a);
    if (!strcmp(a.command, "check")) return command_check(&a);
    if (!strcmp(a.command, "modes")) return command_modes(&a);
    if (!strcmp(a.command, "irregularity")) return command_irregularity(&a);
    if (!strcmp(a.command, "crosscheck")) {
        if (a.out_dir == NULL) {
            fprintf(stderr, "ttbi: crosscheck needs -o DIR\n");
            return EXIT_BAD_INPUT;
        }
        return cli_crosscheck(a.case_path, a.sets, a.n_sets, a.out_dir, &a.tol, &a.limits);
    }
    if (!strcmp(a.command, "sweep")) {
        if (a.out_dir == NULL) {
            fprintf(stderr, "ttbi: sweep needs -o DIR\n");
            return EXIT_BAD_INPUT;
        }
        if (a.n_sets > 0) {
            fprintf(stderr, "ttbi: sweep takes no --set; put overrides in the study's set:\n");
            return EXIT_BAD_INPUT;
        }
        return cli_sweep(a.case_path, a.out_dir, a.jobs, a.mpi, cli_make_directory);
    }
    fprintf(stderr, "ttbi: unknown command '%s'\n", a.command);
    usage(stderr);
    return EXIT_BAD_INPUT;
}
