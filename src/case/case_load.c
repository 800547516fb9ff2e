/*
 * case_load.c — loading and validating a YAML case file into a ttbi_case (case.h), after applying
 * "path.to.key=value" overrides to the document; cases/README.md documents every key.
 *
 * The schema is a set of tables (case_schema.c).  One generic reader walks a mapping with its
 * table: its kind first (if it has one), then its keys (unknown, duplicate, missing, mutually
 * exclusive), its numbers stored as double or int (those in SI units, then those converted) or
 * their defaults, the positions on the girder, then every other field in the order of the table
 * (choices, names, texts, paths, flags, mappings, and lists item by item, names unique within a
 * list), and last the mapping's validate function: the checks that involve several keys, grouped
 * below.  The first error found is the one reported.
 *
 * Error locations: a value of the file is reported at its 1-based line and column, the message
 * "path.to.key: what is wrong; what was expected"; a value given by an override (even when the
 * error is found while converting) at file YAML_OVERRIDE_ORIGIN, line 0, as
 * "YAML_OVERRIDE_ORIGIN path=value: what is wrong; what was expected".  Numbers are parsed in the
 * C locale whatever the caller's locale is.
 */
#include <errno.h>
#include <limits.h>
#include <locale.h>
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case/case.h"
#include "base/api_struct.h"
#include "base/error.h"
#include "case/case_schema.h"
#include "case/yaml_tree.h"

enum {
    PATH_LEN = 160,      /* "outputs.probes[63].lowpass_Hz" and the like */
    LIST_LEN = 512,      /* a list of keys or names in a message */
    QUOTE_MAX = 40,      /* characters of a bad value quoted in a message */
    MAX_VEHICLES = 100000
};
#define POSITION_TOL_M 1e-9

/* ---- messages ------------------------------------------------------------------------------ */

struct loader {
    yaml_tree tree;
    const char *file;   /* the case file, for error locations */
    const char *text;   /* the case's text in memory (ttbi_case_load_buffer), NULL: read file */
    size_t text_length;
    ttbi_error *err;
    locale_t c_numeric; /* for strtod */
};

static ttbi_status fail(const loader *ld, int node, const char *path, const char *fmt, ...)
    TTBI_PRINTF(4, 5);

/* Report an input error at node (see the top of the file for the two forms). */
static ttbi_status fail(const loader *ld, int node, const char *path, const char *fmt, ...)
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
static const char *join(char path[PATH_LEN], const char *parent, const char *key)
{
    if (parent[0] == '\0') return cut_path(path, snprintf(path, PATH_LEN, "%s", key));
    return cut_path(path, snprintf(path, PATH_LEN, "%s.%s", parent, key));
}

/* "parent[i]" */
static const char *item_path(char path[PATH_LEN], const char *parent, int i)
{
    return cut_path(path, snprintf(path, PATH_LEN, "%s[%d]", parent, i));
}

/* Append ", word" (or "word" to an empty buf). */
static void append_word(char *buf, size_t size, const char *word)
{
    size_t used = strlen(buf);
    if (used < size) snprintf(buf + used, size - used, "%s%s", used > 0 ? ", " : "", word);
}

static const char *list_words(const char *const *words, char buf[LIST_LEN])
{
    buf[0] = '\0';
    for (int i = 0; words[i] != NULL; i++) append_word(buf, LIST_LEN, words[i]);
    return buf;
}

static const char *list_keys(const map_spec *spec, int kind, char buf[LIST_LEN])
{
    buf[0] = '\0';
    const map_spec *parts[2] = {spec, schema_kind_keys(spec, kind)};
    for (int p = 0; p < 2; p++)
        for (size_t i = 0; parts[p] != NULL && i < parts[p]->n_fields; i++)
            append_word(buf, LIST_LEN, parts[p]->fields[i].key);
    return buf;
}

static int is_one_of(const char *s, const char *const *words)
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

static int is_nonfinite(const char *s)
{
    static const char *const words[] = {".inf", ".Inf", ".INF", ".nan", ".NaN", ".NAN", NULL};
    return is_one_of(s + (s[0] == '+' || s[0] == '-'), words);
}

/* What a node is, for "got ...": "a mapping", "a list", "an empty value", "'abc'". */
static const char *got(const loader *ld, int node, char *buf, size_t size)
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
static ttbi_status fail_expected(const loader *ld, int node, const char *path,
                                 const char *expected)
{
    char what[QUOTE_MAX + 24];
    return fail(ld, node, path, "expected %s, got %s", expected, got(ld, node, what, sizeof what));
}

/* ---- scalars ------------------------------------------------------------------------------- */

static int value_of(const loader *ld, int map, const char *key)
{
    int i = yaml_tree_find(&ld->tree, map, key);
    return i >= 0 ? yaml_tree_value(&ld->tree, map, i) : 0;
}

static yaml_node_type_t type_of(const loader *ld, int node)
{
    return yaml_tree_node(&ld->tree, node)->type;
}

/* The text of a plain (unquoted) scalar, NULL for anything else. */
static const char *plain_text(const loader *ld, int node)
{
    const yaml_node_t *n = yaml_tree_node(&ld->tree, node);
    return n->type == YAML_SCALAR_NODE && n->data.scalar.style == YAML_PLAIN_SCALAR_STYLE
               ? (const char *)n->data.scalar.value
               : NULL;
}

static const char *skip_digits(const char *p)
{
    while (*p >= '0' && *p <= '9') p++;
    return p;
}

/* YAML 1.2 core schema int: [-+]?[0-9]+ */
static int is_integer_syntax(const char *s)
{
    const char *p = s + (s[0] == '+' || s[0] == '-');
    const char *end = skip_digits(p);
    return end > p && *end == '\0';
}

/* YAML 1.2 core schema float (finite): [-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)? */
static int is_number_syntax(const char *s)
{
    const char *p = s + (s[0] == '+' || s[0] == '-');
    const char *q = skip_digits(p);
    int digits = q > p;
    if (*q == '.') {
        const char *r = skip_digits(q + 1);
        digits = digits || r > q + 1;
        q = r;
    }
    if (!digits) return 0;
    if (*q == 'e' || *q == 'E') {
        const char *e = q + 1 + (q[1] == '+' || q[1] == '-');
        q = skip_digits(e);
        if (q == e) return 0;
    }
    return *q == '\0';
}

static double c_strtod(const loader *ld, const char *s)
{
    locale_t previous = uselocale(ld->c_numeric);
    double v = strtod(s, NULL);
    uselocale(previous);
    return v;
}

