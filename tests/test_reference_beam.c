/*
 * test_reference_beam.c — checks of the beam reference solutions in reference_beam.c themselves,
 * before they are used to check the FE model:
 *   - ω_1 of the Yang & Yau beam against a value computed independently (30 digits, mpmath);
 *   - the static point-load formula (PL³/48EI, Maxwell reciprocity, zero at the supports);
 *   - the moving-force series: static limit v → 0 (PL³/48EI at mid-span, and the static deflection
 *     line off mid-span), and agreement with an independent RK4 integration of the modal ODEs
 *     (during the crossing and in free vibration after it), also at resonance ω_1 = Ω_1;
 *   - the sprung mass: convergence in dt (observed order ≈ 4 and peak change) and in n_modes, the
 *     published peak range, the limit k → ∞ with M small (→ moving force M g), the sample API.
 * The numbers the README quotes are printed, and checked, by test_report_numbers.
 */
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>
#include <setjmp.h>
#include <cmocka.h>

#include "assert_close.h"
#include "reference_beam.h"

static const double pi_ = 3.14159265358979323846;

/* Moving-force test case of the brief: the Yang & Yau beam, P = 5750·9.81 N, v = 27.78 m/s. */
#define MF_L 25.0
#define MF_EI (2.87e9 * 2.9)
#define MF_M 2303.0
#define MF_P (5750.0 * 9.81)
#define MF_V 27.78

/* ---------------------------------------------------------------------------------------------- */
/* Independent RK4 of the uncoupled moving-force modal ODEs
 *   q_j'' + ω_j² q_j = (2P/(mL)) sin(jπvt/L) for t ≤ L/v, 0 after,  q_j(0) = q_j'(0) = 0,
 * with the step h = (L/v)/n_per_crossing so that a step ends exactly at L/v.  Writes w(x, t_i) at
 * t_i = i·h·every for i = 0..n_out−1.  ω_j is computed here, not with the function under test. */
static void rk4_moving_force(double x, double L, double EI, double m, double P, double v, int n_modes,
                             long n_per_crossing, long every, size_t n_out, double *w_out)
{
    double tau = L / v, h = tau / (double)n_per_crossing, F = 2.0 * P / (m * L);
    for (size_t i = 0; i < n_out; i++)
        w_out[i] = 0.0;
    for (int j = 1; j <= n_modes; j++) {
        double kj = (double)j * pi_ / L;
        double om2 = kj * kj * kj * kj * EI / m; /* ω² = (jπ/L)⁴ EI/m */
        double Om = (double)j * pi_ * v / L;
        double shape = sin(kj * x);
        double q = 0.0, p = 0.0;
        for (long s = 0; (size_t)(s / every) < n_out; s++) {
            if (s % every == 0)
                w_out[s / every] += q * shape;
            double t = (double)s * h;
            int on = s < n_per_crossing; /* the whole step lies in [0, τ] */
            /* f(t) = F sin(Ωt) on the beam; q'' = −ω² q + f */
            double f0 = on ? F * sin(Om * t) : 0.0;
            double fm = on ? F * sin(Om * (t + 0.5 * h)) : 0.0;
            double f1 = on ? F * sin(Om * (t + h)) : 0.0;
            double k1q = p, k1p = -om2 * q + f0;
            double k2q = p + 0.5 * h * k1p, k2p = -om2 * (q + 0.5 * h * k1q) + fm;
            double k3q = p + 0.5 * h * k2p, k3p = -om2 * (q + 0.5 * h * k2q) + fm;
            double k4q = p + h * k3p, k4p = -om2 * (q + h * k3q) + f1;
            q += h / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
            p += h / 6.0 * (k1p + 2.0 * k2p + 2.0 * k3p + k4p);
        }
    }
}

/* ---------------------------------------------------------------------------------------------- */

