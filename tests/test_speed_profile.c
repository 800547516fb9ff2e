/*
 * test_speed_profile.c — speeds that change (train.acceleration_m_s2, train.speed_profile_file,
 * train.speed_profile; src/MODEL.md "Position of the train"): a moving force braking over the
 * simply supported beam against the beam's modal equations integrated here by RK4; the same
 * braking given as a t_s,v_m_s table, and that table as the case's list (bit for bit); the
 * x_m,v_m_s law against a quadrature of dt = dx / v; a braking wheel sees a sine irregularity
 * at the Doppler-shifted frequency v(t)/λ; profiles that stop the train before it has crossed,
 * and bad tables and list items, refused at their file, line and column; the report and
 * summary.yaml give the speed at each probe's peak.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "assert_close.h"
#include "cli_run.h"
#include "model/speed_profile.h"
#include "run_dir.h"
#include "solve/simulation.h"
#include "text_file.h"

/* cases/beam-moving-force.yaml: the 25 m beam, EI, mass per metre, the force, its speed. */
static const double L = 25.0, EI = 2.87e9 * 2.9, m = 2303.0, P = 56407.5, v0 = 27.78;
static const double decel = 8.0; /* m/s², braking */

static char dir[] = "/tmp/ttbi_speed_XXXXXX";

/* cases/<name>.yaml with its train's speed line replaced by `speed` and its solver block by
 * `solver`, loaded as dir/case.yaml (so that tables are found beside it). */
static ttbi_status load_variant(const char *name, const char *speed, const char *solver,
                                ttbi_case **c, ttbi_error *err)
{
    char path[256];
    snprintf(path, sizeof path, "cases/%s.yaml", name);
    char *base = read_text_file(path);
    char *speed_at = strstr(base, "\n  speed_"), *solver_at = strstr(base, "\nsolver:\n");
    char *outputs_at = strstr(base, "\noutputs:\n");
    assert_non_null(speed_at);
    assert_non_null(solver_at);
    assert_non_null(outputs_at);
    char *speed_end = strchr(speed_at + 1, '\n');
    size_t size = strlen(base) + strlen(speed) + strlen(solver) + 64;
    char *text = malloc(size);
    assert_non_null(text);
    snprintf(text, size, "%.*s\n%s%.*s\nsolver:\n%s%s", (int)(speed_at - base), base, speed,
             (int)(solver_at - speed_end), speed_end, solver, outputs_at);
    snprintf(path, sizeof path, "%s/case.yaml", dir);
    ttbi_status st = ttbi_case_load_buffer(text, strlen(text), path, NULL, 0, c, err);
    free(text);
    free(base);
    return st;
}

static ttbi_sim *sim_of(const char *name, const char *speed, const char *solver)
{
    ttbi_case *c;
    ttbi_sim *sim;
    ttbi_error err;
    ttbi_status st = load_variant(name, speed, solver, &c, &err);
    if (st == TTBI_OK) st = ttbi_sim_create(c, &sim, &err);
    if (st != TTBI_OK) print_error("%s:%ld:%ld: %s\n", err.file, err.line, err.column, err.message);
    assert_int_equal(st, TTBI_OK);
    ttbi_case_free(c);
    assert_int_equal(sim_static_equilibrium(sim, &err), TTBI_OK);
    return sim;
}

/* The mid-span deflection of every step (w[0] at t = 0); the number of steps. */
static long midspan_history(ttbi_sim *sim, double *w, long max)
{
    coupled_system *s = sim_system(sim);
    ttbi_error err;
    assert_true(s->n_steps < max);
    w[0] = system_girder_value(s, sim_displacement(sim), L / 2);
    for (long k = 1; k <= s->n_steps; k++) {
        assert_int_equal(sim_newmark_step(sim, (double)k * 1e-3, &err), TTBI_OK);
        w[k] = system_girder_value(s, sim_displacement(sim), L / 2);
    }
    return s->n_steps;
}

/* ---- the modal reference ------------------------------------------------------------------ */

enum { MODES = 20 };

