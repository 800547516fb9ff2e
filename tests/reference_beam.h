/*
 * reference_beam.h — independent reference solutions for a simply supported Euler–Bernoulli beam
 * under a moving constant force and under a moving sprung mass.  Test support only: nothing here
 * uses the ttbi finite-element model (no src/ header is included), so the tests can compare the FE
 * solver against it.
 *
 * Beam: span L_m [m], bending stiffness EI_N_m2 [N·m²], mass per length m_kg_m [kg/m], pinned at
 * x = 0 and x = L, undamped.  Vertical displacements (beam deflection w, mass displacement z) and
 * forces are positive DOWNWARD.  SI units throughout.
 *
 * Modal expansion (Frýba, Vibration of Solids and Structures under Moving Loads, 1972/1999, §1):
 *     m w_tt + EI w_xxxx = f(x,t),   w(x,t) = Σ_{j=1..n} q_j(t) sin(jπx/L),
 *     ω_j = (jπ/L)² √(EI/m),         modal mass ∫ m sin²(jπx/L) dx = mL/2,
 * so a downward point force F(t) at x = a(t) drives
 *     q_j'' + ω_j² q_j = (2/(mL)) sin(jπ a(t)/L) F(t).                                          (B)
 *
 * 1. ref_ss_beam_frequency_rad_s: ω_j [rad/s].
 *
 * 2. ref_moving_force_deflection_m: constant force P entering at x = 0 at t = 0, speed v, beam at
 *    rest and undeflected at t = 0 (Frýba §1).  With F = 2P/(mL) and Ω_j = jπv/L, (B) reads
 *    q_j'' + ω_j² q_j = F sin(Ω_j t), q_j(0) = q_j'(0) = 0, whose solution for 0 ≤ t ≤ τ = L/v is
 *        q_j(t)  = F/(ω_j² − Ω_j²) · [sin(Ω_j t) − (Ω_j/ω_j) sin(ω_j t)],
 *        q_j'(t) = F Ω_j/(ω_j² − Ω_j²) · [cos(Ω_j t) − cos(ω_j t)].
 *    It is evaluated in the algebraically identical form (S = (ω+Ω)/2, δ = (ω−Ω)/2,
 *    sinc x = sin x / x)
 *        q_j(t)  = F/(ω+Ω) · [sin(ωt)/ω − t cos(St) sinc(δt)],
 *        q_j'(t) = F Ω/(ω+Ω) · t sin(St) sinc(δt),
 *    which has no 0/0 at resonance ω_j = Ω_j and there reduces to the resonant solution
 *    q = F/(2ω²)·[sin ωt − ωt cos ωt], q' = (F/2)·t sin ωt (no NAN returned).
 *    For t > τ the force has left (sin(jπ) = 0, so the forcing is continuous) and each mode
 *    vibrates freely from its state at τ:
 *        q_j(t) = q_j(τ) cos(ω_j (t−τ)) + q_j'(τ)/ω_j · sin(ω_j (t−τ)).
 *    For t < 0 the deflection is 0.  Static check: Σ_{j odd} 2PL³/(EIπ⁴j⁴) = PL³/(48EI).
 *
 * 3. ref_sprung_mass_*: the moving sprung mass of Yang & Yau (Y.-B. Yang and J.-D. Yau,
 *    "Vehicle-bridge interaction element for dynamic analysis", J. Struct. Eng. (ASCE) 123(11),
 *    1997): a mass M on a linear spring k whose massless foot (wheel) stays in contact with the
 *    beam at x_c = vt, no damping anywhere.  z [m] is the downward displacement of the mass from
 *    its static equilibrium on a rigid base (static spring compression Mg/k not included);
 *    w_c = w(vt, t) is the beam deflection under the wheel.  Spring compression force
 *    (= downward contact force on the beam):
 *        F_c = M g + k (z − w_c),
 *    mass:  M z'' = −k (z − w_c),
 *    beam:  q_j'' + ω_j² q_j = (2/(mL)) sin(jπvt/L) F_c,       0 ≤ t ≤ L/v.
 *    Initial state: beam at rest and undeflected, z = z' = 0 as the wheel enters at x = 0.
 *    The 2n+2 first-order equations are integrated with classical fixed-step RK4
 *    (Abramowitz & Stegun 25.5.10) over 0 ≤ t ≤ L/v only.
 *
 * All functions are pure (no global state) and thread-safe.
 */
#ifndef TTBI_TESTS_REFERENCE_BEAM_H
#define TTBI_TESTS_REFERENCE_BEAM_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Status codes of ref_sprung_mass_run: meaning in the sign. */
#define REF_OK            0   /* done */
#define REF_TRUNCATED     1   /* done, but more samples than capacity: the first `capacity` written */
#define REF_EINVAL      (-1)  /* an argument is out of range (nothing computed) */
#define REF_ENOMEM      (-2)  /* out of memory */

/* ω_j = (jπ/L)² √(EI/m) [rad/s] of mode j ≥ 1 of the simply supported beam; NAN if j < 1 or any
 * of L, EI, m is not > 0. */
double ref_ss_beam_frequency_rad_s(int j, double L_m, double EI_N_m2, double m_kg_m);

/* Static deflection [m, downward] at x of the simply supported beam under a downward point force
 * P at x = a (exact closed form, beam theory): for x ≤ a, w = P b x (L² − b² − x²)/(6 EI L) with
 * b = L − a; mirrored for x > a.  NAN if x or a is outside [0, L] or L, EI are not > 0. */
