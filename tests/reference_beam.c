/*
 * reference_beam.c — closed-form moving force (Frýba 1972/1999, §1) and RK4 moving sprung mass
 * (Yang & Yau, J. Struct. Eng. 1997) on a simply supported Euler–Bernoulli beam.  Equations, sign
 * conventions (downward positive) and units (SI) are in reference_beam.h.  Independent of the
 * ttbi FE model: only <math.h> and <stdlib.h>.
 */
#include "reference_beam.h"

#include <math.h>
#include <stdlib.h>

static const double ref_pi = 3.14159265358979323846;

/* sin(x)/x, with its Taylor series near 0 (error < x⁴/120 ≤ 1e-18 for |x| < 1e-4). */
static double ref_sinc(double x)
{
    if (fabs(x) < 1e-4)
        return 1.0 - x * x / 6.0;
    return sin(x) / x;
}

double ref_ss_beam_frequency_rad_s(int j, double L_m, double EI_N_m2, double m_kg_m)
{
    if (j < 1 || !(L_m > 0.0) || !(EI_N_m2 > 0.0) || !(m_kg_m > 0.0))
        return NAN;
    double kj = (double)j * ref_pi / L_m; /* wavenumber jπ/L [1/m] */
    return kj * kj * sqrt(EI_N_m2 / m_kg_m); /* ω_j = (jπ/L)² √(EI/m) */
}

double ref_ss_beam_static_point_load_m(double x_m, double a_m, double L_m, double EI_N_m2,
                                       double P_N)
{
    if (!(L_m > 0.0) || !(EI_N_m2 > 0.0) || !(x_m >= 0.0 && x_m <= L_m) ||
        !(a_m >= 0.0 && a_m <= L_m))
        return NAN;
    if (x_m > a_m) { /* mirror x → L − x, a → L − a */
        x_m = L_m - x_m;
        a_m = L_m - a_m;
    }
    double b = L_m - a_m;
    /* w = P b x (L² − b² − x²) / (6 EI L), x ≤ a */
    return P_N * b * x_m * (L_m * L_m - b * b - x_m * x_m) / (6.0 * EI_N_m2 * L_m);
}

/* Modal coordinate q_j(t) and velocity q_j'(t) of the moving constant force while it is on the
 * beam (0 ≤ t ≤ L/v), F = 2P/(mL); see the header for the resonance-safe form. */
static void ref_moving_force_mode_on(double t, double F, double omega, double Omega, double *q,
                                     double *qd)
{
    double S = 0.5 * (omega + Omega);     /* (ω+Ω)/2 */
    double d = 0.5 * (omega - Omega);     /* (ω−Ω)/2 */
    double sc = t * ref_sinc(d * t);      /* 2 sin(δt)/(ω−Ω) = t sinc(δt) */
    /* q = F/(ω+Ω) [sin(ωt)/ω − t cos(St) sinc(δt)] */
    *q = F / (omega + Omega) * (sin(omega * t) / omega - cos(S * t) * sc);
    /* q' = F Ω/(ω+Ω) t sin(St) sinc(δt) */
    *qd = F * Omega / (omega + Omega) * sin(S * t) * sc;
}

/* Σ_j c_j q_j(t) sin(jπx/L) of the moving force's modes, c_j = 1 (the deflection) or, with
 * moment set, EI (jπ/L)² (the sagging moment −EI w'' of each mode). */
static double moving_force_series(double x_m, double t_s, double L_m, double EI_N_m2,
                                  double m_kg_m, double P_N, double v_m_s, int n_modes,
                                  int moment);

double ref_moving_force_deflection_m(double x_m, double t_s, double L_m, double EI_N_m2,
                                     double m_kg_m, double P_N, double v_m_s, int n_modes)
{
    return moving_force_series(x_m, t_s, L_m, EI_N_m2, m_kg_m, P_N, v_m_s, n_modes, 0);
}

double ref_moving_force_moment_N_m(double x_m, double t_s, double L_m, double EI_N_m2,
                                   double m_kg_m, double P_N, double v_m_s, int n_modes)
{
    return moving_force_series(x_m, t_s, L_m, EI_N_m2, m_kg_m, P_N, v_m_s, n_modes, 1);
}