/* q̈_n = −ω_n² q_n + (2P/(mL)) sin(nπ x(t)/L) while 0 ≤ x ≤ L, x(t) = v0 t − ½ a t². */
static void modal_rhs(double t, const double *y, double *dy, double a)
{
    double x = v0 * t - 0.5 * a * t * t;
    for (int n = 1; n <= MODES; n++) {
        double k = n * M_PI / L, omega2 = k * k * k * k * EI / m;
        double f = x >= 0.0 && x <= L ? 2.0 * P / (m * L) * sin(k * x) : 0.0;
        dy[2 * (n - 1)] = y[2 * (n - 1) + 1];
        dy[2 * (n - 1) + 1] = -omega2 * y[2 * (n - 1)] + f;
    }
}

/* The mid-span deflection Σ q_n sin(nπ/2) every 1 ms to n_out steps, RK4 with 100 substeps. */
static void modal_midspan(double a, double *w, long n_out)
{
    double y[2 * MODES] = {0}, k1[2 * MODES], k2[2 * MODES], k3[2 * MODES], k4[2 * MODES],
           tmp[2 * MODES];
    const int sub = 100;
    const double h = 1e-3 / sub;
    double t = 0.0;
    w[0] = 0.0;
    for (long k = 1; k <= n_out; k++) {
        for (int j = 0; j < sub; j++) {
            modal_rhs(t, y, k1, a);
            for (int i = 0; i < 2 * MODES; i++) tmp[i] = y[i] + 0.5 * h * k1[i];
            modal_rhs(t + 0.5 * h, tmp, k2, a);
            for (int i = 0; i < 2 * MODES; i++) tmp[i] = y[i] + 0.5 * h * k2[i];
            modal_rhs(t + 0.5 * h, tmp, k3, a);
            for (int i = 0; i < 2 * MODES; i++) tmp[i] = y[i] + h * k3[i];
            modal_rhs(t + h, tmp, k4, a);
            for (int i = 0; i < 2 * MODES; i++)
                y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            t = (double)(k - 1) * 1e-3 + (double)(j + 1) * h;
        }
        w[k] = 0.0;
        for (int n = 1; n <= MODES; n++) w[k] += y[2 * (n - 1)] * sin(n * M_PI / 2.0);
    }
}

enum { MAX_STEPS = 2000 };
static double w_run[MAX_STEPS], w_ref[MAX_STEPS], w_const[MAX_STEPS], w_table[MAX_STEPS];

/* 3. A force braking at 8 m/s² from 27.78 m/s: 23.78 m in 1 s, 19.78 m/s at the end. */
static void test_braking_force_against_modal_reference(void **state)
{
    (void)state;
    char speed[64];
    snprintf(speed, sizeof speed, "  speed_m_s: %g\n  acceleration_m_s2: %g", v0, -decel);
    ttbi_sim *sim = sim_of("beam-moving-force", speed, "  dt_s: 1.0e-3\n  t_end_s: 1.0\n");
    long n = midspan_history(sim, w_run, MAX_STEPS);
    assert_int_equal(n, 1000);
    const coupled_system *s = sim_system(sim);
    assert_close(s->wheels[0].x_m, v0 - 0.5 * decel, 1e-12, 0);
    assert_close(s->speed_m_s, v0, 1e-12, 0);            /* the highest speed: the first */
    assert_close(s->speed_min_m_s, v0 - decel, 1e-12, 0); /* the lowest: the last */
    ttbi_sim_free(sim);
    modal_midspan(decel, w_ref, n);
    modal_midspan(0.0, w_const, n);
    double peak = 0.0, diff = 0.0, braking_effect = 0.0;
    for (long k = 0; k <= n; k++) {
        peak = fmax(peak, fabs(w_ref[k]));
        diff = fmax(diff, fabs(w_run[k] - w_ref[k]));
        braking_effect = fmax(braking_effect, fabs(w_const[k] - w_ref[k]));
    }
    print_message("braking force: peak %.6e m, largest difference to the modal reference "
                  "%.3e m (%.3f %% of the peak); braking changes the reference by %.1f %% of "
                  "the peak\n", peak, diff, 100 * diff / peak, 100 * braking_effect / peak);
    assert_true(diff <= 5e-3 * peak);
    assert_true(braking_effect > 10 * 5e-3 * peak); /* a constant speed would fail */
}

