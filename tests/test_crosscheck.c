/*
 * test_crosscheck.c — Newmark and SUNDIALS IDA on the same assembled equations:
 * a damped single-DOF oscillator under a step load against its closed form (Newmark second
 * order, IDA to its tolerance); the small system with a sine irregularity and a shortened
 * Yellow River case, peaks within 0.5 % (displacement) / 3 % (acceleration, wheel forces) and RMS
 * differences below 2 % of the peak; and a loss-of-contact case where both find the same
 * contact-loss intervals within one output step.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "assert_close.h"
#include "case_builders.h"
#include "solve/ida_integrator.h"
#include "solve/newmark.h"
#include "run_dir.h"

/* ---- the single-DOF oscillator ----------------------------------------------------------- */

static const double m_kg = 1000.0, k_N_m = 4.0e5, zeta = 0.05, F_N = 1.0e4;

static double exact_x(double t)
{
    double w = sqrt(k_N_m / m_kg), wd = w * sqrt(1 - zeta * zeta);
    return F_N / k_N_m * (1 - exp(-zeta * w * t) * (cos(wd * t) + zeta / sqrt(1 - zeta * zeta) * sin(wd * t)));
}

static double newmark_sdof_error(double dt, double t_end)
{
    newmark nm;
    newmark_init(&nm, dt, 0.25, 0.5);
    const double c = 2 * zeta * sqrt(k_N_m * m_kg);
    double x = 0, v = 0, a = F_N / m_kg, history, worst = 0;
    /* the 1×1 M and C through the solver's own history product M u + C w */
    idx_t Ap[2] = {0, 1}, Ai[1] = {0};
    const csc_pattern P = {.n = 1, .Ap = Ap, .Ai = Ai, .nnz = 1};
    long n = lround(t_end / dt);
    for (long i = 1; i <= n; i++) {
        newmark_history_product(&nm, &P, &m_kg, &c, &x, &v, &a, &history);
        double x_new = (F_N + history) / (k_N_m + nm.a0 * m_kg + nm.a1 * c);
        newmark_advance(&nm, 1, &x_new, &x, &v, &a);
        worst = fmax(worst, fabs(x - exact_x((double)i * dt)));
    }
    return worst;
}

typedef struct {
    csc_pattern P;
    double M, C, K;
    double worst;
} sdof;

static ttbi_status sdof_stiffness(void *ctx, double t, const csc_pattern **P, const double **Kx,
                                  double *F, int *changed, ttbi_error *err)
{
    (void)t;
    (void)err;
    sdof *s = ctx;
    *P = &s->P;
    *Kx = &s->K;
    F[0] = F_N;
    *changed = 0;
    return TTBI_OK;
}

static int sdof_output(void *user, double t, const double *x, const double *v, const double *a)
{
    (void)v;
    (void)a;
    sdof *s = user;
    s->worst = fmax(s->worst, fabs(x[0] - exact_x(t)));
    return 0;
}

static void test_sdof_step_load_both_integrators(void **state)
{
    (void)state;
    /* Newmark: second order over four halvings */
    double e[5];
    for (int i = 0; i < 5; i++) e[i] = newmark_sdof_error(4e-3 / pow(2, i), 2.0);
    double order = log(e[0] / e[4]) / log(16.0);
    print_message("Newmark SDOF: errors %.3e ... %.3e, order %.3f\n", e[0], e[4], order);
    assert_close(order, 2.0, 0, 0.2);
    assert_true(e[4] < 1e-3 * F_N / k_N_m);
    /* IDA to its tolerance */
    static idx_t Ap[2] = {0, 1}, Ai[1] = {0};
    sdof s = {.P = {.n = 1, .Ap = Ap, .Ai = Ai, .nnz = 1}, .M = m_kg,
              .C = 2 * zeta * sqrt(k_N_m * m_kg), .K = k_N_m};
    ida_model model = {.n = 1, .P0 = &s.P, .M0x = &s.M, .C0x = &s.C, .ctx = &s,
                       .stiffness_at = sdof_stiffness};
    double x0 = 0, v0 = 0;
    double tight = 0;
    for (int pass = 0; pass < 2; pass++) {
        ida_options opt = {.rtol = pass ? 1e-8 : 1e-4, .atol = 1e-12};
        ida_stats st;
        ttbi_error err;
        s.worst = 0;
        assert_int_equal(ida_integrate(&model, &x0, &v0, 2.0, 1e-3, &opt, sdof_output, &s, &st, &err),
                         TTBI_OK);
        print_message("IDA SDOF rtol %.0e: max error %.3e of F/k\n", opt.rtol, s.worst / (F_N / k_N_m));
        if (pass) tight = s.worst;
        else assert_true(s.worst < 1e-3 * F_N / k_N_m);
    }
    assert_true(tight < 1e-6 * F_N / k_N_m);
}

/* ---- the coupled system ------------------------------------------------------------------- */

typedef struct {
    int n_columns;
    char names[16][64];
    double *v;
    long n_rows;
} history;

