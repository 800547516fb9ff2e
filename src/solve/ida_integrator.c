/*
 * ida_integrator.c — the second integrator: SUNDIALS IDA (variable-order, variable-step BDF) with
 * its KLU linear solver on the equation of motion M Ẍ + C Ẋ + K X = F (paper §3.4, Eq. 36;
 * src/MODEL.md "Integration"), written first order with y = [x; v], y' = [x'; v']:
 *
 *   F(t, y, y') = [ x' − v ;  M v' + C v + K(t) x − F(t) ] = 0                        (residual)
 *   J = ∂F/∂y + cj ∂F/∂y' = [[cj I, −I], [K(t), C + cj M]]                             (Jacobian)
 *
 * M, C are constant on the pattern P0; K(t), F(t) come from the model for its current discrete
 * state (the contact set of src/MODEL.md "Wheel–rail contact": a wheel is in contact while its
 * penetration is positive).  The penetrations are IDA root functions, so a contact change stops
 * the integration; the model updates its state there and IDA is re-initialised at that instant
 * with a consistent y' (the BDF history never spans a kink of the force law).
 *
 * Initial and restart values: y = [x; v], y' = [v; a] with a from M a = F(t) − C v − K(t) x (a
 * solve with the constant M, factored once per call by the KLU wrapper of klu_solver.c).  This is exactly consistent, so IDACalcIC is
 * not needed (and M must be nonsingular: every DOF carries mass).
 *
 * Jacobian storage (2n × 2n CSC): columns 0..n−1 (∂/∂x_j) hold cj at row j, then K(:, j) at rows
 * n + P.Ai; columns n..2n−1 (∂/∂v_j) hold −1 at row j, then C(:, j) + cj M(:, j) at rows n + P0.Ai.
 * The column pointers follow from P and P0 (Jp[j] = j + P.Ap[j], ...), so the "map to slots" is
 * that formula and no copy of the pattern is kept.  IDA zeroes the whole sparse matrix (indices
 * included, SUNMatZero_Sparse) before every Jacobian call, so the fill writes indices and values
 * in one O(nnz) pass without allocating.  Only K's pattern can change: the model's pattern_changed
 * (seen in any stiffness_at call) marks the KLU analysis stale, and the next Jacobian call, which
 * runs just before IDA's SUNLinSolSetup, reallocates the matrix and calls SUNLinSol_KLUReInit
 * (full), so KLU re-analyses the new pattern; until then IDA keeps the old, self-consistent
 * factorisation as its Newton matrix.  A K pattern with a different nnz is treated as a change
 * even if unreported; a change that keeps nnz must be reported.
 *
 * Stops: every output time k·output_dt (and t_end) is an IDASetStopTime, so the output is IDA's
 * own step solution there (a = the v' part of y'); at each stop before t_end (t = 0 included) and
 * at each root, update_discrete is called and, when it reports changes, IDA is re-initialised.
 * IDA returns a root at the first time where g has crossed (or is exactly 0), so the restart
 * begins on the new side; root functions that are exactly 0 at a restart are left inactive by IDA
 * until they move away (IDASetNoInactiveRootWarn silences its warning).  Event times strictly
 * increase; 100 events in a row closer than 1e-12·max(1, |t|) are reported as chattering.
 */
#include "solve/ida_integrator.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <ida/ida.h>
#include <klu.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "base/clock.h"
#include "base/error.h"
#include "solve/klu_solver.h"

_Static_assert(sizeof(sunindextype) == sizeof(SuiteSparse_long),
               "SUNDIALS' sunindextype must match KLU's SuiteSparse_long (klu_l_*)");
_Static_assert(sizeof(realtype) == sizeof(double), "SUNDIALS must be built in double precision");

/* Steps per IDASolve call (one output interval or up to a root) before IDA_TOO_MUCH_WORK. */
#define MAX_STEPS_PER_CALL 100000000L
/* Roots closer than this (relative to max(1, |t|)) to the previous event do not count as
 * progress; so many in a row are reported as chattering instead of looping forever. */