double ref_ss_beam_static_point_load_m(double x_m, double a_m, double L_m, double EI_N_m2,
                                       double P_N);

/* Frýba's modal series, item 2 above: deflection w(x, t) [m, downward] at x ∈ [0, L] and time
 * t [s] (any t; 0 for t ≤ 0, free vibration for t > L/v) of the beam crossed by the constant
 * downward force P_N [N] at speed v_m_s > 0 [m/s], summed over modes 1..n_modes.
 * NAN if x is outside [0, L], n_modes < 1 or L, EI, m, v are not > 0. */
double ref_moving_force_deflection_m(double x_m, double t_s, double L_m, double EI_N_m2,
                                     double m_kg_m, double P_N, double v_m_s, int n_modes);
/* The same series for the sagging bending moment M = −EI w'' = Σ EI (jπ/L)² q_j sin(jπx/L)
 * [N m]; it converges as 1/n_modes under the load (a kink of the static moment there). */
double ref_moving_force_moment_N_m(double x_m, double t_s, double L_m, double EI_N_m2,
                                   double m_kg_m, double P_N, double v_m_s, int n_modes);

/* Peak of |w(x, t)| of ref_moving_force_deflection_m over 0 ≤ t ≤ t_end_s: a scan at step
 * scan_dt_s (> 0) refined by golden-section search around the best sample to ~1e-12·t_end.
 * Returns the peak [m] (NAN on invalid arguments) and, if t_peak_s is not NULL, its time [s]. */
double ref_moving_force_peak_deflection_m(double x_m, double t_end_s, double scan_dt_s,
                                          double L_m, double EI_N_m2, double m_kg_m, double P_N,
                                          double v_m_s, int n_modes, double *t_peak_s);

/* Parameters of the sprung-mass crossing (item 3 above). */
typedef struct {
    double L_m;       /* span [m] */
    double EI_N_m2;   /* bending stiffness [N·m²] */
    double m_kg_m;    /* beam mass per length [kg/m] */
    double M_kg;      /* sprung mass [kg] */
    double k_N_m;     /* spring stiffness [N/m] */
    double v_m_s;     /* speed [m/s], > 0 */
    double g_m_s2;    /* gravity [m/s²] */
} ref_sprung_mass_params;

/* Fill p with the example of Yang & Yau (1997): L = 25 m, E = 2.87e9 Pa, I = 2.9 m⁴
 * (EI = 8.323e9 N·m²), m = 2303 kg/m, M = 5750 kg, k = 1595e3 N/m, v = 100 km/h, g = 9.81 m/s². */
void ref_sprung_mass_params_yang_yau_1997(ref_sprung_mass_params *p);

/* One output sample of the sprung-mass crossing. */
typedef struct {
    double t_s;             /* time [s] */
    double w_mid_m;         /* beam deflection at mid-span w(L/2, t) [m, downward] */
    double z_m;             /* mass displacement from static equilibrium z [m, downward] */
    double z_acc_m_s2;      /* mass acceleration z'' = −(k/M)(z − w_c) [m/s², downward] */
    double w_contact_m;     /* beam deflection under the wheel w_c = w(vt, t) [m, downward] */
    double contact_force_N; /* F_c = M g + k (z − w_c) [N, downward on the beam] */
} ref_sprung_mass_sample;

/* Peaks over every RK4 step (not only the output samples) of 0 ≤ t ≤ L/v. */
typedef struct {
    double w_mid_peak_m;     /* max |w(L/2, t)| [m] */
    double w_mid_peak_t_s;   /* its time [s] */
    double z_acc_peak_m_s2;  /* max |z''(t)| [m/s²] */
    double z_acc_peak_t_s;   /* its time [s] */
} ref_sprung_mass_peaks;

/* Number of samples ref_sprung_mass_run produces for output interval out_dt_s > 0: the times
 * t_i = i·out_dt for 0 ≤ t_i ≤ L/v, plus t = L/v itself when L/v is not a whole multiple of out_dt
 * (within 1e-9·out_dt).  0 on invalid arguments (L, v or out_dt not > 0, or > 1e9 samples). */
size_t ref_sprung_mass_sample_count(const ref_sprung_mass_params *p, double out_dt_s);

/* Integrate the sprung-mass crossing 0 ≤ t ≤ L/v with n_modes ≥ 1 beam modes and RK4 steps of at
 * most dt_s > 0: each interval between consecutive output times (see ref_sprung_mass_sample_count)
 * is split into ceil(interval/dt_s) equal steps, so samples fall exactly on their times and the run
 * ends exactly at L/v.
 *   samples  caller-owned array of `capacity` entries, or NULL (then capacity is ignored and only
 *            the count and the peaks are returned);
 *   n_samples (may be NULL) receives the full number of samples, even when truncated;
 *   peaks    (may be NULL) receives the peaks over all steps.
 * Returns REF_OK, REF_TRUNCATED (samples != NULL and capacity < count: the first capacity samples
 * are written, integration and peaks complete), REF_EINVAL or REF_ENOMEM. */
int ref_sprung_mass_run(const ref_sprung_mass_params *p, int n_modes, double dt_s, double out_dt_s,
                        ref_sprung_mass_sample *samples, size_t capacity, size_t *n_samples,
                        ref_sprung_mass_peaks *peaks);

/* Peaks only: ref_sprung_mass_run with no output (one interval 0..L/v).  Same return codes. */
int ref_sprung_mass_peaks_compute(const ref_sprung_mass_params *p, int n_modes, double dt_s,
                                  ref_sprung_mass_peaks *peaks);

#ifdef __cplusplus
}
#endif

#endif