static void test_frequency(void **state)
{
    (void)state;
    /* (π/25)² √(2.87e9·2.9/2303), mpmath at 30 digits */
    assert_close(ref_ss_beam_frequency_rad_s(1, MF_L, MF_EI, MF_M), 30.0201395243360212890083818081,
                 1e-14, 0.0);
    for (int j = 1; j <= 30; j++) /* ω_j = j² ω_1 */
        assert_close(ref_ss_beam_frequency_rad_s(j, MF_L, MF_EI, MF_M),
                     (double)(j * j) * 30.0201395243360212890083818081, 1e-13, 0.0);
    assert_true(isnan(ref_ss_beam_frequency_rad_s(0, MF_L, MF_EI, MF_M)));
    assert_true(isnan(ref_ss_beam_frequency_rad_s(1, 0.0, MF_EI, MF_M)));
    assert_true(isnan(ref_ss_beam_frequency_rad_s(1, MF_L, -1.0, MF_M)));
    assert_true(isnan(ref_ss_beam_frequency_rad_s(1, MF_L, MF_EI, 0.0)));
}

static void test_static_point_load(void **state)
{
    (void)state;
    double wmid = MF_P * MF_L * MF_L * MF_L / (48.0 * MF_EI);
    assert_close(wmid, 0.00220615359921302414994593295687, 1e-14, 0.0); /* mpmath */
    assert_close(ref_ss_beam_static_point_load_m(MF_L / 2, MF_L / 2, MF_L, MF_EI, MF_P), wmid, 1e-14,
                 0.0);
    assert_close(ref_ss_beam_static_point_load_m(0.0, 7.0, MF_L, MF_EI, MF_P), 0.0, 0.0, 1e-20);
    assert_close(ref_ss_beam_static_point_load_m(MF_L, 7.0, MF_L, MF_EI, MF_P), 0.0, 0.0, 1e-20);
    /* Maxwell–Betti reciprocity w(x; a) = w(a; x), on both sides of the load */
    for (double x = 1.0; x < MF_L; x += 3.7)
        for (double a = 0.5; a < MF_L; a += 4.1)
            assert_close(ref_ss_beam_static_point_load_m(x, a, MF_L, MF_EI, MF_P),
                         ref_ss_beam_static_point_load_m(a, x, MF_L, MF_EI, MF_P), 1e-13, 0.0);
    /* deflection under the load P a² b² / (3 EI L) */
    double a = 8.0, b = MF_L - a;
    assert_close(ref_ss_beam_static_point_load_m(a, a, MF_L, MF_EI, MF_P),
                 MF_P * a * a * b * b / (3.0 * MF_EI * MF_L), 1e-13, 0.0);
    assert_true(isnan(ref_ss_beam_static_point_load_m(-1.0, a, MF_L, MF_EI, MF_P)));
    assert_true(isnan(ref_ss_beam_static_point_load_m(1.0, MF_L + 1.0, MF_L, MF_EI, MF_P)));
}

/* v → 0: the force at mid-span gives PL³/(48EI) at mid-span as n_modes grows.  The truncation error
 * of the series is Σ_{j>n, odd} 96/(π⁴ j⁴) ≈ 1.6e-4 for n = 10 and ≈ 3e-7 for n = 80; the dynamic
 * part is O(Ω_1/ω_1) = O(πv/(Lω_1)) ≈ 4e-6 at v = 1e-3 m/s and 4e-7 at v = 1e-4 m/s. */
static void test_moving_force_static_limit(void **state)
{
    (void)state;
    double wst = MF_P * MF_L * MF_L * MF_L / (48.0 * MF_EI);
    double v = 1e-3;
    assert_close(ref_moving_force_deflection_m(MF_L / 2, MF_L / 2 / v, MF_L, MF_EI, MF_M, MF_P, v, 10),
                 wst, 1e-3, 0.0);
    double err_prev = INFINITY;
    for (int n = 5; n <= 80; n *= 2) { /* the truncation error falls as n grows */
        double w = ref_moving_force_deflection_m(MF_L / 2, MF_L / 2 / 1e-4, MF_L, MF_EI, MF_M, MF_P,
                                                 1e-4, n);
        double err = fabs(w - wst);
        assert_true(err < err_prev);
        err_prev = err;
    }
    v = 1e-4;
    assert_close(ref_moving_force_deflection_m(MF_L / 2, MF_L / 2 / v, MF_L, MF_EI, MF_M, MF_P, v, 80),
                 wst, 1e-6, 0.0);
    /* the whole static deflection line for off-centre load positions a = vt */
    for (double a = 2.5; a < MF_L; a += 5.0)
        for (double x = 0.0; x <= MF_L; x += 2.5) {
            double w = ref_moving_force_deflection_m(x, a / v, MF_L, MF_EI, MF_M, MF_P, v, 200);
            assert_close(w, ref_ss_beam_static_point_load_m(x, a, MF_L, MF_EI, MF_P), 0.0, 2e-6 * wst);
        }
}

