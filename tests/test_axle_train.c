/*
 * test_axle_train.c — a train given as its axles (train.axles, train.axles_file: moving forces):
 * the paper's 30-wagon train written as its 120 axles equals the same train as a consist of
 * moving_force vehicles; a two-axle train over the simply supported beam equals the
 * superposition of single-force runs shifted in time; bad axle lists are refused at their file,
 * line and column.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "assert_close.h"
#include "solve/simulation.h"
#include "text_file.h"

/* The paper's wagon (cases/yellow-river.yaml): half bogie spacing, half axle base, length,
 * masses of car body, bogie and wheelset. */
static const double L_c = 4.6, l_t = 0.915, L_v = 12.0;
static const double m_c = 9.0e4, m_t = 460.0, m_w = 2270.0, g = 9.81;
enum { N_WAGONS = 30 };

/* The Yellow River case's bridge, track and irregularity with the given train block, run for
 * t_end_s, no probes. */
static char *yellow_river_with(const char *train, double t_end_s)
{
    char *base = read_text_file("cases/yellow-river.yaml");
    char *train_at = strstr(base, "\ntrain:\n"), *irr_at = strstr(base, "\n# German");
    char *solver_at = strstr(base, "\nsolver:\n"), *outputs_at = strstr(base, "\noutputs:\n");
    assert_non_null(train_at);
    assert_non_null(irr_at);
    assert_non_null(solver_at);
    assert_non_null(outputs_at);
    size_t size = strlen(base) + strlen(train) + 256;
    char *text = malloc(size);
    assert_non_null(text);
    int n = snprintf(text, size, "%.*s\n%s%.*s\nsolver:\n  dt_s: 1.0e-3\n  t_end_s: %g\n",
                     (int)(train_at - base), base, train, (int)(solver_at - irr_at), irr_at,
                     t_end_s);
    assert_true(n > 0 && (size_t)n < size);
    free(base);
    return text;
}