#define EVENT_SEPARATION_REL 1e-12
#define MAX_EVENTS_WITHOUT_PROGRESS 100

typedef struct {
    const ida_model *m;
    idx_t n;
    double *F_N;                /* F(t) from the model, size n */
    double *b_N;                /* right-hand side / acceleration of the M solve, size n */
    int *roots_found;           /* size n_roots */
    klu_solver mass;            /* the factors of the constant M */
    SUNContext sun;
    N_Vector y, yp;             /* size 2n */
    SUNMatrix J;                /* 2n × 2n CSC */
    SUNLinearSolver LS;
    void *ida;
    sunindextype jac_nnz;       /* nnz the KLU analysis is valid for */
    int pattern_stale;          /* the model reported a new pattern of K since that analysis */
    ttbi_status cb_status;      /* failure inside a callback (model or Jacobian) */
    ttbi_error cb_err;
    char ida_message[512];      /* IDA's last error message (its handler stores, never prints) */
    double t_s;                 /* time of y, yp */
    double last_event_s;
    int n_events_without_progress;
    ida_stats done;             /* roots, re-inits and the counters of IDA's earlier runs */
    int linear_counters_stale;  /* after IDAReInit, nje is reset only by the next IDASolve */
} ida_run;

/* ---- model evaluation --------------------------------------------------------------------- */

/* K(t) on *P and F(t) into s->F_N; notes a pattern change. */
static ttbi_status model_at(ida_run *s, double t_s, const csc_pattern **P, const double **Kx,
                            ttbi_error *err)
{
    int changed = 0;
    TRY(s->m->stiffness_at(s->m->ctx, t_s, P, Kx, s->F_N, &changed, err));
    if (*P == NULL || (*P)->n != s->n) {
        error_set(err, NULL, 0, 0, "ida: stiffness_at at t = %.9g s returned a pattern that is "
                  "not %ld × %ld", t_s, (long)s->n, (long)s->n);
        return TTBI_ERR_INPUT;
    }
    if (changed) s->pattern_stale = 1;
    return TTBI_OK;
}

/* y += A x (A with values Ax on pattern p). */
static void multiply_add(const csc_pattern *p, const double *Ax, const double *x, double *y)
{
    for (idx_t j = 0; j < p->n; j++) {
        const double xj = x[j];
        if (xj == 0.0) continue;
        for (idx_t q = p->Ap[j]; q < p->Ap[j + 1]; q++) y[p->Ai[q]] += Ax[q] * xj;
    }
}

/* s->b_N ← a from M a = F(t) − C v − K(t) x (x, v of size n). */
static ttbi_status acceleration(ida_run *s, double t_s, const double *x, const double *v,
                                ttbi_error *err)
{
    const csc_pattern *P;
    const double *Kx;
    TRY(model_at(s, t_s, &P, &Kx, err));
    const idx_t n = s->n;
    const csc_pattern *P0 = s->m->P0;
    for (idx_t i = 0; i < n; i++) s->b_N[i] = -s->F_N[i];
    multiply_add(P0, s->m->C0x, v, s->b_N);
    multiply_add(P, Kx, x, s->b_N);
    for (idx_t i = 0; i < n; i++) s->b_N[i] = -s->b_N[i];
    if (klu_solver_solve(&s->mass, n, s->b_N, err) == TTBI_OK) return TTBI_OK;
    error_set(err, NULL, 0, 0, "ida: klu_solve with the mass matrix failed (status %ld) at "
              "t = %.9g s", (long)s->mass.common.status, t_s);
    return TTBI_ERR_SOLVER;
}

/* KLU factors of the constant M on P0, kept for every acceleration solve. */
static ttbi_status mass_factor(ida_run *s, ttbi_error *err)
{
    const csc_pattern *P0 = s->m->P0;
    klu_solver_init(&s->mass, 0.0);
    s->mass.common.scale = 2; /* rows scaled by their largest entry (KLU's default): factored once,
                               * unlike K̂, whose refactor skips the scaling to be fast */
    ttbi_status status = klu_solver_analyze(&s->mass, P0, err);
    if (status == TTBI_OK) status = klu_solver_factor(&s->mass, P0, (double *)s->m->M0x, err);
    if (status != TTBI_ERR_SOLVER) return status;
    error_set(err, NULL, 0, 0, "ida: the mass matrix cannot be factored (KLU status %ld); IDA "
              "needs a nonsingular M (no massless DOFs)", (long)s->mass.common.status);
    return TTBI_ERR_SOLVER;
}