static int in_range(double v, const range *r)
{
    int above = r->lo_open ? v > r->lo : v >= r->lo;
    int below = r->hi_open ? v < r->hi : v <= r->hi;
    return above && below;
}

/* "> 0", ">= 1", "in (0, 0.5]". */
static void range_text(const range *r, char *buf, size_t size)
{
    if (r->hi == HUGE_VAL)
        snprintf(buf, size, "%s %.17g", r->lo_open ? ">" : ">=", r->lo);
    else
        snprintf(buf, size, "in %c%.17g, %.17g%c", r->lo_open ? '(' : '[', r->lo, r->hi,
                 r->hi_open ? ')' : ']');
}

static ttbi_status range_error(const loader *ld, int node, const char *path, const field_spec *f,
                               const char *text, int integer)
{
    const range *r = f->range;
    char unit[32] = "", limits[64];
    if (f->unit[0] != '\0') snprintf(unit, sizeof unit, " (%s)", f->unit);
    int from_zero = !integer && r->lo == 0.0 && r->hi == HUGE_VAL;
    if (from_zero && r->lo_open)
        return fail(ld, node, path, "%s is not a positive %s; expected a number > 0%s", text,
                    schema_unit_noun(f->unit), unit);
    if (from_zero)
        return fail(ld, node, path, "%s is a negative %s; expected a number >= 0%s", text,
                    schema_unit_noun(f->unit), unit);
    range_text(r, limits, sizeof limits);
    return fail(ld, node, path, "%s is out of range; expected %s %s%s", text,
                integer ? "an integer" : "a number", limits, unit);
}

static int plausible(double v, const range *r)
{
    return !(r->plausible_lo < r->plausible_hi) || (v >= r->plausible_lo && v <= r->plausible_hi);
}

static ttbi_status plausibility_error(const loader *ld, int node, const char *path,
                                      const field_spec *f, const char *text)
{
    const range *r = f->range;
    char unit[32] = "";
    if (f->unit[0] != '\0') snprintf(unit, sizeof unit, " %s", f->unit);
    return fail(ld, node, path, "%s%s is beyond any railway; expected a %s in [%g, %g]%s "
                "(the plausibility bounds of cases/README.md)", text, unit, schema_unit_noun(f->unit),
                r->plausible_lo, r->plausible_hi, unit);
}

/* A finite number within the field's range and its plausibility bounds. */
static ttbi_status read_number(const loader *ld, int node, const char *path, const field_spec *f,
                               double *out)
{
    const char *s = plain_text(ld, node);
    if (s != NULL && is_nonfinite(s))
        return fail(ld, node, path, "expected a finite number, got '%s'", s);
    if (s == NULL || !is_number_syntax(s)) return fail_expected(ld, node, path, "a number");
    double v = c_strtod(ld, s);
    if (!isfinite(v))
        return fail(ld, node, path, "expected a finite number, got '%s' (too large)", s);
    if (!in_range(v, f->range)) return range_error(ld, node, path, f, s, 0);
    if (!plausible(v, f->range)) return plausibility_error(ld, node, path, f, s);
    *out = v;
    return TTBI_OK;
}

/* A YAML integer within the field's range. */
static ttbi_status read_integer(const loader *ld, int node, const char *path,
                                const field_spec *f, long long *out)
{
    const char *s = plain_text(ld, node);
    if (s == NULL || !is_integer_syntax(s)) return fail_expected(ld, node, path, "an integer");
    errno = 0;
    long long v = strtoll(s, NULL, 10);
    if (errno == ERANGE || !in_range((double)v, f->range))
        return range_error(ld, node, path, f, s, 1);
    *out = v;
    return TTBI_OK;
}

static ttbi_status read_int(const loader *ld, int node, const char *path, const field_spec *f,
                            int *out)
{
    long long v;
    TRY(read_integer(ld, node, path, f, &v));
    if (v > INT_MAX)
        return fail(ld, node, path, "%lld is too large; expected an integer <= %d", v, INT_MAX);
    *out = (int)v;
    return TTBI_OK;
}

/* The index of the node's word in words. */
static ttbi_status read_choice(const loader *ld, int node, const char *path,
                               const char *const *words, int *out)
{
    const char *s = yaml_tree_scalar(&ld->tree, node);
    for (int i = 0; s != NULL && words[i] != NULL; i++) {
        if (strcmp(s, words[i]) == 0) {
            *out = i;
            return TTBI_OK;
        }
    }
    char list[LIST_LEN], expected[LIST_LEN + 16];
    snprintf(expected, sizeof expected, "one of: %s", list_words(words, list));
    return fail_expected(ld, node, path, expected);
}

