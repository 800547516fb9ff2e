/*
 * test_beam_element.c — the frame element against independent references:
 * the textbook prismatic element, a high-order numerical integration of the variable section,
 * symmetry, and rigid-body motions without strain energy.
 */
#include <math.h>
#include <string.h>

#include "assert_close.h"
#include "model/beam_element.h"

/* Textbook Euler–Bernoulli frame element (Przemieniecki; Cook et al.), local axes. */
static void textbook(double E, double A, double I, double rho, double l, double K[36], double M[36])
{
    memset(K, 0, 36 * sizeof *K);
    memset(M, 0, 36 * sizeof *M);
    const double ea = E * A / l, ei = E * I / (l * l * l), m = rho * A * l;
    K[0 * 6 + 0] = K[3 * 6 + 3] = ea;
    K[0 * 6 + 3] = K[3 * 6 + 0] = -ea;
    const double kb[4][4] = {{12, 6 * l, -12, 6 * l},
                             {6 * l, 4 * l * l, -6 * l, 2 * l * l},
                             {-12, -6 * l, 12, -6 * l},
                             {6 * l, 2 * l * l, -6 * l, 4 * l * l}};
    const double mb[4][4] = {{156, 22 * l, 54, -13 * l},
                             {22 * l, 4 * l * l, 13 * l, -3 * l * l},
                             {54, 13 * l, 156, -22 * l},
                             {-13 * l, -3 * l * l, -22 * l, 4 * l * l}};
    const int bd[4] = {1, 2, 4, 5};
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            K[bd[i] * 6 + bd[j]] = ei * kb[i][j];
            M[bd[i] * 6 + bd[j]] = m / 420.0 * mb[i][j];
        }
    M[0] = M[21] = m / 3.0;
    M[3] = M[18] = m / 6.0;
}

static void test_prismatic_equals_textbook(void **state)
{
    (void)state;
    beam_element e = {.length_m = 2.5, .E_Pa = 3.45e10, .density_kg_m3 = 2500, .area1_m2 = 7.2,
                      .area2_m2 = 7.2, .inertia1_m4 = 9.1, .inertia2_m4 = 9.1, .cos_a = 1, .sin_a = 0};
    double K[36], M[36], Kt[36], Mt[36];
    beam_element_local(&e, K, M);
    textbook(e.E_Pa, 7.2, 9.1, 2500, 2.5, Kt, Mt);
    for (int i = 0; i < 36; i++) {
        assert_close(K[i], Kt[i], 1e-13, 1e-13 * Kt[28]);
        assert_close(M[i], Mt[i], 1e-13, 1e-13 * Mt[0]);
    }
}

/* Independent shape functions and composite Simpson integration with 4000 intervals. */
static void shapes_independent(double x, double l, double Nv[4], double d2Nv[4])
{
    double s = x / l;
    Nv[0] = 1 - 3 * s * s + 2 * s * s * s;
    Nv[1] = l * (s - 2 * s * s + s * s * s);
    Nv[2] = 3 * s * s - 2 * s * s * s;
    Nv[3] = l * (-s * s + s * s * s);
    d2Nv[0] = (12 * s - 6) / (l * l);
    d2Nv[1] = (6 * s - 4) / l;
    d2Nv[2] = (6 - 12 * s) / (l * l);
    d2Nv[3] = (6 * s - 2) / l;
}

static void simpson_element(const beam_element *e, double K[36], double M[36])
{
    const int n = 4000;
    const double l = e->length_m, h = l / n;
    const int bd[4] = {1, 2, 4, 5}, ax[2] = {0, 3};
    memset(K, 0, 36 * sizeof *K);
    memset(M, 0, 36 * sizeof *M);
    for (int k = 0; k <= n; k++) {
        double x = k * h, w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
        w *= h / 3.0;
        double s = x / l;
        double A = e->area1_m2 * (1 - s) + e->area2_m2 * s;
        double I = e->inertia1_m4 * (1 - s) + e->inertia2_m4 * s;
        double Nv[4], d2[4], Nu[2] = {1 - s, s}, dNu[2] = {-1 / l, 1 / l};
        shapes_independent(x, l, Nv, d2);
        for (int a = 0; a < 4; a++)
            for (int b = 0; b < 4; b++) {
                K[bd[a] * 6 + bd[b]] += w * e->E_Pa * I * d2[a] * d2[b];
                M[bd[a] * 6 + bd[b]] += w * e->density_kg_m3 * A * Nv[a] * Nv[b];
            }
        for (int a = 0; a < 2; a++)
            for (int b = 0; b < 2; b++) {
                K[ax[a] * 6 + ax[b]] += w * e->E_Pa * A * dNu[a] * dNu[b];
                M[ax[a] * 6 + ax[b]] += w * e->density_kg_m3 * A * Nu[a] * Nu[b];
            }
    }
}