/* The same braking as a table t_s,v_m_s: v linear in t between rows, s exact. */
static void test_time_table_equals_acceleration(void **state)
{
    (void)state;
    char table[128];
    snprintf(table, sizeof table, "t_s,v_m_s\n0,%.17g\n0.6,%.17g\n# held beyond\n1.2,%.17g\n",
             v0, v0 - 0.6 * decel, v0 - 1.2 * decel);
    write_text_file_in(dir, "braking.csv", table);
    ttbi_sim *sim = sim_of("beam-moving-force", "  speed_profile_file: braking.csv",
                           "  dt_s: 1.0e-3\n  t_end_s: 1.0\n");
    const case_train *tr = &sim_system(sim)->c->train;
    assert_int_equal(tr->speed_kind, SPEED_BY_TIME);
    assert_close(tr->speed_m_s, v0, 0, 0);
    for (double t = 0.0; t <= 1.2; t += 0.05) {
        assert_close(speed_profile_distance_m(tr, t), v0 * t - 0.5 * decel * t * t, 1e-13, 1e-13);
        assert_close(speed_profile_speed_m_s(tr, t), v0 - decel * t, 1e-13, 1e-13);
        assert_close(speed_profile_time_s(tr, v0 * t - 0.5 * decel * t * t), t, 1e-12, 1e-12);
    }
    double s12 = v0 * 1.2 - 0.5 * decel * 1.44, v12 = v0 - 1.2 * decel;
    assert_close(speed_profile_distance_m(tr, 2.0), s12 + v12 * 0.8, 1e-13, 0); /* held */
    long n = midspan_history(sim, w_table, MAX_STEPS);
    ttbi_sim_free(sim);
    double diff = 0.0;
    for (long k = 0; k <= n; k++) diff = fmax(diff, fabs(w_table[k] - w_run[k]));
    print_message("table t_s,v_m_s vs acceleration_m_s2: largest difference %.3e m\n", diff);
    assert_true(diff <= 1e-9 * 2.4e-3);
}

/* The profile of braking.csv as train.speed_profile items: the same knots and, step by step,
 * the same mid-span history bit for bit; an x_m,v_m_s table and its list, the same knots. */
static void test_inline_list_equals_table(void **state)
{
    (void)state;
    char table[160], list[256];
    double v[] = {v0, v0 - 0.6 * decel, v0 - 1.2 * decel};
    snprintf(table, sizeof table, "t_s,v_m_s\n0,%.17g\n0.6,%.17g\n1.2,%.17g\n", v[0], v[1], v[2]);
    write_text_file_in(dir, "braking_t.csv", table);
    snprintf(list, sizeof list, "  speed_profile: [{t_s: 0, v_m_s: %.17g}, {t_s: 0.6, v_m_s: "
             "%.17g},\n                  {v_m_s: %.17g, t_s: 1.2}]", v[0], v[1], v[2]);
    const char *solver = "  dt_s: 1.0e-3\n  t_end_s: 1.0\n";
    ttbi_sim *from_file = sim_of("beam-moving-force", "  speed_profile_file: braking_t.csv",
                                 solver);
    ttbi_sim *from_list = sim_of("beam-moving-force", list, solver);
    const case_train *a = &sim_system(from_file)->c->train, *b = &sim_system(from_list)->c->train;
    assert_int_equal(b->speed_kind, SPEED_BY_TIME);
    assert_int_equal(b->n_speed_points, a->n_speed_points);
    assert_memory_equal(b->speed_points, a->speed_points,
                        (size_t)a->n_speed_points * sizeof *a->speed_points);
    long n = midspan_history(from_file, w_table, MAX_STEPS);
    assert_int_equal(midspan_history(from_list, w_run, MAX_STEPS), n);
    assert_memory_equal(w_run, w_table, (size_t)(n + 1) * sizeof *w_run);
    assert_true(fabs(w_run[n / 2]) > 1e-4); /* a history, not zeros */
    ttbi_sim_free(from_file);
    ttbi_sim_free(from_list);
    write_text_file_in(dir, "braking_x.csv", "x_m,v_m_s\n-10,32\n5,30\n20,12\n");
    ttbi_case *cf, *cl;
    ttbi_error err;
    const char *to_end = "  dt_s: 1.0e-3\n  past_bridge_m: 0\n";
    assert_int_equal(load_variant("beam-moving-force", "  speed_profile_file: braking_x.csv",
                                  to_end, &cf, &err), TTBI_OK);
    assert_int_equal(load_variant("beam-moving-force", "  speed_profile:\n    - {x_m: -10, v_m_s: "
                                  "32}\n    - {x_m: 5, v_m_s: 30}\n    - {x_m: 20, v_m_s: 12}",
                                  to_end, &cl, &err), TTBI_OK);
    assert_int_equal(cl->train.speed_kind, SPEED_BY_POSITION);
    assert_int_equal(cl->train.n_speed_points, 3); /* the start, 5 m, 20 m */
    assert_int_equal(cl->train.n_speed_points, cf->train.n_speed_points);
    assert_memory_equal(cl->train.speed_points, cf->train.speed_points,
                        3 * sizeof *cf->train.speed_points);
    assert_close(cl->train.speed_m_s, 32 + (30 - 32) * 10.0 / 15.0, 1e-14, 0);
    ttbi_case_free(cf);
    ttbi_case_free(cl);
}