/* A name of 1 to CASE_NAME_MAX - 1 characters of [A-Za-z0-9] and extra_chars. */
static ttbi_status read_name(const loader *ld, int node, const char *path, const char *extra_chars,
                             char out[CASE_NAME_MAX])
{
    const char *s = yaml_tree_scalar(&ld->tree, node);
    if (s == NULL) return fail_expected(ld, node, path, "a name");
    size_t n = strlen(s);
    if (n == 0)
        return fail(ld, node, path, "empty name; expected 1 to %d characters of [A-Za-z0-9%s]",
                    CASE_NAME_MAX - 1, extra_chars);
    if (n >= CASE_NAME_MAX)
        return fail(ld, node, path, "'%.*s...' is %zu characters long; expected at most %d",
                    QUOTE_MAX, s, n, CASE_NAME_MAX - 1);
    for (const char *p = s; *p != '\0'; p++) {
        int letter = (*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z');
        int digit = *p >= '0' && *p <= '9';
        if (!letter && !digit && strchr(extra_chars, *p) == NULL)
            return fail(ld, node, path, "'%s' has characters outside [A-Za-z0-9%s]; expected a "
                        "name of those characters", s, extra_chars);
    }
    memcpy(out, s, n + 1);
    return TTBI_OK;
}

/* ---- the generic reader -------------------------------------------------------------------- */

static ttbi_status expect_map(const loader *ld, int node, const char *path)
{
    if (type_of(ld, node) == YAML_MAPPING_NODE) return TTBI_OK;
    return fail_expected(ld, node, path, "a mapping");
}

/* A list of min_items to max_items items; its length in *n. */
static ttbi_status expect_list(const loader *ld, int node, const char *path, int min_items,
                               int max_items, int *n)
{
    if (type_of(ld, node) != YAML_SEQUENCE_NODE) return fail_expected(ld, node, path, "a list");
    *n = yaml_tree_size(&ld->tree, node);
    if (*n < min_items) return fail(ld, node, path, "empty list; expected at least one item");
    if (*n > max_items)
        return fail(ld, node, path, "%d items exceed the limit of %d", *n, max_items);
    return TTBI_OK;
}

/* Key i of map: a known key, given once, not together with the key it excludes. */
static ttbi_status check_key(const loader *ld, int map, const char *path, const map_spec *spec,
                             int kind, int i)
{
    const yaml_tree *t = &ld->tree;
    int key = yaml_tree_key(t, map, i);
    const char *name = yaml_tree_scalar(t, key);
    char keys[LIST_LEN];
    if (name == NULL) return fail_expected(ld, key, path, "a key name");
    const field_spec *f = schema_field(spec, kind, name);
    if (f == NULL && schema_kind_keys(spec, kind) != NULL)
        return fail(ld, key, path, "unknown key '%s' for kind %s; expected one of: %s", name,
                    schema_find(spec, "kind")->choices[kind], list_keys(spec, kind, keys));
    if (f == NULL)
        return fail(ld, key, path, "unknown key '%s'; expected one of: %s", name,
                    list_keys(spec, kind, keys));
    int first = yaml_tree_find(t, map, name);
    if (first < i)
        return fail(ld, key, path, "duplicate key '%s' (first given at line %ld)", name,
                    yaml_tree_line(t, yaml_tree_key(t, map, first)));
    int other = f->exclusive != NULL ? yaml_tree_find(t, map, f->exclusive) : -1;
    if (other >= 0 && other < i)
        return fail(ld, key, path, "'%s' and '%s' are mutually exclusive; expected only one of "
                    "them", f->exclusive, name);
    return TTBI_OK;
}

static ttbi_status check_present(const loader *ld, int map, const char *path, const field_spec *f)
{
    char unit[32] = "";
    if (f->unit[0] != '\0') snprintf(unit, sizeof unit, ", %s", f->unit);
    if (f->presence == REQUIRED && value_of(ld, map, f->key) == 0)
        return fail(ld, map, path, "missing required key '%s' (%s%s)", f->key, f->doc, unit);
    if (f->presence == ONE_OF && value_of(ld, map, f->key) == 0 &&
        value_of(ld, map, f->exclusive) == 0)
        return fail(ld, map, path, "missing required key '%s' or '%s' (%s)", f->key, f->exclusive,
                    f->doc);
    return TTBI_OK;
}

static ttbi_status check_keys(const loader *ld, int map, const char *path, const map_spec *spec,
                              int kind)
{
    TRY(expect_map(ld, map, path));
    int n = yaml_tree_size(&ld->tree, map);
    for (int i = 0; i < n; i++) TRY(check_key(ld, map, path, spec, kind, i));
    const map_spec *parts[2] = {spec, schema_kind_keys(spec, kind)};
    for (int p = 0; p < 2; p++)
        for (size_t i = 0; parts[p] != NULL && i < parts[p]->n_fields; i++)
            TRY(check_present(ld, map, path, &parts[p]->fields[i]));
    return TTBI_OK;
}

static void *member_of(void *dest, size_t offset)
{
    return (char *)dest + offset;
}

/* The default of an optional number, seed or choice index at member. */
static void store_default(const field_spec *f, void *member)
{
    if (f->type == V_NUMBER) *(double *)member = f->default_value;
    if (f->type == V_INTEGER || (f->type == V_CHOICE && f->text_size == 0))
        *(int *)member = (int)f->default_value;
    if (f->type == V_SEED) *(unsigned long *)member = (unsigned long)f->default_value;
}

/* What the loader stores for a mapping given without keys (or absent and optional): the
 * defaults of its optional keys and of its mappings', kind 0. */
static void store_defaults(const map_spec *spec, void *dest)
{
    const map_spec *parts[2] = {spec, schema_kind_keys(spec, 0)};
    for (int p = 0; p < 2; p++) {
        for (size_t i = 0; parts[p] != NULL && i < parts[p]->n_fields; i++) {
            const field_spec *f = &parts[p]->fields[i];
            if (f->type == V_MAP && !f->flags_present)
                store_defaults(f->sub, member_of(dest, f->offset));
            else if (f->presence == OPTIONAL && f->offset != NO_DEST)
                store_default(f, member_of(dest, f->offset));
        }
    }
}

/* Call step for every field of the mapping: its own, then those of its kind. */
static ttbi_status for_each_field(const map_read *m, const map_spec *spec,
                                  ttbi_status (*step)(const map_read *m, const field_spec *f))
{
    const map_spec *parts[2] = {spec, schema_kind_keys(spec, m->kind)};
    for (int p = 0; p < 2; p++)
        for (size_t i = 0; parts[p] != NULL && i < parts[p]->n_fields; i++)
            TRY(step(m, &parts[p]->fields[i]));
    return TTBI_OK;
}

/* First pass: a number stored as double or int, or its default when absent; one given in
 * another unit than its member's is converted. */
static ttbi_status read_number_field(const map_read *m, const field_spec *f)
{
    if (f->offset == NO_DEST || (f->type != V_NUMBER && f->type != V_INTEGER)) return TTBI_OK;
    int node = value_of(m->ld, m->map, f->key);
    void *member = member_of(m->dest, f->offset);
    char key_path[PATH_LEN];
    if (node == 0 && f->presence == OPTIONAL) store_default(f, member);
    if (node == 0) return TTBI_OK; /* defaulted, or the absent one of a ONE_OF pair */
    join(key_path, m->path, f->key);
    if (f->type == V_INTEGER) return read_int(m->ld, node, key_path, f, member);
    if (!(f->si_divisor > 0.0)) return read_number(m->ld, node, key_path, f, member);
    double value;
    TRY(read_number(m->ld, node, key_path, f, &value));
    *(double *)member = value / f->si_divisor;
    return TTBI_OK;
}

/* The numbers in SI units first, then those in other units (speed_km_h). */
static ttbi_status read_si_number(const map_read *m, const field_spec *f)
{
    return f->si_divisor > 0.0 ? TTBI_OK : read_number_field(m, f);
}

static ttbi_status read_converted_number(const map_read *m, const field_spec *f)
{
    return f->si_divisor > 0.0 ? read_number_field(m, f) : TTBI_OK;
}

static double girder_length_m(const case_bridge *b)
{
    double L = 0.0;
    for (int i = 0; i < b->n_spans; i++) L += b->spans_m[i];
    return L;
}

/* x (the value of key of map) within [lo, hi] up to POSITION_TOL_M. */
static ttbi_status check_position(const loader *ld, int map, const char *path, const char *key,
                                  double x, double lo, double hi, const char *where)
{
    if (x >= lo - POSITION_TOL_M && x <= hi + POSITION_TOL_M) return TTBI_OK;
    char key_path[PATH_LEN];
    int node = value_of(ld, map, key);
    return fail(ld, node, join(key_path, path, key), "%s is outside %s; expected a position "
                "in [%g, %g] (m)", yaml_tree_scalar(&ld->tree, node), where, lo, hi);
}

/* After the first pass: a position on the girder lies within [0, L]. */
static ttbi_status check_on_girder(const map_read *m, const field_spec *f)
{
    if (!f->on_girder) return TTBI_OK;
    const double *x = member_of(m->dest, f->offset);
    return check_position(m->ld, m->map, m->path, f->key, *x, 0.0, girder_length_m(&m->c->bridge),
                          "the girder");
}

/* A text shorter than size characters. */
static ttbi_status read_text(const loader *ld, int node, const char *path, size_t size,
                             char *out)
{
    const char *text = yaml_tree_scalar(&ld->tree, node);
    if (text == NULL || strlen(text) >= size)
        return fail(ld, node, path, "expected a text of at most %d characters", (int)size - 1);
    snprintf(out, size, "%s", text);
    return TTBI_OK;
}

/* A file path; a relative one of the case file is taken from the case file's directory, one
 * given by an override from the working directory. */
static ttbi_status read_path(const loader *ld, int node, const char *path, size_t size, char *out)
{
    const char *file = yaml_tree_scalar(&ld->tree, node);
    if (file == NULL || file[0] == '\0') return fail_expected(ld, node, path, "a file path");
    const char *slash = strrchr(ld->file, '/');
    int given_by_override = yaml_tree_origin(&ld->tree, node) != NULL;
    int from_case_dir = file[0] != '/' && slash != NULL && !given_by_override;
    int dir_length = from_case_dir ? (int)(slash - ld->file) + 1 : 0;
    if ((size_t)dir_length + strlen(file) >= size)
        return fail(ld, node, path, "the path is longer than %d characters", (int)size - 1);
    snprintf(out, size, "%.*s%s", dir_length, ld->file, file);
    return TTBI_OK;
}

/* A choice: its index as an int, or its word. */
static ttbi_status read_choice_field(const loader *ld, int node, const char *path,
                                     const field_spec *f, void *member)
{
    int choice;
    TRY(read_choice(ld, node, path, f->choices, &choice));
    if (f->text_size > 0)
        snprintf(member, f->text_size, "%s", f->choices[choice]);
    else
        *(int *)member = choice;
    return TTBI_OK;
}

/* A non-empty list of words without repetition, each setting its flag. */
static ttbi_status read_flags(const loader *ld, int list, const char *path, const field_spec *f,
                              int *flags)
{
    int n;
    char words[LIST_LEN];
    TRY(expect_list(ld, list, path, 1, INT_MAX, &n));
    for (int i = 0; i < n; i++) {
        char item_p[PATH_LEN];
        int item = yaml_tree_item(&ld->tree, list, i), flag;
        TRY(read_choice(ld, item, item_path(item_p, path, i), f->choices, &flag));
        if (flags[flag])
            return fail(ld, item, item_p, "'%s' given twice; expected each of %s at most once",
                        f->choices[flag], list_words(f->choices, words));
        flags[flag] = 1;
    }
    return TTBI_OK;
}

static ttbi_status read_map(const loader *ld, int map, const char *path, const map_spec *spec,
                            void *dest, int index, ttbi_case *c);

/* Item i of a list has no name (a unique field) that an earlier item has. */
static ttbi_status check_unique(const loader *ld, int item, const char *path,
                                const char *list_path, const field_spec *list, int i,
                                const char *items)
{
    for (size_t k = 0; k < list->sub->n_fields; k++) {
        const field_spec *f = &list->sub->fields[k];
        if (!f->unique) continue;
        const char *name = items + (size_t)i * list->item_size + f->offset;
        char key_path[PATH_LEN];
        for (int j = 0; j < i; j++)
            if (strcmp(items + (size_t)j * list->item_size + f->offset, name) == 0)
                return fail(ld, value_of(ld, item, f->key), join(key_path, path, f->key),
                            "duplicate %s '%s' (also %s[%d]); expected unique names", f->doc,
                            name, list_path, j);
    }
    return TTBI_OK;
}

/* A list of mappings or numbers into its array and count. */
static ttbi_status read_list(const map_read *m, const field_spec *f, int list, const char *path)
{
    const loader *ld = m->ld;
    char *items = member_of(m->dest, f->offset);
    int *n = member_of(m->dest, f->count_offset);
    TRY(expect_list(ld, list, path, f->presence == REQUIRED ? 1 : 0, f->max_items, n));
    for (int i = 0; i < *n; i++) {
        char item_p[PATH_LEN];
        int item = yaml_tree_item(&ld->tree, list, i);
        void *dest = items + (size_t)i * f->item_size;
        item_path(item_p, path, i);
        if (f->sub == NULL) {
            TRY(read_number(ld, item, item_p, f, dest));
            continue;
        }
        TRY(read_map(ld, item, item_p, f->sub, dest, i, m->c));
        TRY(check_unique(ld, item, item_p, path, f, i, items));
    }
    return TTBI_OK;
}

/* A mapping; an absent optional one stores its defaults, or leaves its struct zero if it has a
 * presence flag. */
static ttbi_status read_map_field(const map_read *m, const field_spec *f, int node,
                                  const char *path)
{
    void *dest = member_of(m->dest, f->offset);
    if (node == 0) {
        if (!f->flags_present) store_defaults(f->sub, dest);
        return TTBI_OK;
    }
    TRY(read_map(m->ld, node, path, f->sub, dest, -1, m->c));
    if (f->flags_present) *(int *)member_of(dest, f->present_offset) = 1;
    return TTBI_OK;
}

/* Second pass: every other field, in the order of the table. */
static ttbi_status read_other_field(const map_read *m, const field_spec *f)
{
    const loader *ld = m->ld;
    if (f->read != NULL) return f->read(m, f);
    if (f->type == V_NUMBER || f->type == V_INTEGER) return TTBI_OK; /* the first pass */
    int node = value_of(ld, m->map, f->key);
    void *member = member_of(m->dest, f->offset);
    char path[PATH_LEN];
    join(path, m->path, f->key);
    if (f->type == V_MAP) return read_map_field(m, f, node, path);
    if (node == 0) {
        if (f->presence == OPTIONAL) store_default(f, member);
        return TTBI_OK;
    }
    switch (f->type) {
    case V_SEED: {
        long long seed;
        TRY(read_integer(ld, node, path, f, &seed));
        *(unsigned long *)member = (unsigned long)seed;
        return TTBI_OK;
    }
    case V_NAME: return read_name(ld, node, path, f->name_chars, member);
    case V_TEXT: return read_text(ld, node, path, f->text_size, member);
    case V_PATH: return read_path(ld, node, path, f->text_size, member);
    case V_CHOICE: return read_choice_field(ld, node, path, f, member);
    case V_FLAGS: return read_flags(ld, node, path, f, member);
    case V_LIST: return read_list(m, f, node, path);
    default: return TTBI_OK;
    }
}

/* The kind of a mapping with a "kind" key (the index of its word), stored at its field. */
static ttbi_status read_kind(map_read *m, const map_spec *spec)
{
    const field_spec *f = schema_find(spec, "kind");
    char key_path[PATH_LEN];
    TRY(expect_map(m->ld, m->map, m->path));
    int node = value_of(m->ld, m->map, "kind");
    if (node == 0) return fail(m->ld, m->map, m->path, "missing required key 'kind' (%s)", f->doc);
    TRY(read_choice(m->ld, node, join(key_path, m->path, "kind"), f->choices, &m->kind));
    *(int *)member_of(m->dest, f->offset) = m->kind;
    return TTBI_OK;
}

/* A mapping of spec into dest (item index of its list, -1 if none): its kind, its keys, its
 * numbers, the positions on the girder, the other fields, then the checks of several keys. */
static ttbi_status read_map(const loader *ld, int map, const char *path, const map_spec *spec,
                            void *dest, int index, ttbi_case *c)
{
    map_read m = {.ld = ld, .map = map, .path = path, .dest = dest, .kind = NO_KIND,
                  .index = index, .c = c};
    if (spec->kinds != NULL) TRY(read_kind(&m, spec));
    TRY(check_keys(ld, map, path, spec, m.kind));
    TRY(for_each_field(&m, spec, read_si_number));
    TRY(for_each_field(&m, spec, read_converted_number));
    TRY(for_each_field(&m, spec, check_on_girder));
    TRY(for_each_field(&m, spec, read_other_field));
    return spec->validate != NULL ? spec->validate(&m) : TTBI_OK;
}

/* ---- checks that involve several keys ------------------------------------------------------ */

/* Key sections at strictly increasing positions. */
ttbi_status validate_section(const map_read *m)
{
    const case_section *s = m->dest;
    char x_path[PATH_LEN];
    if (m->index == 0 || s->x_m > s[-1].x_m) return TTBI_OK;
    int x = value_of(m->ld, m->map, "x_m");
    return fail(m->ld, x, join(x_path, m->path, "x_m"), "%s is not greater than the x_m of the "
                "previous section (%g); expected strictly increasing positions",
                yaml_tree_scalar(&m->ld->tree, x), s[-1].x_m);
}

/* Rayleigh frequencies: both 0 (the first two vertical modes) or 0 < f1 < f2.  The error points
 * at f1_Hz if an override gave it or f2_Hz is absent, else at f2_Hz. */
ttbi_status validate_damping(const map_read *m)
{
    const case_bridge *b = m->dest;
    double f1 = b->damping_f1_Hz, f2 = b->damping_f2_Hz;
    if (b->damping != DAMPING_RAYLEIGH || (f1 == 0.0 && f2 == 0.0) || (f1 > 0.0 && f2 > f1))
        return TTBI_OK;
    int f1_node = value_of(m->ld, m->map, "f1_Hz"), f2_node = value_of(m->ld, m->map, "f2_Hz");
    int at_f1 = f2_node == 0 || (f1_node != 0 && yaml_tree_origin(&m->ld->tree, f1_node) != NULL);
    const char *key = at_f1 ? "f1_Hz" : "f2_Hz";
    char path[PATH_LEN];
    return fail(m->ld, value_of(m->ld, m->map, key), join(path, m->path, key),
                "f1_Hz = %g, f2_Hz = %g; expected both 0 (the first two vertical modes) or "
                "0 < f1_Hz < f2_Hz", f1, f2);
}

/* A wagon's wheelsets lie inside its bogie spacing and its bogies inside its length. */
ttbi_status validate_vehicle_type(const map_read *m)
{
    const case_vehicle_type *v = m->dest;
    char key_path[PATH_LEN];
    if (v->kind != VEHICLE_WAGON) return TTBI_OK;
    if (!(v->l_t_m < v->L_c_m))
        return fail(m->ld, value_of(m->ld, m->map, "l_t_m"), join(key_path, m->path, "l_t_m"),
                    "%g is not less than L_c_m (%g); expected the half axle base l_t_m < the half "
                    "bogie spacing L_c_m", v->l_t_m, v->L_c_m);
    double wheelbase_m = 2.0 * (v->L_c_m + v->l_t_m);
    if (!(wheelbase_m <= v->length_m + POSITION_TOL_M))
        return fail(m->ld, value_of(m->ld, m->map, "length_m"),
                    join(key_path, m->path, "length_m"), "%g is shorter than the wheelbase "
                    "2*(L_c_m + l_t_m) = %g; expected length_m >= 2*(L_c_m + l_t_m)", v->length_m,
                    wheelbase_m);
    return TTBI_OK;
}

/* The index of the vehicle type named by the consist item's "type". */
ttbi_status read_consist_type(const map_read *m, const field_spec *f)
{
    const case_train *tr = &m->c->train;
    case_consist_item *ci = m->dest;
    char type_path[PATH_LEN], names[LIST_LEN] = "", what[QUOTE_MAX + 24];
    int node = value_of(m->ld, m->map, f->key);
    const char *name = yaml_tree_scalar(&m->ld->tree, node);
    join(type_path, m->path, f->key);
    for (int k = 0; name != NULL && k < tr->n_vehicle_types; k++) {
        if (strcmp(name, tr->vehicle_types[k].name) == 0) {
            ci->type = k;
            return TTBI_OK;
        }
    }
    for (int k = 0; k < tr->n_vehicle_types; k++)
        append_word(names, sizeof names, tr->vehicle_types[k].name);
    return fail(m->ld, node, type_path, "unknown vehicle type %s; expected one of: %s",
                got(m->ld, node, what, sizeof what), names);
}

/* At most MAX_VEHICLES vehicles in the consist. */
ttbi_status validate_train(const map_read *m)
{
    const case_train *tr = m->dest;
    long long n_vehicles = 0;
    char path[PATH_LEN];
    for (int i = 0; i < tr->n_consist; i++) n_vehicles += tr->consist[i].count;
    if (n_vehicles <= MAX_VEHICLES) return TTBI_OK;
    return fail(m->ld, value_of(m->ld, m->map, "consist"), join(path, m->path, "consist"),
                "%lld vehicles in total exceed the limit of %d", n_vehicles, MAX_VEHICLES);
}

/* A sample's wavelength band: lambda_min_m < lambda_max_m. */
ttbi_status validate_irregularity(const map_read *m)
{
    const case_irregularity *ir = m->dest;
    char path[PATH_LEN];
    if (ir->kind != IRREG_PSD || ir->lambda_min_m < ir->lambda_max_m) return TTBI_OK;
    return fail(m->ld, value_of(m->ld, m->map, "lambda_max_m"),
                join(path, m->path, "lambda_max_m"), "%g is not greater than lambda_min_m (%g); "
                "expected lambda_min_m < lambda_max_m", ir->lambda_max_m, ir->lambda_min_m);
}

/* The end given, and a step in which no wheel crosses more than one element of what it runs on
 * (the rail, or the girder without a track): the contact pattern and the load's shape functions
 * assume it. */
ttbi_status validate_solver(const map_read *m)
{
    case_solver *s = m->dest;
    const ttbi_case *c = m->c;
    s->end = value_of(m->ld, m->map, "t_end_s") != 0 ? END_TIME : END_PAST_BRIDGE;
    const char *key = c->track.present ? "track.element_length_m" : "bridge.element_length_m";
    double element_m = c->track.present ? c->track.element_length_m : c->bridge.element_length_m;
    double step_m = c->train.speed_m_s * s->dt_s;
    char path[PATH_LEN];
    if (step_m <= element_m) return TTBI_OK;
    return fail(m->ld, value_of(m->ld, m->map, "dt_s"), join(path, m->path, "dt_s"),
                "%g s moves a wheel %g m per step at %g m/s, more than one element (%s %g m); "
                "expected dt_s <= %g s", s->dt_s, step_m, c->train.speed_m_s, key, element_m,
                element_m / c->train.speed_m_s);
}

static int vehicle_count(const case_train *tr)
{
    int n = 0;
    for (int i = 0; i < tr->n_consist; i++) n += tr->consist[i].count;
    return n;
}

/* The type of vehicle `number` (1-based, front first) of a train that has it. */
static const case_vehicle_type *vehicle_type_of(const case_train *tr, int number)
{
    int i = 0;
    for (number--; number >= tr->consist[i].count; i++) number -= tr->consist[i].count;
    return &tr->vehicle_types[tr->consist[i].type];
}

static int wheels_of(const case_vehicle_type *v)
{
    return v->kind == VEHICLE_WAGON ? 4 : 1;
}

/* A vehicle probe's wagon, wheel and bogie exist in the train. */
static ttbi_status check_vehicle_probe(const map_read *m, const case_probe *p)
{
    const case_train *tr = &m->c->train;
    char key_path[PATH_LEN];
    int n = vehicle_count(tr), wagon = value_of(m->ld, m->map, "wagon");
    join(key_path, m->path, "wagon");
    if (p->wagon > n)
        return fail(m->ld, wagon, key_path, "%d is beyond the train; expected a vehicle number "
                    "in [1, %d]", p->wagon, n);
    const case_vehicle_type *v = vehicle_type_of(tr, p->wagon);
    const char *kind = schema_vehicle_kind_word(v->kind);
    if (p->kind == PROBE_CAR_BODY && v->kind == VEHICLE_MOVING_FORCE)
        return fail(m->ld, wagon, key_path, "vehicle %d is a moving_force, which has no car "
                    "body; expected a wagon or a sprung_mass", p->wagon);
    if (p->kind == PROBE_BOGIE && v->kind != VEHICLE_WAGON)
        return fail(m->ld, wagon, key_path, "vehicle %d is a %s, which has no bogies; expected a "
                    "wagon", p->wagon, kind);
    if (p->kind == PROBE_CONTACT_FORCE && p->wheel > wheels_of(v))
        return fail(m->ld, value_of(m->ld, m->map, "wheel"), join(key_path, m->path, "wheel"),
                    "%d is beyond the wheels of vehicle %d (a %s); expected a wheel number in "
                    "[1, %d]", p->wheel, p->wagon, kind, wheels_of(v));
    return TTBI_OK;
}

/* A probe's quantity (the force for contact_force; a low-pass only on an acceleration) and its
 * place: on the girder, on the track, or a vehicle of the train. */
ttbi_status validate_probe(const map_read *m)
{
    case_probe *p = m->dest;
    const ttbi_case *c = m->c;
    const case_track *tr = &c->track;
    double L = girder_length_m(&c->bridge);
    char key_path[PATH_LEN];
    int lowpass = value_of(m->ld, m->map, "lowpass_Hz");
    if (p->kind == PROBE_CONTACT_FORCE) p->quantity = QTY_FORCE;
    if (lowpass != 0 && p->quantity != QTY_ACCELERATION)
        return fail(m->ld, lowpass, join(key_path, m->path, "lowpass_Hz"), "allowed only with "
                    "quantity acceleration; this probe measures %s",
                    schema_quantity_word(p->quantity));
    if (p->kind == PROBE_BRIDGE)
        return check_position(m->ld, m->map, m->path, "x_m", p->x_m, 0.0, L, "the girder");
    if (p->kind != PROBE_RAIL) return check_vehicle_probe(m, p);
    if (!tr->present)
        return fail(m->ld, value_of(m->ld, m->map, "kind"), join(key_path, m->path, "kind"),
                    "a rail probe needs a track; expected a 'track' section in the case");
    return check_position(m->ld, m->map, m->path, "x_m", p->x_m, -tr->approach_left_m,
                          L + tr->approach_right_m, "the track");
}

/* The probe a reference names. */
ttbi_status read_reference_probe(const map_read *m, const field_spec *f)
{
    const case_outputs *o = &m->c->outputs;
    case_reference *r = m->dest;
    char key_path[PATH_LEN], probe[CASE_NAME_MAX];
    int node = value_of(m->ld, m->map, f->key);
    join(key_path, m->path, f->key);
    TRY(read_name(m->ld, node, key_path, f->name_chars, probe));
    r->probe = -1;
    for (int i = 0; i < o->n_probes; i++)
        if (strcmp(o->probes[i].name, probe) == 0) r->probe = i;
    if (r->probe >= 0) return TTBI_OK;
    return fail(m->ld, node, key_path, "no probe named '%s'; expected the name of one of "
                "outputs.probes", probe);
}

static const char *probe_unit(const case_probe *p)
{
    if (p->kind == PROBE_CONTACT_FORCE) return "N";
    return p->quantity == QTY_VELOCITY ? "m/s" : p->quantity == QTY_ACCELERATION ? "m/s^2" : "m";
}

/* A reference's unit is its probe's. */
ttbi_status read_reference_unit(const map_read *m, const field_spec *f)
{
    const case_reference *r = m->dest;
    const case_probe *p = &m->c->outputs.probes[r->probe];
    char key_path[PATH_LEN];
    int unit = value_of(m->ld, m->map, f->key);
    const char *want = probe_unit(p), *given = yaml_tree_scalar(&m->ld->tree, unit);
    if (given != NULL && strcmp(given, want) == 0) return TTBI_OK;
    return fail(m->ld, unit, join(key_path, m->path, f->key), "'%s' is not the unit of probe "
                "'%s'; expected %s (values are in SI units)", given ? given : "", p->name, want);
}

/* The bridge carries the case's name. */
ttbi_status validate_case(const map_read *m)
{
    ttbi_case *c = m->dest;
    memcpy(c->bridge.name, c->name, sizeof c->name);
    return TTBI_OK;
}

/* ---- the case ------------------------------------------------------------------------------ */

/* The document's root must be a mapping before overrides walk it. */
static ttbi_status check_root(const loader *ld)
{
    int root = yaml_tree_root(&ld->tree);
    char keys[LIST_LEN];
    if (root != 0) return expect_map(ld, root, "");
    error_set(ld->err, ld->file, 0, 0, "the case file is empty; expected a mapping with the keys "
              "%s", list_keys(&case_spec, NO_KIND, keys));
    return TTBI_ERR_INPUT;
}

/* ---- overrides ----------------------------------------------------------------------------- */

static int is_index(const char *s)
{
    return s[0] != '\0' && s[strspn(s, "0123456789")] == '\0';
}

/* The table of the mapping that holds the override's key, NULL where the schema has none
 * (a reserved mapping).  Keys of the schema are never numbers, so numeric segments are list
 * indices and keep the table of the list's items. */
static const map_spec *spec_of_parent(const yaml_override *o)
{
    const map_spec *spec = &case_spec;
    for (int i = 0; spec != NULL && i < o->n_segments - 1; i++) {
        if (is_index(o->segments[i])) continue;
        const field_spec *f = schema_field_any_kind(spec, o->segments[i]);
        spec = f != NULL ? f->sub : NULL;
    }
    return spec;
}

/* The kind of a mapping as the document says it now, NO_KIND if it has no valid one. */
static int kind_in_document(const loader *ld, int map, const map_spec *spec)
{
    const char *word = yaml_tree_scalar(&ld->tree, value_of(ld, map, "kind"));
    const char *const *words = schema_find(spec, "kind")->choices;
    for (int k = 0; word != NULL && words[k] != NULL; k++)
        if (strcmp(word, words[k]) == 0) return k;
    return NO_KIND;
}

/* The field an override sets in a mapping (NULL where the schema cannot tell: a reserved
 * mapping, a mapping without a valid kind, a key of the file the conversion will reject); a key
 * it would add must be one the mapping allows. */
static ttbi_status override_field(const loader *ld, const yaml_override *o, const yaml_target *at,
                                  const field_spec **out)
{
    const map_spec *spec = spec_of_parent(o);
    const char *key = o->segments[o->n_segments - 1];
    int kinded = spec != NULL && spec->kinds != NULL;
    int kind = kinded ? kind_in_document(ld, at->parent, spec) : NO_KIND;
    *out = NULL;
    if (spec == NULL || (kinded && kind == NO_KIND)) return TTBI_OK;
    *out = schema_field(spec, kind, key);
    if (*out != NULL || at->index >= 0) return TTBI_OK;
    char keys[LIST_LEN], where[YAML_OVERRIDE_PATH_MAX + 32];
    if (o->n_segments == 1)
        snprintf(where, sizeof where, "the top level");
    else
        snprintf(where, sizeof where, "%.*s", yaml_override_prefix_length(o, o->n_segments - 2),
                 o->text);
    if (kinded)
        error_set(ld->err, YAML_OVERRIDE_ORIGIN, 0, 0, YAML_OVERRIDE_ORIGIN " %s: unknown key '%s' in %s (kind %s); expected "
                  "one of: %s", o->text, key, where, schema_find(spec, "kind")->choices[kind],
                  list_keys(spec, kind, keys));
    else
        error_set(ld->err, YAML_OVERRIDE_ORIGIN, 0, 0, YAML_OVERRIDE_ORIGIN " %s: unknown key '%s' in %s; expected one of: %s",
                  o->text, key, where, list_keys(spec, kind, keys));
    return TTBI_ERR_INPUT;
}

/* Set the override's value; setting one key of a mutually exclusive pair removes the other. */
static ttbi_status apply_override(loader *ld, const char *text)
{
    yaml_override o;
    yaml_target at;
    const field_spec *f = NULL;
    TRY(yaml_override_parse(text, &o, ld->err));
    TRY(yaml_tree_target(&ld->tree, &o, &at, ld->err));
    if (type_of(ld, at.parent) == YAML_MAPPING_NODE) TRY(override_field(ld, &o, &at, &f));
    TRY(yaml_tree_assign(&ld->tree, &o, &at, ld->err));
    if (f != NULL && f->exclusive != NULL) yaml_tree_remove(&ld->tree, at.parent, f->exclusive);
    return TTBI_OK;
}

static ttbi_status load(loader *ld, const char *const *overrides, size_t n_overrides, ttbi_case *c)
{
    if (ld->text != NULL) TRY(yaml_tree_load_buffer(&ld->tree, ld->text, ld->text_length, ld->file,
                                                    ld->err));
    else TRY(yaml_tree_load(&ld->tree, ld->file, ld->err));
    TRY(check_root(ld));
    for (size_t i = 0; i < n_overrides; i++) {
        if (overrides[i] == NULL) {
            error_set(ld->err, YAML_OVERRIDE_ORIGIN, 0, 0, "override %zu is NULL; expected "
                      "path.to.key=value", i);
            return TTBI_ERR_INPUT;
        }
        TRY(apply_override(ld, overrides[i]));
    }
    TRY(read_map(ld, yaml_tree_root(&ld->tree), "", &case_spec, c, -1, c));
    memcpy(c->path, ld->file, strlen(ld->file) + 1);
    return TTBI_OK;
}

/* The arguments a caller controls beyond the case: non-NULL pointers, limits.  source is the
 * path or the text (ttbi_case_load_buffer), what names it for the message ("f: path"). */
static ttbi_status check_arguments(const char *function, const char *source_name,
                                   const char *source, const char *name,
                                   const char *const *overrides, size_t n_overrides,
                                   ttbi_case **out, ttbi_error *err)
{
    TRY(api_require(out, function, "out", err));
    TRY(api_require(source, function, source_name, err));
    if (n_overrides > 0) TRY(api_require(overrides, function, "overrides", err));
    if (n_overrides > CASE_MAX_OVERRIDES) {
        error_set(err, YAML_OVERRIDE_ORIGIN, 0, 0, "%zu overrides exceed the limit of %d",
                  n_overrides, CASE_MAX_OVERRIDES);
        return TTBI_ERR_INPUT;
    }
    if (strlen(name) >= CASE_PATH_MAX) {
        error_set(err, NULL, 0, 0, "the case path is longer than %d characters", CASE_PATH_MAX - 1);
        return TTBI_ERR_INPUT;
    }
    return TTBI_OK;
}

/* Load the case of ld (a file, or text in memory) into a new ttbi_case. */
static ttbi_status load_new_case(loader *ld, const char *const *overrides, size_t n_overrides,
                                 ttbi_case **out)
{
    ld->c_numeric = newlocale(LC_NUMERIC_MASK, "C", (locale_t)0);
    if (ld->c_numeric == (locale_t)0) return error_nomem(ld->err, "the C locale for numbers");
    ttbi_case *c = calloc(1, sizeof *c);
    ttbi_status status = c != NULL ? load(ld, overrides, n_overrides, c)
                                   : error_nomem(ld->err, "the case");
    yaml_tree_free(&ld->tree);
    freelocale(ld->c_numeric);
    if (status == TTBI_OK)
        *out = c;
    else
        free(c);
    return status;
}

/* ---- the value of a key (calibration) --------------------------------------------------- */

/* The number at the key's path in the document after the overrides, or the schema's default
 * when the document leaves an optional key out. */
static ttbi_status key_number(loader *ld, const char *const *overrides, size_t n_overrides,
                              const char *key, double *out)
{
    char text[YAML_OVERRIDE_PATH_MAX + 2];
    yaml_override o;
    yaml_target at;
    if (ld->text != NULL) TRY(yaml_tree_load_buffer(&ld->tree, ld->text, ld->text_length, ld->file,
                                                    ld->err));
    else TRY(yaml_tree_load(&ld->tree, ld->file, ld->err));
    TRY(check_root(ld));
    for (size_t i = 0; i < n_overrides; i++) TRY(apply_override(ld, overrides[i]));
    snprintf(text, sizeof text, "%s=", key);
    TRY(yaml_override_parse(text, &o, ld->err));
    const map_spec *spec = spec_of_parent(&o);
    const field_spec *f = spec != NULL ? schema_field_any_kind(spec, o.segments[o.n_segments - 1])
                                       : NULL;
    if (f == NULL || (f->type != V_NUMBER && f->type != V_INTEGER)) {
        error_set(ld->err, NULL, 0, 0, "fit key %s: not a numeric key of the case; expected the "
                  "path of a number, as an override gives it (cases/README.md)", key);
        return TTBI_ERR_INPUT;
    }
    TRY(yaml_tree_target(&ld->tree, &o, &at, ld->err));
    const char *scalar = at.index >= 0 && type_of(ld, at.parent) == YAML_MAPPING_NODE
                             ? yaml_tree_scalar(&ld->tree, yaml_tree_value(&ld->tree, at.parent,
                                                                           at.index))
                             : NULL;
    if (scalar != NULL && is_number_syntax(scalar)) *out = c_strtod(ld, scalar);
    else if (scalar == NULL && f->presence == OPTIONAL) *out = f->default_value;
    else {
        error_set(ld->err, NULL, 0, 0, "fit key %s: the case gives it no number; expected a "
                  "number in the case or an optional key", key);
        return TTBI_ERR_INPUT;
    }
    return TTBI_OK;
}

ttbi_status case_key_number(const char *path, const char *yaml, size_t len,
                            const char *const *overrides, size_t n_overrides, const char *key,
                            double *out, ttbi_error *err)
{
    loader ld = {.file = path != NULL ? path : "<buffer>", .text = yaml, .text_length = len,
                 .err = err};
    if (strlen(key) >= YAML_OVERRIDE_PATH_MAX) {
        error_set(err, NULL, 0, 0, "fit key %.40s...: the key is too long", key);
        return TTBI_ERR_INPUT;
    }
    ld.c_numeric = newlocale(LC_NUMERIC_MASK, "C", (locale_t)0);
    if (ld.c_numeric == (locale_t)0) return error_nomem(err, "a locale to read the case");
    ttbi_status status = key_number(&ld, overrides, n_overrides, key, out);
    yaml_tree_free(&ld.tree);
    freelocale(ld.c_numeric);
    return status;
}

ttbi_status ttbi_case_load(const char *path, const char *const *overrides, size_t n_overrides,
                           ttbi_case **out, ttbi_error *err)
{
    error_clear(err);
    if (out != NULL) *out = NULL;
    TRY(check_arguments("ttbi_case_load", "path", path, path != NULL ? path : "", overrides,
                        n_overrides, out, err));
    loader ld = {.file = path, .err = err};
    return load_new_case(&ld, overrides, n_overrides, out);
}

ttbi_status ttbi_case_load_buffer(const char *yaml, size_t len, const char *name_for_errors,
                                  const char *const *overrides, size_t n_overrides,
                                  ttbi_case **out, ttbi_error *err)
{
    error_clear(err);
    if (out != NULL) *out = NULL;
    const char *name = name_for_errors != NULL ? name_for_errors : "<buffer>";
    TRY(check_arguments("ttbi_case_load_buffer", "yaml", yaml, name, overrides, n_overrides, out,
                        err));
    loader ld = {.file = name, .text = yaml, .text_length = len, .err = err};
    return load_new_case(&ld, overrides, n_overrides, out);
}

void ttbi_case_free(ttbi_case *c)
{
    free(c);
}

const char *ttbi_case_name(const ttbi_case *c)
{
    return c != NULL ? c->name : NULL;
}

void case_defaults(ttbi_case *c)
{
    memset(c, 0, sizeof *c);
    store_defaults(&case_spec, c);
}

void case_track_defaults(case_track *t)
{
    memset(t, 0, sizeof *t);
    store_defaults(schema_find(&case_spec, "track")->sub, t);
}