/* ---- IDA callbacks ------------------------------------------------------------------------ */

/* r = [x' − v; M v' + C v + K(t) x − F(t)] */
static int residual_fn(realtype t_s, N_Vector y, N_Vector yp, N_Vector r, void *data)
{
    ida_run *s = data;
    const csc_pattern *P;
    const double *Kx;
    s->cb_status = model_at(s, t_s, &P, &Kx, &s->cb_err);
    if (s->cb_status != TTBI_OK) return -1;
    const idx_t n = s->n;
    const double *x = N_VGetArrayPointer(y), *v = x + n;
    const double *xp = N_VGetArrayPointer(yp), *vp = xp + n;
    double *r1 = N_VGetArrayPointer(r), *r2 = r1 + n;
    const csc_pattern *P0 = s->m->P0;
    const double *M0x = s->m->M0x, *C0x = s->m->C0x;
    for (idx_t i = 0; i < n; i++) {
        r1[i] = xp[i] - v[i];
        r2[i] = -s->F_N[i];
    }
    for (idx_t j = 0; j < n; j++) /* r2 += M v' + C v in one pass over P0 */
        for (idx_t q = P0->Ap[j]; q < P0->Ap[j + 1]; q++)
            r2[P0->Ai[q]] += M0x[q] * vp[j] + C0x[q] * v[j];
    multiply_add(P, Kx, x, r2);
    return 0;
}

/* The layout described at the top of the file. */
static void jacobian_fill(const ida_model *m, const csc_pattern *P, const double *Kx, double cj,
                          sunindextype *Jp, sunindextype *Ji, double *Jx)
{
    const idx_t n = m->n;
    const csc_pattern *P0 = m->P0;
    sunindextype q = 0;
    for (idx_t j = 0; j < n; j++) { /* ∂F/∂x_j + cj ∂F/∂x'_j = [cj e_j; K(:, j)] */
        Jp[j] = q;
        Ji[q] = j;
        Jx[q++] = cj;
        for (idx_t p = P->Ap[j]; p < P->Ap[j + 1]; p++) {
            Ji[q] = n + P->Ai[p];
            Jx[q++] = Kx[p];
        }
    }
    for (idx_t j = 0; j < n; j++) { /* ∂F/∂v_j + cj ∂F/∂v'_j = [−e_j; C(:, j) + cj M(:, j)] */
        Jp[n + j] = q;
        Ji[q] = j;
        Jx[q++] = -1.0;
        for (idx_t p = P0->Ap[j]; p < P0->Ap[j + 1]; p++) {
            Ji[q] = n + P0->Ai[p];
            Jx[q++] = m->C0x[p] + cj * m->M0x[p];
        }
    }
    Jp[2 * n] = q;
}

static int jacobian_fn(realtype t_s, realtype cj, N_Vector y, N_Vector yp, N_Vector r,
                       SUNMatrix J, void *data, N_Vector tmp1, N_Vector tmp2, N_Vector tmp3)
{
    (void)y, (void)yp, (void)r, (void)tmp1, (void)tmp2, (void)tmp3;
    ida_run *s = data;
    const csc_pattern *P;
    const double *Kx;
    s->cb_status = model_at(s, t_s, &P, &Kx, &s->cb_err);
    if (s->cb_status != TTBI_OK) return -1;
    if (J != s->J) { /* IDA's direct linear solver interface uses the matrix it was given */
        error_set(&s->cb_err, NULL, 0, 0, "ida: IDA passed an unknown Jacobian matrix");
        s->cb_status = TTBI_ERR_SOLVER;
        return -1;
    }
    const sunindextype nnz = 2 * s->n + P->nnz + s->m->P0->nnz;
    if (s->pattern_stale || nnz != s->jac_nnz) {
        /* resize J to nnz and drop KLU's symbolic analysis: SUNLinSolSetup re-analyses next */
        if (SUNLinSol_KLUReInit(s->LS, J, nnz, SUNKLU_REINIT_FULL) != SUNLS_SUCCESS) {
            error_set(&s->cb_err, NULL, 0, 0, "ida: SUNLinSol_KLUReInit failed for %ld nonzeros "
                      "at t = %.9g s", (long)nnz, t_s);
            s->cb_status = TTBI_ERR_NOMEM;
            return -1;
        }
        s->jac_nnz = nnz;
        s->pattern_stale = 0;
    }
    jacobian_fill(s->m, P, Kx, cj, SUNSparseMatrix_IndexPointers(J),
                  SUNSparseMatrix_IndexValues(J), SUNSparseMatrix_Data(J));
    return 0;
}

