/*
 * test_locale.c — a host in a comma-decimal locale (de_DE.UTF-8: "1,5") reads the same numbers
 * as one in the C locale: a case with a measured irregularity profile loads and runs to
 * bit-identical probe extremes, a measured record (ttbi_record_load) loads to the same values,
 * and the host's locale is left as it was.  The command line gives byte-identical histories
 * whatever LC_ALL its environment sets.
 *
 * The locale is generated when the system lacks it (host_locale.c: localedef, of Debian's
 * locales package, into build/tests/locale, found through LOCPATH); if it cannot be, the tests
 * fail.
 */
#include <locale.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "assert_close.h"
#include "cli_run.h"
#include "host_locale.h"
#include "scratch_dir.h"
#include "text_file.h"
#include "ttbi.h"

enum { PROFILE_ROWS = 401, RECORD_ROWS = 50, MAX_PROBES = 8 };

/* Switch the whole process to HOST_LOCALE, generating it first if the system has none. */
static void host_locale_enter(void)
{
    host_locale_prepare();
    assert_non_null(setlocale(LC_ALL, HOST_LOCALE));
    assert_string_equal(localeconv()->decimal_point, ",");
}

static void host_locale_leave(void)
{
    assert_non_null(setlocale(LC_ALL, "C"));
    assert_string_equal(localeconv()->decimal_point, ".");
}

/* Every test starts in the C locale (a failed one may have left the host's). */
static int c_locale(void **state)
{
    (void)state;
    return setlocale(LC_ALL, "C") == NULL ? -1 : 0;
}

/* A profile from x = -100.000 m every 0.5 m, three decimals as a surveyor's file has them. */
static void write_profile(const char *path)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs("x_m,r_m\n", f);
    for (int i = 0; i < PROFILE_ROWS; i++)
        fprintf(f, "%.3f,%.6e\n", -100.0 + 0.5 * i, 1e-3 * sin(0.7 * i));
    assert_int_equal(fclose(f), 0);
}

/* cases/beam-sprung-mass.yaml (its sprung mass feels the rail) on the profile of path, into yaml
 * (size bytes). */
static void case_on_profile(const char *profile, char *yaml, size_t size)
{
    FILE *f = fopen("cases/beam-sprung-mass.yaml", "r");
    assert_non_null(f);
    size_t len = fread(yaml, 1, size - 600, f);
    assert_true(feof(f));
    fclose(f);
    snprintf(yaml + len, 600, "irregularity: {kind: file, file: '%s'}\n", profile);
}

/* That case's probe extremes into out (its files into dir, if not NULL); their number. */
static size_t run_on_profile(const char *profile, const char *dir, ttbi_probe_result *out)
{
    char yaml[8192];
    case_on_profile(profile, yaml, sizeof yaml);
    ttbi_case *c;
    ttbi_sim *sim;
    ttbi_error err;
    if (ttbi_case_load_buffer(yaml, strlen(yaml), "cases/beam-sprung-mass.yaml", NULL, 0, &c,
                              &err) != TTBI_OK)
        fail_msg("%s:%ld:%ld: %s", err.file, err.line, err.column, err.message);
    if (ttbi_sim_create(c, &sim, &err) != TTBI_OK ||
        ttbi_sim_run(sim, dir, NULL, 0, NULL, NULL, &err) != TTBI_OK)
        fail_msg("%s:%ld:%ld: %s", err.file, err.line, err.column, err.message);
    size_t n = ttbi_sim_probe_count(sim);
    assert_true(n >= 2 && n <= MAX_PROBES);
    for (size_t i = 0; i < n; i++) {
        out[i] = (ttbi_probe_result){.size = sizeof out[i]};
        assert_int_equal(ttbi_sim_probe_result(sim, i, &out[i], &err), TTBI_OK);
    }
    ttbi_sim_free(sim);
    ttbi_case_free(c);
    return n;
}

static void expect_same_bits(double a, double b, const char *what, size_t i)
{
    if (memcmp(&a, &b, sizeof a) != 0)
        fail_msg("%s %zu: %.17g in the C locale, %.17g in " HOST_LOCALE, what, i, a, b);
}

