/*
 * case_scalars.h — the values of single YAML nodes as the schema types them (internal to
 * src/case/; case_scalars.c): numbers in the YAML 1.2 core schema, parsed in the C locale,
 * within their field's range and plausibility bounds; integers; choices; names; texts; paths.
 */
#ifndef TTBI_CASE_SCALARS_H
#define TTBI_CASE_SCALARS_H

#include "case/case_messages.h"

/* The value node of key in map, 0 if map has no such key. */
int value_of(const loader *ld, int map, const char *key);
yaml_node_type_t type_of(const loader *ld, int node);
/* YAML 1.2 core schema float (finite), and its value in the C locale. */
int is_number_syntax(const char *s);
double c_strtod(const loader *ld, const char *s);

/* A finite number within the field's range and its plausibility bounds. */
ttbi_status read_number(const loader *ld, int node, const char *path, const field_spec *f,
                        double *out);
/* A YAML integer within the field's range (as long long, or as int). */
ttbi_status read_integer(const loader *ld, int node, const char *path, const field_spec *f,
                         long long *out);
ttbi_status read_int(const loader *ld, int node, const char *path, const field_spec *f,
                     int *out);
/* The index of the node's word in words. */
ttbi_status read_choice(const loader *ld, int node, const char *path, const char *const *words,
                        int *out);
/* A name of 1 to CASE_NAME_MAX - 1 characters of [A-Za-z0-9] and extra_chars (of any characters
 * if extra_chars is NULL). */
ttbi_status read_name(const loader *ld, int node, const char *path, const char *extra_chars,
                      char out[CASE_NAME_MAX]);
/* A text shorter than size characters. */
ttbi_status read_text(const loader *ld, int node, const char *path, size_t size, char *out);
/* A file path, relative to the file's directory unless an override gave it. */
ttbi_status read_path(const loader *ld, int node, const char *path, size_t size, char *out);

#endif /* TTBI_CASE_SCALARS_H */
