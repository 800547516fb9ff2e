/*
 * test_calibrate.c — calibration (README, "Calibration"): a synthetic record of the small system
 * made at a known girder stiffness (0.85), with 3 % noise (a seeded generator) and an unknown
 * 1.3 s time shift, is fitted back to the stiffness within 1 % and the shift within one output
 * step; a two-key fit (stiffness and damping ratio) reports finite, positive standard errors
 * that cover the truth; a peak fit recovers the stiffness from the closed-form static deflection
 * PL³/(48EI) of a slowly crossed beam; these good fits are trusted (converged, no value at a
 * bound, fit quality good).  A fit that only a value beyond its bounds could satisfy (a peak of
 * stiffness 0.5 within [0.8, 1.2], the record of 0.85 within [0.9, 1.2]) ends at the bound and
 * is not converged; a record the model cannot explain (upside down) has a poor fit quality; the
 * CLI exits 3 and says so in calibration.yaml.  A record from CSV; bad input (unknown key, bad
 * bounds, a column that is no probe, a negative peak, a solver or output key, a bad CSV) is an
 * input error with its message before any run, and `ttbi calibrate` exits 2 writing nothing; a
 * CLI peak fit writes its files.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "assert_close.h"
#include "case_builders.h"
#include "cli_run.h"
#include "scratch_dir.h"
#include "text_file.h"
#include "ttbi.h"

static const char *const small_case = "cases/small-system.yaml";
static const double dt_out_s = 1e-3; /* the small system's output step */
static const double true_shift_s = 1.3;

/* A quasi-static crossing: a 25 m beam (EI = 2.87e9 · 2.9 N·m²), P = 56407.5 N at 0.25 m/s, the
 * force on a node at every output step; its mid-span peak is PL³/(48 EI · stiffness factor). */
static const char beam_yaml[] =
    "name: slow-beam\n"
    BEAM_25M_MOVING_FORCE_YAML
    "  speed_m_s: 0.25\n"
    "  start_x_m: 0.0\n"
    "solver: {dt_s: 2.0e-2, t_end_s: 100.0}\n"
    "outputs:\n"
    "  probes: [{name: midspan, kind: bridge, x_m: 12.5, quantity: displacement}]\n";

/* The same beam crossed at 1 m/s (a dynamic amplification of about v / (2 L f1) = 0.4 %, f1 =
 * 4.8 Hz), in 25 s: for the fits that end at a bound, which creep to it. */
static const char quick_beam_yaml[] =
    "name: quick-beam\n"
    BEAM_25M_MOVING_FORCE_YAML
    "  speed_m_s: 1.0\n"
    "  start_x_m: 0.0\n"
    "solver: {dt_s: 2.0e-2, t_end_s: 25.0}\n"
    "outputs:\n"
    "  probes: [{name: midspan, kind: bridge, x_m: 12.5, quantity: displacement}]\n";

/* ---- a synthetic record --------------------------------------------------------------------- */

typedef struct {
    double *t_s, *values;
    size_t n, cap, n_columns;
    size_t probes[2];
} series;

static int keep(void *user, double t_s, const double *values, size_t n_values)
{
    series *s = user;
    if (s->n == s->cap) {
        s->cap = s->cap ? 2 * s->cap : 4096;
        s->t_s = realloc(s->t_s, s->cap * sizeof *s->t_s);
        s->values = realloc(s->values, s->cap * s->n_columns * sizeof *s->values);
        assert_non_null(s->t_s);
        assert_non_null(s->values);
    }
    s->t_s[s->n] = t_s;
    for (size_t k = 0; k < s->n_columns; k++) {
        assert_true(s->probes[k] < n_values);
        s->values[s->n * s->n_columns + k] = values[s->probes[k]];
    }
    s->n++;
    return 0;
}

/* Standard normal deviates from a seeded xorshift64* generator (Box–Muller). */
static double normal(uint64_t *state)
{
    double u[2];
    for (int i = 0; i < 2; i++) {
        *state ^= *state >> 12;
        *state ^= *state << 25;
        *state ^= *state >> 27;
        u[i] = ((double)((*state * 2685821657736338717ULL) >> 11) + 0.5) / 9007199254740992.0;
    }
    return sqrt(-2.0 * log(u[0])) * cos(2.0 * 3.14159265358979323846 * u[1]);
}