static void test_profile_case_runs_the_same(void **state)
{
    (void)state;
    char profile[256];
    snprintf(profile, sizeof profile, "%s/profile.csv", scratch_dir());
    write_profile(profile);
    ttbi_probe_result in_c[MAX_PROBES], in_host[MAX_PROBES];
    size_t n = run_on_profile(profile, NULL, in_c);
    assert_true(in_c[0].abs_max > 1e-3); /* the beam's ≈ 2.4 mm: the run is the real one */
    host_locale_enter();
    size_t n_host = run_on_profile(profile, NULL, in_host);
    assert_string_equal(localeconv()->decimal_point, ","); /* the host's locale untouched */
    host_locale_leave();
    assert_int_equal(n_host, n);
    for (size_t i = 0; i < n; i++) {
        expect_same_bits(in_c[i].max, in_host[i].max, "max of probe", i);
        expect_same_bits(in_c[i].min, in_host[i].min, "min of probe", i);
        expect_same_bits(in_c[i].abs_max, in_host[i].abs_max, "abs_max of probe", i);
        expect_same_bits(in_c[i].t_abs_max_s, in_host[i].t_abs_max_s, "t_abs_max_s of probe", i);
    }
}

/* The files a host in that locale gets from ttbi_sim_run: '.' decimals, byte for byte those of
 * the C locale (the library switches the calling thread alone while it writes). */
static void test_files_written_the_same(void **state)
{
    (void)state;
    char profile[256], dir[2][256], path[512];
    static char text_c[1 << 20], text_host[1 << 20];
    snprintf(profile, sizeof profile, "%s/profile_files.csv", scratch_dir());
    write_profile(profile);
    ttbi_probe_result out[MAX_PROBES];
    for (int k = 0; k < 2; k++) {
        snprintf(dir[k], sizeof dir[k], "%s/files_%d", scratch_dir(), k);
        assert_int_equal(mkdir(dir[k], 0755), 0);
        if (k == 1) host_locale_enter();
        run_on_profile(profile, dir[k], out);
        if (k == 1) {
            assert_string_equal(localeconv()->decimal_point, ","); /* the host's, restored */
            host_locale_leave();
        }
    }
    static const char *const names[] = {"history.csv", "irregularity.csv", "envelope.csv"};
    for (size_t i = 0; i < sizeof names / sizeof *names; i++) {
        snprintf(path, sizeof path, "%s/%s", dir[0], names[i]);
        assert_int_equal(cli_read_file(path, text_c, sizeof text_c), 0);
        snprintf(path, sizeof path, "%s/%s", dir[1], names[i]);
        assert_int_equal(cli_read_file(path, text_host, sizeof text_host), 0);
        assert_non_null(strstr(text_c, "e-0"));
        if (strcmp(text_c, text_host) != 0) fail_msg("%s differs in " HOST_LOCALE, names[i]);
    }
    snprintf(path, sizeof path, "%s/summary.yaml", dir[1]);
    assert_int_equal(cli_read_file(path, text_host, sizeof text_host), 0);
    assert_non_null(strstr(text_host, "dt_s: 0.001"));
}

/* A record with decimals: the loaded values are strtod's of the C locale, bit for bit. */
static void test_record_loads_the_same(void **state)
{
    (void)state;
    char path[256], text[RECORD_ROWS * 64 + 64], *p = text;
    double t_s[RECORD_ROWS], disp_m[RECORD_ROWS];
    snprintf(path, sizeof path, "%s/record.csv", scratch_dir());
    p += sprintf(p, "t_s,bridge_midspan_disp_m\n");
    for (int i = 0; i < RECORD_ROWS; i++) {
        char t_text[32], d_text[32];
        snprintf(t_text, sizeof t_text, "%.3f", 0.125 * i);
        snprintf(d_text, sizeof d_text, "%.6f", -2.5e-3 * sin(0.3 * i) - 0.5);
        t_s[i] = strtod(t_text, NULL);
        disp_m[i] = strtod(d_text, NULL);
        p += sprintf(p, "%s,%s\n", t_text, d_text);
    }
    write_text_file(path, text);
    host_locale_enter();
    ttbi_record *r;
    ttbi_error err;
    ttbi_status st = ttbi_record_load(path, &r, &err);
    assert_string_equal(localeconv()->decimal_point, ",");
    host_locale_leave();
    if (st != TTBI_OK) fail_msg("%s:%ld:%ld: %s", err.file, err.line, err.column, err.message);
    assert_int_equal(r->n_columns, 1);
    assert_int_equal(r->n_samples, RECORD_ROWS);
    for (size_t i = 0; i < RECORD_ROWS; i++) {
        expect_same_bits(t_s[i], r->t_s[i], "t_s of row", i);
        expect_same_bits(disp_m[i], r->values[i], "bridge_midspan_disp_m of row", i);
    }
    ttbi_record_free(r);
}

