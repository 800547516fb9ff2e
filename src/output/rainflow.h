/*
 * rainflow.h — rainflow cycle counting of a history (internal; src/MODEL.md "Fatigue"):
 * ASTM E1049-85 §5.4.4, the three-point method, on the history's turning points.  Pure
 * functions on caller arrays: nothing is allocated.
 */
#ifndef TTBI_RAINFLOW_H
#define TTBI_RAINFLOW_H

#include <stddef.h>

#include "ttbi.h"

/* Reduce x[0..n) in place to its turning points (the first and the last value, and every peak
 * and valley between them; a repeated equal value counts once, a plateau is one point) and
 * return their number k <= n.  The values must not be NaN. */
size_t rainflow_reduce(double *x, size_t n);

/* Turn the k turning points of one period of a periodic history (the period wraps from the last
 * value to the first) into the open history that closes every cycle: rotated to start at the
 * point of largest |value|, that point appended again at the end (tp has room for k + 1), and
 * reduced again (the wrap may join two runs into one).  Returns the new count (<= k + 1). */
size_t rainflow_close_period(double *tp, size_t k);

/* Count the cycles of the k turning points tp (consumed: tp is the counting stack) by the
 * three-point rule: with Y the range before the most recent range X, X >= Y counts Y as a full
 * cycle and discards its two points, unless Y holds the starting point (the oldest point left),
 * which counts Y as a half cycle and discards that point (closed = 0; with closed = 1, for
 * rainflow_close_period's history, Y is then a full cycle too).  The ranges left at the end (the
 * residue) are half cycles.  Writes the first max_cycles cycles into cycles (may be NULL with
 * max_cycles 0) in the order they are counted and returns the number of cycles, at most k - 1
 * (0 for k < 2). */
size_t rainflow_count(double *tp, size_t k, int closed, ttbi_cycle *cycles, size_t max_cycles);

/* Bin n cycles by range and mean: counts[i·n_mean_bins + j] (zeroed first) sums the counts of
 * the cycles with range in [i·range_width, (i+1)·range_width) and mean in
 * [mean_origin + j·mean_width, mean_origin + (j+1)·mean_width); with n_mean_bins 1 every mean is
 * in bin 0 (mean_origin and mean_width unused).  Returns the sum of the counts of the cycles off
 * the grid.  Widths > 0 and finite. */
double rainflow_histogram(const ttbi_cycle *cycles, size_t n, double range_width,
                          double mean_origin, double mean_width, size_t n_range_bins,
                          size_t n_mean_bins, double *counts);

#endif