/* v linear in x: t(x) = ∫ dx / v against Simpson's rule, v(t) and s(t) its inverse. */
static void test_position_table_integrates_dx_over_v(void **state)
{
    (void)state;
    /* rows before the start (x = 0) and beyond the bridge; v from 30 down to 12 m/s */
    write_text_file_in(dir, "by_x.csv", "x_m,v_m_s\n-10,32\n5,30\n20,12\n40,12\n");
    ttbi_case *c;
    ttbi_error err;
    assert_int_equal(load_variant("beam-moving-force", "  speed_profile_file: by_x.csv",
                                  "  dt_s: 1.0e-3\n  past_bridge_m: 0\n", &c, &err), TTBI_OK);
    const case_train *tr = &c->train;
    assert_int_equal(tr->speed_kind, SPEED_BY_POSITION);
    double v_start = 32 + (30 - 32) * 10.0 / 15.0;
    assert_close(tr->speed_m_s, v_start, 1e-14, 0);
    const double xs[] = {0, 0.5, 5, 7.5, 13, 20, 31, 45};
    for (size_t i = 0; i < sizeof xs / sizeof *xs; i++) {
        /* the reference: Simpson's rule over each piece of [0, x] between the table's rows
         * (v is linear on each, 1/v smooth) */
        const double knots[] = {0, 5, 20, INFINITY};
        double x = xs[i], t_ref = 0.0;
        for (int p = 0; p < 3 && knots[p] < x; p++) {
            double a = knots[p], b = fmin(knots[p + 1], x), sum = 0.0;
            const int n = 2000;
            for (int j = 0; j <= n; j++) {
                double u = a + (b - a) * j / n;
                double v = u < 5 ? v_start + (30 - v_start) * u / 5
                           : u < 20 ? 30 + (12 - 30.0) * (u - 5) / 15 : 12;
                sum += (j == 0 || j == n ? 1 : j % 2 ? 4 : 2) / v;
            }
            t_ref += sum * (b - a) / n / 3.0;
        }
        double v_ref = x < 5 ? v_start + (30 - v_start) * x / 5 : x < 20 ? 30 + (12 - 30.0) * (x - 5) / 15 : 12;
        assert_close(speed_profile_time_s(tr, x), t_ref, 1e-9, 1e-12);
        assert_close(speed_profile_distance_m(tr, t_ref), x, 1e-9, 1e-9);
        assert_close(speed_profile_speed_m_s(tr, t_ref), v_ref, 1e-9, 0);
    }
    double v_min, v_max;
    speed_profile_range(tr, 10.0, &v_min, &v_max);
    assert_close(v_min, 12, 0, 0);
    assert_close(v_max, v_start, 0, 0); /* at the start, between the rows at -10 m and 5 m */
    ttbi_case_free(c);
}

/* 4. A sine of λ = 1 m under a sprung mass braking at 8 m/s² on a stiff beam: the contact
 * force's oscillation crosses its static value where the wheel passes x = j λ/2, so its period
 * grows as λ / v(t). */