/* Closed form vs RK4 (h = τ/90000 ≈ 1e-5 s) of the modal ODEs, 10 modes, mid-span and x = L/3,
 * over 0 ≤ t ≤ 2τ (crossing and free vibration), sampled every 100 steps: within 1e-6·peak. */
static void check_vs_rk4(double v, int n_modes, double tol_rel_peak)
{
    double tau = MF_L / v;
    const long n_per = 90000, every = 100;
    size_t n_out = (size_t)(2 * n_per / every) + 1;
    double *w = malloc(n_out * sizeof *w);
    assert_non_null(w);
    const double xs[2] = {MF_L / 2, MF_L / 3};
    for (int ix = 0; ix < 2; ix++) {
        rk4_moving_force(xs[ix], MF_L, MF_EI, MF_M, MF_P, v, n_modes, n_per, every, n_out, w);
        double peak = 0.0;
        for (size_t i = 0; i < n_out; i++)
            peak = fmax(peak, fabs(w[i]));
        assert_true(peak > 0.0);
        for (size_t i = 0; i < n_out; i++) {
            double t = (double)i * (double)every * tau / (double)n_per;
            double wc = ref_moving_force_deflection_m(xs[ix], t, MF_L, MF_EI, MF_M, MF_P, v, n_modes);
            assert_close(wc, w[i], 0.0, tol_rel_peak * peak);
        }
    }
    free(w);
}

static void test_moving_force_vs_rk4(void **state)
{
    (void)state;
    check_vs_rk4(MF_V, 10, 1e-6);
}

/* Resonance of mode 1: Ω_1 = ω_1, v = ω_1 L/π ≈ 239 m/s.  The closed form has no 0/0 there and
 * matches RK4; it is continuous in v across resonance. */
static void test_moving_force_resonance(void **state)
{
    (void)state;
    double vres = ref_ss_beam_frequency_rad_s(1, MF_L, MF_EI, MF_M) * MF_L / pi_;
    check_vs_rk4(vres, 3, 1e-6);
    double t = 0.8 * MF_L / vres;
    double w0 = ref_moving_force_deflection_m(MF_L / 2, t, MF_L, MF_EI, MF_M, MF_P, vres, 3);
    /* explicit resonant solution of mode 1: q = F/(2ω²)[sin ωt − ωt cos ωt] */
    double om = ref_ss_beam_frequency_rad_s(1, MF_L, MF_EI, MF_M), F = 2.0 * MF_P / (MF_M * MF_L);
    double q1 = F / (2.0 * om * om) * (sin(om * t) - om * t * cos(om * t));
    assert_close(ref_moving_force_deflection_m(MF_L / 2, t, MF_L, MF_EI, MF_M, MF_P, vres, 1), q1,
                 1e-12, 0.0);
    for (double e = 1e-3; e > 1e-12; e *= 1e-3) {
        double wp = ref_moving_force_deflection_m(MF_L / 2, t, MF_L, MF_EI, MF_M, MF_P, vres * (1 + e), 3);
        double wm = ref_moving_force_deflection_m(MF_L / 2, t, MF_L, MF_EI, MF_M, MF_P, vres * (1 - e), 3);
        assert_close(wp, w0, 10.0 * e, 1e-15);
        assert_close(wm, w0, 10.0 * e, 1e-15);
    }
}

