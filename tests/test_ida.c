/*
 * test_ida.c — the IDA integrator (src/solve/ida_integrator.c) on small hand-built models of
 * M ẍ + C ẋ + K(t) x = F(t) (paper §3.4, Eq. 36; src/MODEL.md "Integration"):
 *
 * 1. a damped single-DOF oscillator under a step load F against the closed form
 *    x(t) = (F/k)[1 − e^{−ζωt}(cos ω_d t + ζ/√(1−ζ²) sin ω_d t)], ω_d = ω√(1−ζ²);
 * 2. a mass on a unilateral spring (the contact law of src/MODEL.md "Wheel–rail contact":
 *    force k x only while the compression x > 0), launched upward: lift-off and landing times
 *    against the closed form, through several bounces (roots and re-initialisations);
 * 3. a 3-DOF chain with off-diagonal M, C, K and a harmonic load against a fine RK4;
 * 4. a pattern change of K (explicit zeros added, or a new spring) at a stop and inside steps:
 *    the same result as a model with a fixed pattern;
 * 5. output times, cancellation, a failing model, a singular M, bad arguments, an IDA failure,
 *    events that make no progress.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "assert_close.h"
#include "solve/ida_integrator.h"

#define NMAX 3

/* ---- helpers: CSC from dense, output recording -------------------------------------------- */

/* Pattern of the nonzeros of the row-major n × n matrix A, plus the entries where keep is set
 * (keep may be NULL); values into *Ax (allocated). */
static void csc_dense(idx_t n, const double *A, const int *keep, csc_pattern *p, double **Ax)
{
    p->n = n;
    p->Ap = malloc((size_t)(n + 1) * sizeof *p->Ap);
    p->Ai = malloc((size_t)(n * n) * sizeof *p->Ai);
    *Ax = malloc((size_t)(n * n) * sizeof **Ax);
    assert_non_null(p->Ap);
    assert_non_null(p->Ai);
    assert_non_null(*Ax);
    idx_t q = 0;
    for (idx_t j = 0; j < n; j++) {
        p->Ap[j] = q;
        for (idx_t i = 0; i < n; i++) {
            if (A[i * n + j] == 0.0 && !(keep && keep[i * n + j])) continue;
            p->Ai[q] = i;
            (*Ax)[q++] = A[i * n + j];
        }
    }
    p->Ap[n] = q;
    p->nnz = q;
}

typedef struct {
    idx_t n;
    long count, cap;
    double *t_s, *x, *v, *a; /* cap rows of n */
    double cancel_after_s;   /* return nonzero at the first output after this time */
} recorder;

static void recorder_init(recorder *r, idx_t n, long cap)
{
    memset(r, 0, sizeof *r);
    r->n = n;
    r->cap = cap;
    r->t_s = malloc((size_t)cap * sizeof *r->t_s);
    r->x = malloc((size_t)(cap * n) * sizeof *r->x);
    r->v = malloc((size_t)(cap * n) * sizeof *r->v);
    r->a = malloc((size_t)(cap * n) * sizeof *r->a);
    r->cancel_after_s = INFINITY;
    assert_true(r->t_s && r->x && r->v && r->a);
}

static void recorder_free(recorder *r)
{
    free(r->t_s);
    free(r->x);
    free(r->v);
    free(r->a);
}

static int record(void *user, double t_s, const double *x, const double *v, const double *a)
{
    recorder *r = user;
    if (r->count == r->cap) return 1;
    size_t n = (size_t)r->n, k = (size_t)r->count++;
    r->t_s[k] = t_s;
    memcpy(&r->x[k * n], x, n * sizeof *x);
    memcpy(&r->v[k * n], v, n * sizeof *v);
    memcpy(&r->a[k * n], a, n * sizeof *a);
    return t_s > r->cancel_after_s;
}

/* ---- a linear model with constant M, C and one or two K patterns -------------------------- */

enum switch_mode {
    SWITCH_NONE,    /* K stays on PK[0] */
    SWITCH_AT_STOP, /* update_discrete moves K to PK[1] at the first stop ≥ t_switch */
    SWITCH_IN_TIME  /* stiffness_at uses PK[t ≥ t_switch]: changes seen inside steps */
};

