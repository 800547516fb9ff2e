/*
 * section_forces.c — the girder's section forces N, V, M from equilibrium along the element
 * (src/MODEL.md "Section forces").
 *
 * In dynamics the forces that the nodes of girder element e exert on it are
 *   f_e = K_e u_e + C_e v_e + M_e a_e − ∫ N_vᵀ q dx − Σ P_k N_v(x_k)ᵀ,
 * not K_e u_e alone: the element's own inertia (M_e a_e) and damping (C_e v_e = α M_e v_e +
 * β K_e v_e + the viscous c_b part) take part of the nodal forces, and the loads acting on the
 * element itself (the ballast's pressure q(x) = k_rb (v_r − v_b) + c_rb (v̇_r − v̇_b), the wheels
 * of a case without track) are not nodal forces.  The section at s is then the free body from
 * the left node to s: its end force, the distributed d'Alembert and damping forces −m(ξ)(a(ξ) +
 * α v̇(ξ)) − c_b v̇(ξ), the ballast pressure (all with the Hermite interpolation of the element's
 * and the rail's DOFs, the same fields the matrices integrate) and the wheels between.  The
 * integrals run over the rail elements lying on the girder element with 4-point Gauss–Legendre:
 * exact for these polynomial fields (degree ≤ 5).  The β K_e part is internal to the element
 * (a stress proportional to the strain rate) and loads the free body only through f_e.
 *
 * The girder is horizontal (bridge_mesh.h: girder nodes at y = 0), so local and global axes of
 * its elements are the same.
 */
#include "assemble/section_forces.h"

#include "model/beam_element.h"

typedef struct {
    const coupled_system *s;
    const beam_element *be;
    double x0_m;                  /* left node of the girder element */
    double u[3][6];               /* the element's DOFs of x, v, a (0 where fixed) */
    double alpha_1_s, c_b_N_s_m2; /* mass-proportional Rayleigh factor, viscous damping */
} element_state;

/* The distributed forces on the element at ξ: axial p_u and transverse p (down), per metre;
 * q_only leaves out the element's own inertia and damping (the ballast's pressure alone). */
static void distributed(const element_state *es, const track_element *re, const double *x,
                        const double *v, double xi_m, int q_only, double *p_u, double *p)
{
    const double l = es->be->length_m, t = xi_m / l;
    double N[4], vb[3];
    hermite_shape(xi_m, l, N, NULL, NULL);
    static const int bend[4] = {1, 2, 4, 5};
    for (int k = 0; k < 3; k++) {
        vb[k] = 0.0;
        for (int i = 0; i < 4; i++) vb[k] += N[i] * es->u[k][bend[i]];
    }
    *p_u = 0.0;
    *p = 0.0;
    if (re != NULL) {
        const case_track *tr = &es->s->c->track;
        double Nr[4], vr = 0.0, vr_dot = 0.0;
        hermite_shape(es->x0_m + xi_m - re->x0_m, re->length_m, Nr, NULL, NULL);
        for (int i = 0; i < 4; i++)
            if (re->dof[i] >= 0) {
                vr += Nr[i] * x[re->dof[i]];
                vr_dot += Nr[i] * v[re->dof[i]];
            }
        *p = tr->k_rb_N_m2 * (vr - vb[0]) + tr->c_rb_N_s_m2 * (vr_dot - vb[1]);
    }
    if (q_only) return;
    const beam_element *be = es->be;
    const double m = be->density_kg_m3 * (be->area1_m2 + (be->area2_m2 - be->area1_m2) * t);
    double ub[3];
    for (int k = 0; k < 3; k++) ub[k] = (1.0 - t) * es->u[k][0] + t * es->u[k][3];
    *p_u = -m * (ub[2] + es->alpha_1_s * ub[1]) - es->c_b_N_s_m2 * ub[1];
    *p += -m * (vb[2] + es->alpha_1_s * vb[1]) - es->c_b_N_s_m2 * vb[1];
}

/* Integrals over [0, s] of the element: ∫p_u, ∫p, ∫(ξ − s) p and the consistent load vector
 * ∫N_vᵀ p (bending DOFs), over the pieces that the rail elements on it cut [0, s] into. */
typedef struct {
    double p_u, p, moment, load[4];
} integrals;

static void add_piece(const element_state *es, const track_element *re, const double *x,
                      const double *v, double lo_m, double hi_m, double s_m, int q_only,
                      integrals *out)
{
    if (hi_m <= lo_m) return;
    for (int g = 0; g < 4; g++) {
        const double xi = lo_m + (hi_m - lo_m) * gauss4_s[g], w = (hi_m - lo_m) * gauss4_w[g];
        double p_u, p, N[4];
        distributed(es, re, x, v, xi, q_only, &p_u, &p);
        hermite_shape(xi, es->be->length_m, N, NULL, NULL);
        out->p_u += w * p_u;
        out->p += w * p;
        out->moment += w * (xi - s_m) * p;
        for (int i = 0; i < 4; i++) out->load[i] += w * N[i] * p;
    }
}