static int root_fn(realtype t_s, N_Vector y, N_Vector yp, realtype *g, void *data)
{
    (void)yp;
    ida_run *s = data;
    s->m->roots(s->m->ctx, t_s, N_VGetArrayPointer(y), g);
    return 0;
}

static void error_handler_fn(int code, const char *module, const char *function, char *msg,
                             void *data)
{
    ida_run *s = data;
    if (code < 0) snprintf(s->ida_message, sizeof s->ida_message, "%s %s: %s", module, function, msg);
}

/* ---- errors and statistics ---------------------------------------------------------------- */

/* The error of a failed IDA call: the callback's own error if one failed, else IDA's flag. */
static ttbi_status ida_failure(ida_run *s, const char *call, int flag, double t_s,
                               ttbi_error *err)
{
    if (s->cb_status != TTBI_OK) {
        if (err) *err = s->cb_err;
        return s->cb_status;
    }
    char *name = IDAGetReturnFlagName(flag);
    error_set(err, NULL, 0, 0, "ida: %s failed at t = %.9g s: %s%s%s", call, t_s,
              name ? name : "IDA error", s->ida_message[0] ? " — " : "", s->ida_message);
    free(name);
    return flag == IDA_MEM_FAIL ? TTBI_ERR_NOMEM : TTBI_ERR_SOLVER;
}

/* A SUNDIALS call's flag as a status: TTBI_OK on success, else ida_failure. */
static ttbi_status ida_check(ida_run *s, const char *call, int flag, double t_s, ttbi_error *err)
{
    return flag == IDA_SUCCESS ? TTBI_OK : ida_failure(s, call, flag, t_s, err);
}

/* total = done + the counters of the current IDA run (total may be &s->done). */
static void stats_total(const ida_run *s, ida_stats *total)
{
    long nst = 0, nre = 0, nje = 0, nsetups = 0, nni = 0, netf = 0;
    int order = 0;
    *total = s->done;
    if (s->ida == NULL) return;
    IDAGetNumSteps(s->ida, &nst);
    IDAGetNumResEvals(s->ida, &nre);
    IDAGetNumJacEvals(s->ida, &nje);
    IDAGetNumLinSolvSetups(s->ida, &nsetups);
    IDAGetNumNonlinSolvIters(s->ida, &nni);
    IDAGetNumErrTestFails(s->ida, &netf);
    IDAGetLastOrder(s->ida, &order);
    total->n_steps += nst;
    total->n_residuals += nre;
    if (!s->linear_counters_stale) total->n_jacobians += nje;
    total->n_linear_setups += nsetups;
    total->n_nonlinear_iterations += nni;
    total->n_error_test_failures += netf;
    if (nst > 0) total->last_order = order;
}

/* ---- setup, restarts, stepping ------------------------------------------------------------ */