typedef struct {
    idx_t n;
    csc_pattern P0, PK[2];
    double *M0x, *C0x, *Kx[2];
    double F0_N[NMAX], Famp_N[NMAX], Omega_rad_s; /* F(t) = F0 + Famp sin(Ωt) */
    enum switch_mode mode;
    double t_switch_s;
    int restart_at_switch; /* update_discrete returns 1 at that stop (even if K is unchanged) */
    int same_pattern;      /* PK[0] and PK[1] are the same pattern (only the values differ) */
    int which, reported, switched;
    long n_pattern_reports;
    double fail_after_s; /* stiffness_at fails after this time */
} linear_model;

static ttbi_status linear_stiffness(void *ctx, double t_s, const csc_pattern **P,
                                    const double **Kx, double *F, int *pattern_changed,
                                    ttbi_error *err)
{
    linear_model *lm = ctx;
    if (t_s > lm->fail_after_s) {
        snprintf(err->message, sizeof err->message, "injected model failure at t = %g", t_s);
        return TTBI_ERR_DIVERGED;
    }
    if (lm->mode == SWITCH_IN_TIME) lm->which = t_s >= lm->t_switch_s;
    *P = &lm->PK[lm->which];
    *Kx = lm->Kx[lm->which];
    for (idx_t i = 0; i < lm->n; i++) F[i] = lm->F0_N[i] + lm->Famp_N[i] * sin(lm->Omega_rad_s * t_s);
    *pattern_changed = lm->which != lm->reported && !lm->same_pattern;
    lm->n_pattern_reports += *pattern_changed;
    lm->reported = lm->which;
    return TTBI_OK;
}

static long linear_update(void *ctx, double t_s, const double *x)
{
    (void)x;
    linear_model *lm = ctx;
    if (lm->switched || t_s < lm->t_switch_s) return 0;
    lm->switched = 1;
    if (lm->mode == SWITCH_AT_STOP) lm->which = 1;
    return lm->restart_at_switch || lm->mode == SWITCH_AT_STOP;
}

/* M, C, K0 dense row-major n × n; K1 (may be NULL: same as K0) with extra pattern entries keep1. */
static void linear_init(linear_model *lm, idx_t n, const double *M, const double *C,
                        const double *K0, const double *K1, const int *keep1)
{
    memset(lm, 0, sizeof *lm);
    lm->n = n;
    int keep0[NMAX * NMAX]; /* P0 carries both M and C: their union */
    for (idx_t k = 0; k < n * n; k++) keep0[k] = M[k] != 0.0 || C[k] != 0.0;
    csc_dense(n, M, keep0, &lm->P0, &lm->M0x);
    csc_pattern same_as_P0;
    csc_dense(n, C, keep0, &same_as_P0, &lm->C0x);
    csc_free(&same_as_P0);
    csc_dense(n, K0, NULL, &lm->PK[0], &lm->Kx[0]);
    csc_dense(n, K1 ? K1 : K0, keep1, &lm->PK[1], &lm->Kx[1]);
    lm->t_switch_s = INFINITY;
    lm->fail_after_s = INFINITY;
}

static void linear_free(linear_model *lm)
{
    csc_free(&lm->P0);
    csc_free(&lm->PK[0]);
    csc_free(&lm->PK[1]);
    free(lm->M0x);
    free(lm->C0x);
    free(lm->Kx[0]);
    free(lm->Kx[1]);
}

static ida_model linear_ida_model(linear_model *lm)
{
    ida_model m = {.n = lm->n, .P0 = &lm->P0, .M0x = lm->M0x, .C0x = lm->C0x, .ctx = lm,
                   .stiffness_at = linear_stiffness, .n_roots = 0, .roots = NULL,
                   .update_discrete = linear_update};
    return m;
}

static ttbi_status run_linear(linear_model *lm, const double *x0, const double *v0,
                              double t_end_s, double dt_s, double rtol, recorder *rec,
                              ida_stats *stats, ttbi_error *err)
{
    ida_model m = linear_ida_model(lm);
    ida_options opt = {.rtol = rtol, .atol = 1e-12, .max_step_s = 0.0};
    return ida_integrate(&m, x0, v0, t_end_s, dt_s, &opt, record, rec, stats, err);
}

/* ---- 1. single-DOF step response ---------------------------------------------------------- */

static const double sdof_m_kg = 1000.0, sdof_k_N_m = 4e5, sdof_zeta = 0.05, sdof_F_N = 1e4;

