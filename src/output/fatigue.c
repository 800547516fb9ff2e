/*
 * fatigue.c — the public fatigue functions of ttbi.h (README "Embedding"; src/MODEL.md
 * "Fatigue"): their arguments checked, then rainflow.c's counting and histogram.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/error.h"
#include "output/rainflow.h"
#include "output/sn_curve.h"

static ttbi_status input_error(ttbi_error *err, const char *fmt, const char *fn, const char *what)
{
    error_set(err, NULL, 0, 0, fmt, fn, what);
    return TTBI_ERR_INPUT;
}

static ttbi_status check_history(const double *x, size_t n, ttbi_error *err)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(x[i])) {
            error_set(err, NULL, 0, 0, "ttbi_rainflow: x[%zu] is %g; expected a finite number",
                      i, x[i]);
            return TTBI_ERR_INPUT;
        }
    return TTBI_OK;
}

ttbi_status ttbi_rainflow(const double *x, size_t n, int residue_closed, ttbi_cycle *cycles,
                          size_t max_cycles, size_t *n_cycles, ttbi_error *err)
{
    error_clear(err);
    const char *fn = "ttbi_rainflow";
    if (n_cycles == NULL) return input_error(err, "%s: %s is NULL", fn, "n_cycles");
    *n_cycles = 0;
    if (x == NULL && n > 0) return input_error(err, "%s: %s is NULL", fn, "x");
    if (cycles == NULL && max_cycles > 0) return input_error(err, "%s: %s is NULL", fn, "cycles");
    TRY(check_history(x, n, err));
    if (n < 2) return TTBI_OK;
    double *tp = malloc((n + 1) * sizeof *tp); /* the turning points, then the stack */
    if (tp == NULL) return error_nomem(err, "the turning points of a rainflow count");
    memcpy(tp, x, n * sizeof *tp);
    size_t k = rainflow_reduce(tp, n);
    if (residue_closed) k = rainflow_close_period(tp, k);
    *n_cycles = rainflow_count(tp, k, residue_closed != 0, cycles, max_cycles);
    free(tp);
    if (cycles != NULL && *n_cycles > max_cycles) {
        error_set(err, NULL, 0, 0, "ttbi_rainflow: the history has %zu cycles, max_cycles is "
                  "%zu; expected room for all (at most n - 1 = %zu)", *n_cycles, max_cycles, n - 1);
        return TTBI_ERR_INPUT;
    }
    return TTBI_OK;
}

static int positive_finite(double v)
{
    return v > 0.0 && isfinite(v);
}

ttbi_status ttbi_rainflow_histogram(const ttbi_cycle *cycles, size_t n, double range_width,
                                    double mean_origin, double mean_width, size_t n_range_bins,
                                    size_t n_mean_bins, double *counts, double *off_grid,
                                    ttbi_error *err)
{
    error_clear(err);
    const char *fn = "ttbi_rainflow_histogram";
    if (cycles == NULL && n > 0) return input_error(err, "%s: %s is NULL", fn, "cycles");
    if (counts == NULL) return input_error(err, "%s: %s is NULL", fn, "counts");
    if (n_range_bins == 0 || n_mean_bins == 0)
        return input_error(err, "%s: %s is 0; expected at least one bin each", fn,
                           n_range_bins == 0 ? "n_range_bins" : "n_mean_bins");
    if (!positive_finite(range_width)) {
        error_set(err, NULL, 0, 0, "%s: range_width is %g; expected a positive finite width", fn,
                  range_width);
        return TTBI_ERR_INPUT;
    }
    if (n_mean_bins > 1 && (!positive_finite(mean_width) || !isfinite(mean_origin))) {
        error_set(err, NULL, 0, 0, "%s: mean_origin is %g and mean_width %g; expected a finite "
                  "origin and a positive finite width", fn, mean_origin, mean_width);
        return TTBI_ERR_INPUT;
    }
    double off = rainflow_histogram(cycles, n, range_width, mean_origin, mean_width,
                                    n_range_bins, n_mean_bins, counts);
    if (off_grid != NULL) *off_grid = off;
    return TTBI_OK;
}

ttbi_status ttbi_sn_curve_en1993(double detail_category_MPa, double gamma_Ff, double gamma_Mf,
                                 ttbi_sn_curve *out, ttbi_error *err)
{
    error_clear(err);
    const char *fn = "ttbi_sn_curve_en1993";
    if (out == NULL) return input_error(err, "%s: %s is NULL", fn, "out");
    if (!positive_finite(detail_category_MPa)) {
        error_set(err, NULL, 0, 0, "%s: detail_category_MPa is %g; expected a positive finite "
                  "detail category in MPa (EN 1993-1-9 Tables 8.1-8.10: 36 to 160)", fn,
                  detail_category_MPa);
        return TTBI_ERR_INPUT;
    }
    ttbi_sn_curve c = sn_curve_en1993(detail_category_MPa * 1e6, gamma_Ff, gamma_Mf);
    TRY(sn_curve_check(&c, fn, err));
    *out = c;
    return TTBI_OK;
}

/* Cycle i of a Miner sum: a finite range >= 0 and a finite count >= 0. */
static ttbi_status check_cycle(const ttbi_cycle *c, size_t i, ttbi_error *err)
{
    const char *fn = "ttbi_miner_damage";
    if (!(c->range >= 0.0 && isfinite(c->range))) {
        error_set(err, NULL, 0, 0, "%s: cycles[%zu].range is %g; expected a finite range >= 0 "
                  "in Pa", fn, i, c->range);
        return TTBI_ERR_INPUT;
    }
    if (!(c->count >= 0.0 && isfinite(c->count))) {
        error_set(err, NULL, 0, 0, "%s: cycles[%zu].count is %g; expected a finite count >= 0 "
                  "(1 or 0.5 from ttbi_rainflow)", fn, i, c->count);
        return TTBI_ERR_INPUT;
    }
    return TTBI_OK;
}

ttbi_status ttbi_sn_cycles_to_failure(const ttbi_sn_curve *c, double range_Pa, double *N_out,
                                      ttbi_error *err)
{
    error_clear(err);
    const char *fn = "ttbi_sn_cycles_to_failure";
    if (c == NULL) return input_error(err, "%s: %s is NULL", fn, "c");
    if (N_out == NULL) return input_error(err, "%s: %s is NULL", fn, "N_out");
    TRY(sn_curve_check(c, fn, err));
    if (!(range_Pa >= 0.0 && isfinite(range_Pa))) {
        error_set(err, NULL, 0, 0, "%s: range_Pa is %g; expected a finite range >= 0", fn,
                  range_Pa);
        return TTBI_ERR_INPUT;
    }
    *N_out = sn_curve_cycles(c, range_Pa);
    return TTBI_OK;
}

ttbi_status ttbi_miner_damage(const ttbi_sn_curve *c, const ttbi_cycle *cycles, size_t n,
                              double *damage, ttbi_error *err)
{
    error_clear(err);
    const char *fn = "ttbi_miner_damage";
    if (c == NULL) return input_error(err, "%s: %s is NULL", fn, "c");
    if (damage == NULL) return input_error(err, "%s: %s is NULL", fn, "damage");
    if (cycles == NULL && n > 0) return input_error(err, "%s: %s is NULL", fn, "cycles");
    TRY(sn_curve_check(c, fn, err));
    for (size_t i = 0; i < n; i++) TRY(check_cycle(&cycles[i], i, err));
    *damage = sn_miner_damage(c, cycles, n);
    return TTBI_OK;
}
