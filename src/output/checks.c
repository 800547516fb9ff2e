/*
 * checks.c — the code checks of a run (README "Code checks"; cases/README.md "checks" cites each
 * limit):
 *   deck acceleration: the peak over every girder node of |v̈| low-passed at max(30 Hz, 1.5 f1,
 *     f3) (EN 1990 A2.4.4.2.1(4)P) against 3.5 m/s² (ballasted) or 5 m/s² (direct fastening);
 *   wheel-load reduction ΔP/P = (P_static − P_min) / P_static over every wheel on the bridge,
 *     against 0.6 (GB 5599), and contact loss (wheel-output-steps out of contact, limit 0);
 *   car-body vertical acceleration (0.7 g) and Sperling's index (4.25) of the car bodies on the
 *     bridge (GB 5599, freight wagons).
 * margin = (limit − value) / limit; pass = value ≤ limit.
 */
#include "output/checks.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

double checks_en1990_cutoff_Hz(double f1_Hz, double f3_Hz)
{
    double fc = 30.0;
    if (1.5 * f1_Hz > fc) fc = 1.5 * f1_Hz;
    if (f3_Hz > fc) fc = f3_Hz;
    return fc;
}

static double or_default(double value, double fallback)
{
    return value > 0.0 ? value : fallback;
}

static check_result *add(checks_results *out, const char *name, const char *unit,
                         const char *source, double value, double limit)
{
    check_result *c = &out->checks[out->n_checks++];
    memset(c, 0, sizeof *c);
    c->name = name;
    c->unit = unit;
    c->source = source;
    c->value = value;
    c->limit = limit;
    c->margin = limit != 0.0 ? (limit - value) / limit : NAN;
    c->pass = value <= limit;
    c->x_m = c->t_s = NAN;
    return c;
}

static void deck_acceleration(checks_results *out, const case_checks *k, const run_envelope *e)
{
    long at = -1;
    for (long i = 0; i < e->n_nodes; i++)
        if (at < 0 || e->acc_lp_peak_m_s2[i] > e->acc_lp_peak_m_s2[at]) at = i;
    if (at < 0 || e->n_samples == 0) return;
    int direct = k->deck == DECK_DIRECT_FASTENING;
    double code = direct ? CHECK_DEFAULT_DECK_DIRECT_M_S2 : CHECK_DEFAULT_DECK_BALLASTED_M_S2;
    const char *source = k->deck_acceleration_m_s2 > 0.0
                             ? "the case (checks.deck_acceleration_m_s2)"
                         : direct ? "EN 1990 A2.4.4.2.1(4)P, direct fastening"
                                  : "EN 1990 A2.4.4.2.1(4)P, ballasted track";
    check_result *c = add(out, "deck_acceleration", "m/s^2", source, e->acc_lp_peak_m_s2[at],
                          or_default(k->deck_acceleration_m_s2, code));
    c->x_m = e->x_m[at];
    c->t_s = e->t_acc_lp_peak_s[at];
    snprintf(c->where, sizeof c->where, "girder node at x = %.3f m, low-passed at %.4g Hz",
             c->x_m, out->filter.cutoff_Hz);
}

static void wheel_unloading(checks_results *out, const case_checks *k, const run_envelope *e,
                            const coupled_system *s)
{
    long at = -1;
    double worst = -INFINITY;
    for (long w = 0; w < e->n_wheels; w++) {
        if (!isfinite(e->force_min_N[w]) || !(e->P_static_N[w] > 0.0)) continue;
        double r = (e->P_static_N[w] - e->force_min_N[w]) / e->P_static_N[w];
        if (r > worst) {
            worst = r;
            at = w;
        }
    }
    if (at < 0) return;
    const wheel_state *ws = &s->wheels[at];
    check_result *c = add(out, "wheel_unloading", "", "GB 5599 (wheel-load reduction rate)", worst,
                          or_default(k->wheel_unloading, CHECK_DEFAULT_WHEEL_UNLOADING));
    c->x_m = e->x_force_min_m[at];
    c->t_s = e->t_force_min_s[at];
    snprintf(c->where, sizeof c->where, "wagon %d wheel %d (P_static %.6g N, P_min %.6g N)",
             ws->vehicle + 1, ws->local + 1, e->P_static_N[at], e->force_min_N[at]);
    c = add(out, "contact_loss", "wheel-steps", "no loss of wheel-rail contact",
            (double)e->n_loss_steps, 0.0);
    if (e->loss_wheel < 0) {
        snprintf(c->where, sizeof c->where, "none");
        return;
    }
    c->x_m = e->x_loss_m;
    c->t_s = e->t_loss_s;
    snprintf(c->where, sizeof c->where, "first: wagon %d wheel %d",
             s->wheels[e->loss_wheel].vehicle + 1, s->wheels[e->loss_wheel].local + 1);
}

static const char *sperling_grade(double W)
{
    return W < 3.5 ? "excellent (< 3.5)" : W < 4.0 ? "good (< 4.0)"
           : W <= 4.25 ? "acceptable (<= 4.25)" : "beyond acceptable (> 4.25)";
}

