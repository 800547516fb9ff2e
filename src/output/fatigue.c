/*
 * fatigue.c — the public fatigue functions of ttbi.h (README "Embedding"; src/MODEL.md
 * "Fatigue"): their arguments checked, then rainflow.c's counting and histogram.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/error.h"
#include "output/rainflow.h"

static ttbi_status input_error(ttbi_error *err, const char *fmt, const char *fn, const char *what)
{
    error_set(err, NULL, 0, 0, fmt, fn, what);
    return TTBI_ERR_INPUT;
}

static ttbi_status check_history(const double *x, size_t n, ttbi_error *err)
{
    for (size_t i = 0; i < n; i++)
        if (isnan(x[i])) {
            error_set(err, NULL, 0, 0, "ttbi_rainflow: x[%zu] is NaN; expected a number", i);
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
