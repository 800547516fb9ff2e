/*
 * case_load.c — loading and validating a YAML case file into a ttbi_case (case.h), after applying
 * "path.to.key=value" overrides to the document (case_overrides.c); cases/README.md documents
 * every key.  The schema is a set of tables (case_schema.c) that the generic reader
 * (case_reader.c) walks; the errors are located as cases/README.md, "Errors", says
 * (case_messages.h).  Also the number a key has in a case (the calibration's starting values).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case/case.h"
#include "base/api_struct.h"
#include "case/case_overrides.h"
#include "case/case_reader.h"

/* ---- the case ------------------------------------------------------------------------------ */

/* The overrides applied to the open document of ld, then the document read into c. */
static ttbi_status load(loader *ld, const char *const *overrides, size_t n_overrides, ttbi_case *c)
{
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
    ttbi_case *c = NULL;
    ttbi_status status = loader_open(ld, &case_spec, "the case file");
    if (status == TTBI_OK && (c = calloc(1, sizeof *c)) == NULL)
        status = error_nomem(ld->err, "the case");
    if (status == TTBI_OK) status = load(ld, overrides, n_overrides, c);
    loader_close(ld);
    if (status == TTBI_OK)
        *out = c;
    else
        free(c);
    return status;
}

/* ---- the value of a key (calibration) --------------------------------------------------- */

/* The number at the key's path in the open document of ld after the overrides, or the schema's
 * default when the document leaves an optional key out. */
static ttbi_status key_number(loader *ld, const char *const *overrides, size_t n_overrides,
                              const char *key, double *out)
{
    char text[YAML_OVERRIDE_PATH_MAX + 2];
    yaml_override o;
    yaml_target at;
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
    ttbi_status status = loader_open(&ld, &case_spec, "the case file");
    if (status == TTBI_OK) status = key_number(&ld, overrides, n_overrides, key, out);
    loader_close(&ld);
    return status;
}

int case_key_fittable(const char *key, char *sections, size_t size)
{
    size_t len = strcspn(key, "."), n = 0;
    int fittable = 0;
    if (sections != NULL && size > 0) sections[0] = '\0';
    for (size_t i = 0; i < case_spec.n_fields; i++) {
        const field_spec *f = &case_spec.fields[i];
        if (f->sub == NULL || !f->sub->fittable) continue;
        if (strlen(f->key) == len && strncmp(key, f->key, len) == 0) fittable = 1;
        if (sections != NULL && n < size)
            n += (size_t)snprintf(sections + n, size - n, "%s%s", n ? ", " : "", f->key);
    }
    return fittable;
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