/* The small system run with the overrides, probes kept, noise of 3 % of each column's peak,
 * times shifted by −1.3 s and the samples before the new origin dropped. */
static void synthetic_record(const char *const *sets, size_t n_sets, const size_t *probes,
                             size_t n_columns, series *s)
{
    ttbi_case *c;
    ttbi_sim *sim;
    ttbi_error err;
    *s = (series){.n_columns = n_columns};
    memcpy(s->probes, probes, n_columns * sizeof *probes);
    assert_int_equal(ttbi_case_load(small_case, sets, n_sets, &c, &err), TTBI_OK);
    assert_int_equal(ttbi_sim_create(c, &sim, &err), TTBI_OK);
    ttbi_sim_set_observer(sim, keep, s, NULL);
    assert_int_equal(ttbi_sim_run(sim, NULL, NULL, 0, NULL, NULL, &err), TTBI_OK);
    ttbi_sim_free(sim);
    ttbi_case_free(c);
    uint64_t state = 20261215;
    size_t n = 0;
    for (size_t k = 0; k < n_columns; k++) {
        double peak = 0;
        for (size_t j = 0; j < s->n; j++) peak = fmax(peak, fabs(s->values[j * n_columns + k]));
        for (size_t j = 0; j < s->n; j++) s->values[j * n_columns + k] += 0.03 * peak * normal(&state);
    }
    for (size_t j = 0; j < s->n; j++) {
        double t = s->t_s[j] - true_shift_s;
        if (t < -1e-9) continue;
        s->t_s[n] = t;
        memmove(&s->values[n * n_columns], &s->values[j * n_columns], n_columns * sizeof(double));
        n++;
    }
    s->n = n;
}

static void series_free(series *s)
{
    free(s->t_s);
    free(s->values);
}

/* A good fit: stopped on its tolerances, every value inside its bounds, the misfit below the
 * threshold. */
static void expect_trusted(const ttbi_calibration_result *out)
{
    assert_int_equal(out->converged, 1);
    for (size_t k = 0; k < out->n_keys; k++) assert_int_equal(out->fitted[k].at_bound, 0);
    assert_int_equal(out->time_shift_at_bound, 0);
    assert_int_equal(out->fit_quality_ok, 1);
    assert_true(out->fit_quality_misfit <= out->fit_quality_threshold);
    if (out->has_time_shift) {
        assert_close(out->fit_quality_misfit, out->rms_residual, 0, 0);
        assert_close(out->fit_quality_threshold, 0.5, 0, 0);
    }
}

static ttbi_calibration_spec record_spec(const ttbi_record *r, const ttbi_fit_key *keys,
                                         size_t n_keys)
{
    return (ttbi_calibration_spec){.size = sizeof(ttbi_calibration_spec), .case_path = small_case,
                                   .keys = keys, .n_keys = n_keys, .record = r, .jobs = 2};
}

/* ---- fits ----------------------------------------------------------------------------------- */