static double moving_force_series(double x_m, double t_s, double L_m, double EI_N_m2,
                                  double m_kg_m, double P_N, double v_m_s, int n_modes,
                                  int moment)
{
    if (n_modes < 1 || !(L_m > 0.0) || !(EI_N_m2 > 0.0) || !(m_kg_m > 0.0) || !(v_m_s > 0.0) ||
        !(x_m >= 0.0 && x_m <= L_m) || isnan(t_s) || isnan(P_N))
        return NAN;
    if (t_s <= 0.0)
        return 0.0;
    double tau = L_m / v_m_s;             /* exit time L/v [s] */
    double F = 2.0 * P_N / (m_kg_m * L_m); /* 2P/(mL) [N/kg = m/s²] */
    double w = 0.0;
    for (int j = n_modes; j >= 1; j--) { /* small terms first */
        double omega = ref_ss_beam_frequency_rad_s(j, L_m, EI_N_m2, m_kg_m);
        double Omega = (double)j * ref_pi * v_m_s / L_m; /* Ω_j = jπv/L */
        double q, qd;
        if (t_s <= tau) {
            ref_moving_force_mode_on(t_s, F, omega, Omega, &q, &qd);
        } else {
            double q0, qd0;
            ref_moving_force_mode_on(tau, F, omega, Omega, &q0, &qd0);
            double s = t_s - tau;
            /* free vibration: q = q(τ) cos ω(t−τ) + q'(τ)/ω sin ω(t−τ) */
            q = q0 * cos(omega * s) + qd0 / omega * sin(omega * s);
        }
        double k = (double)j * ref_pi / L_m;
        if (moment) q *= EI_N_m2 * k * k;
        w += q * sin((double)j * ref_pi * x_m / L_m); /* w = Σ q_j sin(jπx/L) */
    }
    return w;
}

double ref_moving_force_peak_deflection_m(double x_m, double t_end_s, double scan_dt_s,
                                          double L_m, double EI_N_m2, double m_kg_m, double P_N,
                                          double v_m_s, int n_modes, double *t_peak_s)
{
    if (!(t_end_s > 0.0) || !(scan_dt_s > 0.0) || t_end_s / scan_dt_s > 1e9)
        return NAN;
    double w0 = ref_moving_force_deflection_m(x_m, 0.0, L_m, EI_N_m2, m_kg_m, P_N, v_m_s, n_modes);
    if (isnan(w0))
        return NAN;
    long n = (long)ceil(t_end_s / scan_dt_s);
    double h = t_end_s / (double)n;
    long ibest = 0;
    double best = fabs(w0);
    for (long i = 1; i <= n; i++) {
        double a = fabs(ref_moving_force_deflection_m(x_m, (double)i * h, L_m, EI_N_m2, m_kg_m, P_N,
                                                      v_m_s, n_modes));
        if (a > best) {
            best = a;
            ibest = i;
        }
    }
    /* golden-section search for the maximum of |w| on [t_best − h, t_best + h] ∩ [0, t_end] */
    double lo = fmax(0.0, (double)(ibest - 1) * h), hi = fmin(t_end_s, (double)(ibest + 1) * h);
    const double gr = 0.5 * (sqrt(5.0) - 1.0);
    double c = hi - gr * (hi - lo), d = lo + gr * (hi - lo);
    double fc = fabs(ref_moving_force_deflection_m(x_m, c, L_m, EI_N_m2, m_kg_m, P_N, v_m_s, n_modes));
    double fd = fabs(ref_moving_force_deflection_m(x_m, d, L_m, EI_N_m2, m_kg_m, P_N, v_m_s, n_modes));
    while (hi - lo > 1e-12 * t_end_s) {
        if (fc > fd) {
            hi = d;
            d = c;
            fd = fc;
            c = hi - gr * (hi - lo);
            fc = fabs(ref_moving_force_deflection_m(x_m, c, L_m, EI_N_m2, m_kg_m, P_N, v_m_s,
                                                    n_modes));
        } else {
            lo = c;
            c = d;
            fc = fd;
            d = lo + gr * (hi - lo);
            fd = fabs(ref_moving_force_deflection_m(x_m, d, L_m, EI_N_m2, m_kg_m, P_N, v_m_s,
                                                    n_modes));
        }
    }
    double tbest = (double)ibest * h;
    double tm = 0.5 * (lo + hi);
    double fm = fabs(ref_moving_force_deflection_m(x_m, tm, L_m, EI_N_m2, m_kg_m, P_N, v_m_s, n_modes));
    if (fm > best) {
        best = fm;
        tbest = tm;
    }
    if (t_peak_s)
        *t_peak_s = tbest;
    return best;
}

void ref_sprung_mass_params_yang_yau_1997(ref_sprung_mass_params *p)
{
    if (!p)
        return;
    p->L_m = 25.0;
    p->EI_N_m2 = 2.87e9 * 2.9;
    p->m_kg_m = 2303.0;
    p->M_kg = 5750.0;
    p->k_N_m = 1595e3;
    p->v_m_s = 100.0 / 3.6;
    p->g_m_s2 = 9.81;
}

