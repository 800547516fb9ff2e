/*
 * ida_integrator.h — the second integrator (internal): SUNDIALS IDA (variable-order, variable-step
 * BDF) with its KLU linear solver on the same assembled equations as Newmark (the cross-check of
 * README "Verification").  The model is seen only through this interface, so the integrator knows
 * nothing of bridges or wagons:
 *
 *   F(t, y, y') = [ x' − v ;  M v' + C v + K(t) x − F(t) ] = 0,   y = [x; v],
 *   J = ∂F/∂y + cj ∂F/∂y' = [[cj I, −I], [K(t), C + cj M]].
 *
 * K(t) and F(t) hold for the current discrete state (contact set); roots of the model's root
 * functions (wheel penetrations) stop the integration, the model updates its discrete state and
 * IDA is re-initialised there, so the BDF never steps over a kink.
 */
#ifndef TTBI_IDA_INTEGRATOR_H
#define TTBI_IDA_INTEGRATOR_H

#include "assemble/sparse.h"

typedef struct {
    idx_t n;                        /* DOFs of x (IDA integrates 2n unknowns) */
    const csc_pattern *P0;          /* pattern of the constant M and C */
    const double *M0x, *C0x;        /* values on P0 */
    void *ctx;
    /* K(t) (values *Kx on pattern *P, n × n) and F(t) (size n) for the current discrete state.
     * *pattern_changed = 1 when *P differs from the previous call's (the Jacobian pattern must be
     * rebuilt and the linear solver re-initialised). */
    ttbi_status (*stiffness_at)(void *ctx, double t_s, const csc_pattern **P, const double **Kx,
                                double *F, int *pattern_changed, ttbi_error *err);
    const double *atol_scale;       /* NULL, or n factors on atol for x_i and v_i */
    int n_roots;                    /* number of root functions (may be 0) */
    /* g[i] (size n_roots) at (t, x): a sign change of g[i] is a discrete event */
    void (*roots)(void *ctx, double t_s, const double *x, double *g);
    /* At a root or an output stop: update the discrete state from (t, x); return the number of
     * changes (0: nothing changed, no re-initialisation needed). */
    long (*update_discrete)(void *ctx, double t_s, const double *x);
} ida_model;

typedef struct {
    double rtol, atol;              /* IDA's relative and absolute tolerances */
    double max_step_s;              /* 0: no limit */
} ida_options;

typedef struct {
    long n_steps, n_residuals, n_jacobians, n_linear_setups, n_nonlinear_iterations;
    long n_error_test_failures, n_roots_found, n_reinits;
    int last_order;
    double wall_time_s;
} ida_stats;

/* Called at t = 0 and at every multiple of output_dt_s up to t_end_s (and at t_end_s); x, v, a
 * of size n.  Return nonzero to stop (TTBI_ERR_CANCELLED). */
typedef int (*ida_output_fn)(void *user, double t_s, const double *x, const double *v,
                             const double *a);

/* Integrate from (x0, v0) at t = 0, with a0 from M a0 = F − C v0 − K x0.  Never prints. */
ttbi_status ida_integrate(const ida_model *m, const double *x0, const double *v0, double t_end_s,
                          double output_dt_s, const ida_options *opt, ida_output_fn output,
                          void *user, ida_stats *stats, ttbi_error *err);

#endif