static void car_bodies(checks_results *out, const case_checks *k, const ride_record *r)
{
    int at = -1;
    for (int b = 0; b < r->n_bodies; b++)
        if (!isnan(r->t_acc_peak_s[b]) && (at < 0 || r->acc_peak_m_s2[b] > r->acc_peak_m_s2[at]))
            at = b;
    if (at < 0) return;
    check_result *c = add(out, "car_body_acceleration", "m/s^2",
                          "GB 5599, freight wagons, vertical 0.7 g", r->acc_peak_m_s2[at],
                          or_default(k->car_body_acceleration_m_s2, CHECK_DEFAULT_CAR_BODY_M_S2));
    c->x_m = r->x_acc_peak_m[at];
    c->t_s = r->t_acc_peak_s[at];
    snprintf(c->where, sizeof c->where, "car body of wagon %d", r->vehicle[at] + 1);
    int body;
    double t_s;
    double window_s = or_default(k->sperling_window_s, CHECK_DEFAULT_SPERLING_WINDOW_S);
    double W = ride_sperling_max(r, window_s, &body, &t_s);
    if (body < 0) return;
    c = add(out, "sperling", "", "GB 5599, freight wagons (Sperling index)", W,
            or_default(k->sperling, CHECK_DEFAULT_SPERLING));
    c->t_s = t_s;
    snprintf(c->where, sizeof c->where, "car body of wagon %d, %.3g s window from t; %s",
             r->vehicle[body] + 1, window_s, sperling_grade(W));
}

void checks_evaluate(checks_results *out, const case_checks *limits, const run_envelope *e,
                     const ride_record *r, const coupled_system *s)
{
    out->n_checks = 0;
    deck_acceleration(out, limits, e);
    wheel_unloading(out, limits, e, s);
    car_bodies(out, limits, r);
}

void checks_span_dynamic(checks_results *out, const run_envelope *e)
{
    for (int j = 0; j < out->n_spans; j++) {
        span_daf *sp = &out->spans[j];
        sp->dynamic_m = -INFINITY;
        for (long i = 0; i < e->n_nodes; i++) {
            double x = e->x_m[i];
            if (x < sp->x_begin_m - 1e-9 || x > sp->x_end_m + 1e-9) continue;
            if (e->disp_max_m[i] > sp->dynamic_m) {
                sp->dynamic_m = e->disp_max_m[i];
                sp->x_dynamic_m = x;
                sp->t_dynamic_s = e->t_disp_max_s[i];
            }
        }
        sp->daf = sp->static_m > 0.0 ? sp->dynamic_m / sp->static_m : NAN;
    }
}

/* A number, or .nan (YAML) where it does not apply. */
static void write_number(FILE *f, const char *key, double v, const char *format)
{
    fprintf(f, "%s: ", key);
    if (isfinite(v)) fprintf(f, format, v);
    else fprintf(f, ".nan");
}

void checks_write_yaml(FILE *f, const checks_results *r)
{
    fprintf(f, "deck_filter:  # EN 1990 A2.4.4.2.1: max(30 Hz, 1.5 f1, f3), vertical modes\n");
    write_number(f, "  f1_Hz", r->filter.f1_Hz, "%.6g");
    write_number(f, "\n  f3_Hz", r->filter.f3_Hz, "%.6g");
    fprintf(f, "\n  cutoff_Hz: %.6g\n  from_case: %s\n  modes_skipped: %s\n", r->filter.cutoff_Hz,
            r->filter.from_case ? "true" : "false", r->filter.modes_skipped ? "true" : "false");
    if (r->n_spans > 0) {
        fprintf(f, "dynamic_amplification:  # peak dynamic / peak quasi-static displacement per "
                   "span\n  static_positions: %ld\n  static_time_s: %.6f\n  spans:\n",
                r->n_static_positions, r->time_static_s);
        for (int j = 0; j < r->n_spans; j++) {
            const span_daf *sp = &r->spans[j];
            fprintf(f, "    - {span: %d, x_begin_m: %.6g, x_end_m: %.6g, dynamic_m: %.9e, "
                       "x_dynamic_m: %.6g, t_dynamic_s: %.6f,\n       static_m: %.9e, "
                       "x_static_m: %.6g, t_static_s: %.6f, ", j + 1, sp->x_begin_m,
                    sp->x_end_m, sp->dynamic_m, sp->x_dynamic_m, sp->t_dynamic_s, sp->static_m,
                    sp->x_static_m, sp->t_static_s);
            write_number(f, "daf", sp->daf, "%.6f");
            fprintf(f, "}\n");
        }
    }
    if (r->n_checks == 0) return;
    fprintf(f, "checks:\n");
    for (int i = 0; i < r->n_checks; i++) {
        const check_result *c = &r->checks[i];
        fprintf(f, "  %s:\n    value: %.9g\n    limit: %.9g\n", c->name, c->value, c->limit);
        write_number(f, "    margin", c->margin, "%.6f");
        fprintf(f, "\n    pass: %s\n    unit: \"%s\"\n    source: \"%s\"\n    where: \"%s\"\n",
                c->pass ? "true" : "false", c->unit, c->source, c->where);
        write_number(f, "    x_m", c->x_m, "%.6f");
        write_number(f, "\n    t_s", c->t_s, "%.6f");
        fputc('\n', f);
    }
}