static double sdof_exact_m(double t_s)
{
    double w = sqrt(sdof_k_N_m / sdof_m_kg), wd = w * sqrt(1 - sdof_zeta * sdof_zeta);
    return sdof_F_N / sdof_k_N_m *
           (1 - exp(-sdof_zeta * w * t_s) *
                    (cos(wd * t_s) + sdof_zeta / sqrt(1 - sdof_zeta * sdof_zeta) * sin(wd * t_s)));
}

/* Max |x − exact| / (F/k) over the outputs; also the equation-of-motion residual of (x, v, a). */
static double sdof_error(double rtol, ida_stats *stats, double *eom_residual)
{
    double c = 2 * sdof_zeta * sqrt(sdof_k_N_m * sdof_m_kg);
    linear_model lm;
    linear_init(&lm, 1, &sdof_m_kg, &c, &sdof_k_N_m, NULL, NULL);
    lm.F0_N[0] = sdof_F_N;
    recorder rec;
    recorder_init(&rec, 1, 2100);
    double zero = 0.0;
    ttbi_error err;
    assert_int_equal(run_linear(&lm, &zero, &zero, 2.0, 1e-3, rtol, &rec, stats, &err), TTBI_OK);
    assert_int_equal(rec.count, 2001);
    double worst = 0.0, worst_eom = 0.0;
    for (long k = 0; k < rec.count; k++) {
        worst = fmax(worst, fabs(rec.x[k] - sdof_exact_m(rec.t_s[k])));
        double r = sdof_m_kg * rec.a[k] + c * rec.v[k] + sdof_k_N_m * rec.x[k] - sdof_F_N;
        worst_eom = fmax(worst_eom, fabs(r) / sdof_F_N);
    }
    *eom_residual = worst_eom;
    recorder_free(&rec);
    linear_free(&lm);
    return worst / (sdof_F_N / sdof_k_N_m);
}

static void test_sdof_step_load(void **state)
{
    (void)state;
    ida_stats tight, loose;
    double eom_tight, eom_loose;
    double e_tight = sdof_error(1e-8, &tight, &eom_tight);
    double e_loose = sdof_error(1e-4, &loose, &eom_loose);
    print_message("SDOF step load: max error / (F/k) = %.3e (rtol 1e-8, %ld steps, %ld residuals, "
                  "%ld Jacobians, order %d, %.3f s), %.3e (rtol 1e-4, %ld steps); "
                  "|M a + C v + K x − F|/F ≤ %.1e, %.1e\n",
                  e_tight, tight.n_steps, tight.n_residuals, tight.n_jacobians, tight.last_order,
                  tight.wall_time_s, e_loose, loose.n_steps, eom_tight, eom_loose);
    assert_true(e_tight < 1e-6);
    assert_true(e_loose > 10 * e_tight);
    assert_true(tight.n_steps > loose.n_steps && loose.n_steps > 0);
    assert_true(tight.n_residuals > 0 && tight.n_jacobians > 0 && tight.n_linear_setups > 0);
    assert_true(tight.n_nonlinear_iterations > 0 && tight.last_order >= 1);
    assert_true(tight.wall_time_s > 0.0);
    assert_int_equal(tight.n_roots_found, 0);
    assert_int_equal(tight.n_reinits, 0);
    /* a is IDA's v' at the stop: it satisfies the equation of motion to the Newton tolerance */
    assert_true(eom_tight < 1e-6);
}

/* ---- 2. bouncing on a unilateral spring (roots) ------------------------------------------- */

#define MAX_EVENTS 64

typedef struct {
    double m_kg, k_N_m, g_m_s2;
    int in_contact;
    idx_t Ap[2], Ai[1];
    csc_pattern P;
    double M0x[1], C0x[1], Kx[1];
    double event_t_s[MAX_EVENTS];
    int n_events;
} bounce_model;

/* x positive downward (the spring's compression), gravity m g downward, spring force −k x only
 * while compressed. */
static ttbi_status bounce_stiffness(void *ctx, double t_s, const csc_pattern **P,
                                    const double **Kx, double *F, int *pattern_changed,
                                    ttbi_error *err)
{
    (void)t_s, (void)err;
    bounce_model *b = ctx;
    b->Kx[0] = b->in_contact ? b->k_N_m : 0.0;
    *P = &b->P;
    *Kx = b->Kx;
    F[0] = b->m_kg * b->g_m_s2;
    *pattern_changed = 0;
    return TTBI_OK;
}

