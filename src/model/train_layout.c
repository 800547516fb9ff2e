/*
 * train_layout.c — the vehicles of the consist, their wheels' start positions, the end time of
 * the run, the speed range until then and the stretch of track the irregularity must cover
 * (see train_layout.h).
 */
#include "model/train_layout.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/error.h"
#include "model/bridge_mesh.h"
#include "model/speed_profile.h"

static void place_wheels(const ttbi_case *c, train_layout *t)
{
    double x_ref = t->n_vehicles ? c->train.start_x_m - t->vehicles[0].front_offset_m : 0.0;
    long w = 0;
    if (c->train.n_axles > 0) {
        for (int k = 0; k < c->train.n_axles; k++)
            t->wheel_x0_m[k] = c->train.start_x_m - c->train.axles[k].x_m;
        return;
    }
    for (int k = 0; k < t->n_vehicles; k++) {
        if (k > 0) x_ref -= 0.5 * (t->vehicles[k - 1].length_m + t->vehicles[k].length_m);
        for (int j = 0; j < t->vehicles[k].n_wheels; j++, w++)
            t->wheel_x0_m[w] = x_ref + t->vehicles[k].wheels[j].offset_m;
    }
}

/* The key that makes the speed vary, for messages: "train.acceleration_m_s2". */
static const char *speed_key(const case_train *tr)
{
    if (tr->speed_kind == SPEED_ACCELERATION) return "train.acceleration_m_s2";
    return tr->speed_profile_file[0] != '\0' ? "train.speed_profile_file" : "train.speed_profile";
}

/* An input error at that key: its line and column in the case file, or the override that gave
 * it (as the case reader locates them, cases/README.md "Errors"). */
static ttbi_status speed_error(const ttbi_case *c, ttbi_error *err, const char *fmt, ...)
    TTBI_PRINTF(3, 4);
static ttbi_status speed_error(const ttbi_case *c, ttbi_error *err, const char *fmt, ...)
{
    const case_train *tr = &c->train;
    char what[768];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    if (tr->speed_origin[0] != '\0')
        error_set(err, "--set", 0, 0, "%s: %s", tr->speed_origin, what);
    else
        error_set(err, c->path, tr->speed_line, tr->speed_column, "%s: %s", speed_key(tr), what);
    return TTBI_ERR_INPUT;
}

/* A train that stops before the run ends: it would never leave the bridge. */
static ttbi_status check_no_stop(const ttbi_case *c, const train_layout *t, double x_last_m,
                                 ttbi_error *err)
{
    const case_train *tr = &c->train;
    double t_stop_s = speed_profile_stop_s(tr);
    if (isfinite(t->t_end_s) && t_stop_s > t->t_end_s) return TTBI_OK;
    double s_m = speed_profile_distance_m(tr, t_stop_s);
    return speed_error(c, err, "the speed reaches 0 at t = %g s, the front axle at x = %g m and "
                       "the last at x = %g m, before the run ends (%s); expected a speed > 0 "
                       "until the last axle is past the bridge", t_stop_s, tr->start_x_m + s_m,
                       x_last_m + s_m, c->solver.end == END_TIME
                                           ? "solver.t_end_s"
                                           : "the last axle past_bridge_m beyond the girder");
}

/* One element per step at the highest speed (the case's rule checks the initial one). */
static ttbi_status check_step(const ttbi_case *c, const train_layout *t, ttbi_error *err)
{
    const char *key = c->track.present ? "track.element_length_m" : "bridge.element_length_m";
    double element_m = c->track.present ? c->track.element_length_m : c->bridge.element_length_m;
    double step_m = t->speed_max_m_s * c->solver.dt_s;
    if (step_m <= element_m) return TTBI_OK;
    return speed_error(c, err, "at its highest speed, %g m/s, a step of solver.dt_s = %g s "
                       "moves a wheel %g m, more than one element (%s %g m); expected dt_s <= "
                       "%g s", t->speed_max_m_s, c->solver.dt_s, step_m, key, element_m,
                       element_m / t->speed_max_m_s);
}

/* End time: given, or when the last wheel is past_bridge_m beyond the girder; the speed range
 * until then. */
static ttbi_status end_time(const ttbi_case *c, train_layout *t, ttbi_error *err)
{
    double L = case_girder_length_m(c);
    double x_last = t->n_wheels ? t->wheel_x0_m[t->n_wheels - 1] : c->train.start_x_m;
    t->t_end_s = c->solver.end == END_TIME
                     ? c->solver.t_end_s
                     : speed_profile_time_s(&c->train, L + c->solver.past_bridge_m - x_last);
    if (c->train.speed_kind != SPEED_CONSTANT) TRY(check_no_stop(c, t, x_last, err));
    if (t->t_end_s < 0.0) t->t_end_s = 0.0;
    t->n_steps = (long)ceil(t->t_end_s / c->solver.dt_s - 1e-9);
    speed_profile_range(&c->train, t->t_end_s, &t->speed_min_m_s, &t->speed_max_m_s);
    return c->train.speed_kind != SPEED_CONSTANT ? check_step(c, t, err) : TTBI_OK;
}

/* The vehicle models: the consist's, or a moving force per axle. */
static void build_vehicles(const ttbi_case *c, train_layout *t)
{
    for (int k = 0; k < t->n_vehicles; k++) {
        case_vehicle_type axle = {.kind = VEHICLE_MOVING_FORCE};
        if (c->train.n_axles > 0) axle.force_N = c->train.axles[k].load_N;
        const case_vehicle_type *type = c->train.n_axles > 0 ? &axle : case_vehicle_of(c, k);
        vehicle_model_build(type, c->train.gravity_m_s2, &t->vehicles[k]);
        t->n_wheels += t->vehicles[k].n_wheels;
    }
}

ttbi_status train_layout_build(const ttbi_case *c, train_layout *t, ttbi_error *err)
{
    memset(t, 0, sizeof *t);
    int n = c->train.n_axles > 0 ? c->train.n_axles : case_vehicle_count(c);
    t->vehicles = calloc((size_t)(n ? n : 1), sizeof *t->vehicles);
    if (t->vehicles == NULL) return error_nomem(err, "the vehicle models");
    t->n_vehicles = n;
    build_vehicles(c, t);
    t->wheel_x0_m = calloc((size_t)(t->n_wheels ? t->n_wheels : 1), sizeof *t->wheel_x0_m);
    if (t->wheel_x0_m == NULL) {
        train_layout_free(t);
        return error_nomem(err, "the wheel positions");
    }
    place_wheels(c, t);
    ttbi_status status = end_time(c, t, err);
    if (status != TTBI_OK) train_layout_free(t);
    return status;
}

void train_layout_free(train_layout *t)
{
    free(t->vehicles);
    free(t->wheel_x0_m);
    memset(t, 0, sizeof *t);
}

ttbi_status train_irregularity(const ttbi_case *c, const train_layout *t, const track_mesh *track,
                               irregularity **out, ttbi_error *err)
{
    double lo = track->x_begin_m, hi = track->x_end_m;
    for (long k = 0; k < t->n_wheels; k++) {
        lo = fmin(lo, t->wheel_x0_m[k]);
        hi = fmax(hi, t->wheel_x0_m[k] + speed_profile_distance_m(&c->train, t->t_end_s));
    }
    return irregularity_create(&c->irregularity, lo - 1.0, hi + 1.0, out, err);
}