static void test_record_fit_recovers_stiffness_and_shift(void **state)
{
    (void)state;
    const char *sets[] = {"bridge.stiffness_factor=0.85"};
    const size_t probes[] = {0};
    const char *columns[] = {"bridge_midspan_disp_m"};
    series s;
    synthetic_record(sets, 1, probes, 1, &s);
    ttbi_record r = {.n_columns = 1, .n_samples = s.n, .columns = columns, .t_s = s.t_s,
                     .values = s.values};
    ttbi_fit_key key = {.key = "bridge.stiffness_factor", .lo = NAN, .hi = NAN};
    ttbi_calibration_spec spec = record_spec(&r, &key, 1);
    ttbi_calibration_result out = {.size = sizeof out};
    ttbi_error err;
    assert_int_equal(ttbi_calibrate(&spec, &out, &err), TTBI_OK);
    print_message("stiffness %.5f ± %.5f (from %.2f in [%.2f, %.2f]), shift %.5f ± %.2g s "
                  "(initial %.4f), rms %.4f (initial %.4f), %ld runs, %ld iterations\n",
                  out.fitted[0].value, out.fitted[0].standard_error, out.fitted[0].initial,
                  out.fitted[0].lo, out.fitted[0].hi, out.time_shift_s,
                  out.time_shift_standard_error_s, out.initial_time_shift_s, out.rms_residual,
                  out.initial_rms_residual, out.runs, out.iterations);
    assert_true(out.converged);
    assert_close(out.fitted[0].initial, 1.0, 0, 0);
    assert_close(out.fitted[0].value, 0.85, 0.01, 0);
    assert_close(out.time_shift_s, true_shift_s, 0, dt_out_s);
    assert_true(out.fitted[0].standard_error > 0 && out.fitted[0].standard_error < 0.01);
    assert_true(out.rms_residual < out.initial_rms_residual);
    assert_true(out.runs >= 3);
    expect_trusted(&out);
    assert_int_equal(out.n_rows, s.n);
    assert_string_equal(out.column_names[0], "bridge_midspan_disp_m");
    ttbi_calibration_result_free(&out);
    series_free(&s);
}

static void test_two_keys_with_standard_errors(void **state)
{
    (void)state;
    const char *sets[] = {"bridge.stiffness_factor=0.85", "bridge.damping.ratio=0.04"};
    const size_t probes[] = {0, 1};
    const char *columns[] = {"bridge_midspan_disp_m", "bridge_midspan_acc_m_s2"};
    series s;
    synthetic_record(sets, 2, probes, 2, &s);
    ttbi_record r = {.n_columns = 2, .n_samples = s.n, .columns = columns, .t_s = s.t_s,
                     .values = s.values};
    ttbi_fit_key keys[] = {{.key = "bridge.stiffness_factor", .lo = 0.5, .hi = 1.5},
                           {.key = "bridge.damping.ratio", .lo = 0.005, .hi = 0.1}};
    ttbi_calibration_spec spec = record_spec(&r, keys, 2);
    ttbi_calibration_result out = {.size = sizeof out};
    ttbi_error err;
    assert_int_equal(ttbi_calibrate(&spec, &out, &err), TTBI_OK);
    for (size_t k = 0; k < 2; k++)
        print_message("%s = %.5f ± %.5f (from %.3f)\n", out.fitted[k].key, out.fitted[k].value,
                      out.fitted[k].standard_error, out.fitted[k].initial);
    print_message("shift %.5f s, rms %.4f, %ld runs, %ld iterations\n", out.time_shift_s,
                  out.rms_residual, out.runs, out.iterations);
    assert_true(out.converged);
    const double truth[] = {0.85, 0.04};
    for (size_t k = 0; k < 2; k++) {
        double se = out.fitted[k].standard_error;
        assert_true(isfinite(se) && se > 0);
        assert_close(out.fitted[k].value, truth[k], 0, 4 * se);
    }
    assert_close(out.fitted[0].value, 0.85, 0.01, 0);
    assert_close(out.time_shift_s, true_shift_s, 0, dt_out_s);
    expect_trusted(&out);
    ttbi_calibration_result_free(&out);
    series_free(&s);
}

static void test_peak_fit_matches_static_deflection(void **state)
{
    (void)state;
    const double P_N = 56407.5, L_m = 25.0, EI_N_m2 = 2.87e9 * 2.9, factor = 0.85;
    ttbi_fit_peak peak = {.probe = "midspan_m", .value = P_N * pow(L_m, 3) / (48 * EI_N_m2 * factor)};
    ttbi_fit_key key = {.key = "bridge.stiffness_factor", .lo = 0.5, .hi = 2.0};
    ttbi_calibration_spec spec = {.size = sizeof spec, .case_path = "slow-beam",
                                  .case_yaml = beam_yaml,
                                  .case_yaml_len = strlen(beam_yaml), .keys = &key, .n_keys = 1,
                                  .peaks = &peak, .n_peaks = 1, .jobs = 1};
    ttbi_calibration_result out = {.size = sizeof out};
    ttbi_error err;
    assert_int_equal(ttbi_calibrate(&spec, &out, &err), TTBI_OK);
    print_message("peak %.6g m: stiffness %.6f, %ld runs, %ld iterations\n", peak.value,
                  out.fitted[0].value, out.runs, out.iterations);
    assert_true(out.converged);
    /* within the dynamic amplification of the slow crossing, about v / (2 L f1) = 0.1 % */
    assert_close(out.fitted[0].value, factor, 2e-3, 0);
    assert_true(isnan(out.fitted[0].standard_error)); /* one peak, one key */
    assert_int_equal(out.has_time_shift, 0);
    assert_close(out.measured[0], peak.value, 0, 0);
    expect_trusted(&out);
    assert_close(out.fit_quality_misfit, 0, 0, 1e-6); /* one peak, one key: matched */
    assert_close(out.fit_quality_threshold, 0.05, 0, 0);
    ttbi_calibration_result_free(&out);
}

