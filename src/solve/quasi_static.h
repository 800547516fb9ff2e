/*
 * quasi_static.h — the train moved quasi-statically along its run (internal; README "Code checks"):
 * a static solve K u = F per train position with the same assembled matrices (no inertia, no
 * damping, no irregularity), for the static peak displacement of each span.
 */
#ifndef TTBI_QUASI_STATIC_H
#define TTBI_QUASI_STATIC_H

#include "output/checks.h"
#include "solve/klu_solver.h"

/* Fill out->spans[].static_* (and x_begin_m, x_end_m, n_spans, n_static_positions): the train at
 * t = 0, step_s, 2 step_s, … up to s->t_end_s (and at t_end_s); solver: rcond_min and
 * max_contact_iterations.  s is not changed: the sweep moves a scratch copy of its train
 * (system_scratch_create). */
ttbi_status quasi_static_spans(const coupled_system *s, const double *span_m, int n_spans,
                               double step_s, const case_solver *solver, checks_results *out,
                               ttbi_error *err);

#endif
