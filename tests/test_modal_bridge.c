/*
 * test_modal_bridge.c — a bridge given by its modes (src/MODEL.md "Modal bridge", cases/README.md
 * "bridge.modal"): the simply supported beam of cases/beam-moving-force.yaml as a modal bridge
 * with its analytic sine modes against Frýba's closed-form series, and the Yang & Yau sprung mass
 * running on it against its modal solution; the IDA cross-check on a modal deck; the Yellow River
 * frame against the modal bridge of its own modes (from_frame); and bad modal input refused by
 * the loader at its FILE:LINE:COLUMN, and by `ttbi check` with exit 2.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "assert_close.h"
#include "beam_run.h"
#include "case_builders.h"
#include "cli_run.h"
#include "reference_beam.h"
#include "solve/simulation.h"
#include "text_file.h"

static const double L = 25.0, E = 2.87e9, I = 2.9, m = 2303.0, P = 56407.5, v = 27.78;
static char dir[64];

static int make_dir(void **state)
{
    (void)state;
    snprintf(dir, sizeof dir, "/tmp/ttbi_modal_XXXXXX");
    return mkdtemp(dir) == NULL;
}

static int remove_dir(void **state)
{
    (void)state;
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    return system(cmd) != 0;
}

static double omega_n(int n)
{
    return ref_ss_beam_frequency_rad_s(n, L, E * I, m);
}

/* sin(nπx/L), n = 1 … n_modes, at 201 points into DIR/NAME. */
static void write_sine_shapes(const char *name, int n_modes, char *path, size_t size)
{
    snprintf(path, size, "%s/%s", dir, name);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fprintf(f, "x_m");
    for (int n = 1; n <= n_modes; n++) fprintf(f, ",mode%d_v", n);
    fprintf(f, "\n");
    for (int k = 0; k <= 200; k++) {
        double x = L * k / 200.0;
        fprintf(f, "%.17g", x);
        for (int n = 1; n <= n_modes; n++) fprintf(f, ",%.17g", sin(n * M_PI * x / L));
        fprintf(f, "\n");
    }
    fclose(f);
}

/* The beam of cases/beam-moving-force.yaml as a modal bridge of its first n_modes sine modes:
 * m_n = mL/2, ω_n = (nπ/L)² √(EI/m), undamped. */
static void modal_beam_case(ttbi_case *c, const char *shapes, int n_modes, double dt_s)
{
    tc_defaults(c);
    c->bridge.spans_m[0] = L;
    c->bridge.n_spans = 1;
    c->bridge.element_length_m = 0.5;
    c->bridge.stiffness_factor = 1.0;
    case_modal *mo = &c->bridge.modal;
    mo->present = 1;
    snprintf(mo->shapes_file, sizeof mo->shapes_file, "%s", shapes);
    mo->n_modes = n_modes;
    for (int n = 0; n < n_modes; n++)
        mo->modes[n] = (case_mode){.f_Hz = omega_n(n + 1) / (2 * M_PI), .damping_ratio = 0.0,
                                   .modal_mass_kg = m * L / 2};
    case_vehicle_type force = {.kind = VEHICLE_MOVING_FORCE, .force_N = P};
    tc_add_vehicles(c, &force, 1);
    c->train.speed_m_s = v;
    c->train.start_x_m = 0.0;
    c->solver.dt_s = dt_s;
    c->solver.t_end_s = L / v;
}

/* The peak mid-span acceleration of Frýba's n-mode series over the crossing: its second
 * central difference (h = 1e-5 s) sampled every 1e-5 s. */
static double series_peak_acc(int n_modes)
{
    const double h = 1e-5, tau = L / v;
    double peak = 0.0;
    for (double t = h; t <= tau - h; t += h) {
        double w0 = ref_moving_force_deflection_m(L / 2, t - h, L, E * I, m, P, v, n_modes);
        double w1 = ref_moving_force_deflection_m(L / 2, t, L, E * I, m, P, v, n_modes);
        double w2 = ref_moving_force_deflection_m(L / 2, t + h, L, E * I, m, P, v, n_modes);
        peak = fmax(peak, fabs((w0 - 2 * w1 + w2) / (h * h)));
    }
    return peak;
}

