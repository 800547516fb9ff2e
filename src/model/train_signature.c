/*
 * train_signature.c — ttbi_case_axle_spacing: the dominant spacing d of a case's train from its
 * signature (README "Studies", "Speed sweeps and resonance"; the resonance speeds v_i = f1 d / i).
 *
 * The train's signature (ERRI D214, the decomposition of the excitation at resonance, DER, behind
 * EN 1991-2 Annex E) over the wavelength λ:
 *
 *     G(λ) = | Σ_k P_k exp(−2πi x_k / λ) |,
 *
 * x_k the place of axle k in the train and P_k its static load.  A train that repeats every D
 * makes the terms of each period add up in phase at λ = D / i, so G peaks there; d lies at the
 * largest λ of [SIGNATURE_MIN_M, SIGNATURE_MAX_M], sampled every SIGNATURE_STEP_M, at which G has
 * a local maximum of at least SIGNATURE_PEAK_SHARE of the largest G over the range (the
 * harmonics d / i peak too: the largest of them is the fundamental).
 *
 * A regular train of N vehicles of length D has G(λ) = |V(λ)| · |sin(N π D / λ) / sin(π D / λ)|,
 * V the signature of one vehicle: the second factor peaks at D exactly, but the slope of V moves
 * the product's peak off it by O(D / N²) (55 mm for 20 coaches of 25 m).  So the peak only
 * brackets d (where G stays above half its value at the peak) and d is the distance between two
 * axles that repeats most within the bracket: the pairs of axles x_k − x_j in it, grouped when
 * they are within SIGNATURE_STEP_M of each other, weighted by P_j P_k, the heaviest group's
 * weighted mean (D itself for a regular train).  A bracket where no distance repeats (a record
 * whose spacings scatter) keeps the peak's λ.
 *
 * The axles are the wheels of the library's own train layout (model/train_layout.h): a train
 * given as its axles, or the wheels of its consist's vehicles; a moving force weighs its force,
 * any other vehicle its weight shared equally by its wheels.
 */
#include <math.h>
#include <stdlib.h>

#include "base/api_struct.h"
#include "base/error.h"
#include "model/train_layout.h"

#define SIGNATURE_MIN_M 2.0     /* shortest wavelength searched, m */
#define SIGNATURE_MAX_M 60.0    /* longest wavelength searched, m (above the longest coach) */
#define SIGNATURE_STEP_M 1.0e-3 /* wavelength step, m: d to within half of it */
#define SIGNATURE_PEAK_SHARE 0.5 /* a peak counts from this share of the largest G */

/* The static load of each wheel of the layout into P_N (t->n_wheels of them). */
static void wheel_loads(const train_layout *t, double *P_N)
{
    long w = 0;
    for (int k = 0; k < t->n_vehicles; k++) {
        const vehicle_model *v = &t->vehicles[k];
        double weight_N = 0.0;
        for (int i = 0; i < v->n_dof; i++) weight_N += v->F_gravity_N[i];
        for (int j = 0; j < v->n_wheels; j++, w++)
            P_N[w] = v->n_dof == 0 ? v->wheels[j].force_N : weight_N / v->n_wheels;
    }
}

/* G(λ) of n axles at x_m with loads P_N. */
static double signature(const double *x_m, const double *P_N, long n, double lambda_m)
{
    double re = 0.0, im = 0.0;
    for (long k = 0; k < n; k++) {
        double phase = -2.0 * M_PI * x_m[k] / lambda_m;
        re += P_N[k] * cos(phase);
        im += P_N[k] * sin(phase);
    }
    return hypot(re, im);
}

/* The grid index of the largest λ at which G has a local maximum of at least
 * SIGNATURE_PEAK_SHARE of its largest value, or -1. */
static long peak_index(const double *G, long n_grid)
{
    double G_max = 0.0;
    for (long j = 0; j < n_grid; j++) G_max = fmax(G_max, G[j]);
    for (long j = n_grid - 2; j >= 1; j--)
        if (G[j] > G[j - 1] && G[j] >= G[j + 1] && G[j] >= SIGNATURE_PEAK_SHARE * G_max) return j;
    return -1;
}

typedef struct {
    double s_m, weight; /* x_k − x_j and P_j P_k of a pair of axles */
} axle_pair;

static int by_distance(const void *a, const void *b)
{
    double sa = ((const axle_pair *)a)->s_m, sb = ((const axle_pair *)b)->s_m;
    return (sa > sb) - (sa < sb);
}

/* The distance between two axles that repeats most within [lo_m, hi_m] (see the top comment),
 * or peak_m when none repeats; TTBI_ERR_NOMEM. */