static void test_braking_wheel_sees_doppler_shifted_sine(void **state)
{
    (void)state;
    const double lambda = 1.0, M = 5750.0, g = 9.81;
    char speed[64];
    snprintf(speed, sizeof speed, "  speed_m_s: %g\n  acceleration_m_s2: %g", v0, -decel);
    ttbi_case *c;
    ttbi_error err;
    assert_int_equal(load_variant("beam-sprung-mass", speed, "  dt_s: 2.0e-4\n  t_end_s: 1.0\n",
                                  &c, &err), TTBI_OK);
    c->bridge.E_Pa *= 1e3;                               /* a stiff beam */
    c->train.vehicle_types[0].k_N_m = M * 4 * M_PI * M_PI; /* 1 Hz, far below v/λ */
    c->irregularity.kind = IRREG_SINE;
    c->irregularity.amplitude_m = 1e-3;
    c->irregularity.wavelength_m = lambda;
    ttbi_sim *sim;
    assert_int_equal(ttbi_sim_create(c, &sim, &err), TTBI_OK);
    assert_int_equal(sim_static_equilibrium(sim, &err), TTBI_OK);
    coupled_system *s = sim_system(sim);
    double prev = system_wheel_load_N(s, 0, sim_displacement(sim)) - M * g, t_prev = 0.0;
    int crossings = 0;
    double worst = 0.0, last_period = 0.0;
    for (long k = 1; k <= s->n_steps; k++) {
        double t = (double)k * 2e-4;
        assert_int_equal(sim_newmark_step(sim, t, &err), TTBI_OK);
        double f = system_wheel_load_N(s, 0, sim_displacement(sim)) - M * g;
        if (k > 1 && (prev < 0) != (f < 0)) {
            double t_cross = t_prev + (t - t_prev) * prev / (prev - f);
            crossings++;
            /* the wheel at x = j λ/2: v0 t − ½ a t² = j λ/2 */
            double d = crossings * lambda / 2;
            double t_exact = 2 * d / (v0 + sqrt(v0 * v0 - 2 * decel * d));
            double v = v0 - decel * t_exact, half_period = lambda / (2 * v);
            worst = fmax(worst, fabs(t_cross - t_exact) / half_period);
            last_period = 2 * half_period;
        }
        prev = f;
        t_prev = t;
    }
    print_message("braking wheel over a 1 m sine: %d half periods, from %.2f Hz to %.2f Hz; "
                  "largest crossing time error %.2f %% of a half period\n", crossings,
                  v0 / lambda, 1 / last_period, 100 * worst);
    assert_int_equal(crossings, (int)floor((v0 - 0.5 * decel) / (lambda / 2))); /* 47 */
    assert_true(worst < 0.03);
    assert_close(1 / last_period, (v0 - decel * 1.0) / lambda, 0.02, 0); /* v(1 s)/λ */
    assert_true(1 / last_period < 0.75 * v0 / lambda); /* not the constant speed's v0/λ */
    ttbi_sim_free(sim);
    ttbi_case_free(c);
}

/* The report and summary.yaml give the speed at each probe's peak, v₀ − a t_peak. */
static void test_report_gives_the_speed_at_the_peak(void **state)
{
    (void)state;
    char args[512], out[16384], path[300], text[16384];
    snprintf(args, sizeof args, "run cases/beam-moving-force.yaml -o %s/run --set "
             "train.acceleration_m_s2=-8", dir);
    assert_int_equal(cli_run_output(args, out, sizeof out), 0);
    assert_non_null(strstr(out, "at v (km/h)"));
    snprintf(path, sizeof path, "%s/run/summary.yaml", dir);
    assert_int_equal(cli_read_file(path, text, sizeof text), 0);
    const char *block = strstr(text, "  bridge_midspan_disp:\n");
    assert_non_null(block);
    const char *t_at = strstr(block, "t_abs_max_s: ");
    const char *v_at = strstr(block, "speed_at_abs_max_m_s: ");
    assert_non_null(t_at);
    assert_non_null(v_at);
    double t_peak = strtod(t_at + strlen("t_abs_max_s: "), NULL);
    double v_peak = strtod(v_at + strlen("speed_at_abs_max_m_s: "), NULL);
    assert_true(t_peak > 0.1);
    assert_close(v_peak, v0 - decel * t_peak, 0, 2e-6);
    char line[64];
    snprintf(line, sizeof line, "%10.4f  %12.2f", t_peak, 3.6 * v_peak);
    assert_non_null(strstr(out, line)); /* the report's row of that probe */
    /* a constant speed: no such column, no such key */
    snprintf(args, sizeof args, "run cases/beam-moving-force.yaml -o %s/run --force", dir);
    assert_int_equal(cli_run_output(args, out, sizeof out), 0);
    assert_null(strstr(out, "at v (km/h)"));
    assert_int_equal(cli_read_file(path, text, sizeof text), 0);
    assert_null(strstr(text, "speed_at_abs_max_m_s"));
}