static void test_moving_force_edges(void **state)
{
    (void)state;
    assert_close(ref_moving_force_deflection_m(MF_L / 2, 0.0, MF_L, MF_EI, MF_M, MF_P, MF_V, 10), 0.0,
                 0.0, 0.0);
    assert_close(ref_moving_force_deflection_m(MF_L / 2, -1.0, MF_L, MF_EI, MF_M, MF_P, MF_V, 10), 0.0,
                 0.0, 0.0);
    /* supports never move */
    for (double t = 0.05; t < 2.0; t += 0.1) {
        assert_close(ref_moving_force_deflection_m(0.0, t, MF_L, MF_EI, MF_M, MF_P, MF_V, 10), 0.0, 0.0,
                     1e-18);
        assert_close(ref_moving_force_deflection_m(MF_L, t, MF_L, MF_EI, MF_M, MF_P, MF_V, 10), 0.0, 0.0,
                     1e-15);
    }
    /* linear in P */
    double t = 0.4;
    assert_close(ref_moving_force_deflection_m(7.0, t, MF_L, MF_EI, MF_M, 3.0 * MF_P, MF_V, 10),
                 3.0 * ref_moving_force_deflection_m(7.0, t, MF_L, MF_EI, MF_M, MF_P, MF_V, 10), 1e-14,
                 0.0);
    assert_true(isnan(ref_moving_force_deflection_m(-0.1, t, MF_L, MF_EI, MF_M, MF_P, MF_V, 10)));
    assert_true(isnan(ref_moving_force_deflection_m(1.0, t, MF_L, MF_EI, MF_M, MF_P, MF_V, 0)));
    assert_true(isnan(ref_moving_force_deflection_m(1.0, t, MF_L, MF_EI, MF_M, MF_P, 0.0, 10)));
    assert_true(isnan(ref_moving_force_deflection_m(1.0, NAN, MF_L, MF_EI, MF_M, MF_P, MF_V, 10)));
}

/* The peak search finds a maximum no sample of a fine scan exceeds, and the mid-span peak is
 * above the static value (dynamic amplification) but below twice it. */
static void test_moving_force_peak(void **state)
{
    (void)state;
    double tau = MF_L / MF_V, tp;
    double pk = ref_moving_force_peak_deflection_m(MF_L / 2, tau, 1e-3, MF_L, MF_EI, MF_M, MF_P, MF_V, 40,
                                                   &tp);
    for (double t = 0.0; t <= tau; t += 1e-5)
        assert_true(fabs(ref_moving_force_deflection_m(MF_L / 2, t, MF_L, MF_EI, MF_M, MF_P, MF_V, 40)) <=
                    pk * (1.0 + 1e-12));
    assert_close(fabs(ref_moving_force_deflection_m(MF_L / 2, tp, MF_L, MF_EI, MF_M, MF_P, MF_V, 40)), pk,
                 1e-15, 0.0);
    double wst = MF_P * MF_L * MF_L * MF_L / (48.0 * MF_EI);
    assert_true(pk > wst && pk < 2.0 * wst);
    assert_true(isnan(ref_moving_force_peak_deflection_m(MF_L / 2, -1.0, 1e-3, MF_L, MF_EI, MF_M, MF_P,
                                                         MF_V, 40, NULL)));
}

/* ---------------------------------------------------------------------------------------------- */
/* Sprung mass */

static void test_sprung_mass_published_peak(void **state)
{
    (void)state;
    ref_sprung_mass_params p;
    ref_sprung_mass_params_yang_yau_1997(&p);
    ref_sprung_mass_peaks pk;
    assert_int_equal(ref_sprung_mass_peaks_compute(&p, 20, 1e-5, &pk), REF_OK);
    /* Yang & Yau (1997): ≈ 2.4 mm */
    assert_true(pk.w_mid_peak_m >= 2.3e-3 && pk.w_mid_peak_m <= 2.5e-3);
    assert_true(pk.w_mid_peak_t_s > 0.0 && pk.w_mid_peak_t_s < p.L_m / p.v_m_s);
    assert_true(pk.z_acc_peak_m_s2 > 0.0 && isfinite(pk.z_acc_peak_m_s2));
}

