/*
 * case_overrides.c — "path.to.key=value" overrides applied to a case document before it is read
 * (cases/README.md, "Overrides"): the key must be one the schema allows in its mapping, and
 * setting one key of a mutually exclusive pair removes the other.
 */
#include "case/case_overrides.h"

#include <stdio.h>
#include <string.h>

#include "case/case_scalars.h"

static int is_index(const char *s)
{
    return s[0] != '\0' && s[strspn(s, "0123456789")] == '\0';
}

/* The table of the mapping that holds the override's key, NULL where the schema has none
 * (a reserved mapping).  Keys of the schema are never numbers, so numeric segments are list
 * indices and keep the table of the list's items. */
const map_spec *spec_of_parent(const yaml_override *o)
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
ttbi_status apply_override(loader *ld, const char *text)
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
