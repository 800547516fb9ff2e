/*
 * beam_run.h — a crossing of a simply supported beam run through the solver step by step, from
 * the static equilibrium, whatever the bridge model (frame elements or modes): its peaks, for
 * comparison with the references of reference_beam.h (Frýba's series, the Yang & Yau sprung mass).
 */
#ifndef TTBI_TEST_BEAM_RUN_H
#define TTBI_TEST_BEAM_RUN_H

#include "case/case.h"
#include "reference_beam.h"

typedef struct {
    double w_m;              /* max |w(x, t)| of the girder [m] */
    double w_acc_m_s2;       /* max |ẅ(x, t)| of the girder [m/s²] */
    double vehicle_acc_m_s2; /* max |acceleration| of the first vehicle's first DOF [m/s²]; 0
                              * without one (a moving force) */
} beam_run_peaks;

/* c run to its end: the peaks over every step, the girder's at x_m (cmocka assertion on a
 * failure). */
beam_run_peaks beam_run(const ttbi_case *c, double x_m);

/* c's bridge (span p->L_m) and time step as given; its train replaced by the sprung mass of p
 * entering at x = 0 at p's speed under p's gravity, the run ending as it leaves (t = L/v): the
 * peaks at mid-span (vehicle_acc_m_s2: the mass's z''). */
beam_run_peaks sprung_mass_run(ttbi_case *c, const ref_sprung_mass_params *p);

#endif
