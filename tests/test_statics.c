/*
 * test_statics.c — static solutions of the assembled bridge and track against hand solutions
 *: simply supported beam PL³/48EI, two-span continuous beam reactions, a
 * fixed-base portal frame with rigid joints (slope–deflection), and the rail on the ballast under a
 * wheel load against Winkler's infinite beam w = Pβ/(2k), β = (k/4EI)^¼.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "assemble/assembly.h"
#include "assert_close.h"
#include "case_builders.h"
#include "solve/klu_solver.h"

/* Solve K x = f for the constant stiffness of the triplets (n DOFs). */
static void solve_static(idx_t n, const triplets *t, double *x)
{
    csc_pattern p;
    idx_t *slot = malloc((size_t)t->n * sizeof *slot);
    assert_int_equal(csc_from_triplets(n, t, &p, slot, NULL), TTBI_OK);
    double *Ax = calloc((size_t)p.nnz, sizeof *Ax);
    for (idx_t k = 0; k < t->n; k++) Ax[slot[k]] += t->v0[k];
    klu_solver s;
    klu_solver_init(&s, 1e-14);
    ttbi_error err;
    assert_int_equal(klu_solver_analyze(&s, &p, &err), TTBI_OK);
    assert_int_equal(klu_solver_factor(&s, &p, Ax, &err), TTBI_OK);
    assert_int_equal(klu_solver_solve(&s, n, x, &err), TTBI_OK);
    klu_solver_free(&s);
    free(Ax);
    free(slot);
    csc_free(&p);
}

static long girder_node_at(const bridge_mesh *m, double x)
{
    for (long i = 0; i < m->n_girder_nodes; i++)
        if (fabs(m->node_x_m[i] - x) < 1e-9) return i;
    fail_msg("no girder node at x = %g", x);
    return -1;
}

/* Displacements under nodal loads load_N[i] at DOFs load_dof[i]. */
static double *bridge_solve(const bridge_mesh *m, int n_loads, const idx_t *load_dof,
                            const double *load_N)
{
    triplets t = {0};
    assert_int_equal(assemble_bridge(m, 0, 0, 0, &t, NULL), TTBI_OK);
    double *x = calloc((size_t)m->n_dof, sizeof *x);
    for (int i = 0; i < n_loads; i++) x[load_dof[i]] += load_N[i];
    solve_static(m->n_dof, &t, x);
    triplets_free(&t);
    return x;
}

/* Vertical reaction at girder node `node`: Σ over the elements at the node of (K_e d_e)_v. */
static double vertical_reaction(const bridge_mesh *m, long node, const double *x)
{
    double r = 0.0;
    for (long e = 0; e < m->n_elements; e++)
        for (int end = 0; end < 2; end++) {
            if (m->element_node[e][end] != node) continue;
            double K[36], M[36], d[6];
            long dof[6];
            beam_element_global(&m->elements[e], K, M);
            bridge_element_dofs(m, e, dof);
            for (int i = 0; i < 6; i++) d[i] = dof[i] >= 0 ? x[dof[i]] : 0.0;
            for (int j = 0; j < 6; j++) r += K[(3 * end + 1) * 6 + j] * d[j];
        }
    return r;
}

static void test_simply_supported_central_load(void **state)
{
    (void)state;
    ttbi_case c;
    tc_defaults(&c);
    const double L = 32.0, E = 3.45e10, I = 9.1, P = 2.5e5;
    tc_continuous_beam(&c, &L, 1, E, I, 1e4, 1.0);
    bridge_mesh m;
    ttbi_error err;
    assert_int_equal(bridge_mesh_build(&c.bridge, &m, &err), TTBI_OK);
    long mid = girder_node_at(&m, L / 2);
    double *x = bridge_solve(&m, 1, &m.node_dof[mid][1], &P);
    assert_close(x[m.node_dof[mid][1]], P * L * L * L / (48 * E * I), 1e-6, 0);
    assert_close(x[m.node_dof[0][2]], P * L * L / (16 * E * I), 1e-6, 0); /* end slope */
    free(x);
    bridge_mesh_free(&m);
}

static void test_two_span_reactions(void **state)
{
    (void)state;
    ttbi_case c;
    tc_defaults(&c);
    const double spans[2] = {20.0, 20.0}, P = 1e5;
    tc_continuous_beam(&c, spans, 2, 3.0e10, 2.0, 1e4, 1.0);
    bridge_mesh m;
    ttbi_error err;
    assert_int_equal(bridge_mesh_build(&c.bridge, &m, &err), TTBI_OK);
    double *x = bridge_solve(&m, 1, &m.node_dof[girder_node_at(&m, 10.0)][1], &P);
    /* load P downward at the middle of span 1: upward reactions 13P/32 at A, 22P/32 at B, and
     * 3P/32 downward at C.  With v positive down an upward reaction is negative. */
    assert_close(vertical_reaction(&m, 0, x), -13.0 / 32.0 * P, 1e-9, 0);
    assert_close(vertical_reaction(&m, girder_node_at(&m, 20.0), x), -22.0 / 32.0 * P, 1e-9, 0);
    assert_close(vertical_reaction(&m, girder_node_at(&m, 40.0), x), 3.0 / 32.0 * P, 1e-9, 0);
    free(x);
    bridge_mesh_free(&m);
}