static void bounce_roots(void *ctx, double t_s, const double *x, double *g)
{
    (void)ctx, (void)t_s;
    g[0] = x[0];
}

static long bounce_update(void *ctx, double t_s, const double *x)
{
    bounce_model *b = ctx;
    int contact = x[0] > 0.0;
    if (contact == b->in_contact) return 0;
    b->in_contact = contact;
    if (b->n_events < MAX_EVENTS) b->event_t_s[b->n_events++] = t_s;
    return 1;
}

/* Closed form: from the static compression x_s = m g / k with upward speed V, the mass leaves the
 * spring at t1 = asin(x_s ω / V) / ω with speed u = √(V² − (x_s ω)²), flies for 2u/g, lands with
 * speed u and stays on the spring for (2π − 2 acos(x_s ω / V)) / ω (no damping), and so on. */
static double bounce_event_s(const bounce_model *b, double V_m_s, int k)
{
    double w = sqrt(b->k_N_m / b->m_kg), xs = b->m_kg * b->g_m_s2 / b->k_N_m;
    double u = sqrt(V_m_s * V_m_s - xs * w * xs * w);
    double flight = 2 * u / b->g_m_s2, contact = (2 * M_PI - 2 * acos(xs * w / V_m_s)) / w;
    double t = asin(xs * w / V_m_s) / w;
    for (int i = 1; i <= k; i++) t += (i % 2) ? flight : contact;
    return t;
}

static void test_bounce_roots(void **state)
{
    (void)state;
    bounce_model b = {.m_kg = 1000.0, .k_N_m = 4e5, .g_m_s2 = 9.81, .in_contact = 1,
                      .Ap = {0, 1}, .Ai = {0}, .M0x = {1000.0}, .C0x = {0.0}};
    b.P = (csc_pattern){.n = 1, .Ap = b.Ap, .Ai = b.Ai, .nnz = 1};
    const double V_m_s = 1.0, x0 = b.m_kg * b.g_m_s2 / b.k_N_m, v0 = -V_m_s;
    ida_model m = {.n = 1, .P0 = &b.P, .M0x = b.M0x, .C0x = b.C0x, .ctx = &b,
                   .stiffness_at = bounce_stiffness, .n_roots = 1, .roots = bounce_roots,
                   .update_discrete = bounce_update};
    ida_options opt = {.rtol = 1e-10, .atol = 1e-12, .max_step_s = 0.0};
    recorder rec;
    recorder_init(&rec, 1, 2100);
    ida_stats stats;
    ttbi_error err;
    assert_int_equal(ida_integrate(&m, &x0, &v0, 2.0, 1e-3, &opt, record, &rec, &stats, &err),
                     TTBI_OK);
    double worst = 0.0;
    for (int k = 0; k < b.n_events; k++)
        worst = fmax(worst, fabs(b.event_t_s[k] - bounce_event_s(&b, V_m_s, k)));
    print_message("bounces: %d events (first lift-off %.9f s, landing %.9f s), max event-time "
                  "error %.3e s; %ld roots, %ld re-inits, %ld steps\n", b.n_events,
                  b.event_t_s[0], b.event_t_s[1], worst, stats.n_roots_found, stats.n_reinits,
                  stats.n_steps);
    int expected = 0;
    while (bounce_event_s(&b, V_m_s, expected) < 2.0) expected++;
    assert_int_equal(b.n_events, expected);
    assert_true(b.n_events >= 8);
    assert_true(worst < 1e-6);
    assert_int_equal(stats.n_roots_found, b.n_events);
    assert_int_equal(stats.n_reinits, b.n_events);
    assert_int_equal(rec.count, 2001);
    /* in flight the mass is above the spring, in contact below: the state follows x */
    for (long k = 0; k < rec.count; k++) {
        int phase = 0;
        while (phase < b.n_events && b.event_t_s[phase] <= rec.t_s[k]) phase++;
        if (phase % 2) assert_true(rec.x[k] <= 1e-12);
        else assert_true(rec.x[k] >= -1e-12);
    }
    recorder_free(&rec);
}

/* ---- 3. a 3-DOF chain against RK4 ---------------------------------------------------------- */