/* ---- fits that cannot be trusted ------------------------------------------------------------- */

/* The quick beam's static peak at stiffness 0.5, fitted within [0.8, 1.2]: the best the bounds
 * allow is 0.8, whose peak is 0.5 / 0.8 of the measured one (a relative residual of −0.375). */
static void test_peak_beyond_the_bounds_is_at_bound(void **state)
{
    (void)state;
    const double P_N = 56407.5, L_m = 25.0, EI_N_m2 = 2.87e9 * 2.9;
    ttbi_fit_peak peak = {.probe = "midspan", .value = P_N * pow(L_m, 3) / (48 * EI_N_m2 * 0.5)};
    ttbi_fit_key key = {.key = "bridge.stiffness_factor", .lo = 0.8, .hi = 1.2};
    ttbi_calibration_spec spec = {.size = sizeof spec, .case_path = "quick-beam", .case_yaml = quick_beam_yaml,
                                  .case_yaml_len = strlen(quick_beam_yaml), .keys = &key,
                                  .n_keys = 1, .peaks = &peak, .n_peaks = 1, .jobs = 1};
    ttbi_calibration_result out = {.size = sizeof out};
    ttbi_error err;
    assert_int_equal(ttbi_calibrate(&spec, &out, &err), TTBI_OK);
    print_message("stiffness %.6f in [0.8, 1.2], misfit %.4f, %ld runs, %ld iterations\n",
                  out.fitted[0].value, out.fit_quality_misfit, out.runs, out.iterations);
    assert_int_equal(out.fitted[0].at_bound, 1);
    assert_close(out.fitted[0].value, 0.8, 0, 1e-3 * 0.4);
    assert_int_equal(out.converged, 0);
    assert_int_equal(out.fit_quality_ok, 0);
    assert_close(out.fit_quality_misfit, 1 - 0.5 / 0.8, 2e-2, 0); /* less the amplification */
    ttbi_calibration_result_free(&out);
}

/* The quick beam's fit to a record of its mid-span (a sample every 0.05 s for 22.5 s), the key
 * within [lo, hi]. */
static void beam_record_fit(const double *values, double lo, double hi,
                            ttbi_calibration_result *out)
{
    enum { N = 451 };
    static double t[N];
    for (size_t j = 0; j < N; j++) t[j] = 0.05 * (double)j;
    const char *columns[] = {"midspan_m"};
    ttbi_record r = {.n_columns = 1, .n_samples = N, .columns = columns, .t_s = t,
                     .values = values};
    ttbi_fit_key key = {.key = "bridge.stiffness_factor", .lo = lo, .hi = hi};
    ttbi_calibration_spec spec = {.size = sizeof spec, .case_path = "quick-beam", .case_yaml = quick_beam_yaml,
                                  .case_yaml_len = strlen(quick_beam_yaml), .keys = &key,
                                  .n_keys = 1, .record = &r, .jobs = 1};
    ttbi_error err;
    assert_int_equal(ttbi_calibrate(&spec, out, &err), TTBI_OK);
    print_message("stiffness %.5f in [%.2f, %.2f], shift %.3f s, rms %.4f, %ld runs, %ld "
                  "iterations\n", out->fitted[0].value, lo, hi, out->time_shift_s,
                  out->rms_residual, out->runs, out->iterations);
}

