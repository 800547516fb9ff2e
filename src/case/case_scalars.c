/*
 * case_scalars.c — single values of a document as the schema types them (case_scalars.h).
 * Numbers follow the YAML 1.2 core schema and are parsed in the C locale whatever the caller's
 * locale is; a number outside its range or its plausibility bounds (cases/README.md,
 * "Plausibility bounds") is an error that says which bound.
 */
#include "case/case_scalars.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int is_nonfinite(const char *s)
{
    static const char *const words[] = {".inf", ".Inf", ".INF", ".nan", ".NaN", ".NAN", NULL};
    return is_one_of(s + (s[0] == '+' || s[0] == '-'), words);
}


int value_of(const loader *ld, int map, const char *key)
{
    int i = yaml_tree_find(&ld->tree, map, key);
    return i >= 0 ? yaml_tree_value(&ld->tree, map, i) : 0;
}

yaml_node_type_t type_of(const loader *ld, int node)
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
int is_number_syntax(const char *s)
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

double c_strtod(const loader *ld, const char *s)
{
    locale_t previous = c_numeric_enter(&ld->c_numeric);
    double v = strtod(s, NULL);
    c_numeric_leave(previous);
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
ttbi_status read_number(const loader *ld, int node, const char *path, const field_spec *f,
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
ttbi_status read_integer(const loader *ld, int node, const char *path,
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

ttbi_status read_int(const loader *ld, int node, const char *path, const field_spec *f,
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
ttbi_status read_choice(const loader *ld, int node, const char *path,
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
ttbi_status read_name(const loader *ld, int node, const char *path, const char *extra_chars,
                             char out[CASE_NAME_MAX])
{
    const char *s = yaml_tree_scalar(&ld->tree, node);
    if (s == NULL) return fail_expected(ld, node, path, "a name");
    size_t n = strlen(s);
    if (n == 0 && extra_chars == NULL)
        return fail(ld, node, path, "empty name; expected 1 to %d characters", CASE_NAME_MAX - 1);
    if (n == 0)
        return fail(ld, node, path, "empty name; expected 1 to %d characters of [A-Za-z0-9%s]",
                    CASE_NAME_MAX - 1, extra_chars);
    if (n >= CASE_NAME_MAX)
        return fail(ld, node, path, "'%.*s...' is %zu characters long; expected at most %d",
                    QUOTE_MAX, s, n, CASE_NAME_MAX - 1);
    for (const char *p = s; extra_chars != NULL && *p != '\0'; p++) {
        int letter = (*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z');
        int digit = *p >= '0' && *p <= '9';
        if (!letter && !digit && strchr(extra_chars, *p) == NULL)
            return fail(ld, node, path, "'%s' has characters outside [A-Za-z0-9%s]; expected a "
                        "name of those characters", s, extra_chars);
    }
    memcpy(out, s, n + 1);
    return TTBI_OK;
}

/* A text shorter than size characters. */
ttbi_status read_text(const loader *ld, int node, const char *path, size_t size,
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
ttbi_status read_path(const loader *ld, int node, const char *path, size_t size, char *out)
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