/* Peaks with dt = 1e-5 s and dt = 5e-6 s agree to 1e-8 relative (20 modes). */
static void test_sprung_mass_dt_convergence(void **state)
{
    (void)state;
    ref_sprung_mass_params p;
    ref_sprung_mass_params_yang_yau_1997(&p);
    ref_sprung_mass_peaks a, b;
    assert_int_equal(ref_sprung_mass_peaks_compute(&p, 20, 1e-5, &a), REF_OK);
    assert_int_equal(ref_sprung_mass_peaks_compute(&p, 20, 5e-6, &b), REF_OK);
    assert_close(a.w_mid_peak_m, b.w_mid_peak_m, 1e-8, 0.0);
    assert_close(a.z_acc_peak_m_s2, b.z_acc_peak_m_s2, 1e-8, 0.0);
}

/* Observed order of RK4 at a fixed output time (mid-span deflection and mass acceleration at the
 * sample t = 0.45 s, 3 modes): halving dt from 1e-3 to 5e-4 to 2.5e-4 s against dt = 1e-5 s,
 * the fitted order is ≥ 3.5 (expected 4). */
static void test_sprung_mass_order(void **state)
{
    (void)state;
    ref_sprung_mass_params p;
    ref_sprung_mass_params_yang_yau_1997(&p);
    const double out_dt = 0.05; /* a multiple of every dt below */
    size_t n = ref_sprung_mass_sample_count(&p, out_dt);
    assert_true(n == 19); /* 0, 0.05, …, 0.85 and L/v = 0.9 s */
    ref_sprung_mass_sample ref[19], s[19];
    assert_int_equal(ref_sprung_mass_run(&p, 3, 1e-5, out_dt, ref, 19, NULL, NULL), REF_OK);
    const size_t i = 9; /* t = 0.45 s */
    assert_close(ref[i].t_s, 0.45, 1e-15, 0.0);
    double dts[3] = {1e-3, 5e-4, 2.5e-4}, ew[3], ea[3];
    for (int k = 0; k < 3; k++) {
        assert_int_equal(ref_sprung_mass_run(&p, 3, dts[k], out_dt, s, 19, NULL, NULL), REF_OK);
        ew[k] = fabs(s[i].w_mid_m - ref[i].w_mid_m);
        ea[k] = fabs(s[i].z_acc_m_s2 - ref[i].z_acc_m_s2);
    }
    /* least-squares slope of log e against log dt */
    double ow = 0.0, oa = 0.0;
    for (int k = 0; k < 2; k++) {
        ow += log(ew[k] / ew[k + 1]) / log(2.0) / 2.0;
        oa += log(ea[k] / ea[k + 1]) / log(2.0) / 2.0;
    }
    print_message("RK4 observed order: w_mid %.3f, z'' %.3f (errors w %.3g %.3g %.3g m)\n", ow, oa,
                  ew[0], ew[1], ew[2]);
    assert_true(ow >= 3.5 && ow < 4.5);
    assert_true(oa >= 3.5 && oa < 4.5);
}

/* Modal truncation.  The mid-span point-load series converges like Σ j⁻⁴ (tail ~ n⁻³): going
 * 10 → 20 modes changes the deflection peak by 1.08e-4 relative (just above the 1e-4 of the brief)
 * and 20 → 40 by 6e-6, so the 1e-4 criterion is asserted for 20 → 40 and 20 modes is the count the
 * other tests use; 10 → 20 is bounded by 2e-4. */