/* The static mid-span deflection of the quick beam's force at a = v (t + 1.25 s), stiffness 0.85
 * (P a (3L² − 4a²) / (48 EI), a mirrored beyond L/2), fitted within [0.9, 1.2]: it ends at the
 * bound 0.9, though its misfit stays small (the two judgements are apart: the model at 0.9 is
 * 0.85/0.9 of the record).  A 0.8 Hz sine of the same size: no stiffness and shift explain it,
 * the rms residual is about the record's own σ (1: nothing explained). */
static void test_record_beyond_the_bounds_or_unexplained(void **state)
{
    (void)state;
    const double P_N = 56407.5, L_m = 25.0, EI_N_m2 = 2.87e9 * 2.9, v_m_s = 1.0;
    double deflection[451], sine[451];
    for (size_t j = 0; j < 451; j++) {
        double t = 0.05 * (double)j, a = fmin(v_m_s * (t + 1.25), L_m - v_m_s * (t + 1.25));
        deflection[j] = P_N * a * (3 * L_m * L_m - 4 * a * a) / (48 * EI_N_m2 * 0.85);
        sine[j] = 2e-3 * sin(2 * 3.14159265358979323846 * 4 * t / 5); /* 0.8 Hz: off f1 */
    }
    ttbi_calibration_result out = {.size = sizeof out};
    beam_record_fit(deflection, 0.9, 1.2, &out);
    assert_int_equal(out.fitted[0].at_bound, 1);
    assert_close(out.fitted[0].value, 0.9, 0, 1e-3 * 0.3);
    assert_int_equal(out.converged, 0);
    assert_int_equal(out.time_shift_at_bound, 0);
    assert_close(out.time_shift_s, 1.25, 0, 0.05); /* a step of the record */
    assert_close(out.fit_quality_misfit, out.rms_residual, 0, 0);
    assert_close(out.fit_quality_threshold, 0.5, 0, 0);
    assert_int_equal(out.fit_quality_ok, 1);
    ttbi_calibration_result_free(&out);
    beam_record_fit(sine, 0.5, 2.0, &out);
    assert_int_equal(out.fit_quality_ok, 0);
    assert_true(out.fit_quality_misfit > 0.9);
    ttbi_calibration_result_free(&out);
}

/* ---- bad input ------------------------------------------------------------------------------ */

static int count_progress(void *user, long iteration, long runs, double rms)
{
    (void)iteration, (void)runs, (void)rms;
    ++*(int *)user;
    return 0;
}

/* Refused before any run: no run counted, the progress never called. */
static void expect_input_error(const ttbi_calibration_spec *spec, const char *part)
{
    ttbi_calibration_result out = {.size = sizeof out};
    ttbi_error err;
    ttbi_calibration_spec s = *spec;
    int calls = 0;
    s.progress = count_progress;
    s.user = &calls;
    assert_int_equal(ttbi_calibrate(&s, &out, &err), TTBI_ERR_INPUT);
    if (strstr(err.message, part) == NULL) fail_msg("message '%s' lacks '%s'", err.message, part);
    assert_int_equal(out.runs, 0);
    assert_int_equal(calls, 0);
    ttbi_calibration_result_free(&out);
}

