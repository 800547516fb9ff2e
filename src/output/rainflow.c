/*
 * rainflow.c — rainflow counting, ASTM E1049-85 §5.4.4 (src/MODEL.md "Fatigue"):
 *   1. the history is reduced to its turning points (peaks and valleys);
 *   2. the three-point rule: X = |s[d−1] − s[d−2]| the most recent range, Y = |s[d−2] − s[d−3]|
 *      the one before; X < Y: read the next point; X >= Y: if Y holds the starting point S
 *      (the oldest point left, s[0]), Y is a half cycle and S is discarded, else Y is a full
 *      cycle and both its points are discarded; then compare again;
 *   3. the ranges left (the residue) are half cycles.
 * A cycle's range is |peak − valley|, its mean (peak + valley)/2.  The points not discarded
 * never outnumber the points read, so the stack lives in the array being read.
 * A periodic history is counted as repeated: started and ended at its largest |value|, which
 * nothing exceeds, every cycle closes (a full cycle) and no residue is left.
 */
#include "output/rainflow.h"

#include <math.h>

size_t rainflow_reduce(double *x, size_t n)
{
    size_t k = 0;
    for (size_t i = 0; i < n; i++) {
        if (k > 0 && x[i] == x[k - 1]) continue;             /* a repeated value */
        if (k > 1 && (x[k - 1] > x[k - 2]) == (x[i] > x[k - 1]))
            x[k - 1] = x[i];                                 /* the run goes on */
        else
            x[k++] = x[i];
    }
    return k;
}

static void reverse(double *a, size_t n)
{
    for (size_t i = 0; i < n / 2; i++) {
        double t = a[i];
        a[i] = a[n - 1 - i];
        a[n - 1 - i] = t;
    }
}

size_t rainflow_close_period(double *tp, size_t k)
{
    if (k == 0) return 0;
    size_t j = 0;
    for (size_t i = 1; i < k; i++)
        if (fabs(tp[i]) > fabs(tp[j])) j = i;
    reverse(tp, j); /* rotate left by j: three reversals */
    reverse(tp + j, k - j);
    reverse(tp, k);
    tp[k] = tp[0];
    return rainflow_reduce(tp, k + 1);
}

/* The counted cycles: the first max of them stored, all of them counted. */
typedef struct {
    ttbi_cycle *cycles;
    size_t max, n;
} cycle_sink;

static void emit(cycle_sink *sink, double a, double b, double count)
{
    if (sink->n < sink->max)
        sink->cycles[sink->n] = (ttbi_cycle){.range = fabs(a - b), .mean = 0.5 * (a + b),
                                             .count = count};
    sink->n++;
}

size_t rainflow_count(double *tp, size_t k, int closed, ttbi_cycle *cycles, size_t max_cycles)
{
    cycle_sink sink = {.cycles = cycles, .max = cycles != NULL ? max_cycles : 0, .n = 0};
    double *s = tp; /* s[0..d) the points not discarded; d <= i + 1 */
    size_t d = 0;
    for (size_t i = 0; i < k; i++) {
        s[d++] = tp[i];
        while (d >= 3 && fabs(s[d - 1] - s[d - 2]) >= fabs(s[d - 2] - s[d - 3])) {
            if (d == 3 && !closed) { /* Y holds the starting point: a half cycle */
                emit(&sink, s[0], s[1], 0.5);
                s[0] = s[1];
                s[1] = s[2];
                d = 2;
            } else {
                emit(&sink, s[d - 3], s[d - 2], 1.0);
                s[d - 3] = s[d - 1];
                d -= 2;
            }
        }
    }
    for (size_t i = 0; i + 1 < d; i++) emit(&sink, s[i], s[i + 1], 0.5); /* the residue */
    return sink.n;
}

/* The bin of v in bins of width w from origin, or n when it is off the n bins. */
static size_t bin_of(double v, double origin, double w, size_t n)
{
    double b = floor((v - origin) / w);
    return b >= 0.0 && b < (double)n ? (size_t)b : n;
}

double rainflow_histogram(const ttbi_cycle *cycles, size_t n, double range_width,
                          double mean_origin, double mean_width, size_t n_range_bins,
                          size_t n_mean_bins, double *counts)
{
    for (size_t i = 0; i < n_range_bins * n_mean_bins; i++) counts[i] = 0.0;
    double off = 0.0;
    for (size_t c = 0; c < n; c++) {
        size_t i = bin_of(cycles[c].range, 0.0, range_width, n_range_bins);
        size_t j = n_mean_bins == 1 ? 0
                                    : bin_of(cycles[c].mean, mean_origin, mean_width, n_mean_bins);
        if (i < n_range_bins && j < n_mean_bins)
            counts[i * n_mean_bins + j] += cycles[c].count;
        else
            off += cycles[c].count;
    }
    return off;
}
