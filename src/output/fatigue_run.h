/*
 * fatigue_run.h — the fatigue block of a case in a run (internal; src/MODEL.md "Fatigue",
 * cases/README.md "fatigue"): the turning points of each listed stress probe's history as it is
 * sampled, and at the end of a complete run its rainflow cycles (rainflow.h, residue as half
 * cycles), largest range and Miner damage (sn_curve.h); DIR/cycles.csv and summary.yaml's
 * fatigue: section.
 */
#ifndef TTBI_FATIGUE_RUN_H
#define TTBI_FATIGUE_RUN_H

#include <stdio.h>

#include "output/probes.h"

typedef struct {
    int probe;                   /* index into the case's probes */
    double *tp;                  /* turning points of the history so far */
    size_t n_tp, cap;
    ttbi_cycle *cycles;          /* after fatigue_run_finish */
    size_t n_cycles;
    double full_cycles, half_cycles, max_range_Pa, damage;
} fatigue_track;

typedef struct {
    const case_fatigue *spec;    /* NULL or not present: no fatigue */
    ttbi_sn_curve curve;
    fatigue_track tracks[CASE_MAX_PROBES];
    int n_tracks;
    int finished;                /* the results of a complete run are there */
} fatigue_run;

/* Empty (before a run); frees what an earlier run kept. */
void fatigue_run_reset(fatigue_run *f, const case_fatigue *spec);
void fatigue_run_free(fatigue_run *f);
/* An output step: the probes' values (all of them, in case order).  TTBI_ERR_NOMEM. */
ttbi_status fatigue_run_sample(fatigue_run *f, const double *values, ttbi_error *err);
/* The counting and the damage at the end of a complete run. */
ttbi_status fatigue_run_finish(fatigue_run *f, ttbi_error *err);
/* DIR/cycles.csv: per probe the nonzero bins of the range–mean histogram. */
ttbi_status fatigue_run_write_cycles(const fatigue_run *f, const probe *probes, const char *dir,
                                     ttbi_error *err);
/* summary.yaml's fatigue: section. */
void fatigue_run_write_yaml(FILE *out, const fatigue_run *f, const probe *probes);

#endif