static const double chain_M[9] = {2000, 300, 0, 300, 1500, 200, 0, 200, 1000};
static const double chain_K[9] = {7e5, -3e5, 0, -3e5, 5e5, -2e5, 0, -2e5, 2e5};
static const double chain_x0[3] = {0.01, 0.0, -0.01}, chain_v0[3] = {0.0, 0.1, 0.0};

/* non-proportional: 0.002 K plus a dashpot of 800 N s/m at DOF 2 and one of 300 between 0 and 2 */
static void chain_damping(double *C)
{
    for (int k = 0; k < 9; k++) C[k] = 0.002 * chain_K[k];
    C[8] += 800.0 + 300.0;
    C[0] += 300.0;
    C[2] -= 300.0;
    C[6] -= 300.0;
}

static void chain_init(linear_model *lm, const double *K1, const int *keep1)
{
    double C[9];
    chain_damping(C);
    linear_init(lm, 3, chain_M, C, chain_K, K1, keep1);
    lm->F0_N[2] = 1e4;
    lm->Famp_N[0] = 5e3;
    lm->Omega_rad_s = 15.0;
}

static void mat3_inverse(const double *A, double *B)
{
    double det = A[0] * (A[4] * A[8] - A[5] * A[7]) - A[1] * (A[3] * A[8] - A[5] * A[6]) +
                 A[2] * (A[3] * A[7] - A[4] * A[6]);
    B[0] = (A[4] * A[8] - A[5] * A[7]) / det;
    B[1] = (A[2] * A[7] - A[1] * A[8]) / det;
    B[2] = (A[1] * A[5] - A[2] * A[4]) / det;
    B[3] = (A[5] * A[6] - A[3] * A[8]) / det;
    B[4] = (A[0] * A[8] - A[2] * A[6]) / det;
    B[5] = (A[2] * A[3] - A[0] * A[5]) / det;
    B[6] = (A[3] * A[7] - A[4] * A[6]) / det;
    B[7] = (A[1] * A[6] - A[0] * A[7]) / det;
    B[8] = (A[0] * A[4] - A[1] * A[3]) / det;
}

/* s = [x; v], ds = [v; M⁻¹(F − C v − K x)] */
static void chain_rate(const double *Minv, const double *C, double t_s, const double *s,
                       double *ds)
{
    double f[3] = {5e3 * sin(15.0 * t_s), 0.0, 1e4};
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) f[i] -= C[3 * i + j] * s[3 + j] + chain_K[3 * i + j] * s[j];
    for (int i = 0; i < 3; i++) {
        ds[i] = s[3 + i];
        ds[3 + i] = Minv[3 * i] * f[0] + Minv[3 * i + 1] * f[1] + Minv[3 * i + 2] * f[2];
    }
}