static void test_variable_section_matches_simpson(void **state)
{
    (void)state;
    /* section 1 → 2 of the Yellow River girder (Table 1) over 55/16 m */
    beam_element e = {.length_m = 55.0 / 16.0, .E_Pa = 3.55e10, .density_kg_m3 = 2701.3,
                      .area1_m2 = 23.92, .area2_m2 = 22.74, .inertia1_m4 = 247.47,
                      .inertia2_m4 = 210.91, .cos_a = 1, .sin_a = 0};
    double K[36], M[36], Ks[36], Ms[36];
    beam_element_local(&e, K, M);
    simpson_element(&e, Ks, Ms);
    double kscale = fabs(Ks[1 * 6 + 1]), mscale = fabs(Ms[1 * 6 + 1]);
    for (int i = 0; i < 36; i++) {
        assert_close(K[i], Ks[i], 1e-10, 1e-10 * kscale);
        assert_close(M[i], Ms[i], 1e-10, 1e-10 * mscale);
    }
    /* and it differs from the prismatic element of the mean section by far more than that */
    beam_element mean = e;
    mean.inertia1_m4 = mean.inertia2_m4 = 0.5 * (e.inertia1_m4 + e.inertia2_m4);
    mean.area1_m2 = mean.area2_m2 = 0.5 * (e.area1_m2 + e.area2_m2);
    double Km[36], Mm[36];
    beam_element_local(&mean, Km, Mm);
    assert_true(fabs(Km[2 * 6 + 2] - K[2 * 6 + 2]) > 1e-3 * fabs(K[2 * 6 + 2]));
}

static void test_symmetric_and_rigid_body_free(void **state)
{
    (void)state;
    const double angles[3] = {0.0, M_PI / 2, 0.7};
    for (int a = 0; a < 3; a++) {
        beam_element e = {.length_m = 4.0, .E_Pa = 3.45e10, .density_kg_m3 = 2500,
                          .area1_m2 = 12.0, .area2_m2 = 8.0, .inertia1_m4 = 40.0, .inertia2_m4 = 20.0,
                          .cos_a = cos(angles[a]), .sin_a = sin(angles[a])};
        double K[36], M[36];
        beam_element_global(&e, K, M);
        for (int i = 0; i < 6; i++)
            for (int j = 0; j < 6; j++) {
                assert_close(K[i * 6 + j], K[j * 6 + i], 1e-14, 1e-14 * K[7]);
                assert_close(M[i * 6 + j], M[j * 6 + i], 1e-14, 1e-14 * M[7]);
            }
        /* node 2 at (X, Y) = l (c, s); rigid rotation φ about node 1: u = −φY, v = φX, θ = φ */
        const double X = e.length_m * e.cos_a, Y = e.length_m * e.sin_a;
        const double rigid[3][6] = {{1, 0, 0, 1, 0, 0}, {0, 1, 0, 0, 1, 0}, {0, 0, 1, -Y, X, 1}};
        for (int r = 0; r < 3; r++)
            for (int i = 0; i < 6; i++) {
                double f = 0.0;
                for (int j = 0; j < 6; j++) f += K[i * 6 + j] * rigid[r][j];
                assert_close(f, 0.0, 0.0, 1e-9 * K[0]);
            }
        /* and a bending deformation does carry energy */
        const double bend[6] = {0, 0, 1, 0, 0, -1};
        double energy = 0.0;
        for (int i = 0; i < 6; i++)
            for (int j = 0; j < 6; j++) energy += bend[i] * K[i * 6 + j] * bend[j];
        assert_true(energy > 1e6);
    }
}

static void test_foundation_matrix(void **state)
{
    (void)state;
    /* ∫ N_vᵀN_v dx = (l/420)·(the consistent mass pattern) */
    double F[16], l = 0.6;
    beam_foundation_matrix(l, 6e7, F);
    const double mb[4][4] = {{156, 22 * l, 54, -13 * l},
                             {22 * l, 4 * l * l, 13 * l, -3 * l * l},
                             {54, 13 * l, 156, -22 * l},
                             {-13 * l, -3 * l * l, -22 * l, 4 * l * l}};
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) assert_close(F[i * 4 + j], 6e7 * l / 420 * mb[i][j], 1e-13, 1e-6);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_prismatic_equals_textbook),
        cmocka_unit_test(test_variable_section_matches_simpson),
        cmocka_unit_test(test_symmetric_and_rigid_body_free),
        cmocka_unit_test(test_foundation_matrix),
    };
    return cmocka_run_group_tests_name("beam_element", tests, NULL, NULL);
}