static void history_read(const char *dir, history *h)
{
    char path[256], line[4096];
    snprintf(path, sizeof path, "%s/history.csv", dir);
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    assert_non_null(fgets(line, sizeof line, f));
    h->n_columns = 0;
    for (char *tok = strtok(line, ",\n"); tok; tok = strtok(NULL, ",\n"))
        snprintf(h->names[h->n_columns++], 64, "%s", tok);
    long cap = 1024;
    h->v = malloc((size_t)cap * (size_t)h->n_columns * sizeof *h->v);
    h->n_rows = 0;
    while (fgets(line, sizeof line, f)) {
        if (h->n_rows == cap) {
            cap *= 2;
            h->v = realloc(h->v, (size_t)cap * (size_t)h->n_columns * sizeof *h->v);
        }
        char *p = line;
        for (int c = 0; c < h->n_columns; c++) {
            h->v[h->n_rows * h->n_columns + c] = strtod(p, &p);
            p += *p == ',';
        }
        h->n_rows++;
    }
    fclose(f);
}

static void run_case(const ttbi_case *c, case_integrator integrator, const char *dir)
{
    ttbi_case copy = *c;
    copy.solver.integrator = integrator;
    ttbi_sim *sim;
    ttbi_error err;
    assert_int_equal(ttbi_sim_create(&copy, &sim, &err), TTBI_OK);
    ttbi_status st = ttbi_sim_run(sim, dir, NULL, 0, NULL, NULL, &err);
    if (st != TTBI_OK) fail_msg("%s", err.message);
    ttbi_sim_free(sim);
}

/* Both integrators on c; every probe's peak and RMS difference within the bounds. */
static void crosscheck(const ttbi_case *c, history *a, history *b)
{
    char dir_a[] = "/tmp/ttbi_cc_XXXXXX", dir_b[] = "/tmp/ttbi_cc_XXXXXX";
    assert_non_null(mkdtemp(dir_a));
    assert_non_null(mkdtemp(dir_b));
    run_case(c, INTEGRATOR_NEWMARK, dir_a);
    run_case(c, INTEGRATOR_IDA, dir_b);
    history_read(dir_a, a);
    history_read(dir_b, b);
    run_dir_remove(dir_a);
    run_dir_remove(dir_b);
    assert_int_equal(a->n_rows, b->n_rows);
    for (int col = 1; col < a->n_columns; col++) {
        double pa = 0, pb = 0, sq = 0;
        for (long r = 0; r < a->n_rows; r++) {
            double va = a->v[r * a->n_columns + col], vb = b->v[r * b->n_columns + col];
            pa = fmax(pa, fabs(va));
            pb = fmax(pb, fabs(vb));
            sq += (va - vb) * (va - vb);
        }
        double rms = sqrt(sq / (double)a->n_rows) / pa;
        int disp = strstr(a->names[col], "_disp_m") != NULL;
        /* the rail's acceleration does not converge with mesh or dt (src/MODEL.md,
         * "Integration"): reported, not judged */
        int judged = !(strncmp(a->names[col], "rail_", 5) == 0 && strstr(a->names[col], "_m_s2"));
        print_message("  %-28s newmark %.6e ida %.6e  peak diff %.3f %%  RMS %.3f %%%s\n",
                      a->names[col], pa, pb, 100 * (pb - pa) / pa, 100 * rms,
                      judged ? "" : "  (not judged)");
        if (!judged) continue;
        assert_close(pb, pa, disp ? 0.005 : 0.03, 0);
        assert_true(rms < 0.02);
    }
}

static void small_system(ttbi_case *c)
{
    tc_defaults(c);
    const double span = 32.0;
    tc_continuous_beam(c, &span, 1, 3.45e10, 9.0, 7.0 * 2500, 1.0);
    c->bridge.damping = DAMPING_RAYLEIGH;
    c->bridge.damping_ratio = 0.02;
    tc_track(c, 30.0, 30.0, 0.5);
    case_vehicle_type wagon = tc_heavy_haul_wagon();
    tc_add_vehicles(c, &wagon, 3);
    c->train.speed_m_s = 80 / 3.6;
    c->train.start_x_m = -20.0;
    c->irregularity = (case_irregularity){.kind = IRREG_SINE, .amplitude_m = 0.5e-3,
                                          .wavelength_m = 5.0, .x0_m = -10.0};
    c->solver.end = END_PAST_BRIDGE;
    c->solver.past_bridge_m = 10.0;
    tc_add_probe(c, "bridge_midspan_disp", PROBE_BRIDGE, QTY_DISPLACEMENT, 16.0, 0, 0);
    tc_add_probe(c, "bridge_midspan_acc", PROBE_BRIDGE, QTY_ACCELERATION, 16.0, 0, 0);
    tc_add_probe(c, "wheel1_force", PROBE_CONTACT_FORCE, QTY_FORCE, 0, 2, 1);
    tc_add_probe(c, "wheel4_force", PROBE_CONTACT_FORCE, QTY_FORCE, 0, 2, 4);
}