static void test_portal_frame_sway(void **state)
{
    (void)state;
    /* girder of span L on two piers of height h, rigid joints, clamped feet; lateral load H.
     * Slope–deflection with a = EI_c/h, b = EI_b/L (antisymmetric sway, inextensible members):
     * Δ = H h³ (4a + 6b) / (24 E I_c (a + 6b)). */
    const double L = 12.0, h = 8.0, E = 3.0e10, Ib = 3.0, Ic = 2.0, H = 1e6;
    ttbi_case c;
    tc_defaults(&c);
    case_bridge *b = &c.bridge;
    b->E_Pa = E;
    b->density_kg_m3 = 2500;
    b->n_spans = 1;
    b->spans_m[0] = L;
    b->n_sections = 1;
    b->sections[0] = (case_section){0, 1e4, Ib}; /* large areas: axial strain negligible */
    b->element_length_m = 1.0;
    b->n_supports = 0;
    b->n_piers = 2;
    for (int p = 0; p < 2; p++)
        b->piers[p] = (case_pier){.x_m = p * L, .height_m = h, .area_m2 = 1e4, .inertia_m4 = Ic,
                                  .E_Pa = E, .density_kg_m3 = 2500, .n_elements = 8,
                                  .joint = PIER_JOINT_RIGID};
    bridge_mesh m;
    ttbi_error err;
    assert_int_equal(bridge_mesh_build(b, &m, &err), TTBI_OK);
    /* H/2 at each joint, so the girder carries no axial force (its shortening would otherwise
     * make the two joints sway differently by H L/(2EA)) */
    const idx_t dofs[2] = {m.node_dof[0][0], m.node_dof[m.n_girder_nodes - 1][0]};
    const double loads[2] = {H / 2, H / 2};
    double *x = bridge_solve(&m, 2, dofs, loads);
    const double a = E * Ic / h, bb = E * Ib / L;
    double sway = H * h * h * h * (4 * a + 6 * bb) / (24 * E * Ic * (a + 6 * bb));
    assert_close(x[m.node_dof[0][0]], sway, 1e-5, 0);
    assert_close(x[m.node_dof[m.n_girder_nodes - 1][0]], sway, 1e-5, 0);
    /* both joints rotate clockwise (θ > 0) by θ = 6aΔ/(h(4a + 6b)) */
    assert_close(x[m.node_dof[0][2]], 6 * a * sway / (h * (4 * a + 6 * bb)), 1e-4, 0);
    free(x);
    bridge_mesh_free(&m);
}

static void test_rail_on_ballast_winkler(void **state)
{
    (void)state;
    ttbi_case c;
    tc_defaults(&c);
    const double span = 10.0;
    tc_continuous_beam(&c, &span, 1, 3.0e10, 5.0, 1e4, 1.0);
    tc_track(&c, 60.0, 60.0, 0.5); /* the shipped rail element length */
    bridge_mesh m;
    track_mesh tm;
    ttbi_error err;
    assert_int_equal(bridge_mesh_build(&c.bridge, &m, &err), TTBI_OK);
    assert_int_equal(track_mesh_build(&c, &m, m.n_dof, &tm, &err), TTBI_OK);
    triplets t = {0};
    assert_int_equal(assemble_bridge(&m, 0, 0, 0, &t, &err), TTBI_OK);
    assert_int_equal(assemble_track(&c.track, &m, &tm, &t, &err), TTBI_OK);
    idx_t n = m.n_dof + tm.n_dof;
    double *x = calloc((size_t)n, sizeof *x);
    const double P = 122.6e3, x_load = -30.0; /* a 25 t axle on the left approach */
    long e = track_locate(&tm, x_load, 0);
    assert_close(tm.elements[e].x0_m, x_load, 0, 1e-9);
    x[tm.elements[e].dof[0]] = P;
    solve_static(n, &t, x);
    const double k = c.track.k_rb_N_m2, EI = c.track.E_Pa * c.track.inertia_m4;
    const double beta = pow(k / (4 * EI), 0.25);
    /* measured: −0.06 % at the load and 0.05 % of the peak one element away (0.5 m elements); a
     * 1 % stiffer ballast moves both by 0.7–0.8 % */
    assert_close(x[tm.elements[e].dof[0]], P * beta / (2 * k), 2e-3, 0);
    /* the deflection line w = Pβ/(2k) e^{−βx}(cos βx + sin βx) one element away */
    double xr = tm.elements[e + 1].x0_m - x_load;
    double w_exact = P * beta / (2 * k) * exp(-beta * xr) * (cos(beta * xr) + sin(beta * xr));
    print_message("Winkler: beta = %.4f 1/m, peak %.6e m (exact %.6e), at %.2f m %.4e (exact %.4e)\n",
                  beta, x[tm.elements[e].dof[0]], P * beta / (2 * k), xr, x[tm.elements[e + 1].dof[0]],
                  w_exact);
    assert_close(x[tm.elements[e + 1].dof[0]], w_exact, 0, 2e-3 * P * beta / (2 * k));
    free(x);
    triplets_free(&t);
    track_mesh_free(&tm);
    bridge_mesh_free(&m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_simply_supported_central_load),
        cmocka_unit_test(test_two_span_reactions),
        cmocka_unit_test(test_portal_frame_sway),
        cmocka_unit_test(test_rail_on_ballast_winkler),
    };
    return cmocka_run_group_tests_name("statics", tests, NULL, NULL);
}