static ttbi_status check_arguments(const ida_model *m, const double *x0, const double *v0,
                                   double t_end_s, double output_dt_s, const ida_options *opt,
                                   ttbi_error *err)
{
    const char *why = NULL;
    if (!m || !m->P0 || !m->M0x || !m->C0x || !m->stiffness_at || !x0 || !v0 || !opt)
        why = "a required argument is NULL";
    else if (m->n <= 0 || m->P0->n != m->n) why = "the model size n and P0 disagree";
    else if (m->n_roots < 0 || (m->n_roots > 0 && !m->roots)) why = "bad root functions";
    else if (!isfinite(t_end_s) || t_end_s < 0.0) why = "t_end_s must be finite and ≥ 0";
    else if (!(output_dt_s > 0.0) || !isfinite(output_dt_s)) why = "output_dt_s must be > 0";
    else if (!(opt->rtol > 0.0) || !(opt->atol > 0.0)) why = "rtol and atol must be > 0";
    else if (!(opt->max_step_s >= 0.0)) why = "max_step_s must be ≥ 0";
    if (why == NULL) return TTBI_OK;
    error_set(err, NULL, 0, 0, "ida_integrate: %s", why);
    return TTBI_ERR_INPUT;
}

/* y' = [v; a] consistent with y = [x; v] at s->t_s for the current discrete state. */
static ttbi_status consistent_yp(ida_run *s, ttbi_error *err)
{
    const idx_t n = s->n;
    const double *y = N_VGetArrayPointer(s->y);
    double *yp = N_VGetArrayPointer(s->yp);
    TRY(acceleration(s, s->t_s, y, y + n, err));
    memcpy(yp, y + n, (size_t)n * sizeof *yp);
    memcpy(yp + n, s->b_N, (size_t)n * sizeof *yp);
    return TTBI_OK;
}

/* y = [x0; v0], y' = [v0; a0] at t = 0. */
static ttbi_status initial_state(ida_run *s, const double *x0, const double *v0, ttbi_error *err)
{
    double *y = N_VGetArrayPointer(s->y);
    memcpy(y, x0, (size_t)s->n * sizeof *y);
    memcpy(y + s->n, v0, (size_t)s->n * sizeof *y);
    s->t_s = 0.0;
    return consistent_yp(s, err);
}

/* Context, vectors, the 2n × 2n matrix (sized by K's pattern at t = 0), KLU, IDA. */
static ttbi_status sundials_create(ida_run *s, ttbi_error *err)
{
    const csc_pattern *P;
    const double *Kx;
    TRY(model_at(s, 0.0, &P, &Kx, err));
    s->jac_nnz = 2 * s->n + P->nnz + s->m->P0->nnz;
    s->pattern_stale = 0;
    const sunindextype n2 = 2 * s->n;
    if (SUNContext_Create(NULL, &s->sun) != 0) s->sun = NULL;
    if (s->sun) s->y = N_VNew_Serial(n2, s->sun);
    if (s->y) s->yp = N_VClone(s->y);
    if (s->yp) s->J = SUNSparseMatrix(n2, n2, s->jac_nnz, CSC_MAT, s->sun);
    if (s->J) s->LS = SUNLinSol_KLU(s->y, s->J, s->sun);
    if (s->LS) s->ida = IDACreate(s->sun);
    if (s->ida == NULL) return error_nomem(err, "ida: the SUNDIALS objects");
    TRY(ida_check(s, "setup", IDASetErrHandlerFn(s->ida, error_handler_fn, s), 0.0, err));
    return ida_check(s, "setup", SUNLinSol_KLUSetOrdering(s->LS, 0) /* AMD */, 0.0, err);
}

/* rtol and atol, or atol·atol_scale[i] on x_i and v_i when the model gives a scale per DOF. */
static int set_tolerances(ida_run *s, const ida_options *opt)
{
    if (s->m->atol_scale == NULL) return IDASStolerances(s->ida, opt->rtol, opt->atol);
    N_Vector atol = N_VClone(s->y);
    if (atol == NULL) return IDA_MEM_FAIL;
    double *a = N_VGetArrayPointer(atol);
    for (idx_t i = 0; i < s->m->n; i++) a[i] = a[s->m->n + i] = opt->atol * s->m->atol_scale[i];
    int flag = IDASVtolerances(s->ida, opt->rtol, atol); /* IDA keeps its own copy */
    N_VDestroy(atol);
    return flag;
}

