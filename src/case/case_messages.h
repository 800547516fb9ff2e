/*
 * case_messages.h — the document being read and the input errors of the generic reader
 * (internal to src/case/; case_messages.c).  Error locations are those of cases/README.md,
 * "Errors": a value of the file at its 1-based line and column, "path.to.key: what is wrong;
 * what was expected"; a value given by an override at file YAML_OVERRIDE_ORIGIN, line 0, as
 * "YAML_OVERRIDE_ORIGIN path=value: what is wrong; what was expected".
 */
#ifndef TTBI_CASE_MESSAGES_H
#define TTBI_CASE_MESSAGES_H

#include <stddef.h>

#include "base/c_numeric.h"
#include "base/error.h"
#include "case/case_schema.h"
#include "case/yaml_tree.h"

enum {
    PATH_LEN = 160, /* "outputs.probes[63].lowpass_Hz" and the like */
    LIST_LEN = 512, /* a list of keys or names in a message */
    QUOTE_MAX = 40  /* characters of a bad value quoted in a message */
};

/* A YAML document being read with the schema's tables. */
struct loader {
    yaml_tree tree;
    const char *file;   /* the file, for error locations */
    const char *text;   /* the file's text in memory (ttbi_case_load_buffer), NULL: read file */
    size_t text_length;
    ttbi_error *err;
    c_numeric c_numeric; /* for strtod */
};

/* Report an input error at node: "path: what" (what without the path if path is ""). */
ttbi_status fail(const loader *ld, int node, const char *path, const char *fmt, ...)
    TTBI_PRINTF(4, 5);
/* "expected <expected>, got <what the node is>" */
ttbi_status fail_expected(const loader *ld, int node, const char *path, const char *expected);
/* What a node is, for "got ...": "a mapping", "a list", "an empty value", "'abc'". */
const char *got(const loader *ld, int node, char *buf, size_t size);

/* "parent.key" ("key" at the top level), "parent[i]"; marked with "..." if cut. */
const char *join(char path[PATH_LEN], const char *parent, const char *key);
const char *item_path(char path[PATH_LEN], const char *parent, int i);
/* Append ", word" (or "word" to an empty buf). */
void append_word(char *buf, size_t size, const char *word);
/* "a, b, c": the NULL-terminated words; the keys of a mapping of this kind. */
const char *list_words(const char *const *words, char buf[LIST_LEN]);
const char *list_keys(const map_spec *spec, int kind, char buf[LIST_LEN]);
/* Whether s is one of the NULL-terminated words. */
int is_one_of(const char *s, const char *const *words);

#endif /* TTBI_CASE_MESSAGES_H */
