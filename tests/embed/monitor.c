/*
 * monitor.c — an example host of libttbi: a bridge-monitoring program that builds its case in
 * memory from its own records, drives the simulation's clock itself, takes the mid-span
 * deflection as it is computed (the observer) and compares it with what its sensor "measured".
 *
 * The bridge: a simply supported 25 m span (EI = 8.323e9 N m², 2303 kg/m) crossed by one axle
 * load P = 56 407.5 N at 5 m/s, slowly enough that the deflection stays close to the quasi-static
 * one; the "measured" series is that quasi-static deflection under the moving load, sampled at
 * 100 Hz:  w(a) = P a (3 L² − 4 a²) / (48 EI) for the load at a ≤ L/2 (and symmetric beyond).
 * The program prints the largest discrepancy and exits 1 if it exceeds the alarm threshold
 * (5 % of the measured peak), 2 if the library fails.
 *
 * Build:  cc -std=c99 monitor.c $(pkg-config --cflags --libs ttbi) -o monitor
 * (it needs nothing else: not even libm, to show that pkg-config's flags suffice)
 */
#include <stdio.h>
#include <string.h>

#include <ttbi.h>

#define SPAN_M 25.0
#define EI_N_M2 (2.87e9 * 2.9)
#define LOAD_N 56407.5
#define SPEED_M_S 5.0
#define SENSOR_DT_S 0.01
#define N_SENSOR 501 /* 0 to 5 s: the crossing */

static const char case_yaml[] =
    "name: monitored-span\n"
    "bridge:\n"
    "  girder: {E_Pa: 2.87e9, density_kg_m3: 2303}\n"
    "  spans_m: [25.0]\n"
    "  sections: [{x_m: 0, area_m2: 1.0, inertia_m4: 2.9}]\n"
    "  element_length_m: 0.5\n"
    "  supports: [{x_m: 0, fix: [u, v]}, {x_m: 25, fix: [v]}]\n"
    "train:\n"
    "  vehicle_types: [{name: axle, kind: moving_force, force_N: 56407.5}]\n"
    "  consist: [{type: axle, count: 1}]\n"
    "  speed_m_s: 5.0\n"
    "  start_x_m: 0.0\n"
    "solver: {dt_s: 1.0e-3, t_end_s: 5.0}\n"
    "outputs:\n"
    "  every: 10\n" /* 100 Hz, the sensor's rate */
    "  probes: [{name: midspan, kind: bridge, x_m: 12.5, quantity: displacement}]\n";

static double magnitude(double x)
{
    return x < 0 ? -x : x;
}

/* The sensor's record: the quasi-static mid-span deflection under the moving load (m). */
static void measure(double *w_m)
{
    for (int i = 0; i < N_SENSOR; i++) {
        double a = SPEED_M_S * SENSOR_DT_S * i;
        if (a > SPAN_M / 2) a = SPAN_M - a;
        w_m[i] = a >= 0 ? LOAD_N * a * (3 * SPAN_M * SPAN_M - 4 * a * a) / (48 * EI_N_M2) : 0.0;
    }
}

typedef struct {
    const double *measured_m;
    double peak_m, worst_m, t_worst_s;
    int n_compared;
} comparison;

/* Called by the library at every output step, in the host's thread. */
static int compare(void *user, double t_s, const double *values, size_t n_values)
{
    comparison *c = user;
    long i = (long)(t_s / SENSOR_DT_S + 0.5);
    if (n_values < 1 || i < 0 || i >= N_SENSOR) return 0;
    double diff = magnitude(values[0] - c->measured_m[i]);
    if (diff > c->worst_m) {
        c->worst_m = diff;
        c->t_worst_s = t_s;
    }
    if (magnitude(c->measured_m[i]) > c->peak_m) c->peak_m = magnitude(c->measured_m[i]);
    c->n_compared++;
    return 0;
}

static int fail(const char *what, const ttbi_error *err)
{
    char text[2048];
    ttbi_error_format(err, text, sizeof text);
    fprintf(stderr, "monitor: %s: %s\n", what, text);
    return 2;
}

int main(void)
{
    double measured_m[N_SENSOR];
    measure(measured_m);
    ttbi_case *c;
    ttbi_sim *sim;
    ttbi_error err;
    if (ttbi_case_load_buffer(case_yaml, strlen(case_yaml), "monitored-span", NULL, 0, &c, &err))
        return fail("case", &err);
    ttbi_status st = ttbi_sim_create(c, &sim, &err);
    ttbi_case_free(c);
    if (st != TTBI_OK) return fail("model", &err);
    comparison cmp = {measured_m, 0, 0, 0, 0};
    st = ttbi_sim_set_observer(sim, compare, &cmp, &err);
    /* the host's clock: half a second at a time, as the records arrive */
    for (double t_s = 0.5; st == TTBI_OK && ttbi_sim_time_s(sim) < ttbi_sim_end_time_s(sim);
         t_s += 0.5)
        st = ttbi_sim_advance(sim, t_s, &err);
    if (st != TTBI_OK) {
        ttbi_sim_free(sim);
        return fail("run", &err);
    }
    printf("ttbi %s: %s (%s) compared at %d sensor samples\n", ttbi_version(),
           ttbi_sim_probe_name(sim, 0), ttbi_sim_probe_unit(sim, 0), cmp.n_compared);
    printf("largest discrepancy: %.4f mm at t = %.2f s (%.2f %% of the measured peak %.4f mm)\n",
           1e3 * cmp.worst_m, cmp.t_worst_s, 100 * cmp.worst_m / cmp.peak_m, 1e3 * cmp.peak_m);
    ttbi_sim_free(sim);
    return cmp.n_compared == N_SENSOR && cmp.worst_m <= 0.05 * cmp.peak_m ? 0 : 1;
}