/* IDAInit and the options: tolerances, KLU with our Jacobian, step limits, root functions. */
static ttbi_status ida_configure(ida_run *s, const ida_options *opt, ttbi_error *err)
{
    const char *what = "initialisation";
    TRY(ida_check(s, what, IDAInit(s->ida, residual_fn, 0.0, s->y, s->yp), 0.0, err));
    TRY(ida_check(s, what, IDASetUserData(s->ida, s), 0.0, err));
    TRY(ida_check(s, what, set_tolerances(s, opt), 0.0, err));
    TRY(ida_check(s, what, IDASetLinearSolver(s->ida, s->LS, s->J), 0.0, err));
    TRY(ida_check(s, what, IDASetJacFn(s->ida, jacobian_fn), 0.0, err));
    TRY(ida_check(s, what, IDASetMaxNumSteps(s->ida, MAX_STEPS_PER_CALL), 0.0, err));
    if (opt->max_step_s > 0.0)
        TRY(ida_check(s, what, IDASetMaxStep(s->ida, opt->max_step_s), 0.0, err));
    if (s->m->n_roots == 0) return TTBI_OK;
    TRY(ida_check(s, what, IDARootInit(s->ida, s->m->n_roots, root_fn), 0.0, err));
    return ida_check(s, what, IDASetNoInactiveRootWarn(s->ida), 0.0, err);
}

/* Restart IDA at s->t_s from the current y with y' = [v; a] for the new discrete state. */
static ttbi_status restart(ida_run *s, double target_s, ttbi_error *err)
{
    TRY(consistent_yp(s, err));
    stats_total(s, &s->done); /* IDAReInit resets IDA's counters */
    TRY(ida_check(s, "IDAReInit", IDAReInit(s->ida, s->t_s, s->y, s->yp), s->t_s, err));
    TRY(ida_check(s, "IDAReInit", IDASetStopTime(s->ida, target_s), s->t_s, err));
    s->done.n_reinits++;
    s->linear_counters_stale = 1;
    return TTBI_OK;
}

/* The model updates its discrete state from x(t); restart if anything changed. */
static ttbi_status discrete_update(ida_run *s, double target_s, ttbi_error *err)
{
    if (s->m->update_discrete == NULL) return TTBI_OK;
    long changes = s->m->update_discrete(s->m->ctx, s->t_s, N_VGetArrayPointer(s->y));
    return changes > 0 ? restart(s, target_s, err) : TTBI_OK;
}

static ttbi_status root_stop(ida_run *s, double target_s, ttbi_error *err)
{
    TRY(ida_check(s, "IDAGetRootInfo", IDAGetRootInfo(s->ida, s->roots_found), s->t_s, err));
    for (int i = 0; i < s->m->n_roots; i++) s->done.n_roots_found += s->roots_found[i] != 0;
    if (s->t_s - s->last_event_s <= EVENT_SEPARATION_REL * fmax(1.0, fabs(s->t_s))) {
        if (++s->n_events_without_progress >= MAX_EVENTS_WITHOUT_PROGRESS) {
            error_set(err, NULL, 0, 0, "ida: %d discrete events without progress at t = %.12g s "
                      "(the discrete state chatters)", s->n_events_without_progress, s->t_s);
            return TTBI_ERR_SOLVER;
        }
    } else {
        s->n_events_without_progress = 0;
    }
    s->last_event_s = s->t_s;
    return discrete_update(s, target_s, err);
}

/* IDA cannot start a step to a tout within its roundoff of t: that target is reached. */
static int reached(double t_s, double target_s)
{
    return fabs(target_s - t_s) <= 8.0 * DBL_EPSILON * (fabs(t_s) + fabs(target_s));
}

