/*
 * clock.h — the library's one clock (internal; the command line uses it too): seconds of
 * CLOCK_MONOTONIC, for wall times and the split of a step's time in ttbi_stats.
 */
#ifndef TTBI_CLOCK_H
#define TTBI_CLOCK_H

/* Seconds since an arbitrary origin that never jumps (CLOCK_MONOTONIC): only differences mean
 * anything. */
double clock_monotonic_s(void);

#endif