static void test_sine_modes_fryba(void **state)
{
    (void)state;
    char shapes[160];
    write_sine_shapes("sine.csv", 20, shapes, sizeof shapes);
    const double dt_s = 5e-5;
    double ref_disp = ref_moving_force_peak_deflection_m(L / 2, L / v, 1e-4, L, E * I, m, P, v, 50,
                                                         NULL);
    static const int counts[] = {1, 2, 5, 10, 20};
    beam_run_peaks at[5];
    print_message("modes  peak w (m)     vs series(50)  peak a (m/s^2)  series a (same modes)\n");
    for (int k = 0; k < 5; k++) {
        ttbi_case c;
        modal_beam_case(&c, shapes, counts[k], dt_s);
        at[k] = beam_run(&c, L / 2);
        double acc_ref = series_peak_acc(counts[k]);
        print_message("%5d  %.6e  %+8.4f %%     %.5f         %.5f\n", counts[k], at[k].w_m,
                      100 * (at[k].w_m / ref_disp - 1), at[k].w_acc_m_s2, acc_ref);
        /* The modal system integrates the modes of the series: up to 10 modes (479 Hz, ω dt =
         * 0.15) Newmark's period error is too small to shift the peak; beyond, the phases of the
         * kHz modes drift over the crossing and the peak of their sum with them. */
        if (counts[k] <= 10)
            assert_close(at[k].w_acc_m_s2, acc_ref, 5e-3, 0);
    }
    assert_close(at[3].w_m, ref_disp, 1e-3, 0); /* 10 modes: Frýba within 0.1 % */
    assert_close(ref_disp, 2.3969e-3, 1e-3, 0);     /* the series itself (test_moving_load.c) */
}

/* The sprung mass of Yang & Yau (1997) on the deck itself: the contact row carries φ(x) on every
 * mode (20: more DOFs than a frame element's row). */
static void test_sprung_mass_on_modal_deck(void **state)
{
    (void)state;
    char shapes[160];
    write_sine_shapes("sine20.csv", 20, shapes, sizeof shapes);
    ref_sprung_mass_params p;
    ref_sprung_mass_params_yang_yau_1997(&p);
    ref_sprung_mass_peaks ref;
    assert_int_equal(ref_sprung_mass_peaks_compute(&p, 20, 1e-5, &ref), 0);
    ttbi_case c;
    modal_beam_case(&c, shapes, 20, 1e-3);
    beam_run_peaks run = sprung_mass_run(&c, &p);
    print_message("sprung mass on 20 sine modes: peak deflection %.6e m (reference %.6e), peak "
                  "acceleration %.5f m/s^2 (reference %.5f)\n", run.w_m, ref.w_mid_peak_m,
                  run.vehicle_acc_m_s2, ref.z_acc_peak_m_s2);
    assert_close(run.w_m, ref.w_mid_peak_m, 1e-3, 0);
    assert_close(run.vehicle_acc_m_s2, ref.z_acc_peak_m_s2, 3e-3, 0);
}

/* The IDA cross-check (`ttbi crosscheck`) on the same M, C, K: a sprung mass on 10 damped sine
 * modes, Newmark and IDA agree within the command's tolerances (exit 0). */
static void test_crosscheck_on_modal_deck(void **state)
{
    (void)state;
    char shapes[160], text[4096], args[400], err[4096];
    write_sine_shapes("sine10.csv", 10, shapes, sizeof shapes);
    int n = snprintf(text, sizeof text, "name: beam-modal\nbridge:\n  length_m: 25\n"
                     "  element_length_m: 0.5\n  modal:\n    shapes_file: sine10.csv\n"
                     "    modes:\n");
    for (int j = 1; j <= 10; j++)
        n += snprintf(text + n, sizeof text - (size_t)n, "      - {f_Hz: %.10g, damping_ratio: "
                      "0.01, modal_mass_kg: %.10g}\n", omega_n(j) / (2 * M_PI), m * L / 2);
    snprintf(text + n, sizeof text - (size_t)n,
             "train:\n  vehicle_types: [{name: M, kind: sprung_mass, mass_kg: 5750, "
             "k_N_m: 1595e3}]\n  consist: [{type: M, count: 1}]\n  speed_m_s: 27.78\n"
             "  start_x_m: 0.0\nsolver: {dt_s: 1.0e-3, t_end_s: 0.9}\noutputs:\n  probes:\n"
             "    - {name: mid, kind: bridge, x_m: 12.5, quantity: displacement}\n"
             "    - {name: car, kind: car_body, wagon: 1, quantity: acceleration}\n");
    write_text_file_in(dir, "crosscheck.yaml", text);
    snprintf(args, sizeof args, "crosscheck '%s/crosscheck.yaml' -o '%s/cc'", dir, dir);
    int rc = cli_run(args, err, sizeof err);
    if (rc != 0) fail_msg("crosscheck exit %d: %s", rc, err);
}

