/*
 * case_reader.c — the generic reader (case_reader.h).  It walks a mapping with its table
 * (case_schema.h): its kind first (if it has one), then its keys (unknown, duplicate, missing,
 * mutually exclusive), its numbers stored as double or int (those in SI units, then those
 * converted) or their defaults, the positions on the girder, then every other field in the
 * order of the table (choices, names, texts, paths, flags, mappings, and lists item by item,
 * names unique within a list), and last the mapping's validate function: the checks that
 * involve several keys (case_rules.c).  The first error found is the one reported.
 */
#include "case/case_reader.h"

#include <limits.h>
#include <stdio.h>
#include <string.h>

ttbi_status expect_map(const loader *ld, int node, const char *path)
{
    if (type_of(ld, node) == YAML_MAPPING_NODE) return TTBI_OK;
    return fail_expected(ld, node, path, "a mapping");
}

ttbi_status loader_open(loader *ld, const map_spec *spec, const char *what)
{
    TRY(c_numeric_open(&ld->c_numeric, ld->err));
    if (ld->text != NULL)
        TRY(yaml_tree_load_buffer(&ld->tree, ld->text, ld->text_length, ld->file, ld->err));
    else
        TRY(yaml_tree_load(&ld->tree, ld->file, ld->err));
    int root = yaml_tree_root(&ld->tree);
    char keys[LIST_LEN];
    if (root != 0) return expect_map(ld, root, "");
    error_set(ld->err, ld->file, 0, 0, "%s is empty; expected a mapping with the keys %s", what,
              list_keys(spec, NO_KIND, keys));
    return TTBI_ERR_INPUT;
}

void loader_close(loader *ld)
{
    yaml_tree_free(&ld->tree);
    c_numeric_close(&ld->c_numeric);
}

/* A list of min_items to max_items items; its length in *n. */
ttbi_status expect_list(const loader *ld, int node, const char *path, int min_items,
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

/* Whether one of the keys that waive f is given in map. */
static int waived(const loader *ld, int map, const field_spec *f)
{
    for (size_t i = 0; f->waived_by != NULL && f->waived_by[i] != NULL; i++)
        if (value_of(ld, map, f->waived_by[i]) != 0) return 1;
    return 0;
}

static ttbi_status check_present(const loader *ld, int map, const char *path, const field_spec *f)
{
    char unit[32] = "";
    if (f->unit[0] != '\0') snprintf(unit, sizeof unit, ", %s", f->unit);
    if (f->presence == REQUIRED && value_of(ld, map, f->key) == 0)
        return fail(ld, map, path, "missing required key '%s' (%s%s)", f->key, f->doc, unit);
    if (f->presence == ONE_OF && value_of(ld, map, f->key) == 0 &&
        value_of(ld, map, f->exclusive) == 0 && !waived(ld, map, f))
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
void store_defaults(const map_spec *spec, void *dest)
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

double girder_length_m(const case_bridge *b)
{
    double L = 0.0;
    for (int i = 0; i < b->n_spans; i++) L += b->spans_m[i];
    return L;
}

/* x (the value of key of map) within [lo, hi] up to POSITION_TOL_M. */
ttbi_status check_position(const loader *ld, int map, const char *path, const char *key,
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
    const ttbi_case *c = m->top; /* positions on the girder are keys of case files */
    return check_position(m->ld, m->map, m->path, f->key, *x, 0.0, girder_length_m(&c->bridge),
                          "the girder");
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
        TRY(read_map(ld, item, item_p, f->sub, dest, i, m->top));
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
    TRY(read_map(m->ld, node, path, f->sub, dest, -1, m->top));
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
ttbi_status read_map(const loader *ld, int map, const char *path, const map_spec *spec,
                            void *dest, int index, void *top)
{
    map_read m = {.ld = ld, .map = map, .path = path, .dest = dest, .kind = NO_KIND,
                  .index = index, .top = top};
    if (spec->kinds != NULL) TRY(read_kind(&m, spec));
    TRY(check_keys(ld, map, path, spec, m.kind));
    TRY(for_each_field(&m, spec, read_si_number));
    TRY(for_each_field(&m, spec, read_converted_number));
    TRY(for_each_field(&m, spec, check_on_girder));
    TRY(for_each_field(&m, spec, read_other_field));
    return spec->validate != NULL ? spec->validate(&m) : TTBI_OK;
}
