/*
 * sprung_mass_run.h — the Yang & Yau (1997) sprung mass (reference_beam.h, item 3) run through
 * the solver over a simply supported beam, whatever the bridge model (frame elements or modes),
 * for comparison with ref_sprung_mass_peaks_compute.
 */
#ifndef TTBI_TEST_SPRUNG_MASS_RUN_H
#define TTBI_TEST_SPRUNG_MASS_RUN_H

#include "case/case.h"
#include "reference_beam.h"

typedef struct {
    double w_mid_m;    /* max |w(L/2, t)| of the girder [m] */
    double z_acc_m_s2; /* max |z''(t)| of the mass [m/s²] */
} sprung_mass_run_peaks;

/* c's bridge (span p->L_m) and time step as given; its train replaced by the sprung mass of p
 * entering at x = 0 at p's speed under p's gravity, the run ending as it leaves (t = L/v), from
 * the static equilibrium: the peaks over every step (cmocka assertion on a failure). */
sprung_mass_run_peaks sprung_mass_run(ttbi_case *c, const ref_sprung_mass_params *p);

#endif