static void test_bad_spec_is_an_input_error(void **state)
{
    (void)state;
    double t[] = {0, 1, 2}, v[] = {0, 1, 0};
    const char *columns[] = {"bridge_midspan_disp_m"}, *wrong[] = {"no_such_probe_m"};
    ttbi_record r = {.n_columns = 1, .n_samples = 3, .columns = columns, .t_s = t, .values = v};
    ttbi_record r_wrong = r;
    r_wrong.columns = wrong;
    ttbi_fit_key unknown = {.key = "bridge.stifness_factor", .lo = NAN, .hi = NAN};
    ttbi_fit_key bounds = {.key = "bridge.stiffness_factor", .lo = 2.0, .hi = 1.0};
    ttbi_fit_key good = {.key = "bridge.stiffness_factor", .lo = NAN, .hi = NAN};
    ttbi_calibration_spec s = record_spec(&r, &unknown, 1);
    expect_input_error(&s, "not a numeric key");
    s = record_spec(&r, &bounds, 1);
    expect_input_error(&s, "LO < HI");
    s = record_spec(&r_wrong, &good, 1);
    expect_input_error(&s, "'no_such_probe_m' is not a probe of the case");
    ttbi_fit_key value_out_of_case = {.key = "bridge.stiffness_factor", .lo = -2.0, .hi = -1.0};
    s = record_spec(&r, &value_out_of_case, 1);
    expect_input_error(&s, "stiffness_factor"); /* −1.5 is not a valid stiffness factor */
    /* a peak is an absolute maximum: a negative one cannot be measured */
    ttbi_fit_peak negative = {.probe = "bridge_midspan_disp", .value = -1e-3};
    s = (ttbi_calibration_spec){.size = sizeof s, .case_path = small_case, .keys = &good, .n_keys = 1,
                                .peaks = &negative, .n_peaks = 1, .jobs = 1};
    expect_input_error(&s, "peak bridge_midspan_disp=-0.001: a measured peak is an absolute "
                           "maximum; expected a finite, positive value");
    /* the solver's, the outputs' settings are no property of the system */
    ttbi_fit_key dt = {.key = "solver.dt_s", .lo = NAN, .hi = NAN};
    s = record_spec(&r, &dt, 1);
    expect_input_error(&s, "fit key solver.dt_s: section solver does not describe the system");
    expect_input_error(&s, "may be fitted: bridge, track, train, irregularity");
    ttbi_fit_key probe_x = {.key = "outputs.probes.0.x_m", .lo = NAN, .hi = NAN};
    s = record_spec(&r, &probe_x, 1);
    expect_input_error(&s, "section outputs does not describe the system");
    /* keys of the train, the track and the irregularity pass that check (and fail on the probe) */
    const char *system_keys[] = {"train.speed_km_h", "track.ballast.k_N_m2",
                                 "irregularity.amplitude_m"};
    for (size_t i = 0; i < 3; i++) {
        ttbi_fit_key k = {.key = system_keys[i], .lo = NAN, .hi = NAN};
        s = record_spec(&r_wrong, &k, 1);
        expect_input_error(&s, "'no_such_probe_m' is not a probe of the case");
    }
}

static void test_record_from_csv(void **state)
{
    (void)state;
    char path[256];
    ttbi_record *r;
    ttbi_error err;
    snprintf(path, sizeof path, "%s/rec.csv", scratch_dir());
    write_text_file(path, "# a record\nbridge_midspan_disp_m, t_s\n1.5e-3, 0.0\n2.5e-3, 0.5\n\n");
    assert_int_equal(ttbi_record_load(path, &r, &err), TTBI_OK);
    assert_int_equal(r->n_columns, 1);
    assert_int_equal(r->n_samples, 2);
    assert_string_equal(r->columns[0], "bridge_midspan_disp_m");
    assert_close(r->t_s[1], 0.5, 0, 0);
    assert_close(r->values[1], 2.5e-3, 0, 0);
    ttbi_record_free(r);
    write_text_file(path, "t_s,bridge_midspan_disp_m\n0.0,1e-3\n0.5,abc\n");
    assert_int_equal(ttbi_record_load(path, &r, &err), TTBI_ERR_INPUT);
    assert_null(r);
    assert_int_equal(err.line, 3);
    assert_int_equal(err.column, 5);
    write_text_file(path, "t_s,bridge_midspan_disp_m\n0.5,1e-3\n0.5,2e-3\n");
    assert_int_equal(ttbi_record_load(path, &r, &err), TTBI_ERR_INPUT);
    assert_non_null(strstr(err.message, "increasing"));
}

/* ---- the command line ----------------------------------------------------------------------- */

static void expect_exit_2(const char *args, const char *part, const char *dir)
{
    char cmd[2048], err[4096];
    snprintf(cmd, sizeof cmd, "calibrate %s -o '%s'", args, dir);
    assert_int_equal(cli_run(cmd, err, sizeof err), 2);
    if (strstr(err, part) == NULL) fail_msg("ttbi %s: stderr '%s' lacks '%s'", cmd, err, part);
    assert_int_equal(access(dir, F_OK), -1);
}