/* x at every multiple of out_dt up to t_end (rows of 3), classical RK4 with h = out_dt / sub. */
static void chain_rk4(double t_end_s, double out_dt_s, int sub, double *x_out)
{
    double C[9], Minv[9], s[6], k1[6], k2[6], k3[6], k4[6], tmp[6];
    chain_damping(C);
    mat3_inverse(chain_M, Minv);
    memcpy(s, chain_x0, sizeof chain_x0);
    memcpy(s + 3, chain_v0, sizeof chain_v0);
    long n_out = lround(t_end_s / out_dt_s);
    double h = out_dt_s / sub;
    memcpy(x_out, s, 3 * sizeof *s);
    for (long k = 0; k < n_out; k++) {
        for (int q = 0; q < sub; q++) {
            double t = (double)k * out_dt_s + q * h;
            chain_rate(Minv, C, t, s, k1);
            for (int i = 0; i < 6; i++) tmp[i] = s[i] + 0.5 * h * k1[i];
            chain_rate(Minv, C, t + 0.5 * h, tmp, k2);
            for (int i = 0; i < 6; i++) tmp[i] = s[i] + 0.5 * h * k2[i];
            chain_rate(Minv, C, t + 0.5 * h, tmp, k3);
            for (int i = 0; i < 6; i++) tmp[i] = s[i] + h * k3[i];
            chain_rate(Minv, C, t + h, tmp, k4);
            for (int i = 0; i < 6; i++) s[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
        }
        memcpy(&x_out[3 * (k + 1)], s, 3 * sizeof *s);
    }
}

/* max |a − b| over all entries, and max |b| */
static double max_difference(long count, const double *a, const double *b, double *peak)
{
    double d = 0.0;
    *peak = 0.0;
    for (long k = 0; k < count; k++) {
        d = fmax(d, fabs(a[k] - b[k]));
        *peak = fmax(*peak, fabs(b[k]));
    }
    return d;
}

static void test_chain_against_rk4(void **state)
{
    (void)state;
    const double t_end = 2.0, dt = 1e-3;
    double *x_ref = malloc(2001 * 3 * sizeof *x_ref);
    assert_non_null(x_ref);
    chain_rk4(t_end, dt, 100, x_ref);
    linear_model lm;
    chain_init(&lm, NULL, NULL);
    recorder rec;
    recorder_init(&rec, 3, 2100);
    ida_stats stats;
    ttbi_error err;
    assert_int_equal(run_linear(&lm, chain_x0, chain_v0, t_end, dt, 1e-10, &rec, &stats, &err),
                     TTBI_OK);
    assert_int_equal(rec.count, 2001);
    double peak, d = max_difference(3 * rec.count, rec.x, x_ref, &peak);
    print_message("3-DOF chain vs RK4 (h = 1e-5 s): max error %.3e m = %.3e of the peak %.3e m "
                  "(%ld steps, %ld Jacobians)\n", d, d / peak, peak, stats.n_steps,
                  stats.n_jacobians);
    assert_true(d / peak < 1e-6);
    recorder_free(&rec);
    linear_free(&lm);
    free(x_ref);
}

/* ---- 4. pattern changes ------------------------------------------------------------------- */

static const int keep_corners[9] = {0, 0, 1, 0, 0, 0, 1, 0, 0}; /* entries (0, 2) and (2, 0) */

/* The chain with K switched at t = 0.4 s to K1 (NULL: the same values) on K's pattern plus the
 * entries (0, 2), (2, 0), against a reference holding both on that larger pattern from the start,
 * so that only the first reports a pattern change.  Returns max difference / peak of x. */
static double pattern_change_difference(enum switch_mode mode, const double *K1, long *n_reports)
{
    const double t_end = 1.0, dt = 1e-3;
    linear_model lm, ref;
    chain_init(&lm, K1, keep_corners);
    chain_init(&ref, K1, keep_corners);
    csc_free(&ref.PK[0]);
    free(ref.Kx[0]);
    csc_dense(3, chain_K, keep_corners, &ref.PK[0], &ref.Kx[0]);
    ref.same_pattern = 1;
    linear_model *both[2] = {&lm, &ref};
    for (int i = 0; i < 2; i++) {
        both[i]->mode = mode;
        both[i]->t_switch_s = 0.4;
        both[i]->restart_at_switch = mode == SWITCH_AT_STOP;
    }
    recorder a, b;
    recorder_init(&a, 3, 1100);
    recorder_init(&b, 3, 1100);
    ida_stats sa, sb;
    ttbi_error err;
    assert_int_equal(run_linear(&lm, chain_x0, chain_v0, t_end, dt, 1e-10, &a, &sa, &err), TTBI_OK);
    assert_int_equal(run_linear(&ref, chain_x0, chain_v0, t_end, dt, 1e-10, &b, &sb, &err), TTBI_OK);
    assert_int_equal(a.count, 1001);
    assert_int_equal(b.count, 1001);
    double peak, d = max_difference(3 * a.count, a.x, b.x, &peak);
    *n_reports = lm.n_pattern_reports;
    print_message("pattern change (%s, %s): max difference %.3e of the peak %.3e m; %ld pattern "
                  "reports, %ld re-inits (reference %ld), %ld vs %ld steps\n",
                  mode == SWITCH_AT_STOP ? "at a stop" : "inside steps",
                  K1 ? "new spring" : "explicit zeros", d / peak, peak, lm.n_pattern_reports,
                  sa.n_reinits, sb.n_reinits, sa.n_steps, sb.n_steps);
    assert_int_equal(ref.n_pattern_reports, 0);
    assert_int_equal(sa.n_reinits, sb.n_reinits);
    recorder_free(&a);
    recorder_free(&b);
    linear_free(&lm);
    linear_free(&ref);
    return d / peak;
}

static void test_pattern_change_at_stop(void **state)
{
    (void)state;
    long reports;
    assert_true(pattern_change_difference(SWITCH_AT_STOP, NULL, &reports) < 1e-9);
    assert_int_equal(reports, 1);
}

static void test_pattern_change_inside_steps(void **state)
{
    (void)state;
    long reports;
    assert_true(pattern_change_difference(SWITCH_IN_TIME, NULL, &reports) < 1e-9);
    assert_true(reports >= 1);
}

static void test_pattern_change_new_spring(void **state)
{
    (void)state;
    double K1[9]; /* a spring of 1e5 N/m between DOFs 0 and 2 from the switch on */
    memcpy(K1, chain_K, sizeof K1);
    K1[0] += 1e5, K1[8] += 1e5, K1[2] -= 1e5, K1[6] -= 1e5;
    long reports;
    assert_true(pattern_change_difference(SWITCH_AT_STOP, K1, &reports) < 1e-9);
    assert_int_equal(reports, 1);
}

/* ---- 5. outputs and failures -------------------------------------------------------------- */

static void test_output_times(void **state)
{
    (void)state;
    linear_model lm;
    chain_init(&lm, NULL, NULL);
    recorder rec;
    recorder_init(&rec, 3, 100);
    ttbi_error err;
    assert_int_equal(run_linear(&lm, chain_x0, chain_v0, 0.0105, 1e-3, 1e-8, &rec, NULL, &err),
                     TTBI_OK);
    assert_int_equal(rec.count, 12);
    for (long k = 0; k <= 10; k++) assert_true(rec.t_s[k] == (double)k * 1e-3);
    assert_true(rec.t_s[11] == 0.0105);
    for (int i = 0; i < 3; i++) { /* t = 0: the initial state itself */
        assert_true(rec.x[i] == chain_x0[i]);
        assert_true(rec.v[i] == chain_v0[i]);
    }
    /* t_end = 0: only the initial output */
    rec.count = 0;
    assert_int_equal(run_linear(&lm, chain_x0, chain_v0, 0.0, 1e-3, 1e-8, &rec, NULL, &err),
                     TTBI_OK);
    assert_int_equal(rec.count, 1);
    recorder_free(&rec);
    linear_free(&lm);
}

static void test_cancel_and_model_failure(void **state)
{
    (void)state;
    linear_model lm;
    chain_init(&lm, NULL, NULL);
    recorder rec;
    recorder_init(&rec, 3, 2100);
    ida_stats stats;
    ttbi_error err;
    rec.cancel_after_s = 0.05;
    assert_int_equal(run_linear(&lm, chain_x0, chain_v0, 1.0, 1e-3, 1e-8, &rec, &stats, &err),
                     TTBI_ERR_CANCELLED);
    assert_int_equal(rec.count, 52);
    assert_non_null(strstr(err.message, "cancelled"));
    assert_true(stats.n_steps > 0);

    rec.count = 0;
    rec.cancel_after_s = INFINITY;
    lm.fail_after_s = 0.3;
    assert_int_equal(run_linear(&lm, chain_x0, chain_v0, 1.0, 1e-3, 1e-8, &rec, &stats, &err),
                     TTBI_ERR_DIVERGED);
    assert_non_null(strstr(err.message, "injected model failure"));
    assert_true(rec.count > 250 && rec.count <= 301);
    recorder_free(&rec);
    linear_free(&lm);
}

static void test_bad_input(void **state)
{
    (void)state;
    linear_model lm;
    chain_init(&lm, NULL, NULL);
    ida_model m = linear_ida_model(&lm);
    ida_options opt = {.rtol = 1e-6, .atol = 1e-12, .max_step_s = 0.0};
    ttbi_error err;
    assert_int_equal(ida_integrate(&m, chain_x0, chain_v0, 1.0, 0.0, &opt, NULL, NULL, NULL, &err),
                     TTBI_ERR_INPUT);
    opt.rtol = -1.0;
    assert_int_equal(ida_integrate(&m, chain_x0, chain_v0, 1.0, 1e-3, &opt, NULL, NULL, NULL, &err),
                     TTBI_ERR_INPUT);
    /* a massless DOF: row and column 2 of M zero, M singular */
    opt.rtol = 1e-6;
    for (idx_t q = lm.P0.Ap[2]; q < lm.P0.Ap[3]; q++) lm.M0x[q] = 0.0;
    for (idx_t j = 0; j < 2; j++)
        for (idx_t q = lm.P0.Ap[j]; q < lm.P0.Ap[j + 1]; q++)
            if (lm.P0.Ai[q] == 2) lm.M0x[q] = 0.0;
    ida_stats stats;
    assert_int_equal(ida_integrate(&m, chain_x0, chain_v0, 1.0, 1e-3, &opt, NULL, NULL, &stats, &err),
                     TTBI_ERR_SOLVER);
    assert_non_null(strstr(err.message, "mass matrix"));
    linear_free(&lm);
}

/* IDA's own failure: a tolerance below the unit roundoff (IDA_TOO_MUCH_ACC), reported with the
 * flag name and the time, and nothing printed (the error handler stores the message). */
static void test_ida_failure_reported(void **state)
{
    (void)state;
    linear_model lm;
    chain_init(&lm, NULL, NULL);
    ida_model m = linear_ida_model(&lm);
    ida_options opt = {.rtol = 1e-30, .atol = 1e-30, .max_step_s = 0.0};
    ttbi_error err;
    assert_int_equal(ida_integrate(&m, chain_x0, chain_v0, 1.0, 1e-3, &opt, NULL, NULL, NULL, &err),
                     TTBI_ERR_SOLVER);
    print_message("reported: %s\n", err.message);
    assert_non_null(strstr(err.message, "IDA_TOO_MUCH_ACC"));
    assert_non_null(strstr(err.message, "t = "));
    linear_free(&lm);
}

/* A model whose every event schedules the next one 1e-14 s later: the integration must stop with
 * an error instead of looping without progress. */
typedef struct {
    double t_next_s;
    const csc_pattern *P; /* K = 1 on the 1 × 1 pattern */
    double Kx[1];
} stall_model;

static void stall_roots(void *ctx, double t_s, const double *x, double *g)
{
    (void)x;
    g[0] = t_s - ((stall_model *)ctx)->t_next_s;
}

static long stall_update(void *ctx, double t_s, const double *x)
{
    (void)x;
    stall_model *sm = ctx;
    if (t_s < sm->t_next_s - 1e-9) return 0; /* an output stop, not the event */
    sm->t_next_s = t_s + 1e-14;
    return 1;
}

static ttbi_status stall_stiffness(void *ctx, double t_s, const csc_pattern **P,
                                   const double **Kx, double *F, int *pattern_changed,
                                   ttbi_error *err)
{
    (void)t_s, (void)err;
    stall_model *sm = ctx;
    *P = sm->P;
    *Kx = sm->Kx;
    F[0] = 0.0;
    *pattern_changed = 0;
    return TTBI_OK;
}

static void test_events_without_progress(void **state)
{
    (void)state;
    idx_t Ap[2] = {0, 1}, Ai[1] = {0};
    csc_pattern P0 = {.n = 1, .Ap = Ap, .Ai = Ai, .nnz = 1};
    stall_model sm = {.t_next_s = 0.1, .P = &P0, .Kx = {1.0}};
    const double M0x[1] = {1.0}, C0x[1] = {0.0}, x0 = 1.0, v0 = 0.0;
    ida_model m = {.n = 1, .P0 = &P0, .M0x = M0x, .C0x = C0x, .ctx = &sm,
                   .stiffness_at = stall_stiffness, .n_roots = 1, .roots = stall_roots,
                   .update_discrete = stall_update};
    ida_options opt = {.rtol = 1e-8, .atol = 1e-12, .max_step_s = 0.0};
    ida_stats stats;
    ttbi_error err;
    assert_int_equal(ida_integrate(&m, &x0, &v0, 1.0, 1e-2, &opt, NULL, NULL, &stats, &err),
                     TTBI_ERR_SOLVER);
    print_message("reported: %s (%ld roots)\n", err.message, stats.n_roots_found);
    assert_non_null(strstr(err.message, "without progress"));
    assert_true(stats.n_roots_found >= 100 && stats.n_roots_found < 200);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sdof_step_load),
        cmocka_unit_test(test_bounce_roots),
        cmocka_unit_test(test_chain_against_rk4),
        cmocka_unit_test(test_pattern_change_at_stop),
        cmocka_unit_test(test_pattern_change_inside_steps),
        cmocka_unit_test(test_pattern_change_new_spring),
        cmocka_unit_test(test_output_times),
        cmocka_unit_test(test_cancel_and_model_failure),
        cmocka_unit_test(test_bad_input),
        cmocka_unit_test(test_ida_failure_reported),
        cmocka_unit_test(test_events_without_progress),
    };
    return cmocka_run_group_tests_name("ida", tests, NULL, NULL);
}