/* ---- the Yellow River frame against its own modes ----------------------------------------- */

typedef struct {
    double disp_m, wheel_N, car_acc_m_s2;
} river_peaks;

static river_peaks run_river(int from_frame)
{
    static const char *const set[] = {"solver.t_end_s=2.5", "train.start_x_m=175",
                                      "train.consist.0.count=15"};
    ttbi_case *c;
    ttbi_error err;
    assert_int_equal(ttbi_case_load("cases/yellow-river.yaml", set, 3, &c, &err), TTBI_OK);
    if (from_frame > 0) {
        c->bridge.modal.present = 1;
        c->bridge.modal.from_frame = from_frame;
    }
    ttbi_sim *sim;
    assert_int_equal(ttbi_sim_create(c, &sim, &err), TTBI_OK);
    assert_int_equal(sim_static_equilibrium(sim, &err), TTBI_OK);
    coupled_system *s = sim_system(sim);
    river_peaks p = {0, 0, 0};
    for (long k = 1; k <= s->n_steps; k++) {
        assert_int_equal(sim_newmark_step(sim, (double)k * c->solver.dt_s, &err), TTBI_OK);
        p.disp_m = fmax(p.disp_m, fabs(system_girder_value(s, sim_displacement(sim), 162.7)));
        p.wheel_N = fmax(p.wheel_N, s->wheels[4].force_N);
        p.car_acc_m_s2 = fmax(p.car_acc_m_s2, fabs(sim_acceleration(sim)[s->vehicle_dof0[1]]));
    }
    ttbi_sim_free(sim);
    ttbi_case_free(c);
    return p;
}

static void test_yellow_river_from_frame(void **state)
{
    (void)state;
    river_peaks frame = run_river(0), modal = run_river(20);
    print_message("Yellow River, 15 wagons, the front over mid-span, for 2.5 s: frame %.6e m, 20 modes %.6e m "
                  "(%+.3f %%); wheel 5 max %.1f / %.1f N; car 2 |a| %.4f / %.4f m/s^2\n",
                  frame.disp_m, modal.disp_m, 100 * (modal.disp_m / frame.disp_m - 1),
                  frame.wheel_N, modal.wheel_N, frame.car_acc_m_s2, modal.car_acc_m_s2);
    assert_close(modal.disp_m, frame.disp_m, 5e-3, 0);
    assert_close(modal.wheel_N, frame.wheel_N, 5e-3, 0);
    assert_true(frame.disp_m > 1e-3); /* the train loads mid-span */
}

/* ---- bad modal input ---------------------------------------------------------------------- */


static const char case_head[] =
    "name: modal\n"
    "bridge:\n"
    "  %s\n"
    "  modal:\n"
    "    shapes_file: %s\n"
    "    modes:\n"
    "      - {f_Hz: %s, damping_ratio: %s, modal_mass_kg: %s}\n"
    "      - {f_Hz: 19.1, damping_ratio: 0.02, modal_mass_kg: 28787.5}\n"
    "train:\n"
    "  vehicle_types: [{name: P, kind: moving_force, force_N: 56407.5}]\n"
    "  consist: [{type: P, count: 1}]\n"
    "  speed_m_s: 27.78\n"
    "  start_x_m: 0.0\n"
    "solver: {dt_s: 1.0e-3, t_end_s: 0.9}\n"
    "outputs:\n"
    "  probes:\n"
    "    - {name: mid, kind: bridge, x_m: 12.5, quantity: %s}\n";

static const char good_shapes[] = "x_m,mode1_v,mode2_v\n0,0,0\n6.25,0.7071,1\n12.5,1,0\n"
                                  "18.75,0.7071,-1\n25,0,0\n";

typedef struct {
    const char *what, *deck, *shapes, *f, *zeta, *mass, *quantity;
    const char *message; /* must appear in the formatted error */
} bad_modal;

