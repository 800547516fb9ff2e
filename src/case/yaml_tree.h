/*
 * yaml_tree.h — a YAML document as a graph of libyaml nodes, edited in place by overrides,
 * remembering where every node came from: a line and column of the file, or the override that
 * made it (internal; used by the case reader and study.c).
 *
 * Node ids are libyaml's (1-based, 0 = no node).  An override "path.to.key=value" walks mappings
 * by key and sequences by 0-based index; it replaces a scalar or adds a scalar key to a mapping
 * that exists.  The schema checks (is the key allowed, which key it excludes) are the caller's.
 */
#ifndef TTBI_YAML_TREE_H
#define TTBI_YAML_TREE_H

#include <yaml.h>

#include "case/case.h"

enum {
    YAML_TREE_MAX_ADDED = 2 * CASE_MAX_OVERRIDES, /* an override adds at most a key and a value */
    YAML_OVERRIDE_MAX_SEGMENTS = 8,
    YAML_OVERRIDE_PATH_MAX = 256
};

/* The file that override errors are reported at, and the first word of their messages
 * ("--set solver.dt_s=abc: ..."): the command line's option, which the messages of study files
 * and the tests of the library quote. */
#define YAML_OVERRIDE_ORIGIN "--set"

typedef struct {
    yaml_document_t doc;
    int loaded;                                 /* doc holds a document to delete */
    int n_file_nodes;                           /* ids 1..n_file_nodes come from the file */
    const char *added_by[YAML_TREE_MAX_ADDED];  /* override text of node n_file_nodes + 1 + i */
    int n_added;
} yaml_tree;

/* Parse the file at path (one YAML document).  TTBI_ERR_IO if it cannot be opened,
 * TTBI_ERR_INPUT for a syntax error (1-based line and column), TTBI_ERR_NOMEM. */
ttbi_status yaml_tree_load(yaml_tree *t, const char *path, ttbi_error *err);
/* The same from length bytes of text in memory (not kept); name is the file of error locations. */
ttbi_status yaml_tree_load_buffer(yaml_tree *t, const char *text, size_t length, const char *name,
                                  ttbi_error *err);
/* Free the document (harmless on a tree that failed to load or was zeroed). */
void yaml_tree_free(yaml_tree *t);

/* The root node id, 0 for an empty document. */
int yaml_tree_root(const yaml_tree *t);
/* The node of an id, NULL for 0 or an id out of range. */
const yaml_node_t *yaml_tree_node(const yaml_tree *t, int id);
/* The NUL-terminated text of a scalar node, NULL if id is not a scalar. */
const char *yaml_tree_scalar(const yaml_tree *t, int id);
/* Pairs of a mapping or items of a sequence; 0 for a scalar or no node. */
int yaml_tree_size(const yaml_tree *t, int id);
/* The i-th item of a sequence, the i-th key or value of a mapping (0 <= i < size). */
int yaml_tree_item(const yaml_tree *t, int seq, int i);
int yaml_tree_key(const yaml_tree *t, int map, int i);
int yaml_tree_value(const yaml_tree *t, int map, int i);
/* The index of the first pair of map whose key is the scalar key, -1 if there is none. */
int yaml_tree_find(const yaml_tree *t, int map, const char *key);
/* The override that made node id, NULL for a node of the file. */
const char *yaml_tree_origin(const yaml_tree *t, int id);
/* 1-based line and column of the start of a node of the file (0 for no node). */
long yaml_tree_line(const yaml_tree *t, int id);
long yaml_tree_column(const yaml_tree *t, int id);

/* ---- overrides ------------------------------------------------------------------------------ */

typedef struct {
    const char *text;                               /* "path=value" as given (not copied) */
    char path[YAML_OVERRIDE_PATH_MAX];              /* the path, '.' replaced by '\0' */
    const char *segments[YAML_OVERRIDE_MAX_SEGMENTS];
    int n_segments;
    const char *value;                              /* inside text, after the first '=' */
} yaml_override;

/* Where an override lands: a pair or item of parent, or a key absent from the mapping parent. */
typedef struct {
    int parent;  /* the mapping or sequence holding the target */
    int index;   /* pair index (mapping) or item index (sequence); -1: key absent from mapping */
} yaml_target;

/* Split "a.b.c=value" into segments.  Errors (TTBI_ERR_INPUT) are reported at file
 * YAML_OVERRIDE_ORIGIN. */
ttbi_status yaml_override_parse(const char *text, yaml_override *o, ttbi_error *err);
/* The length of the text of the path up to and including segment i ("a.b" for i = 1). */
int yaml_override_prefix_length(const yaml_override *o, int i);
/* Walk the document along the override's path. */
ttbi_status yaml_tree_target(const yaml_tree *t, const yaml_override *o, yaml_target *out,
                             ttbi_error *err);
/* Replace the scalar at the target, or add the key to its mapping, with the override's value. */
ttbi_status yaml_tree_assign(yaml_tree *t, const yaml_override *o, const yaml_target *at,
                             ttbi_error *err);
/* Remove the pair with this key from map, if there is one. */
void yaml_tree_remove(yaml_tree *t, int map, const char *key);

#endif /* TTBI_YAML_TREE_H */