static void test_cli_bad_input_exits_2_and_writes_nothing(void **state)
{
    (void)state;
    char rec[256], dir[256], args[1024];
    snprintf(rec, sizeof rec, "%s/cli_rec.csv", scratch_dir());
    snprintf(dir, sizeof dir, "%s/cli_out", scratch_dir());
    write_text_file(rec, "t_s,bridge_midspan_disp_m\n0.0,0.0\n0.5,1e-3\n1.0,0.0\n");
    snprintf(args, sizeof args, "%s --measured %s --fit bridge.stifness_factor", small_case, rec);
    expect_exit_2(args, "not a numeric key", dir);
    snprintf(args, sizeof args, "%s --measured %s --fit bridge.stiffness_factor=2:1", small_case,
             rec);
    expect_exit_2(args, "LO < HI", dir);
    write_text_file(rec, "t_s,carbody_disp_m\n0.0,0.0\n0.5,1e-3\n1.0,0.0\n");
    snprintf(args, sizeof args, "%s --measured %s --fit bridge.stiffness_factor", small_case, rec);
    expect_exit_2(args, "'carbody_disp_m' is not a probe of the case", dir);
    snprintf(args, sizeof args, "%s --peak bridge_midspan_disp=abc --fit bridge.stiffness_factor",
             small_case);
    expect_exit_2(args, "PROBE=VALUE", dir);
    snprintf(args, sizeof args, "%s --fit bridge.stiffness_factor", small_case);
    expect_exit_2(args, "--measured FILE.csv or --peak", dir);
    snprintf(args, sizeof args, "%s --peak bridge_midspan_disp=-1 --fit bridge.stiffness_factor",
             small_case);
    expect_exit_2(args, "peak bridge_midspan_disp=-1: a measured peak is an absolute maximum", dir);
    snprintf(args, sizeof args, "%s --peak bridge_midspan_disp=1e-3 --fit solver.dt_s", small_case);
    expect_exit_2(args, "may be fitted: bridge, track, train, irregularity", dir);
}

static void test_cli_peak_fit_writes_its_files(void **state)
{
    (void)state;
    char yaml[256], dir[256], args[1024], out[8192];
    snprintf(yaml, sizeof yaml, "%s/slow-beam.yaml", scratch_dir());
    snprintf(dir, sizeof dir, "%s/peak_fit", scratch_dir());
    write_text_file(yaml, beam_yaml);
    double peak = 56407.5 * pow(25.0, 3) / (48 * 2.87e9 * 2.9 * 0.85);
    snprintf(args, sizeof args, "calibrate %s --peak midspan=%.9g --fit "
             "bridge.stiffness_factor=0.5:2 -o %s -j 1", yaml, peak, dir);
    int code = cli_run_output(args, out, sizeof out);
    if (code != 0) fail_msg("exit %d: %s", code, out);
    assert_non_null(strstr(out, "bridge.stiffness_factor: {value: 0.85"));
    assert_non_null(strstr(out, "at_bound: false}"));
    assert_non_null(strstr(out, "verdict: good\n"));
    assert_non_null(strstr(out, "trusted: true\n"));
    assert_null(strstr(out, "warning"));
    assert_true(cli_file_exists(dir, "calibration.yaml"));
    assert_true(cli_file_exists(dir, "calibration.csv"));
    assert_true(cli_file_exists(dir, "fitted/history.csv"));
    assert_true(cli_file_exists(dir, "fitted/summary.yaml"));
    assert_true(cli_file_exists(dir, "fig_calibration.png"));
    snprintf(args, sizeof args, "calibrate %s --peak midspan=%.9g --fit "
             "bridge.stiffness_factor=0.6:2 -o %s -j 1", yaml, peak, dir);
    assert_int_equal(cli_run(args, out, sizeof out), 2); /* another calibration's directory */
    assert_non_null(strstr(out, "already holds another calibration"));
}

