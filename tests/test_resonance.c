/*
 * test_resonance.c — the speed sweep and its resonance chart (README "Studies", "Speed sweeps and
 * resonance"), with the CLI as a script runs it: `ttbi sweep cases/short-span-speeds.yaml` puts
 * the largest mid-span displacement and acceleration within one speed step of the first
 * resonance v1 = f1 d, f1 = (pi / 2 L^2) sqrt(EI / m) computed here from the case's numbers;
 * resonance.csv marks v_i = f1 d / i (km/h and m/s axes); `ttbi plot` draws the chart and prints
 * the governing speeds; a study whose axis is not the speed has no resonance file; a train
 * given as its axles (20 coaches of D = 25 m) has d = D from its signature and v1 = f1 D with f1
 * from ttbi_bridge_modes.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "assert_close.h"
#include "cli_run.h"
#include "scratch_dir.h"
#include "text_file.h"
#include "ttbi.h"

/* cases/short-span.yaml: a 20 m simply supported span, E = 35 GPa, I = 0.5625 m^4,
 * m = 2500 kg/m^3 x 6 m^2; one force every 18 m.  cases/short-span-speeds.yaml: 250..330 km/h
 * in steps of 5. */
static const double L_m = 20.0, E_Pa = 35.0e9, I_m4 = 0.5625, m_kg_m = 2500.0 * 6.0, d_m = 18.0;
static const double step_km_h = 5.0;

static double f1_Hz(void)
{
    return M_PI / (2.0 * L_m * L_m) * sqrt(E_Pa * I_m4 / m_kg_m);
}

static char out[65536];

static void sweep(const char *study, const char *name)
{
    char args[1024];
    snprintf(args, sizeof args, "sweep %s -o %s/%s -j 1", study, scratch_dir(), name);
    int rc = cli_run_output(args, out, sizeof out);
    if (rc != 0) fail_msg("ttbi %s: exit %d\n%s", args, rc, out);
}

/* A study file over cases/short-span.yaml in the scratch directory. */
static void write_study(const char *name, const char *axis)
{
    char top[512], path[1024];
    assert_non_null(getcwd(top, sizeof top));
    snprintf(path, sizeof path, "%s/%s.yaml", scratch_dir(), name);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fprintf(f, "name: %s\nbase: %s/cases/short-span.yaml\naxes:\n  - %s\n", name, top, axis);
    fclose(f);
}

/* The rows of a CSV file: fields of each line (no quoted fields). */
typedef struct {
    char names[64][96];
    int n_columns, n_rows;
    char cells[128][64][64];
} table;

static void read_table(const char *path, table *t)
{
    FILE *f = fopen(path, "r");
    if (f == NULL) fail_msg("%s cannot be read", path);
    char line[8192];
    memset(t, 0, sizeof *t);
    for (int row = -1; fgets(line, sizeof line, f) != NULL && row < 128; row++) {
        line[strcspn(line, "\r\n")] = '\0';
        int c = 0;
        for (char *p = line, *q; c < 64; c++, p = q + 1) {
            q = strchr(p, ',');
            if (q) *q = '\0';
            if (row < 0) snprintf(t->names[c], sizeof t->names[c], "%.95s", p);
            else snprintf(t->cells[row][c], sizeof t->cells[row][c], "%.63s", p);
            if (q == NULL) break;
        }
        if (row < 0) t->n_columns = c + 1;
        else t->n_rows = row + 1;
    }
    fclose(f);
}

static int column(const table *t, const char *name)
{
    for (int c = 0; c < t->n_columns; c++)
        if (!strcmp(t->names[c], name)) return c;
    fail_msg("no column %s", name);
    return -1;
}

/* The speed (column 1) of the row with the largest value in column `name`. */
static double governing_speed(const table *t, const char *name)
{
    int c = column(t, name), best = 0;
    for (int r = 1; r < t->n_rows; r++)
        if (atof(t->cells[r][c]) > atof(t->cells[best][c])) best = r;
    return atof(t->cells[best][1]);
}

