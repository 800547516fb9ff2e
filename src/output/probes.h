/*
 * probes.h — named outputs of a run (internal): bridge and rail response at a position, contact
 * forces, car body and bogie motion; their extremes; an optional low-pass filter for
 * accelerations (src/MODEL.md "Integration": EN 1990 A2 judges deck acceleration up to a
 * cut-off).
 */
#ifndef TTBI_PROBES_H
#define TTBI_PROBES_H

#include "assemble/system.h"
#include "output/lowpass.h"

typedef struct {
    const case_probe *spec;
    char column[CASE_NAME_MAX + 8]; /* name with the unit, e.g. "bridge_midspan_disp_m" */
    const char *unit;               /* "m", "m/s", "m/s^2", "N", "N m", "Pa" */
    long wheel;                     /* contact force: global wheel index */
    idx_t dof;                      /* car body / bogie: global DOF */
    lowpass filter;
    double max, min, abs_max, t_abs_max_s;
    long n_samples;
} probe;

/* Resolve every probe of the case in the system; sample_dt_s is the output interval. */
void probes_init(probe *p, const case_outputs *out, const coupled_system *s, double sample_dt_s);
/* Evaluate probe p on state (x, v, a), filter it, record its extremes at time t, return it. */
double probe_sample(probe *p, const coupled_system *s, const double *x, const double *v,
                    const double *a, double t_s);

#endif
