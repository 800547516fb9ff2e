/*
 * ride.h — the car bodies' ride over the bridge (internal; README "Code checks"): the peak vertical
 * acceleration of every car body while its centre is on the bridge, and that acceleration kept
 * anti-aliased and decimated to at least 200 Hz (a few thousand values per car body, not the
 * history of the run), for Sperling's index at the end (sperling.h).
 */
#ifndef TTBI_RIDE_H
#define TTBI_RIDE_H

#include "output/probes.h"

enum { RIDE_RATE_HZ = 200 };          /* at least this sample rate for the Sperling records */
#define RIDE_ANTI_ALIAS_HZ 40.0       /* the upper end of the Sperling band */

typedef struct {
    int n_bodies;                 /* wagons (vehicles with a car body) */
    int *vehicle;                 /* vehicle index of each */
    idx_t *dof;                   /* its v_c DOF */
    double *offset_m;             /* car-body centre relative to its front wheel */
    long *front_wheel;            /* global index of its front wheel */
    double girder_length_m;
    double *acc_peak_m_s2, *t_acc_peak_s, *x_acc_peak_m; /* |v̈_c| on the bridge */
    lowpass *filters;             /* anti-alias filters, one per car body */
    long decimation;              /* keep every decimation-th output sample */
    double record_dt_s;
    long capacity;                /* samples per car body */
    double *records;              /* n_bodies × capacity */
    long *n_recorded;
    double *t_first_s;            /* time of each record's first sample */
    long n_samples;
} ride_record;

ttbi_status ride_create(ride_record *r, const coupled_system *s, double sample_dt_s,
                        ttbi_error *err);
void ride_free(ride_record *r);
void ride_reset(ride_record *r, double sample_dt_s);
/* One output step (acceleration a at t_s): O(car bodies), no allocation. */
void ride_sample(ride_record *r, const coupled_system *s, const double *a, double t_s);

/* The largest Sperling index over car bodies and windows of window_s (the last window ends at
 * the record's end; a record shorter than a window is one window); *body and *t_s say whose and
 * when the window starts.  0 with *body = −1 without car bodies on the bridge. */
double ride_sperling_max(const ride_record *r, double window_s, int *body, double *t_s);

#endif