static ttbi_status repeated_distance_m(const double *x_m, const double *P_N, long n, double lo_m,
                                       double hi_m, double peak_m, double *d_m, ttbi_error *err)
{
    size_t n_pairs = 0;
    for (long j = 0; j < n; j++)
        for (long k = j + 1; k < n; k++) {
            double s_m = fabs(x_m[k] - x_m[j]);
            n_pairs += s_m >= lo_m && s_m <= hi_m;
        }
    *d_m = peak_m;
    if (n_pairs < 2) return TTBI_OK;
    axle_pair *pairs = malloc(n_pairs * sizeof *pairs);
    if (pairs == NULL) return error_nomem(err, "the axle pairs of the train's signature");
    size_t m = 0;
    for (long j = 0; j < n; j++)
        for (long k = j + 1; k < n; k++) {
            double s_m = fabs(x_m[k] - x_m[j]);
            if (s_m >= lo_m && s_m <= hi_m) pairs[m++] = (axle_pair){s_m, P_N[j] * P_N[k]};
        }
    qsort(pairs, n_pairs, sizeof *pairs, by_distance);
    double best_weight = 0.0;
    for (size_t first = 0, last; first < n_pairs; first = last) {
        double weight = 0.0, moment = 0.0;
        for (last = first; last < n_pairs &&
                           (last == first || pairs[last].s_m - pairs[last - 1].s_m <=
                                                 SIGNATURE_STEP_M);
             last++) {
            weight += pairs[last].weight;
            moment += pairs[last].weight * pairs[last].s_m;
        }
        if (last - first >= 2 && weight > best_weight) {
            best_weight = weight;
            *d_m = moment / weight;
        }
    }
    free(pairs);
    return TTBI_OK;
}

/* d of n axles at x_m with loads P_N (G: the grid's n_grid values, filled here); 0 when G has
 * no peak. */
static ttbi_status dominant_spacing_m(const double *x_m, const double *P_N, long n, double *G,
                                      long n_grid, double *d_m, ttbi_error *err)
{
    for (long j = 0; j < n_grid; j++)
        G[j] = signature(x_m, P_N, n, SIGNATURE_MIN_M + (double)j * SIGNATURE_STEP_M);
    long peak = peak_index(G, n_grid);
    *d_m = 0.0;
    if (peak < 0) return TTBI_OK;
    long lo = peak, hi = peak;
    while (lo > 0 && G[lo - 1] >= 0.5 * G[peak]) lo--;
    while (hi < n_grid - 1 && G[hi + 1] >= 0.5 * G[peak]) hi++;
    return repeated_distance_m(x_m, P_N, n, SIGNATURE_MIN_M + (double)lo * SIGNATURE_STEP_M,
                               SIGNATURE_MIN_M + (double)hi * SIGNATURE_STEP_M,
                               SIGNATURE_MIN_M + (double)peak * SIGNATURE_STEP_M, d_m, err);
}

ttbi_status ttbi_case_axle_spacing(const ttbi_case *c, double *spacing_m, size_t *n_axles,
                                   ttbi_error *err)
{
    error_clear(err);
    TRY(api_require(c, "ttbi_case_axle_spacing", "c", err));
    TRY(api_require(spacing_m, "ttbi_case_axle_spacing", "spacing_m", err));
    train_layout t;
    TRY(train_layout_build(c, &t, err));
    if (t.n_wheels < 2) {
        error_set(err, NULL, 0, 0, "ttbi_case_axle_spacing: the train of case %s has %ld axle%s; "
                  "expected at least 2 for a spacing", c->name, t.n_wheels,
                  t.n_wheels == 1 ? "" : "s");
        train_layout_free(&t);
        return TTBI_ERR_INPUT;
    }
    long n_grid = lround((SIGNATURE_MAX_M - SIGNATURE_MIN_M) / SIGNATURE_STEP_M) + 1;
    double *P_N = malloc((size_t)t.n_wheels * sizeof *P_N);
    double *G = malloc((size_t)n_grid * sizeof *G);
    ttbi_status status = TTBI_OK;
    if (P_N == NULL || G == NULL) {
        status = error_nomem(err, "the train's signature");
    } else {
        wheel_loads(&t, P_N);
        double d_m = 0.0;
        status = dominant_spacing_m(t.wheel_x0_m, P_N, t.n_wheels, G, n_grid, &d_m, err);
        if (status == TTBI_OK && d_m > 0.0) {
            *spacing_m = d_m;
            if (n_axles != NULL) *n_axles = (size_t)t.n_wheels;
        } else if (status == TTBI_OK) {
            error_set(err, NULL, 0, 0, "ttbi_case_axle_spacing: the signature of the train of "
                      "case %s has no peak between %g and %g m; expected a train that repeats "
                      "itself over such a length", c->name, SIGNATURE_MIN_M, SIGNATURE_MAX_M);
            status = TTBI_ERR_INPUT;
        }
    }
    free(P_N);
    free(G);
    train_layout_free(&t);
    return status;
}