static void integrate(const element_state *es, long e, const double *x, const double *v,
                      double s_m, int q_only, integrals *out)
{
    *out = (integrals){0};
    const coupled_system *s = es->s;
    if (!s->c->track.present) {
        if (!q_only) add_piece(es, NULL, x, v, 0.0, s_m, s_m, 0, out);
        return;
    }
    const track_mesh *tm = &s->track;
    long lo_r = 0, hi_r = tm->n_elements; /* the first rail element ending right of the node */
    while (lo_r < hi_r) {
        long mid = (lo_r + hi_r) / 2;
        if (tm->elements[mid].x0_m + tm->elements[mid].length_m <= es->x0_m) lo_r = mid + 1;
        else hi_r = mid;
    }
    const double x_end_m = es->x0_m + es->be->length_m;
    for (long r = lo_r; r < tm->n_elements && tm->elements[r].x0_m < x_end_m; r++) {
        const track_element *re = &tm->elements[r];
        if (re->girder_element != e) continue;
        double lo = re->x0_m - es->x0_m, hi = lo + re->length_m;
        add_piece(es, re, x, v, lo < 0.0 ? 0.0 : lo, hi > s_m ? s_m : hi, s_m, q_only, out);
    }
}

void girder_section_in(const coupled_system *s, long e, double x_local_m, const double *x,
                       const double *v, const double *a, section_force *out)
{
    const bridge_mesh *b = &s->bridge;
    element_state es = {.s = s, .be = &b->elements[e], .x0_m = b->node_x_m[e],
                        .alpha_1_s = s->rayleigh_alpha_1_s,
                        .c_b_N_s_m2 = s->c->bridge.damping == DAMPING_VISCOUS
                                          ? s->c->bridge.damping_viscous_N_s_m2 : 0.0};
    const double l = es.be->length_m;
    long dof[6];
    bridge_element_dofs(b, e, dof);
    const double *state[3] = {x, v, a};
    for (int k = 0; k < 3; k++)
        for (int i = 0; i < 6; i++) es.u[k][i] = dof[i] >= 0 ? state[k][dof[i]] : 0.0;

    /* f_e = K u + C v + M a with C = α M + β K + C_v, as assemble_bridge builds it */
    double K[36], M[36], Cv[36] = {0}, f[6];
    beam_element_global(es.be, K, M);
    if (es.c_b_N_s_m2 > 0.0) {
        beam_element unit = *es.be; /* c_b ∫(N_uᵀN_u + N_vᵀN_v): the mass with ρA → c_b */
        unit.density_kg_m3 = es.c_b_N_s_m2;
        unit.area1_m2 = unit.area2_m2 = 1.0;
        double Kunit[36];
        beam_element_global(&unit, Kunit, Cv);
    }
    for (int i = 0; i < 6; i++) {
        f[i] = 0.0;
        for (int j = 0; j < 6; j++) {
            double c = es.alpha_1_s * M[i * 6 + j] + s->rayleigh_beta_s * K[i * 6 + j] + Cv[i * 6 + j];
            f[i] += K[i * 6 + j] * es.u[0][j] + c * es.u[1][j] + M[i * 6 + j] * es.u[2][j];
        }
    }
    /* minus the consistent loads of the ballast and the wheels on the element */
    integrals q;
    integrate(&es, e, x, v, l, 1, &q);
    static const int bend[4] = {1, 2, 4, 5};
    for (int i = 0; i < 4; i++) f[bend[i]] -= q.load[i];
    double P_before = 0.0, P_moment = 0.0; /* wheels in [0, x_local]: ΣP, Σ(ξ − s) P */
    if (!s->c->track.present)
        for (long k = 0; k < s->n_wheels; k++) {
            const wheel_state *w = &s->wheels[k];
            if (w->element < 0 || s->track.elements[w->element].girder_element != e) continue;
            const double xi = w->x_m - es.x0_m, P = system_wheel_load_N(s, k, x);
            double N[4];
            hermite_shape(xi, l, N, NULL, NULL);
            for (int i = 0; i < 4; i++) f[bend[i]] -= P * N[i];
            if (xi <= x_local_m) {
                P_before += P;
                P_moment += (xi - x_local_m) * P;
            }
        }
    /* the free body [0, x_local]: f[0..2] at ξ = 0, the distributed forces, the wheels */
    integrals d;
    integrate(&es, e, x, v, x_local_m, 0, &d);
    out->axial_N = 0.0 - (f[0] + d.p_u); /* 0.0 −: no −0 where nothing acts */
    out->shear_N = 0.0 - (f[1] + d.p + P_before);
    out->moment_N_m = f[2] - x_local_m * f[1] + d.moment + P_moment;
    const double t = x_local_m / l;
    out->area_m2 = es.be->area1_m2 + (es.be->area2_m2 - es.be->area1_m2) * t;
    out->inertia_m4 = es.be->inertia1_m4 + (es.be->inertia2_m4 - es.be->inertia1_m4) * t;
}

void girder_section_at(const coupled_system *s, double x_m, const double *x, const double *v,
                       const double *a, section_force *out)
{
    double xl;
    long e = bridge_girder_locate(&s->bridge, x_m, &xl);
    girder_section_in(s, e, xl, x, v, a, out);
}