static void test_sprung_mass_mode_convergence(void **state)
{
    (void)state;
    ref_sprung_mass_params p;
    ref_sprung_mass_params_yang_yau_1997(&p);
    ref_sprung_mass_peaks p10, p20, p40;
    assert_int_equal(ref_sprung_mass_peaks_compute(&p, 10, 1e-5, &p10), REF_OK);
    assert_int_equal(ref_sprung_mass_peaks_compute(&p, 20, 1e-5, &p20), REF_OK);
    assert_int_equal(ref_sprung_mass_peaks_compute(&p, 40, 1e-5, &p40), REF_OK);
    assert_close(p40.w_mid_peak_m, p20.w_mid_peak_m, 1e-4, 0.0);
    assert_close(p40.z_acc_peak_m_s2, p20.z_acc_peak_m_s2, 1e-4, 0.0);
    assert_close(p20.w_mid_peak_m, p10.w_mid_peak_m, 2e-4, 0.0);
}

/* k → ∞ and M → 0: the wheel force tends to the constant M g, so the mid-span history tends to the
 * moving-force series with P = M g.  The spring is kept stiff, ω_v = √(k/M) = 2000 rad/s ≈ 67 ω_1,
 * while M goes 575 → 0.575 kg; the residual is then the inertia of the mass riding on the beam,
 * O(M/(mL)) (observed ≈ 1.45 M/(mL): 1.4e-2 … 1.5e-5 of the peak), asserted below 2 M/(mL), falling
 * with M and < 1e-4 at M = 0.575 kg. */
static void test_sprung_mass_moving_force_limit(void **state)
{
    (void)state;
    ref_sprung_mass_params p;
    ref_sprung_mass_params_yang_yau_1997(&p);
    const double out_dt = 1e-3, omv = 2000.0;
    size_t n = ref_sprung_mass_sample_count(&p, out_dt);
    ref_sprung_mass_sample *s = malloc(n * sizeof *s);
    assert_non_null(s);
    double dev_prev = INFINITY;
    for (double M = 575.0; M >= 0.5; M /= 10.0) {
        p.M_kg = M;
        p.k_N_m = M * omv * omv;
        size_t got = 0;
        assert_int_equal(ref_sprung_mass_run(&p, 10, 1e-5, out_dt, s, n, &got, NULL), REF_OK);
        assert_true(got == n);
        double P = M * p.g_m_s2, peak = 0.0, dev = 0.0;
        for (size_t i = 0; i < n; i++) {
            double w = ref_moving_force_deflection_m(p.L_m / 2, s[i].t_s, p.L_m, p.EI_N_m2, p.m_kg_m, P,
                                                     p.v_m_s, 10);
            peak = fmax(peak, fabs(w));
            dev = fmax(dev, fabs(s[i].w_mid_m - w));
        }
        dev /= peak;
        print_message("k→∞ limit: M = %g kg, max |w_sm − w_mf| / peak = %.3g\n", M, dev);
        assert_true(dev < 2.0 * M / (p.m_kg_m * p.L_m) + 1e-7);
        assert_true(dev < dev_prev);
        dev_prev = dev;
    }
    assert_true(dev_prev < 1e-4);
    free(s);
}

/* Output API: exact sample times, t = 0 state, last sample at L/v, truncation, NULL buffers, errors,
 * and peaks over all steps ≥ the peaks of the samples. */