static void append(char **text, size_t *used, size_t *size, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
static void append(char **text, size_t *used, size_t *size, const char *fmt, ...)
{
    va_list ap;
    for (;;) {
        va_start(ap, fmt);
        int n = vsnprintf(*text + *used, *size - *used, fmt, ap);
        va_end(ap);
        assert_true(n >= 0);
        if (*used + (size_t)n < *size) {
            *used += (size_t)n;
            return;
        }
        *size *= 2;
        *text = realloc(*text, *size);
        assert_non_null(*text);
    }
}

/* A wagon's four axles, relative to its front axle: the front bogie's two, then the rear's. */
static double axle_offset_m(int j)
{
    const double x[4] = {0.0, 2 * l_t, 2 * L_c, 2 * L_c + 2 * l_t};
    return x[j];
}

/* The static load of each of a wagon's axles: its weight over four. */
static double axle_load_N(void)
{
    return g * (m_c + 2 * m_t + 4 * m_w) / 4.0;
}

/* The vehicle lengths of force_consist_yaml's wagon, front first (see there). */
static void wagon_lengths_m(double len[5])
{
    double e = L_v - 2 * (L_c + l_t), b = 4 * l_t - e, c = 2 * (L_c - l_t) - b;
    const double l[5] = {e, b, c, b, e};
    memcpy(len, l, sizeof l);
}

/* The 120 axles.  Their x_m are those of the consist's wheels as train_layout.c places them,
 * front first (each reference the mean of two lengths behind the previous one, the rounding of
 * that sum included), so that both trains stand bit for bit at the same places; that they are
 * the wagon's geometry, 12 k + {0, 2 l_t, 2 L_c, 2 L_c + 2 l_t}, is checked to 1e-12 m. */
static char *axle_train_yaml(void)
{
    size_t used = 0, size = 4096;
    char *t = malloc(size);
    assert_non_null(t);
    append(&t, &used, &size, "train:\n  axles:\n");
    double len[5], x_ref = 0.0, prev = 0.0;
    wagon_lengths_m(len);
    for (int k = 0; k < N_WAGONS; k++)
        for (int j = 0, axle = 0; j < 5; j++) {
            if (k > 0 || j > 0) x_ref -= 0.5 * (prev + len[j]);
            prev = len[j];
            if (j == 2) continue; /* the zero force in the bogie gap */
            double x_m = -x_ref;
            assert_close(x_m, k * L_v + axle_offset_m(axle++), 0, 1e-12);
            append(&t, &used, &size, "    - {x_m: %.17g, load_N: %.17g}\n", x_m, axle_load_N());
        }
    append(&t, &used, &size, "  speed_km_h: 80\n  start_x_m: 0.0\n");
    return t;
}

/* The same train as moving_force vehicles: consecutive references are spaced by the mean of the
 * two lengths, so each wagon is five vehicles — end, mid, a zero force in the bogie gap, mid,
 * end — with lengths e = L_v − 2(L_c + l_t), b = 4 l_t − e, c = 2(L_c − l_t) − b. */
static char *force_consist_yaml(void)
{
    double len[5];
    wagon_lengths_m(len);
    double e = len[0], b = len[1], c = len[2];
    size_t used = 0, size = 4096;
    char *t = malloc(size);
    assert_non_null(t);
    append(&t, &used, &size, "train:\n  vehicle_types:\n"
           "    - {name: end, kind: moving_force, force_N: %.17g, length_m: %.17g}\n"
           "    - {name: mid, kind: moving_force, force_N: %.17g, length_m: %.17g}\n"
           "    - {name: gap, kind: moving_force, force_N: 0, length_m: %.17g}\n  consist:\n",
           axle_load_N(), e, axle_load_N(), b, c);
    const char *wagon[5] = {"end", "mid", "gap", "mid", "end"};
    for (int k = 0; k < N_WAGONS; k++)
        for (int j = 0; j < 5; j++) append(&t, &used, &size, "    - {type: %s, count: 1}\n", wagon[j]);
    append(&t, &used, &size, "  speed_km_h: 80\n  start_x_m: 0.0\n");
    return t;
}

static ttbi_sim *sim_of(const char *yaml, const char *name)
{
    ttbi_case *c;
    ttbi_sim *sim;
    ttbi_error err;
    ttbi_status st = ttbi_case_load_buffer(yaml, strlen(yaml), name, NULL, 0, &c, &err);
    if (st != TTBI_OK) print_error("%s:%ld:%ld: %s\n", err.file, err.line, err.column, err.message);
    assert_int_equal(st, TTBI_OK);
    assert_int_equal(ttbi_sim_create(c, &sim, &err), TTBI_OK);
    ttbi_case_free(c);
    assert_int_equal(sim_static_equilibrium(sim, &err), TTBI_OK);
    return sim;
}

/* 1. The 120 axles against the consist of moving forces: every DOF of every step, 3 s. */
static void test_yellow_river_axles_equal_moving_force_consist(void **state)
{
    (void)state;
    char *axles = axle_train_yaml(), *forces = force_consist_yaml();
    char *a_yaml = yellow_river_with(axles, 3.0), *f_yaml = yellow_river_with(forces, 3.0);
    ttbi_sim *a = sim_of(a_yaml, "axles.yaml"), *f = sim_of(f_yaml, "forces.yaml");
    coupled_system *sa = sim_system(a), *sf = sim_system(f);
    assert_int_equal(sa->n_wheels, 4 * N_WAGONS);
    assert_int_equal(sf->n_wheels, 5 * N_WAGONS);
    assert_int_equal(sa->n, sf->n);
    /* the axles stand where the wagon's wheels would: vehicle 1's are at offsets ±L_c ± l_t */
    for (int j = 0; j < 4; j++) assert_close(sa->wheels[j].x0_m, -axle_offset_m(j), 0, 1e-12);
    double peak = 0.0, diff = 0.0;
    ttbi_error err;
    for (long k = 1; k <= sa->n_steps; k++) {
        double t = (double)k * 1e-3;
        assert_int_equal(sim_newmark_step(a, t, &err), TTBI_OK);
        assert_int_equal(sim_newmark_step(f, t, &err), TTBI_OK);
        const double *xa = sim_displacement(a), *xf = sim_displacement(f);
        for (long i = 0; i < (long)sa->n; i++) {
            peak = fmax(peak, fabs(xf[i]));
            diff = fmax(diff, fabs(xa[i] - xf[i]));
        }
    }
    print_message("120 axles vs 150 moving-force vehicles: %ld steps, peak %.6e m, largest "
                  "difference %.3e m\n", sa->n_steps, peak, diff);
    assert_int_equal(sa->n_steps, 3000);
    assert_true(peak > 1e-3); /* the train is on the bridge */
    assert_true(diff <= 1e-12 * peak); /* measured: 0, bit for bit */
    ttbi_sim_free(a);
    ttbi_sim_free(f);
    free(axles);
    free(forces);
    free(a_yaml);
    free(f_yaml);
}

/* The 25 m simply supported beam (cases/beam-moving-force.yaml) crossed by the given axles. */
static char *beam_with_axles(const char *axles)
{
    size_t size = strlen(axles) + 128;
    char *train = malloc(size);
    assert_non_null(train);
    snprintf(train, size, "train:\n  axles: %s\n  speed_m_s: 27.78\n  start_x_m: 0.0", axles);
    char *text = case_text_with_train("cases/beam-moving-force.yaml", train);
    free(train);
    return text;
}

/* The mid-span and quarter-span deflections of every step of a run. */
static long beam_history(const char *axles, double *w_mid, double *w_quarter, long max)
{
    char *yaml = beam_with_axles(axles);
    ttbi_sim *sim = sim_of(yaml, "beam.yaml");
    coupled_system *s = sim_system(sim);
    ttbi_error err;
    assert_true(s->n_steps < max);
    w_mid[0] = system_girder_value(s, sim_displacement(sim), 12.5);
    w_quarter[0] = system_girder_value(s, sim_displacement(sim), 6.25);
    for (long k = 1; k <= s->n_steps; k++) {
        assert_int_equal(sim_newmark_step(sim, (double)k * 1e-3, &err), TTBI_OK);
        w_mid[k] = system_girder_value(s, sim_displacement(sim), 12.5);
        w_quarter[k] = system_girder_value(s, sim_displacement(sim), 6.25);
    }
    long n = s->n_steps;
    ttbi_sim_free(sim);
    free(yaml);
    return n;
}

/* 2. Two axles, P1 at the front and P2 = 0.6 P1 a distance v·100 dt behind: the single-force
 * run plus 0.6 times itself 100 steps later (linearity, and a beam at rest before a force
 * enters it). */
static void test_two_axles_superpose(void **state)
{
    (void)state;
    enum { MAX = 2000, SHIFT = 100 };
    static double w2[MAX], q2[MAX], w1[MAX], q1[MAX];
    const double P1 = 56407.5, ratio = 0.6, d = 27.78 * SHIFT * 1e-3;
    char two[256], one[128];
    snprintf(two, sizeof two, "[{x_m: 0, load_N: %.17g}, {x_m: %.17g, load_N: %.17g}]", P1, d,
             ratio * P1);
    snprintf(one, sizeof one, "[{x_m: 0, load_N: %.17g}]", P1);
    long n2 = beam_history(two, w2, q2, MAX), n1 = beam_history(one, w1, q1, MAX);
    assert_int_equal(n1, n2);
    double peak = 0.0, diff = 0.0;
    for (long k = 0; k <= n2; k++) {
        double mid = w1[k] + (k >= SHIFT ? ratio * w1[k - SHIFT] : 0.0);
        double quarter = q1[k] + (k >= SHIFT ? ratio * q1[k - SHIFT] : 0.0);
        peak = fmax(peak, fabs(mid));
        diff = fmax(diff, fmax(fabs(w2[k] - mid), fabs(q2[k] - quarter)));
    }
    print_message("two axles vs superposed single runs: peak %.6e m, largest difference %.3e m "
                  "(%.2e of the peak)\n", peak, diff, diff / peak);
    assert_true(peak > 2.4e-3); /* more than the single force's 2.40e-3 m */
    assert_true(diff <= 1e-9 * peak);
}

/* ---- bad axle lists ----------------------------------------------------------------------- */

static char dir[] = "/tmp/ttbi_axles_XXXXXX";

/* Load yaml (written as dir/case.yaml, beside its tables); the status and the error. */
static ttbi_status load_case(const char *yaml, ttbi_error *err)
{
    char path[256];
    snprintf(path, sizeof path, "%s/case.yaml", dir);
    ttbi_case *c = NULL;
    ttbi_status st = ttbi_case_load_buffer(yaml, strlen(yaml), path, NULL, 0, &c, err);
    ttbi_case_free(c);
    return st;
}

/* An input error at line:column of file (a name in dir, or the case) containing what. */
static void expect_error(const char *axles_block, const char *file, long line, long column,
                         const char *what)
{
    char *yaml = beam_with_axles(axles_block);
    char path[256];
    ttbi_error err;
    assert_int_equal(load_case(yaml, &err), TTBI_ERR_INPUT);
    snprintf(path, sizeof path, "%s/%s", dir, file);
    print_message("%s:%ld:%ld: %s\n", err.file, err.line, err.column, err.message);
    assert_string_equal(err.file, path);
    assert_int_equal(err.line, line);
    assert_int_equal(err.column, column);
    assert_non_null(strstr(err.message, what));
    free(yaml);
}

static void test_bad_axle_lists(void **state)
{
    (void)state;
    assert_non_null(mkdtemp(dir));
    /* "  axles: " puts the list at column 10 of line 14 */
    expect_error("[{x_m: 0, load_N: 1e5}, {x_m: 3, load_N: 1e5}, {x_m: 2, load_N: 1e5}]",
                 "case.yaml", 14, 63, "train.axles[2].x_m: the axles are not sorted");
    expect_error("[{x_m: 0, load_N: 1e5}, {x_m: 0, load_N: 1e5}]", "case.yaml", 14, 40,
                 "train.axles[1].x_m: zero spacing");
    expect_error("[{x_m: 0, load_N: -1e5}]", "case.yaml", 14, 28,
                 "train.axles[0].load_N: -1e5 is not a positive force");
    expect_error("[{x_m: 0, load_N: 0}]", "case.yaml", 14, 28, "is not a positive force");
    expect_error("[{x_m: 0, load_N: .nan}]", "case.yaml", 14, 28, "train.axles[0].load_N");
    expect_error("[{x_m: 0, load_N: 5e6}]", "case.yaml", 14, 28, "beyond any railway");
    expect_error("[{x_m: 1, load_N: 1e5}]", "case.yaml", 14, 17, "the first axle's x_m is 1 m");
    expect_error("[]", "case.yaml", 14, 10, "train.axles: empty list");
    /* the same in a table: file, line and column of the field */
    write_text_file_in(dir, "unsorted.csv", "x_m,load_N\n0,1e5\n# a comment\n3,1e5\n2.5,1e5\n");
    expect_error("[{x_m: 0, load_N: 1e5}]\n  axles_file: unsorted.csv", "case.yaml", 15, 3,
                 "train: 'axles' and 'axles_file' are mutually exclusive");
    char *yaml = beam_with_axles("[]");
    char *at = strstr(yaml, "  axles: []");
    assert_non_null(at);
    const struct {
        const char *file, *text, *what;
        long line, column;
    } tables[] = {
        {"unsorted.csv", "x_m,load_N\n0,1e5\n# a comment\n3,1e5\n2.5,1e5\n",
         "the axles are not sorted: x_m = 2.5 m", 5, 1},
        {"zero.csv", "x_m,load_N\n0,1e5\n0,1e5\n", "zero spacing", 3, 1},
        {"negative.csv", "x_m,load_N\n0,1e5\n1.8, -2e5\n", "load_N -200000 is not a positive "
         "force", 3, 6},
        {"nan.csv", "x_m,load_N\n0,nan\n", "is not a finite number", 2, 3},
        {"empty.csv", "x_m,load_N\n", "no axles", 1, 1},
        {"header.csv", "x,load\n0,1e5\n", "expected the header \"x_m,load_N\"", 1, 1},
    };
    for (size_t i = 0; i < sizeof tables / sizeof *tables; i++) {
        write_text_file_in(dir, tables[i].file, tables[i].text);
        char block[128];
        size_t pre = (size_t)(at - yaml);
        snprintf(block, sizeof block, "  axles_file: %s", tables[i].file);
        char *text = malloc(strlen(yaml) + sizeof block);
        assert_non_null(text);
        sprintf(text, "%.*s%s%s", (int)pre, yaml, block, at + strlen("  axles: []"));
        ttbi_error err;
        char path[256];
        assert_int_equal(load_case(text, &err), TTBI_ERR_INPUT);
        print_message("%s:%ld:%ld: %s\n", err.file, err.line, err.column, err.message);
        snprintf(path, sizeof path, "%s/%s", dir, tables[i].file);
        assert_string_equal(err.file, path);
        assert_int_equal(err.line, tables[i].line);
        assert_int_equal(err.column, tables[i].column);
        assert_non_null(strstr(err.message, tables[i].what));
        unlink(path);
        free(text);
    }
    free(yaml);
    /* an axle list with a consist, and neither */
    yaml = read_text_file("cases/beam-moving-force.yaml");
    char *speed = strstr(yaml, "  speed_m_s");
    assert_non_null(speed);
    char *text = malloc(strlen(yaml) + 128);
    sprintf(text, "%.*s  axles: [{x_m: 0, load_N: 1e5}]\n%s", (int)(speed - yaml), yaml, speed);
    ttbi_error err;
    assert_int_equal(load_case(text, &err), TTBI_ERR_INPUT);
    assert_non_null(strstr(err.message, "train.vehicle_types: not allowed with 'axles': an axle "
                                        "list replaces vehicle_types and consist"));
    free(text);
    free(yaml);
    yaml = beam_with_axles("[]");
    at = strstr(yaml, "  axles: []\n");
    memmove(at, at + strlen("  axles: []\n"), strlen(at + strlen("  axles: []\n")) + 1);
    assert_int_equal(load_case(yaml, &err), TTBI_ERR_INPUT);
    assert_non_null(strstr(err.message, "train: missing required key 'vehicle_types' (vehicle "
                                        "types), or 'axles' or 'axles_file'"));
    free(yaml);
    /* a probe of a vehicle: moving forces have none */
    yaml = beam_with_axles("[{x_m: 0, load_N: 1e5}]");
    text = malloc(strlen(yaml) + 128);
    assert_non_null(text);
    sprintf(text, "%s    - {name: body, kind: car_body, wagon: 1, quantity: displacement}\n", yaml);
    assert_int_equal(load_case(text, &err), TTBI_ERR_INPUT);
    assert_non_null(strstr(err.message, "outputs.probes[2].wagon: the train is given as its axles"));
    free(text);
    free(yaml);
    char path[256];
    snprintf(path, sizeof path, "%s/unsorted.csv", dir);
    unlink(path);
    assert_int_equal(rmdir(dir), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bad_axle_lists),
        cmocka_unit_test(test_two_axles_superpose),
        cmocka_unit_test(test_yellow_river_axles_equal_moving_force_consist),
    };
    return cmocka_run_group_tests_name("axle_train", tests, NULL, NULL);
}