static void test_peak_at_the_first_resonance(void **state)
{
    (void)state;
    sweep("cases/short-span-speeds.yaml", "speeds");
    char path[1024];
    table t;
    snprintf(path, sizeof path, "%s/speeds/sweep.csv", scratch_dir());
    read_table(path, &t);
    assert_int_equal(t.n_rows, 17);
    double v1_km_h = f1_Hz() * d_m * 3.6; /* 291.5 km/h */
    const char *probes[] = {"bridge_midspan_disp_abs_max_m", "bridge_midspan_acc_abs_max_m_s2",
                            "bridge_midspan_acc_lp_abs_max_m_s2"};
    for (size_t i = 0; i < sizeof probes / sizeof *probes; i++) {
        double v = governing_speed(&t, probes[i]);
        if (fabs(v - v1_km_h) > step_km_h)
            fail_msg("%s peaks at %g km/h, f1 d = %g km/h", probes[i], v, v1_km_h);
    }
    /* a resonance, not a drift: the peak is several times the response 40 km/h off it */
    int c = column(&t, "bridge_midspan_disp_abs_max_m");
    assert_true(atof(t.cells[8][c]) > 2.5 * atof(t.cells[0][c]));   /* 290 vs 250 km/h */
    assert_true(atof(t.cells[8][c]) > 2.5 * atof(t.cells[16][c]));  /* 290 vs 330 km/h */
    /* the chart's file: v1 = f1 d, the only resonance speed within the axis */
    snprintf(path, sizeof path, "%s/speeds/resonance.csv", scratch_dir());
    read_table(path, &t);
    assert_int_equal(t.n_rows, 1);
    assert_string_equal(t.names[1], "speed_km_h");
    assert_int_equal(atoi(t.cells[0][column(&t, "i")]), 1);
    assert_close(atof(t.cells[0][1]), v1_km_h, 1e-3, 0.0); /* the 40-element beam's f1 */
    assert_int_equal(atoi(t.cells[0][column(&t, "in_axis")]), 1);
    assert_close(atof(t.cells[0][column(&t, "spacing_m")]), d_m, 0.0, 0.0);
    assert_string_equal(t.cells[0][column(&t, "vehicle_type")], "bogie");
    assert_int_equal(atoi(t.cells[0][column(&t, "vehicles")]), 12);
}

static void test_every_resonance_speed_is_marked(void **state)
{
    (void)state;
    /* m/s: 25, 45, 65, 85 take in v1 = 81.0, v2 = 40.5, v3 = 27.0; v4 = 20.2 is below */
    write_study("speeds-m-s", "{key: train.speed_m_s, values: {from: 25, to: 85, step: 20}}");
    char study[1024], path[1024];
    snprintf(study, sizeof study, "%s/speeds-m-s.yaml", scratch_dir());
    sweep(study, "m-s");
    table t;
    snprintf(path, sizeof path, "%s/m-s/resonance.csv", scratch_dir());
    read_table(path, &t);
    assert_string_equal(t.names[1], "speed_m_s");
    assert_int_equal(t.n_rows, 3);
    for (int i = 1; i <= 3; i++) {
        assert_int_equal(atoi(t.cells[i - 1][0]), i);
        assert_close(atof(t.cells[i - 1][1]), f1_Hz() * d_m / i, 1e-3, 0.0);
        assert_int_equal(atoi(t.cells[i - 1][2]), 1);
    }
    /* 100..140 km/h: v1 = 291.5 above the axis is listed, not marked; v2 = 145.8 is above too,
     * v3 = 97.2 below; so only v1 and v2 are written, neither in the axis */
    write_study("speeds-off", "{key: train.speed_km_h, values: [100, 140]}");
    snprintf(study, sizeof study, "%s/speeds-off.yaml", scratch_dir());
    sweep(study, "off");
    snprintf(path, sizeof path, "%s/off/resonance.csv", scratch_dir());
    read_table(path, &t);
    assert_int_equal(t.n_rows, 2);
    assert_int_equal(atoi(t.cells[0][2]) + atoi(t.cells[1][2]), 0);
    assert_close(atof(t.cells[1][1]), f1_Hz() * d_m * 3.6 / 2, 1e-3, 0.0);
}

static void test_not_a_speed_sweep(void **state)
{
    (void)state;
    write_study("stiffness", "{key: bridge.stiffness_factor, values: [1.0, 0.9]}");
    char study[1024];
    snprintf(study, sizeof study, "%s/stiffness.yaml", scratch_dir());
    sweep(study, "stiffness");
    char dir[1024];
    snprintf(dir, sizeof dir, "%s/stiffness", scratch_dir());
    assert_false(cli_file_exists(dir, "resonance.csv"));
}

