/*
 * case_messages.c — the input errors of the generic reader (case_messages.h): located messages,
 * key paths, word lists and "got ..." for a value of the wrong kind.
 */
#include "case/case_messages.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

/* Report an input error at node (see the top of the file for the two forms). */
ttbi_status fail(const loader *ld, int node, const char *path, const char *fmt, ...)
{
    char what[800];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    const char *origin = yaml_tree_origin(&ld->tree, node);
    long line = yaml_tree_line(&ld->tree, node), column = yaml_tree_column(&ld->tree, node);
    if (origin != NULL)
        error_set(ld->err, YAML_OVERRIDE_ORIGIN, 0, 0, YAML_OVERRIDE_ORIGIN " %s: %s", origin, what);
    else if (path[0] != '\0')
        error_set(ld->err, ld->file, line, column, "%s: %s", path, what);
    else
        error_set(ld->err, ld->file, line, column, "%s", what);
    return TTBI_ERR_INPUT;
}

/* A path of n characters written into path: marked with "..." if it was cut. */
static const char *cut_path(char path[PATH_LEN], int n)
{
    if (n >= PATH_LEN) memcpy(path + PATH_LEN - 4, "...", 4);
    return path;
}

/* "parent.key" ("key" at the top level). */
const char *join(char path[PATH_LEN], const char *parent, const char *key)
{
    if (parent[0] == '\0') return cut_path(path, snprintf(path, PATH_LEN, "%s", key));
    return cut_path(path, snprintf(path, PATH_LEN, "%s.%s", parent, key));
}

/* "parent[i]" */
const char *item_path(char path[PATH_LEN], const char *parent, int i)
{
    return cut_path(path, snprintf(path, PATH_LEN, "%s[%d]", parent, i));
}

/* Append ", word" (or "word" to an empty buf). */
void append_word(char *buf, size_t size, const char *word)
{
    size_t used = strlen(buf);
    if (used < size) snprintf(buf + used, size - used, "%s%s", used > 0 ? ", " : "", word);
}

const char *list_words(const char *const *words, char buf[LIST_LEN])
{
    buf[0] = '\0';
    for (int i = 0; words[i] != NULL; i++) append_word(buf, LIST_LEN, words[i]);
    return buf;
}

const char *list_keys(const map_spec *spec, int kind, char buf[LIST_LEN])
{
    buf[0] = '\0';
    const map_spec *parts[2] = {spec, schema_kind_keys(spec, kind)};
    for (int p = 0; p < 2; p++)
        for (size_t i = 0; parts[p] != NULL && i < parts[p]->n_fields; i++)
            append_word(buf, LIST_LEN, parts[p]->fields[i].key);
    return buf;
}

int is_one_of(const char *s, const char *const *words)
{
    for (int i = 0; words[i] != NULL; i++)
        if (strcmp(s, words[i]) == 0) return 1;
    return 0;
}

static int is_null(const char *s)
{
    static const char *const nulls[] = {"", "~", "null", "Null", "NULL", NULL};
    return is_one_of(s, nulls);
}

static int is_bool(const char *s)
{
    static const char *const bools[] = {"true", "True", "TRUE", "false", "False", "FALSE", NULL};
    return is_one_of(s, bools);
}

/* What a node is, for "got ...": "a mapping", "a list", "an empty value", "'abc'". */
const char *got(const loader *ld, int node, char *buf, size_t size)
{
    const yaml_node_t *n = yaml_tree_node(&ld->tree, node);
    if (n->type == YAML_MAPPING_NODE) return "a mapping";
    if (n->type == YAML_SEQUENCE_NODE) return "a list";
    const char *s = (const char *)n->data.scalar.value;
    int plain = n->data.scalar.style == YAML_PLAIN_SCALAR_STYLE;
    if (plain && is_null(s)) return "an empty value";
    snprintf(buf, size, "%s'%.*s%s'", !plain ? "the string " : is_bool(s) ? "the boolean " : "",
             QUOTE_MAX, s, strlen(s) > QUOTE_MAX ? "..." : "");
    return buf;
}

/* "expected <expected>, got <what the node is>" */
ttbi_status fail_expected(const loader *ld, int node, const char *path,
                                 const char *expected)
{
    char what[QUOTE_MAX + 24];
    return fail(ld, node, path, "expected %s, got %s", expected, got(ld, node, what, sizeof what));
}