static void test_sprung_mass_samples(void **state)
{
    (void)state;
    ref_sprung_mass_params p;
    ref_sprung_mass_params_yang_yau_1997(&p);
    double T = p.L_m / p.v_m_s; /* 0.9 s */
    assert_true(ref_sprung_mass_sample_count(&p, 1e-3) == 901);
    assert_true(ref_sprung_mass_sample_count(&p, 0.2) == 6); /* 0, .2, .4, .6, .8, .9 */
    assert_true(ref_sprung_mass_sample_count(&p, 0.0) == 0);
    assert_true(ref_sprung_mass_sample_count(NULL, 0.1) == 0);

    ref_sprung_mass_sample s[6];
    size_t got = 0;
    ref_sprung_mass_peaks pk;
    assert_int_equal(ref_sprung_mass_run(&p, 20, 1e-5, 0.2, s, 6, &got, &pk), REF_OK);
    assert_true(got == 6);
    assert_close(s[0].t_s, 0.0, 0.0, 0.0);
    assert_close(s[0].w_mid_m, 0.0, 0.0, 0.0);
    assert_close(s[0].z_acc_m_s2, 0.0, 0.0, 0.0);
    assert_close(s[0].contact_force_N, p.M_kg * p.g_m_s2, 1e-15, 0.0);
    for (size_t i = 1; i < 5; i++)
        assert_close(s[i].t_s, 0.2 * (double)i, 1e-15, 0.0);
    assert_close(s[5].t_s, T, 0.0, 0.0);
    /* the wheel is over the right support at L/v: no deflection under it */
    assert_close(s[5].w_contact_m, 0.0, 0.0, 1e-12);
    for (size_t i = 0; i < 6; i++) {
        assert_true(fabs(s[i].w_mid_m) <= pk.w_mid_peak_m);
        assert_true(fabs(s[i].z_acc_m_s2) <= pk.z_acc_peak_m_s2);
        assert_close(s[i].z_acc_m_s2, -p.k_N_m / p.M_kg * (s[i].z_m - s[i].w_contact_m), 1e-14, 0.0);
        assert_close(s[i].contact_force_N, p.M_kg * (p.g_m_s2 - s[i].z_acc_m_s2), 1e-12, 0.0);
    }
    ref_sprung_mass_peaks pk2;
    assert_int_equal(ref_sprung_mass_peaks_compute(&p, 20, 1e-5, &pk2), REF_OK);
    assert_close(pk2.w_mid_peak_m, pk.w_mid_peak_m, 1e-9, 0.0);
    assert_close(pk2.z_acc_peak_m_s2, pk.z_acc_peak_m_s2, 1e-9, 0.0);

    /* truncation: first 3 written, full count reported, same values */
    ref_sprung_mass_sample t3[3];
    assert_int_equal(ref_sprung_mass_run(&p, 20, 1e-5, 0.2, t3, 3, &got, NULL), REF_TRUNCATED);
    assert_true(got == 6);
    assert_close(t3[2].w_mid_m, s[2].w_mid_m, 0.0, 0.0);
    assert_int_equal(ref_sprung_mass_run(&p, 20, 1e-5, 0.2, NULL, 0, &got, NULL), REF_OK);
    assert_true(got == 6);

    assert_int_equal(ref_sprung_mass_run(&p, 0, 1e-5, 0.2, s, 6, NULL, NULL), REF_EINVAL);
    assert_int_equal(ref_sprung_mass_run(&p, 20, 0.0, 0.2, s, 6, NULL, NULL), REF_EINVAL);
    assert_int_equal(ref_sprung_mass_run(&p, 20, 1e-5, -1.0, s, 6, NULL, NULL), REF_EINVAL);
    assert_int_equal(ref_sprung_mass_run(NULL, 20, 1e-5, 0.2, s, 6, NULL, NULL), REF_EINVAL);
    p.M_kg = 0.0;
    assert_int_equal(ref_sprung_mass_peaks_compute(&p, 20, 1e-5, &pk), REF_EINVAL);
}

/* The mid-span deflection of the moving force from the closed-form modal series (Frýba), summed
 * here independently of reference_beam.c: mode j (odd: sin(jπ/2) = ±1) contributes
 * 2PL³/(j⁴π⁴EI) · [sin(jΩt) − α_j sin(ω_j t)]/(1 − α_j²), Ω = πv/L, α_j = jΩ/ω_j, for t ≤ L/v. */
static double midspan_series_m(double t, int n_modes)
{
    double w = 0.0, Omega = pi_ * MF_V / MF_L;
    for (int j = 1; j <= n_modes; j += 2) {
        double omega_j = pow(j * pi_ / MF_L, 2) * sqrt(MF_EI / MF_M), alpha = j * Omega / omega_j;
        double amp = 2.0 * MF_P * pow(MF_L, 3) / (pow(j * pi_, 4) * MF_EI) / (1.0 - alpha * alpha);
        w += ((j / 2) % 2 ? -1.0 : 1.0) * amp * (sin(j * Omega * t) - alpha * sin(omega_j * t));
    }
    return w;
}