/* ---- refused ------------------------------------------------------------------------------ */

/* The case with this speed and solver is refused, loading or building, at file:line:column
 * with a message containing what. */
static void expect_refused(const char *name, const char *speed, const char *solver,
                           const char *file, long line, long column, const char *what)
{
    ttbi_case *c = NULL;
    ttbi_sim *sim = NULL;
    ttbi_error err;
    ttbi_status st = load_variant(name, speed, solver, &c, &err);
    if (st == TTBI_OK) st = ttbi_sim_create(c, &sim, &err);
    print_message("%s:%ld:%ld: %s\n", err.file, err.line, err.column, err.message);
    assert_int_equal(st, TTBI_ERR_INPUT);
    char path[256];
    snprintf(path, sizeof path, "%s/%s", dir, file);
    assert_string_equal(err.file, path);
    assert_int_equal(err.line, line);
    assert_int_equal(err.column, column);
    assert_non_null(strstr(err.message, what));
    ttbi_sim_free(sim);
    ttbi_case_free(c);
}

static void test_profiles_that_stop_or_are_bad(void **state)
{
    (void)state;
    const char *to_end = "  dt_s: 1.0e-3\n  past_bridge_m: 5\n";
    /* 27.78²/(2·10) = 38.6 m to a stop: the force is past the girder (25 m) but not 20 m past */
    expect_refused("beam-moving-force", "  speed_m_s: 27.78\n  acceleration_m_s2: -10",
                   "  dt_s: 1.0e-3\n  past_bridge_m: 20\n", "case.yaml", 18, 22,
                   "train.acceleration_m_s2: the speed reaches 0 at t = 2.778 s, the front axle "
                   "at x = 38.5864 m");
    expect_refused("beam-moving-force", "  speed_m_s: 27.78\n  acceleration_m_s2: -10",
                   "  dt_s: 1.0e-3\n  t_end_s: 3\n", "case.yaml", 18, 22,
                   "before the run ends (solver.t_end_s)");
    write_text_file_in(dir, "stop.csv", "t_s,v_m_s\n0,20\n0.5,0\n1,10\n");
    expect_refused("beam-moving-force", "  speed_profile_file: stop.csv", to_end, "case.yaml",
                   17, 23, "train.speed_profile_file: the speed reaches 0 at t = 0.5 s");
    /* faster than one element per step at the highest speed (0.5 m elements, 1 ms) */
    write_text_file_in(dir, "fast.csv", "t_s,v_m_s\n0,20\n1,600\n");
    expect_refused("beam-moving-force", "  speed_profile_file: fast.csv", to_end, "fast.csv",
                   3, 3, "v_m_s 600 m/s is beyond any railway");
    /* 0.015 s at 27.78 m/s: 0.42 m per step; at 36.2 m/s, 30 m later, 0.54 m > 0.5 m */
    expect_refused("beam-moving-force", "  speed_m_s: 27.78\n  acceleration_m_s2: 9",
                   "  dt_s: 0.015\n  past_bridge_m: 5\n", "case.yaml", 18, 22,
                   "train.acceleration_m_s2: at its highest speed, 36.2");
    const struct {
        const char *file, *text, *what;
        long line, column;
    } tables[] = {
        {"order.csv", "t_s,v_m_s\n0,20\n1,18\n1,17\n", "t_s 1 is not greater than the "
         "previous row's", 4, 1},
        {"negative.csv", "t_s,v_m_s\n0,20\n1,-1\n", "v_m_s -1: a train that reverses", 3, 3},
        {"zero_x.csv", "x_m,v_m_s\n0,20\n10,0\n", "v_m_s 0: a train that stops", 3, 4},
        {"nan.csv", "t_s,v_m_s\n0,nan\n1,20\n", "is not a finite number", 2, 3},
        {"before.csv", "t_s,v_m_s\n-1,20\n1,20\n", "t_s -1 is negative", 2, 1},
        {"one.csv", "t_s,v_m_s\n0,20\n", "1 row; expected at least 2 rows", 2, 1},
        {"header.csv", "time,v\n0,20\n", "expected the header \"t_s,v_m_s\" or \"x_m,v_m_s\"",
         1, 1},
    };
    for (size_t i = 0; i < sizeof tables / sizeof *tables; i++) {
        char speed[96];
        write_text_file_in(dir, tables[i].file, tables[i].text);
        snprintf(speed, sizeof speed, "  speed_profile_file: %s", tables[i].file);
        expect_refused("beam-moving-force", speed, to_end, tables[i].file, tables[i].line,
                       tables[i].column, tables[i].what);
    }
    expect_refused("beam-moving-force", "  speed_profile_file: one.csv\n  speed_m_s: 3", to_end,
                   "case.yaml", 18, 14, "train.speed_m_s: not allowed with 'speed_profile_file'");
    expect_refused("beam-moving-force",
                   "  speed_profile_file: one.csv\n  acceleration_m_s2: -1", to_end, "case.yaml",
                   18, 22, "train.acceleration_m_s2: not allowed with 'speed_profile_file'");
    expect_refused("beam-moving-force", "  speed_profile_file: missing.csv", to_end,
                   "case.yaml", 17, 23, "cannot open");
    /* the list: its items with the table's checks, at the item's key */
    const struct {
        const char *list, *what;
        long line, column;
    } items[] = {
        {"[{t_s: 0, v_m_s: 20}, {x_m: 1, v_m_s: 20}]", "train.speed_profile[1].x_m: x_m here "
         "but t_s in item 0; expected every item in t_s or every item in x_m", 17, 46},
        {"[{t_s: 0, v_m_s: 20}, {t_s: 0, v_m_s: 18}]", "train.speed_profile[1].t_s: t_s 0 is "
         "not greater than the previous item's", 17, 46},
        {"[{t_s: 0, v_m_s: 20}, {t_s: 1, v_m_s: -1}]", "v_m_s -1: a train that reverses", 17, 56},
        {"[{x_m: 0, v_m_s: 20}, {x_m: 1, v_m_s: 600}]", "v_m_s 600 m/s is beyond any railway",
         17, 56},
        {"[{t_s: -1, v_m_s: 20}, {t_s: 1, v_m_s: 20}]", "t_s -1 is negative", 17, 25},
        {"[{t_s: 0, v_m_s: .nan}, {t_s: 1, v_m_s: 20}]", "expected a finite number", 17, 35},
        {"[{t_s: 0, v_m_s: 20}]", "train.speed_profile: 1 item; expected at least 2 items", 17, 18},
        {"[{v_m_s: 20}, {t_s: 1, v_m_s: 20}]", "missing required key 't_s' or 'x_m'", 17, 19},
        {"[{t_s: 0, v_m_s: 20}, {t_s: 1, v_m_s: 20}]\n  speed_m_s: 3",
         "train.speed_m_s: not allowed with 'speed_profile'", 18, 14},
        {"[{t_s: 0, v_m_s: 20}, {t_s: 1, v_m_s: 20}]\n  acceleration_m_s2: -1",
         "train.acceleration_m_s2: not allowed with 'speed_profile'", 18, 22},
        {"[{t_s: 0, v_m_s: 20}, {t_s: 1, v_m_s: 20}]\n  speed_profile_file: one.csv",
         "'speed_profile' and 'speed_profile_file' are mutually exclusive", 18, 3},
        {"[{t_s: 0, v_m_s: 20}, {t_s: 0.5, v_m_s: 0}, {t_s: 1, v_m_s: 10}]",
         "train.speed_profile: the speed reaches 0 at t = 0.5 s", 17, 18},
    };
    for (size_t i = 0; i < sizeof items / sizeof *items; i++) {
        char speed[160];
        snprintf(speed, sizeof speed, "  speed_profile: %s", items[i].list);
        expect_refused("beam-moving-force", speed, to_end, "case.yaml", items[i].line,
                       items[i].column, items[i].what);
    }
}

static int setup(void **state)
{
    (void)state;
    return mkdtemp(dir) == NULL;
}

static int teardown(void **state)
{
    (void)state;
    run_dir_remove(dir);
    return 0;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_braking_force_against_modal_reference),
        cmocka_unit_test(test_time_table_equals_acceleration),
        cmocka_unit_test(test_inline_list_equals_table),
        cmocka_unit_test(test_position_table_integrates_dx_over_v),
        cmocka_unit_test(test_braking_wheel_sees_doppler_shifted_sine),
        cmocka_unit_test(test_profiles_that_stop_or_are_bad),
        cmocka_unit_test(test_report_gives_the_speed_at_the_peak),
    };
    return cmocka_run_group_tests_name("speed_profile", tests, setup, teardown);
}