/* The sweep of test_peak_at_the_first_resonance (run before this one), plotted. */
static void test_chart_and_governing_speeds(void **state)
{
    (void)state;
    char args[1100], dir[1024];
    snprintf(dir, sizeof dir, "%s/speeds", scratch_dir());
    snprintf(args, sizeof args, "plot %s", dir);
    int rc = cli_run_output(args, out, sizeof out);
    if (rc != 0) fail_msg("ttbi %s: exit %d\n%s", args, rc, out);
    assert_true(cli_file_exists(dir, "fig_study_resonance.png"));
    const char *line = strstr(out, "bridge_midspan_disp ");
    assert_non_null(line);
    double v_km_h = 0.0;
    assert_int_equal(sscanf(line, "bridge_midspan_disp %lf km/h", &v_km_h), 1);
    assert_true(fabs(v_km_h - f1_Hz() * d_m * 3.6) <= step_km_h);
}

/* cases/short-span.yaml with 20 coaches of D = 25 m as train.axles (bogie centres 17.5 m apart,
 * axles 2.5 m apart in a bogie, 170 kN each): d = D from the signature
 * (tests/test_train_signature.c checks it against the closed form). */
static void test_an_axle_train_from_its_signature(void **state)
{
    (void)state;
    const double D_m = 25.0, at_m[4] = {0.0, 2.5, 17.5, 20.0};
    char *base = read_text_file("cases/short-span.yaml");
    char *train_at = strstr(base, "\ntrain:\n"), *solver_at = strstr(base, "\nsolver:\n");
    assert_non_null(train_at);
    assert_non_null(solver_at);
    char case_path[1024], study[1024], path[1024];
    snprintf(case_path, sizeof case_path, "%s/coaches.yaml", scratch_dir());
    FILE *f = fopen(case_path, "w");
    assert_non_null(f);
    fprintf(f, "%.*s\ntrain:\n  axles:\n", (int)(train_at - base), base);
    for (int c = 0; c < 20; c++)
        for (int j = 0; j < 4; j++)
            fprintf(f, "    - {x_m: %g, load_N: 170.0e3}\n", c * D_m + at_m[j]);
    fprintf(f, "  speed_km_h: 290\n  start_x_m: 0.0\n%s", solver_at);
    fclose(f);
    free(base);
    snprintf(study, sizeof study, "%s/coaches-speeds.yaml", scratch_dir());
    f = fopen(study, "w");
    assert_non_null(f);
    fprintf(f, "name: coaches-speeds\nbase: %s\naxes:\n"
               "  - {key: train.speed_km_h, values: [300, 410]}\n", case_path);
    fclose(f);
    sweep(study, "coaches");
    assert_non_null(strstr(out, "d = 25 m (the train's signature, 80 axles)"));
    /* f1 of the case's bridge model */
    ttbi_case *c = NULL;
    ttbi_error err;
    if (ttbi_case_load(case_path, NULL, 0, &c, &err) != TTBI_OK) fail_msg("%s", err.message);
    double freq_Hz[8];
    int vertical[8];
    size_t n = 0;
    assert_int_equal(ttbi_bridge_modes(c, 8, freq_Hz, vertical, &n, NULL, &err), TTBI_OK);
    ttbi_case_free(c);
    assert_true(n > 0 && vertical[0]);
    assert_close(freq_Hz[0], f1_Hz(), 1e-3, 0.0); /* the 40-element beam against the span's */
    table t;
    snprintf(path, sizeof path, "%s/coaches/resonance.csv", scratch_dir());
    read_table(path, &t);
    /* v1 = f1 D = 404.9 km/h is within the axis, v2 = 202 below it: only v1 is written */
    assert_int_equal(t.n_rows, 1);
    assert_close(atof(t.cells[0][1]), freq_Hz[0] * D_m * 3.6, 1e-5, 0.0);
    assert_int_equal(atoi(t.cells[0][column(&t, "in_axis")]), 1);
    assert_close(atof(t.cells[0][column(&t, "spacing_m")]), D_m, 0.0, 5e-4);
    assert_string_equal(t.cells[0][column(&t, "vehicle_type")], "axle signature");
    assert_int_equal(atoi(t.cells[0][column(&t, "vehicles")]), 80);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_peak_at_the_first_resonance),
        cmocka_unit_test(test_every_resonance_speed_is_marked),
        cmocka_unit_test(test_not_a_speed_sweep),
        cmocka_unit_test(test_chart_and_governing_speeds),
        cmocka_unit_test(test_an_axle_train_from_its_signature),
    };
    return cmocka_run_group_tests_name("resonance", tests, scratch_dir_create, scratch_dir_remove);
}