/* A fit in a comma-decimal host: the fitted keys reach the case as overrides written by the
 * library, in its worker threads too (which run in the process's locale); the fit is the C
 * locale's, bit for bit. */
static ttbi_status fit_small_system(ttbi_calibration_result *out, ttbi_error *err)
{
    ttbi_fit_key key = {.key = "bridge.stiffness_factor", .lo = 0.5, .hi = 1.5};
    ttbi_fit_peak peak = {.probe = "bridge_midspan_disp", .value = 3.9e-3};
    const char *sets[] = {"solver.t_end_s=0.6"};
    ttbi_calibration_spec spec = {.size = sizeof spec, .case_path = "cases/small-system.yaml",
                                  .overrides = sets, .n_overrides = 1, .keys = &key,
                                  .n_keys = 1, .peaks = &peak, .n_peaks = 1, .jobs = 2};
    *out = (ttbi_calibration_result){.size = sizeof *out};
    return ttbi_calibrate(&spec, out, err);
}

static void test_fit_is_the_same(void **state)
{
    (void)state;
    ttbi_calibration_result c_out, host_out;
    ttbi_error err;
    if (fit_small_system(&c_out, &err) != TTBI_OK) fail_msg("C locale: %s", err.message);
    host_locale_enter();
    ttbi_status st = fit_small_system(&host_out, &err);
    host_locale_leave();
    if (st != TTBI_OK) fail_msg("%s: %s", HOST_LOCALE, err.message);
    assert_int_equal(host_out.runs, c_out.runs);
    expect_same_bits(c_out.fitted[0].value, host_out.fitted[0].value, "fitted stiffness, run", 0);
    ttbi_calibration_result_free(&c_out);
    ttbi_calibration_result_free(&host_out);
}

/* The command line never takes the locale of its environment: the same history either way. */
static void test_cli_ignores_the_environment_locale(void **state)
{
    (void)state;
    host_locale_enter(); /* generates the locale if need be and sets LOCPATH for the child */
    host_locale_leave();
    char args[1024], err[4096], path_c[512], path_host[512], yaml[8192];
    static char history_c[1 << 20], history_host[1 << 20];
    snprintf(path_c, sizeof path_c, "%s/profile_cli.csv", scratch_dir());
    write_profile(path_c);
    case_on_profile(path_c, yaml, sizeof yaml);
    snprintf(path_host, sizeof path_host, "%s/case.yaml", scratch_dir());
    write_text_file(path_host, yaml);
    const char *env[] = {"C", HOST_LOCALE};
    for (int k = 0; k < 2; k++) {
        setenv("LC_ALL", env[k], 1);
        snprintf(args, sizeof args, "run %s/case.yaml -o %s/cli_%d", scratch_dir(), scratch_dir(),
                 k);
        int code = cli_run(args, err, sizeof err);
        if (code != 0) fail_msg("LC_ALL=%s ttbi %s: exit %d: %s", env[k], args, code, err);
    }
    unsetenv("LC_ALL");
    snprintf(path_c, sizeof path_c, "%s/cli_0/history.csv", scratch_dir());
    snprintf(path_host, sizeof path_host, "%s/cli_1/history.csv", scratch_dir());
    assert_int_equal(cli_read_file(path_c, history_c, sizeof history_c), 0);
    assert_int_equal(cli_read_file(path_host, history_host, sizeof history_host), 0);
    assert_non_null(strstr(history_c, "e-0")); /* numbers with a decimal point in it */
    assert_string_equal(history_host, history_c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup(test_profile_case_runs_the_same, c_locale),
        cmocka_unit_test_setup(test_files_written_the_same, c_locale),
        cmocka_unit_test_setup(test_record_loads_the_same, c_locale),
        cmocka_unit_test_setup(test_fit_is_the_same, c_locale),
        cmocka_unit_test_setup(test_cli_ignores_the_environment_locale, c_locale),
    };
    return cmocka_run_group_tests_name("locale", tests, scratch_dir_create, scratch_dir_remove);
}