static void test_small_system(void **state)
{
    (void)state;
    ttbi_case c;
    small_system(&c);
    history a, b;
    crosscheck(&c, &a, &b);
    free(a.v);
    free(b.v);
}

static void test_yellow_river_shortened(void **state)
{
    (void)state;
    ttbi_case *c;
    ttbi_error err;
    /* three wagons, until the first has passed mid-span of the 132 m span; the wagon probes on
     * the second wagon */
    const char *sets[] = {"train.consist.0.count=3", "solver.t_end_s=11",
                          "outputs.probes.4.wagon=2", "outputs.probes.5.wagon=2",
                          "outputs.probes.6.wagon=2", "outputs.probes.7.wagon=2",
                          "outputs.probes.8.wagon=2", "outputs.probes.9.wagon=2"};
    ttbi_status st = ttbi_case_load("cases/yellow-river.yaml", sets, 8, &c, &err);
    if (st != TTBI_OK) fail_msg("%s:%ld:%ld: %s", err.file, err.line, err.column, err.message);
    history a, b;
    crosscheck(c, &a, &b);
    free(a.v);
    free(b.v);
    ttbi_case_free(c);
}

static void test_same_contact_loss_intervals(void **state)
{
    (void)state;
    ttbi_case c;
    small_system(&c);
    c.irregularity.amplitude_m = 2e-3; /* dips 4 mm deep, 1 m long: the wheels leave the rail */
    c.irregularity.wavelength_m = 1.0;
    c.irregularity.x0_m = 5.0;
    c.solver.end = END_TIME;
    c.solver.t_end_s = 1.5;
    c.outputs.n_probes = 0;
    for (int w = 1; w <= 4; w++) {
        char name[16];
        snprintf(name, sizeof name, "w%d_force", w);
        tc_add_probe(&c, name, PROBE_CONTACT_FORCE, QTY_FORCE, 0, 1, w);
    }
    char dir_a[] = "/tmp/ttbi_cc_XXXXXX", dir_b[] = "/tmp/ttbi_cc_XXXXXX";
    assert_non_null(mkdtemp(dir_a));
    assert_non_null(mkdtemp(dir_b));
    run_case(&c, INTEGRATOR_NEWMARK, dir_a);
    run_case(&c, INTEGRATOR_IDA, dir_b);
    history a, b;
    history_read(dir_a, &a);
    history_read(dir_b, &b);
    run_dir_remove(dir_a);
    run_dir_remove(dir_b);
    for (int col = 1; col < a.n_columns; col++)
        for (long r = 1; r < a.n_rows; r++) {
            int za0 = a.v[(r - 1) * a.n_columns + col] == 0.0, za = a.v[r * a.n_columns + col] == 0.0;
            int zb0 = b.v[(r - 1) * b.n_columns + col] == 0.0, zb = b.v[r * b.n_columns + col] == 0.0;
            if (za != za0 || zb != zb0)
                print_message("%s at t = %.3f s: newmark %s, ida %s\n", a.names[col],
                              a.v[r * a.n_columns], za ? "lifted" : "in contact",
                              zb ? "lifted" : "in contact");
        }
    /* every sample out of contact in one run is within one output step of one in the other, or
     * the other's force there is a grazing contact (below 1 % of the static wheel load, where
     * the sign of a vanishing penetration decides) */
    const double grazing_N = 0.01 * 1e5 * 9.81 / 4;
    long lost_a = 0, lost_b = 0;
    for (int col = 1; col < a.n_columns; col++)
        for (long r = 0; r < a.n_rows; r++) {
            int za = a.v[r * a.n_columns + col] == 0.0, zb = b.v[r * b.n_columns + col] == 0.0;
            lost_a += za;
            lost_b += zb;
            if (za == zb) continue;
            int near = 0;
            for (long q = r - 1; q <= r + 1; q++)
                if (q >= 0 && q < a.n_rows &&
                    ((a.v[q * a.n_columns + col] == 0.0) == (b.v[r * b.n_columns + col] == 0.0)))
                    near = 1;
            double other = za ? b.v[r * b.n_columns + col] : a.v[r * a.n_columns + col];
            if (other < grazing_N) near = 1;
            if (!near) fail_msg("%s at t = %.3f s: newmark %s, ida %s", a.names[col], a.v[r * a.n_columns],
                                za ? "lifted" : "in contact", zb ? "lifted" : "in contact");
        }
    print_message("samples out of contact: newmark %ld, ida %ld\n", lost_a, lost_b);
    assert_true(lost_a > 0 && lost_b > 0);
    free(a.v);
    free(b.v);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sdof_step_load_both_integrators),
        cmocka_unit_test(test_small_system),
        cmocka_unit_test(test_yellow_river_shortened),
        cmocka_unit_test(test_same_contact_loss_intervals),
    };
    return cmocka_run_group_tests_name("crosscheck", tests, NULL, NULL);
}