/* A peak that only stiffness 0.5 gives, fitted within [0.8, 1.2]: exit 3 (finished, written, not
 * to be trusted), the warnings on stderr and in calibration.yaml. */
static void test_cli_fit_at_a_bound_exits_3(void **state)
{
    (void)state;
    char yaml[256], dir[256], args[1024], out[8192], text[8192], path[512];
    snprintf(yaml, sizeof yaml, "%s/quick-beam.yaml", scratch_dir());
    snprintf(dir, sizeof dir, "%s/bound_fit", scratch_dir());
    write_text_file(yaml, quick_beam_yaml);
    double peak = 56407.5 * pow(25.0, 3) / (48 * 2.87e9 * 2.9 * 0.5);
    snprintf(args, sizeof args, "calibrate %s --peak midspan=%.9g --fit "
             "bridge.stiffness_factor=0.8:1.2 -o %s -j 1", yaml, peak, dir);
    int code = cli_run(args, out, sizeof out);
    if (code != 3) fail_msg("exit %d (expected 3): %s", code, out);
    assert_non_null(strstr(out, "ttbi: warning: bridge.stiffness_factor = 0.8"));
    assert_non_null(strstr(out, "is at a bound of [0.8, 1.2]"));
    assert_non_null(strstr(out, "ttbi: warning: poor fit: a fitted peak is 37."));
    snprintf(path, sizeof path, "%s/calibration.yaml", dir);
    assert_int_equal(cli_read_file(path, text, sizeof text), 0);
    const char *expected[] = {"at_bound: true}", "judged: largest_relative_peak_residual",
                              "threshold: 0.05\n", "verdict: poor\n", "converged: false\n",
                              "trusted: false\n", "warnings:\n  - \"bridge.stiffness_factor"};
    for (size_t i = 0; i < sizeof expected / sizeof expected[0]; i++)
        if (strstr(text, expected[i]) == NULL) fail_msg("calibration.yaml lacks '%s':\n%s",
                                                       expected[i], text);
    assert_true(cli_file_exists(dir, "fitted/history.csv"));
}

/* `ttbi plot RUN --measured FILE`: the record's column drawn over the run's figure. */
static void test_cli_plot_overlays_a_record(void **state)
{
    (void)state;
    char run[256], rec[256], args[1024], out[8192];
    snprintf(run, sizeof run, "%s/overlay_run", scratch_dir());
    snprintf(rec, sizeof rec, "%s/overlay.csv", scratch_dir());
    write_text_file(rec, "t_s,bridge_midspan_disp_m\n0.0,0.0\n1.0,1e-3\n2.0,0.0\n");
    snprintf(args, sizeof args, "run %s -o %s --set solver.t_end_s=0.5", small_case, run);
    assert_int_equal(cli_run(args, out, sizeof out), 0);
    snprintf(args, sizeof args, "plot %s --measured %s", run, rec);
    int code = cli_run_output(args, out, sizeof out);
    if (code != 0) fail_msg("exit %d: %s", code, out);
    assert_true(cli_file_exists(run, "fig7_midspan.png"));
    snprintf(args, sizeof args, "plot %s --measured %s/none.csv", run, scratch_dir());
    assert_int_equal(cli_run(args, out, sizeof out), 2);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_record_fit_recovers_stiffness_and_shift),
        cmocka_unit_test(test_two_keys_with_standard_errors),
        cmocka_unit_test(test_peak_fit_matches_static_deflection),
        cmocka_unit_test(test_peak_beyond_the_bounds_is_at_bound),
        cmocka_unit_test(test_record_beyond_the_bounds_or_unexplained),
        cmocka_unit_test(test_bad_spec_is_an_input_error),
        cmocka_unit_test(test_record_from_csv),
        cmocka_unit_test(test_cli_bad_input_exits_2_and_writes_nothing),
        cmocka_unit_test(test_cli_peak_fit_writes_its_files),
        cmocka_unit_test(test_cli_fit_at_a_bound_exits_3),
        cmocka_unit_test(test_cli_plot_overlays_a_record),
    };
    return cmocka_run_group_tests_name("calibrate", tests, scratch_dir_create, scratch_dir_remove);
}