static const bad_modal bad_cases[] = {
    {"a NaN in the shapes", "spans_m: [25]", "x_m,mode1_v,mode2_v\n0,0,0\n12.5,nan,0\n25,0,0\n",
     "4.78", "0.02", "28787.5", "displacement", "shapes.csv:3:"},
    {"x not increasing", "spans_m: [25]", "x_m,mode1_v,mode2_v\n0,0,0\n12.5,1,0\n12.5,1,1\n25,0,0\n",
     "4.78", "0.02", "28787.5", "displacement", "shapes.csv:4:1: x not strictly increasing"},
    {"a column per mode", "spans_m: [25]", "x_m,mode1_v\n0,0\n12.5,1\n25,0\n", "4.78", "0.02",
     "28787.5", "displacement", "case.yaml:7:7: bridge.modal.modes: 2 entries, but the shapes file"},
    {"a zero frequency", "spans_m: [25]", good_shapes, "0", "0.02", "28787.5", "displacement",
     "case.yaml:7:16: bridge.modal.modes[0].f_Hz"},
    {"a negative modal mass", "spans_m: [25]", good_shapes, "4.78", "0.02", "-1", "displacement",
     "case.yaml:7:58: bridge.modal.modes[0].modal_mass_kg"},
    {"a damping ratio of 1", "spans_m: [25]", good_shapes, "4.78", "1", "28787.5", "displacement",
     "case.yaml:7:37: bridge.modal.modes[0].damping_ratio"},
    {"a negative damping ratio", "spans_m: [25]", good_shapes, "4.78", "-0.1", "28787.5",
     "displacement", "bridge.modal.modes[0].damping_ratio"},
    {"a deck beyond the shapes", "length_m: 30", good_shapes, "4.78", "0.02", "28787.5",
     "displacement", "case.yaml:5:18: bridge.modal.shapes_file: the shapes cover x in [0, 25] m"},
    {"a shape zero everywhere", "spans_m: [25]", "x_m,mode1_v,mode2_v\n0,0,0\n12.5,1,0\n25,0,0\n",
     "4.78", "0.02", "28787.5", "displacement", "shapes.csv:1:13: mode column \"mode2_v\" is zero"},
    {"a section force on a modal deck", "spans_m: [25]", good_shapes, "4.78", "0.02", "28787.5",
     "moment", "case.yaml:17:54: outputs.probes[0].quantity: moment is a section force"},
};

static void load_bad(const bad_modal *b, char *message, size_t size, ttbi_status *status)
{
    char text[2048], path[160];
    write_text_file_in(dir, "shapes.csv", b->shapes);
    snprintf(text, sizeof text, case_head, b->deck, "shapes.csv", b->f, b->zeta, b->mass,
             b->quantity);
    write_text_file_in(dir, "case.yaml", text);
    snprintf(path, sizeof path, "%s/case.yaml", dir);
    ttbi_case *c = NULL;
    ttbi_error err;
    *status = ttbi_case_load(path, NULL, 0, &c, &err);
    ttbi_error_format(&err, message, size);
    if (*status == TTBI_OK) ttbi_case_free(c);
}

static void test_bad_modal_input(void **state)
{
    (void)state;
    char message[1200];
    ttbi_status status;
    const bad_modal good = {"good", "spans_m: [25]", good_shapes, "4.78", "0.02", "28787.5",
                            "displacement", ""};
    load_bad(&good, message, sizeof message, &status);
    if (status != TTBI_OK) fail_msg("the good modal case: %s", message);
    for (size_t i = 0; i < sizeof bad_cases / sizeof *bad_cases; i++) {
        load_bad(&bad_cases[i], message, sizeof message, &status);
        print_message("%-32s %s\n", bad_cases[i].what, message);
        assert_int_equal(status, TTBI_ERR_INPUT);
        if (strstr(message, bad_cases[i].message) == NULL)
            fail_msg("%s: expected \"%s\" in \"%s\"", bad_cases[i].what, bad_cases[i].message,
                     message);
    }
    /* and the command line exits 2 before anything runs (the last bad case is on disk) */
    char args[200], err[2048];
    snprintf(args, sizeof args, "check '%s/case.yaml'", dir);
    assert_int_equal(cli_run(args, err, sizeof err), 2);
    assert_non_null(strstr(err, "moment is a section force"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bad_modal_input),
        cmocka_unit_test(test_sine_modes_fryba),
        cmocka_unit_test(test_sprung_mass_on_modal_deck),
        cmocka_unit_test(test_crosscheck_on_modal_deck),
        cmocka_unit_test(test_yellow_river_from_frame),
    };
    return cmocka_run_group_tests_name("modal_bridge", tests, make_dir, remove_dir);
}