static int ref_sprung_mass_params_valid(const ref_sprung_mass_params *p)
{
    return p && p->L_m > 0.0 && p->EI_N_m2 > 0.0 && p->m_kg_m > 0.0 && p->M_kg > 0.0 &&
           p->k_N_m > 0.0 && p->v_m_s > 0.0 && isfinite(p->g_m_s2) && isfinite(p->L_m) &&
           isfinite(p->v_m_s);
}

/* Output grid: n_full = number of whole intervals out_dt in T, extra = 1 if T itself is added. */
static int ref_sprung_mass_grid(double T, double out_dt_s, size_t *n_full, int *extra)
{
    if (!(out_dt_s > 0.0) || !(T / out_dt_s <= 1e9))
        return 0;
    double r = T / out_dt_s;
    double nf = floor(r + 1e-9);
    *n_full = (size_t)nf;
    *extra = (T - nf * out_dt_s > 1e-9 * out_dt_s) ? 1 : 0;
    return 1;
}

size_t ref_sprung_mass_sample_count(const ref_sprung_mass_params *p, double out_dt_s)
{
    if (!ref_sprung_mass_params_valid(p))
        return 0;
    size_t n_full;
    int extra;
    if (!ref_sprung_mass_grid(p->L_m / p->v_m_s, out_dt_s, &n_full, &extra))
        return 0;
    return n_full + 1 + (size_t)extra;
}

/* Workspace and constants of one sprung-mass run.  State y (size 2n+2):
 * y[0..n-1] = q_j, y[n..2n-1] = q_j', y[2n] = z, y[2n+1] = z'. */
typedef struct {
    const ref_sprung_mass_params *p;
    int n;
    double *omega2;   /* ω_j², size n */
    double *phi_mid;  /* sin(jπ/2), size n */
    double *phi;      /* sin(jπvt/L) at the current stage, size n */
} ref_sm_ctx;

/* Beam deflection under the wheel w_c = Σ φ_j(vt) q_j, with c->phi filled for time t. */
static double ref_sm_contact(ref_sm_ctx *c, double t, const double *y)
{
    const ref_sprung_mass_params *p = c->p;
    double xc = p->v_m_s * t;
    int on = xc >= 0.0 && xc <= p->L_m;
    double wc = 0.0;
    for (int j = 0; j < c->n; j++) {
        c->phi[j] = on ? sin((double)(j + 1) * ref_pi * xc / p->L_m) : 0.0;
        wc += c->phi[j] * y[j];
    }
    return wc;
}

/* dy/dt of the coupled system at time t. */
static void ref_sm_rhs(ref_sm_ctx *c, double t, const double *y, double *dy)
{
    const ref_sprung_mass_params *p = c->p;
    int n = c->n;
    double wc = ref_sm_contact(c, t, y);
    double s = y[2 * n] - wc;                 /* z − w_c: extra spring compression [m] */
    double Fc = p->M_kg * p->g_m_s2 + p->k_N_m * s; /* F_c = M g + k (z − w_c) */
    double gen = 2.0 / (p->m_kg_m * p->L_m);  /* 2/(mL) */
    for (int j = 0; j < n; j++) {
        dy[j] = y[n + j];                                          /* q_j' */
        dy[n + j] = -c->omega2[j] * y[j] + gen * c->phi[j] * Fc;   /* q_j'' = −ω² q + 2/(mL) φ F_c */
    }
    dy[2 * n] = y[2 * n + 1];                  /* z' */
    dy[2 * n + 1] = -p->k_N_m / p->M_kg * s;   /* z'' = −(k/M)(z − w_c) */
}

/* Fill a sample from the state at time t. */
static void ref_sm_sample(ref_sm_ctx *c, double t, const double *y, ref_sprung_mass_sample *out)
{
    const ref_sprung_mass_params *p = c->p;
    int n = c->n;
    double wc = ref_sm_contact(c, t, y);
    double wmid = 0.0;
    for (int j = 0; j < n; j++)
        wmid += c->phi_mid[j] * y[j];          /* w(L/2) = Σ q_j sin(jπ/2) */
    double s = y[2 * n] - wc;
    out->t_s = t;
    out->w_mid_m = wmid;
    out->z_m = y[2 * n];
    out->z_acc_m_s2 = -p->k_N_m / p->M_kg * s;
    out->w_contact_m = wc;
    out->contact_force_N = p->M_kg * p->g_m_s2 + p->k_N_m * s;
}

