/*
 * case_reader.h — the generic reader: a mapping read with its schema table into its struct
 * (internal to src/case/; case_reader.c).
 */
#ifndef TTBI_CASE_READER_H
#define TTBI_CASE_READER_H

#include "case/case_scalars.h"

#define POSITION_TOL_M 1e-9

/* Make the C locale of ld's numbers and parse its document (its text in memory, or its file),
 * whose root must be a mapping; an empty one is an error that lists spec's keys, what naming the
 * file ("the case file"). */
ttbi_status loader_open(loader *ld, const map_spec *spec, const char *what);
/* Free what loader_open made (harmless on a loader it failed on). */
void loader_close(loader *ld);

ttbi_status expect_map(const loader *ld, int node, const char *path);
/* A list of min_items to max_items items; its length in *n. */
ttbi_status expect_list(const loader *ld, int node, const char *path, int min_items,
                        int max_items, int *n);
/* A mapping of spec into dest (item index of its list, -1 if none; top the struct of the top
 * level, map_read):
 * its kind, its keys, its numbers, the positions on the girder, the other fields, then the
 * checks of several keys. */
ttbi_status read_map(const loader *ld, int map, const char *path, const map_spec *spec,
                     void *dest, int index, void *top);
/* What the reader stores for a mapping given without keys (or absent and optional): the
 * defaults of its optional keys and of its mappings', kind 0. */
void store_defaults(const map_spec *spec, void *dest);

/* The length of the girder, the sum of its spans. */
double girder_length_m(const case_bridge *b);
/* x (the value of key of map) within [lo, hi] up to POSITION_TOL_M; where names the range. */
ttbi_status check_position(const loader *ld, int map, const char *path, const char *key,
                           double x, double lo, double hi, const char *where);

#endif /* TTBI_CASE_READER_H */