/* Integrate to target_s exactly (IDASetStopTime), stopping at every root on the way. */
static ttbi_status advance_to(ida_run *s, double target_s, ttbi_error *err)
{
    TRY(ida_check(s, "IDASetStopTime", IDASetStopTime(s->ida, target_s), s->t_s, err));
    while (!reached(s->t_s, target_s)) {
        realtype t_ret = s->t_s;
        int flag = IDASolve(s->ida, target_s, &t_ret, s->y, s->yp, IDA_NORMAL);
        s->linear_counters_stale = 0;
        if (flag < 0) return ida_failure(s, "IDASolve", flag, t_ret, err);
        s->t_s = t_ret;
        if (flag != IDA_ROOT_RETURN) break; /* IDA_TSTOP_RETURN or IDA_SUCCESS: at target */
        TRY(root_stop(s, target_s, err));
    }
    s->t_s = target_s;
    return TTBI_OK;
}

static ttbi_status emit(ida_run *s, ida_output_fn output, void *user, ttbi_error *err)
{
    if (output == NULL) return TTBI_OK;
    const double *y = N_VGetArrayPointer(s->y), *yp = N_VGetArrayPointer(s->yp);
    if (output(user, s->t_s, y, y + s->n, yp + s->n) == 0) return TTBI_OK;
    error_set(err, NULL, 0, 0, "ida: cancelled by the output callback at t = %.9g s", s->t_s);
    return TTBI_ERR_CANCELLED;
}

/* Outputs at k·dt while clearly before t_end, then at t_end itself. */
static ttbi_status run(ida_run *s, double t_end_s, double output_dt_s, ida_output_fn output,
                       void *user, ttbi_error *err)
{
    TRY(emit(s, output, user, err));
    for (long k = 1; s->t_s < t_end_s; k++) {
        double target_s = (double)k * output_dt_s;
        int last = target_s >= t_end_s - 1e-9 * output_dt_s;
        if (last) target_s = t_end_s;
        TRY(discrete_update(s, target_s, err));
        TRY(advance_to(s, target_s, err));
        TRY(emit(s, output, user, err));
    }
    return TTBI_OK;
}

static void run_free(ida_run *s)
{
    if (s->ida) IDAFree(&s->ida);
    if (s->LS) SUNLinSolFree(s->LS);
    if (s->J) SUNMatDestroy(s->J);
    if (s->y) N_VDestroy(s->y);
    if (s->yp) N_VDestroy(s->yp);
    if (s->sun) SUNContext_Free(&s->sun);
    klu_solver_free(&s->mass);
    free(s->F_N);
    free(s->b_N);
    free(s->roots_found);
}

/* The work arrays, the mass factors, SUNDIALS and IDA, then the integration (s is released by
 * the caller, run_free). */
static ttbi_status integrate(ida_run *s, const double *x0, const double *v0, double t_end_s,
                             double output_dt_s, const ida_options *opt, ida_output_fn output,
                             void *user, ttbi_error *err)
{
    if (!s->F_N || !s->b_N || !s->roots_found) return error_nomem(err, "ida: the work arrays");
    TRY(mass_factor(s, err));
    TRY(sundials_create(s, err));
    TRY(initial_state(s, x0, v0, err));
    TRY(ida_configure(s, opt, err));
    return run(s, t_end_s, output_dt_s, output, user, err);
}

ttbi_status ida_integrate(const ida_model *m, const double *x0, const double *v0, double t_end_s,
                          double output_dt_s, const ida_options *opt, ida_output_fn output,
                          void *user, ida_stats *stats, ttbi_error *err)
{
    const double start_s = clock_monotonic_s();
    ida_stats local;
    if (stats == NULL) stats = &local;
    memset(stats, 0, sizeof *stats);
    TRY(check_arguments(m, x0, v0, t_end_s, output_dt_s, opt, err));
    ida_run s;
    memset(&s, 0, sizeof s);
    s.m = m;
    s.n = m->n;
    s.F_N = malloc((size_t)m->n * sizeof *s.F_N);
    s.b_N = malloc((size_t)m->n * sizeof *s.b_N);
    s.roots_found = calloc((size_t)m->n_roots + 1, sizeof *s.roots_found);
    s.last_event_s = -INFINITY;
    ttbi_status status = integrate(&s, x0, v0, t_end_s, output_dt_s, opt, output, user, err);
    stats_total(&s, stats);
    stats->wall_time_s = clock_monotonic_s() - start_s;
    run_free(&s);
    return status;
}