static void ref_sm_track(const ref_sprung_mass_sample *s, ref_sprung_mass_peaks *pk)
{
    if (fabs(s->w_mid_m) > pk->w_mid_peak_m) {
        pk->w_mid_peak_m = fabs(s->w_mid_m);
        pk->w_mid_peak_t_s = s->t_s;
    }
    if (fabs(s->z_acc_m_s2) > pk->z_acc_peak_m_s2) {
        pk->z_acc_peak_m_s2 = fabs(s->z_acc_m_s2);
        pk->z_acc_peak_t_s = s->t_s;
    }
}

int ref_sprung_mass_run(const ref_sprung_mass_params *p, int n_modes, double dt_s, double out_dt_s,
                        ref_sprung_mass_sample *samples, size_t capacity, size_t *n_samples,
                        ref_sprung_mass_peaks *peaks)
{
    if (!ref_sprung_mass_params_valid(p) || n_modes < 1 || n_modes > 100000 || !(dt_s > 0.0))
        return REF_EINVAL;
    double T = p->L_m / p->v_m_s; /* crossing time L/v [s] */
    if (!(T / dt_s <= 1e10))
        return REF_EINVAL;
    size_t n_full;
    int extra;
    if (!ref_sprung_mass_grid(T, out_dt_s, &n_full, &extra))
        return REF_EINVAL;
    size_t count = n_full + 1 + (size_t)extra;
    if (n_samples)
        *n_samples = count;

    int n = n_modes;
    size_t N = 2 * (size_t)n + 2; /* state size */
    double *work = calloc(3 * (size_t)n + 6 * N, sizeof *work);
    if (!work)
        return REF_ENOMEM;
    ref_sm_ctx c = {p, n, work, work + n, work + 2 * n};
    double *y = work + 3 * n, *yt = y + N, *k1 = yt + N, *k2 = k1 + N, *k3 = k2 + N, *k4 = k3 + N;
    for (int j = 0; j < n; j++) {
        double om = ref_ss_beam_frequency_rad_s(j + 1, p->L_m, p->EI_N_m2, p->m_kg_m);
        c.omega2[j] = om * om;
        c.phi_mid[j] = ((j + 1) % 2 == 0) ? 0.0 : (((j + 1) % 4 == 1) ? 1.0 : -1.0); /* sin(jπ/2) */
    }
    /* y = 0: beam at rest undeflected, mass at static equilibrium with z' = 0 */

    ref_sprung_mass_peaks pk = {0.0, 0.0, 0.0, 0.0};
    ref_sprung_mass_sample s;
    ref_sm_sample(&c, 0.0, y, &s);
    ref_sm_track(&s, &pk);
    if (samples && capacity > 0)
        samples[0] = s;

    double ta = 0.0;
    for (size_t i = 1; i < count; i++) {
        double tb = (i <= n_full) ? (double)i * out_dt_s : T;
        if (tb > T || i == count - 1)
            tb = T; /* the last sample is exactly L/v */
        double len = tb - ta;
        long m = (long)ceil(len / dt_s - 1e-9);
        if (m < 1)
            m = 1;
        double h = len / (double)m;
        for (long st = 0; st < m; st++) {
            double t = ta + (double)st * h;
            /* classical RK4 (A&S 25.5.10): y += h/6 (k1 + 2k2 + 2k3 + k4) */
            ref_sm_rhs(&c, t, y, k1);
            for (size_t e = 0; e < N; e++) yt[e] = y[e] + 0.5 * h * k1[e];
            ref_sm_rhs(&c, t + 0.5 * h, yt, k2);
            for (size_t e = 0; e < N; e++) yt[e] = y[e] + 0.5 * h * k2[e];
            ref_sm_rhs(&c, t + 0.5 * h, yt, k3);
            for (size_t e = 0; e < N; e++) yt[e] = y[e] + h * k3[e];
            ref_sm_rhs(&c, t + h, yt, k4);
            for (size_t e = 0; e < N; e++)
                y[e] += h / 6.0 * (k1[e] + 2.0 * k2[e] + 2.0 * k3[e] + k4[e]);
            double tn = (st == m - 1) ? tb : ta + (double)(st + 1) * h;
            ref_sm_sample(&c, tn, y, &s);
            ref_sm_track(&s, &pk);
        }
        if (samples && i < capacity)
            samples[i] = s;
        ta = tb;
    }
    free(work);
    if (peaks)
        *peaks = pk;
    return (samples && capacity < count) ? REF_TRUNCATED : REF_OK;
}

int ref_sprung_mass_peaks_compute(const ref_sprung_mass_params *p, int n_modes, double dt_s,
                                  ref_sprung_mass_peaks *peaks)
{
    if (!ref_sprung_mass_params_valid(p))
        return REF_EINVAL;
    return ref_sprung_mass_run(p, n_modes, dt_s, p->L_m / p->v_m_s, NULL, 0, NULL, peaks);
}