/* The reference numbers the README's verification table and the report quote (converged: 80
 * modes, dt = 1e-5 s), printed and checked: the moving-force peak against the series summed here
 * with 160 modes on a scan of the crossing (1e-5 s, refined to 1e-9 s), the ratio to the static
 * PL³/48EI in the dynamic range; the sprung mass converged in modes (40 → 80: measured 4e-7 for
 * the deflection, 7e-6 for the acceleration), the values the README quotes (2.4073 mm,
 * 0.1480 m/s²), and above the moving force P = M g by its own bounce (measured +0.43 %). */
static void test_report_numbers(void **state)
{
    (void)state;
    double tp;
    double pk = ref_moving_force_peak_deflection_m(MF_L / 2, MF_L / MF_V, 1e-3, MF_L, MF_EI, MF_M, MF_P,
                                                   MF_V, 80, &tp);
    double wst = MF_P * MF_L * MF_L * MF_L / (48.0 * MF_EI);
    print_message("moving force P = %.1f N, v = %.2f m/s, 80 modes: peak w(L/2) = %.6f mm at t = %.5f s"
                  " (static %.6f mm)\n",
                  MF_P, MF_V, pk * 1e3, tp, wst * 1e3);
    double t_best = 0.0, w_best = 0.0;
    for (double t = 0.0; t <= MF_L / MF_V; t += 1e-5)
        if (fabs(midspan_series_m(t, 160)) > w_best) w_best = fabs(midspan_series_m(t, 160)), t_best = t;
    for (double t = t_best - 1e-5; t <= t_best + 1e-5; t += 1e-9)
        if (fabs(midspan_series_m(t, 160)) > w_best) w_best = fabs(midspan_series_m(t, 160));
    assert_close(pk, w_best, 1e-6, 0.0);
    assert_true(pk / wst > 1.05 && pk / wst < 1.12);
    ref_sprung_mass_params p;
    ref_sprung_mass_params_yang_yau_1997(&p);
    ref_sprung_mass_peaks k[4];
    for (int i = 0, n = 10; n <= 80; n *= 2, i++) {
        assert_int_equal(ref_sprung_mass_peaks_compute(&p, n, 1e-5, &k[i]), REF_OK);
        print_message("sprung mass, %d modes: peak w(L/2) = %.6f mm at t = %.5f s; peak |z''| = %.6f m/s²"
                      " at t = %.5f s\n",
                      n, k[i].w_mid_peak_m * 1e3, k[i].w_mid_peak_t_s, k[i].z_acc_peak_m_s2,
                      k[i].z_acc_peak_t_s);
    }
    assert_close(k[3].w_mid_peak_m, k[2].w_mid_peak_m, 2e-6, 0.0);
    assert_close(k[3].z_acc_peak_m_s2, k[2].z_acc_peak_m_s2, 2e-5, 0.0);
    assert_close(k[3].w_mid_peak_m * 1e3, 2.4073, 0.0, 5e-5);
    assert_close(k[3].z_acc_peak_m_s2, 0.1480, 0.0, 5e-5);
    assert_close(k[3].w_mid_peak_m / pk, 1.0043, 0.0, 5e-4);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_frequency),
        cmocka_unit_test(test_static_point_load),
        cmocka_unit_test(test_moving_force_static_limit),
        cmocka_unit_test(test_moving_force_vs_rk4),
        cmocka_unit_test(test_moving_force_resonance),
        cmocka_unit_test(test_moving_force_edges),
        cmocka_unit_test(test_moving_force_peak),
        cmocka_unit_test(test_sprung_mass_published_peak),
        cmocka_unit_test(test_sprung_mass_dt_convergence),
        cmocka_unit_test(test_sprung_mass_order),
        cmocka_unit_test(test_sprung_mass_mode_convergence),
        cmocka_unit_test(test_sprung_mass_moving_force_limit),
        cmocka_unit_test(test_sprung_mass_samples),
        cmocka_unit_test(test_report_numbers),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
