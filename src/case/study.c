/*
 * study.c — a parametric study file (cases/README.md, "Study files"): a base case, overrides for
 * every point, one or more axes of values or named variants combined as a product or zipped,
 * and an optional Monte Carlo over irregularity.seed.  Loading expands and validates every point
 * (the base case loaded with that point's overrides) before anything runs, and reports an error
 * at the line and column of the study file that produced the bad override.
 *
 * Point order: the first axis varies slowest, the seeds fastest; a "group" is a point of the
 * axes without the seed, so point = group · n_seeds + seed index.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case/case.h"
#include "base/api_struct.h"
#include "base/error.h"
#include "case/yaml_tree.h"

enum { STUDY_MAX_AXES = 8, STUDY_LABEL_MAX = 64, STUDY_POINTS_MAX = 1000000 };

/* "key=value" and where in the study file it came from. */
typedef struct {
    char *text;
    long line, column;
} study_override;

/* One value of an axis: its label and its overrides, pool[first .. first + count). */
typedef struct {
    char label[STUDY_LABEL_MAX];
    int first, count;
} study_level;

typedef struct {
    char name[STUDY_LABEL_MAX];
    study_level *levels;
    int n_levels;
} study_axis;

struct ttbi_study {
    char path[CASE_PATH_MAX], base[CASE_PATH_MAX], name[CASE_NAME_MAX];
    study_override *pool;
    int n_pool, pool_capacity;
    study_level set;              /* the overrides of every point */
    study_axis axes[STUDY_MAX_AXES + 1]; /* the user's axes, then the seeds (has_seeds) */
    int n_axes, has_seeds, zip;
    size_t n_groups, n_seeds, n_points;
    long *seed_of_point;          /* the irregularity seed each point runs, -1 if not a PSD */
};

typedef struct {
    ttbi_study *s;
    yaml_tree tree;
    ttbi_error *err;
} study_loader;

/* ---- reading the file ---------------------------------------------------------------------- */

static ttbi_status fail_at(const study_loader *ld, int node, const char *fmt, const char *what,
                           const char *detail)
{
    error_set(ld->err, ld->s->path, yaml_tree_line(&ld->tree, node),
              yaml_tree_column(&ld->tree, node), fmt, what, detail);
    return TTBI_ERR_INPUT;
}

static int is_type(const study_loader *ld, int node, yaml_node_type_t type)
{
    const yaml_node_t *n = yaml_tree_node(&ld->tree, node);
    return n != NULL && n->type == type;
}

static int value_of(const study_loader *ld, int map, const char *key)
{
    int i = yaml_tree_find(&ld->tree, map, key);
    return i < 0 ? 0 : yaml_tree_value(&ld->tree, map, i);
}

/* Every key of map must be one of allowed (NULL-terminated). */
static ttbi_status check_keys(const study_loader *ld, int map, const char *where,
                              const char *const *allowed, const char *expected)
{
    for (int i = 0; i < yaml_tree_size(&ld->tree, map); i++) {
        int key = yaml_tree_key(&ld->tree, map, i);
        const char *k = yaml_tree_scalar(&ld->tree, key);
        int ok = 0;
        for (int j = 0; k != NULL && allowed[j] != NULL; j++) ok |= strcmp(k, allowed[j]) == 0;
        if (!ok) {
            char what[160];
            snprintf(what, sizeof what, "unknown key '%.60s' in %.60s", k ? k : "?", where);
            return fail_at(ld, key, "%s; expected %s", what, expected);
        }
    }
    return TTBI_OK;
}

/* Append "key=value" to the pool, located at node of the file. */
static ttbi_status push_override(study_loader *ld, const char *key, const char *value, int node)
{
    ttbi_study *s = ld->s;
    if (s->n_pool == s->pool_capacity) {
        int capacity = s->pool_capacity ? 2 * s->pool_capacity : 16;
        study_override *p = realloc(s->pool, (size_t)capacity * sizeof *p);
        if (p == NULL) return error_nomem(ld->err, "the study's overrides");
        s->pool = p;
        s->pool_capacity = capacity;
    }
    size_t length = strlen(key) + strlen(value) + 2;
    char *text = malloc(length);
    if (text == NULL) return error_nomem(ld->err, "an override of the study");
    snprintf(text, length, "%s=%s", key, value);
    s->pool[s->n_pool++] = (study_override){text, yaml_tree_line(&ld->tree, node),
                                            yaml_tree_column(&ld->tree, node)};
    return TTBI_OK;
}

static ttbi_status add_override(study_loader *ld, const char *key, int value_node)
{
    const char *value = yaml_tree_scalar(&ld->tree, value_node);
    if (value == NULL)
        return fail_at(ld, value_node, "%s: %s", key, "expected a single value (a scalar)");
    return push_override(ld, key, value, value_node);
}

/* A `set:` mapping of key: value pairs into the pool, as one level. */
static ttbi_status read_set(study_loader *ld, int map, study_level *level)
{
    level->first = ld->s->n_pool;
    if (map == 0) return TTBI_OK;
    if (!is_type(ld, map, YAML_MAPPING_NODE))
        return fail_at(ld, map, "%s: %s", "set", "expected a mapping of key.path: value");
    for (int i = 0; i < yaml_tree_size(&ld->tree, map); i++) {
        int key = yaml_tree_key(&ld->tree, map, i);
        const char *k = yaml_tree_scalar(&ld->tree, key);
        if (k == NULL || k[0] == '\0')
            return fail_at(ld, key, "%s: %s", "set", "expected a key path such as solver.dt_s");
        TRY(add_override(ld, k, yaml_tree_value(&ld->tree, map, i)));
        level->count++;
    }
    return TTBI_OK;
}

static ttbi_status copy_label(const study_loader *ld, int node, char *label, const char *text)
{
    if (text == NULL || text[0] == '\0')
        return fail_at(ld, node, "%s: %s", "axes", "expected a non-empty name or value");
    if (strlen(text) >= STUDY_LABEL_MAX)
        return fail_at(ld, node, "%s is longer than 63 characters; %s", "this label",
                       "expected a shorter value or a named variant");
    memcpy(label, text, strlen(text) + 1);
    return TTBI_OK;
}

static ttbi_status new_levels(study_loader *ld, int list, study_axis *axis, const char *key)
{
    if (!is_type(ld, list, YAML_SEQUENCE_NODE) || yaml_tree_size(&ld->tree, list) == 0)
        return fail_at(ld, list ? list : 1, "axes: %s %s", key, "expected a non-empty list");
    axis->n_levels = yaml_tree_size(&ld->tree, list);
    axis->levels = calloc((size_t)axis->n_levels, sizeof *axis->levels);
    return axis->levels == NULL ? error_nomem(ld->err, "the values of an axis") : TTBI_OK;
}

/* {key: path, values: [...], name: optional column name} */
static ttbi_status read_values_axis(study_loader *ld, int map, study_axis *axis)
{
    static const char *const keys[] = {"key", "values", "name", NULL};
    TRY(check_keys(ld, map, "an axis of values", keys, "key, values and name"));
    int key_node = value_of(ld, map, "key"), values = value_of(ld, map, "values");
    const char *key = yaml_tree_scalar(&ld->tree, key_node);
    if (key == NULL || key[0] == '\0')
        return fail_at(ld, key_node ? key_node : map, "axes: %s %s", "key",
                       "expected a key path such as bridge.stiffness_factor");
    TRY(new_levels(ld, values, axis, "values"));
    int name = value_of(ld, map, "name");
    TRY(copy_label(ld, name ? name : key_node, axis->name,
                   name ? yaml_tree_scalar(&ld->tree, name) : key));
    for (int i = 0; i < axis->n_levels; i++) {
        int item = yaml_tree_item(&ld->tree, values, i);
        study_level *level = &axis->levels[i];
        level->first = ld->s->n_pool;
        level->count = 1;
        TRY(add_override(ld, key, item));
        TRY(copy_label(ld, item, level->label, yaml_tree_scalar(&ld->tree, item)));
    }
    return TTBI_OK;
}

/* {name: axis name, variants: [{name: label, set: {...}}, ...]} */
static ttbi_status read_variants_axis(study_loader *ld, int map, study_axis *axis)
{
    static const char *const keys[] = {"name", "variants", NULL};
    static const char *const variant_keys[] = {"name", "set", NULL};
    TRY(check_keys(ld, map, "an axis of variants", keys, "name and variants"));
    int name = value_of(ld, map, "name"), variants = value_of(ld, map, "variants");
    TRY(copy_label(ld, name ? name : map, axis->name, yaml_tree_scalar(&ld->tree, name)));
    TRY(new_levels(ld, variants, axis, "variants"));
    for (int i = 0; i < axis->n_levels; i++) {
        int item = yaml_tree_item(&ld->tree, variants, i);
        if (!is_type(ld, item, YAML_MAPPING_NODE))
            return fail_at(ld, item, "axes: %s; %s", "a variant",
                           "expected a mapping {name: ..., set: {key.path: value, ...}}");
        TRY(check_keys(ld, item, "a variant", variant_keys, "name and set"));
        int label = value_of(ld, item, "name");
        TRY(copy_label(ld, label ? label : item, axis->levels[i].label,
                       yaml_tree_scalar(&ld->tree, label)));
        TRY(read_set(ld, value_of(ld, item, "set"), &axis->levels[i]));
    }
    return TTBI_OK;
}

static ttbi_status read_axes(study_loader *ld, int list)
{
    ttbi_study *s = ld->s;
    if (!is_type(ld, list, YAML_SEQUENCE_NODE) || yaml_tree_size(&ld->tree, list) == 0)
        return fail_at(ld, list ? list : 1, "%s: %s", "axes",
                       "expected a list of {key, values} or {name, variants} axes");
    if (yaml_tree_size(&ld->tree, list) > STUDY_MAX_AXES)
        return fail_at(ld, list, "%s: %s", "axes", "expected at most 8 axes");
    for (int i = 0; i < yaml_tree_size(&ld->tree, list); i++) {
        int map = yaml_tree_item(&ld->tree, list, i);
        if (!is_type(ld, map, YAML_MAPPING_NODE))
            return fail_at(ld, map, "%s: %s", "axes", "expected a mapping {key, values} or "
                           "{name, variants}");
        study_axis *axis = &s->axes[s->n_axes++];
        TRY(value_of(ld, map, "variants") ? read_variants_axis(ld, map, axis)
                                          : read_values_axis(ld, map, axis));
    }
    return TTBI_OK;
}

static ttbi_status read_integer(const study_loader *ld, int node, const char *key, long lo,
                                long hi, long *out)
{
    const char *text = yaml_tree_scalar(&ld->tree, node);
    char *end = NULL;
    long v = text ? strtol(text, &end, 10) : 0;
    if (text == NULL || end == text || *end != '\0' || v < lo || v > hi) {
        char expected[80];
        snprintf(expected, sizeof expected, "expected an integer >= %ld and <= %ld", lo, hi);
        return fail_at(ld, node, "seeds.%s: %s", key, expected);
    }
    *out = v;
    return TTBI_OK;
}

/* seeds: {count: N, first: S} — one more axis, innermost, of irregularity.seed values. */
static ttbi_status read_seeds(study_loader *ld, int map)
{
    static const char *const keys[] = {"count", "first", NULL};
    if (!is_type(ld, map, YAML_MAPPING_NODE))
        return fail_at(ld, map, "%s: %s", "seeds", "expected a mapping {count: N, first: S}");
    TRY(check_keys(ld, map, "seeds", keys, "count and first"));
    long count = 0, first = 1;
    int count_node = value_of(ld, map, "count"), first_node = value_of(ld, map, "first");
    if (count_node == 0)
        return fail_at(ld, map, "%s: %s", "seeds", "missing key count; expected the number of seeds");
    TRY(read_integer(ld, count_node, "count", 1, STUDY_POINTS_MAX, &count));
    if (first_node) TRY(read_integer(ld, first_node, "first", 0, 4294967295L - count + 1, &first));
    study_axis *axis = &ld->s->axes[ld->s->n_axes];
    snprintf(axis->name, sizeof axis->name, "seed");
    axis->n_levels = (int)count;
    if ((axis->levels = calloc((size_t)axis->n_levels, sizeof *axis->levels)) == NULL)
        return error_nomem(ld->err, "the seeds of the study");
    for (int i = 0; i < axis->n_levels; i++) {
        char seed[32];
        snprintf(seed, sizeof seed, "%ld", first + i);
        axis->levels[i] = (study_level){.first = ld->s->n_pool, .count = 1};
        snprintf(axis->levels[i].label, STUDY_LABEL_MAX, "%s", seed);
        /* every seed override points at the count of the seeds mapping */
        TRY(push_override(ld, "irregularity.seed", seed, count_node));
    }
    ld->s->has_seeds = 1;
    return TTBI_OK;
}

/* base: the case file, relative to the study file's directory unless absolute. */
static ttbi_status read_base(study_loader *ld, int node)
{
    ttbi_study *s = ld->s;
    const char *base = yaml_tree_scalar(&ld->tree, node);
    if (base == NULL || base[0] == '\0')
        return fail_at(ld, node ? node : 1, "%s: %s", "base",
                       "expected the path of a case file, relative to the study file");
    const char *slash = strrchr(s->path, '/');
    int dir_length = base[0] != '/' && slash != NULL ? (int)(slash - s->path) + 1 : 0;
    if ((size_t)dir_length + strlen(base) >= sizeof s->base)
        return fail_at(ld, node, "%s: %s", "base", "the path is too long");
    snprintf(s->base, sizeof s->base, "%.*s%s", dir_length, s->path, base);
    return TTBI_OK;
}

static ttbi_status read_combine(study_loader *ld, int node)
{
    const char *word = yaml_tree_scalar(&ld->tree, node);
    if (node == 0 || (word && strcmp(word, "product") == 0)) return TTBI_OK;
    if (word && strcmp(word, "zip") == 0) {
        ld->s->zip = 1;
        return TTBI_OK;
    }
    return fail_at(ld, node, "%s: %s", "combine", "expected product (every combination of the "
                   "axes) or zip (the i-th value of every axis together)");
}

/* The name: `name:` if given, else the file name without directory and extension. */
static ttbi_status read_name(study_loader *ld, int node)
{
    ttbi_study *s = ld->s;
    const char *name = node ? yaml_tree_scalar(&ld->tree, node) : NULL;
    if (node != 0 && (name == NULL || name[0] == '\0' || strlen(name) >= sizeof s->name))
        return fail_at(ld, node, "%s: %s", "name", "expected a short name (up to 63 characters)");
    if (name == NULL) {
        const char *slash = strrchr(s->path, '/');
        name = slash ? slash + 1 : s->path;
    }
    snprintf(s->name, sizeof s->name, "%.63s", name);
    char *dot = node == 0 ? strrchr(s->name, '.') : NULL;
    if (dot != NULL && dot != s->name) *dot = '\0';
    return TTBI_OK;
}

static ttbi_status count_points(study_loader *ld, int axes_node)
{
    ttbi_study *s = ld->s;
    size_t groups = 1;
    for (int a = 0; a < s->n_axes; a++) {
        size_t n = (size_t)s->axes[a].n_levels;
        if (s->zip && n != (size_t)s->axes[0].n_levels)
            return fail_at(ld, axes_node, "%s: %s", "combine: zip",
                           "expected every axis to have the same number of values");
        if (!s->zip && groups > STUDY_POINTS_MAX / n)
            return fail_at(ld, axes_node, "%s: %s", "axes", "more than a million points");
        groups = s->zip ? n : groups * n;
    }
    s->n_groups = groups;
    s->n_seeds = s->has_seeds ? (size_t)s->axes[s->n_axes].n_levels : 1;
    if (groups > STUDY_POINTS_MAX / s->n_seeds)
        return fail_at(ld, axes_node, "%s: %s", "seeds", "more than a million points");
    s->n_points = groups * s->n_seeds;
    return TTBI_OK;
}

static ttbi_status read_study(study_loader *ld)
{
    static const char *const keys[] = {"name", "base", "set", "axes", "combine", "seeds", NULL};
    int root = yaml_tree_root(&ld->tree);
    if (!is_type(ld, root, YAML_MAPPING_NODE))
        return fail_at(ld, root ? root : 1, "%s: %s", "the study file",
                       "expected a mapping with base, axes and optionally set, combine, seeds");
    TRY(check_keys(ld, root, "the study", keys, "name, base, set, axes, combine or seeds"));
    TRY(read_name(ld, value_of(ld, root, "name")));
    TRY(read_base(ld, value_of(ld, root, "base")));
    TRY(read_set(ld, value_of(ld, root, "set"), &ld->s->set));
    TRY(read_axes(ld, value_of(ld, root, "axes")));
    TRY(read_combine(ld, value_of(ld, root, "combine")));
    int seeds = value_of(ld, root, "seeds");
    if (seeds != 0) TRY(read_seeds(ld, seeds));
    return count_points(ld, value_of(ld, root, "axes"));
}

/* The study file's document into ld->s (the caller frees the tree). */
static ttbi_status read_study_file(study_loader *ld)
{
    TRY(yaml_tree_load(&ld->tree, ld->s->path, ld->err));
    return read_study(ld);
}

/* ---- points ---------------------------------------------------------------------------------- */

/* The level of axis a at point. */
static const study_level *level_of(const ttbi_study *s, size_t point, int a)
{
    size_t group = point / s->n_seeds;
    if (a == s->n_axes) return &s->axes[a].levels[point % s->n_seeds];
    if (s->zip) return &s->axes[a].levels[group];
    for (int b = s->n_axes - 1; b > a; b--) group /= (size_t)s->axes[b].n_levels;
    return &s->axes[a].levels[group % (size_t)s->axes[a].n_levels];
}

/* The overrides of a point in the order they apply (later ones win). */
static size_t point_overrides(const ttbi_study *s, size_t point, const study_override **out,
                              size_t max)
{
    size_t n = 0;
    for (int a = -1; a < s->n_axes + s->has_seeds; a++) {
        const study_level *level = a < 0 ? &s->set : level_of(s, point, a);
        for (int i = 0; i < level->count; i++, n++)
            if (n < max) out[n] = &s->pool[level->first + i];
    }
    return n;
}

/* "point 17 (stiffness=0.9, seed=3)" */
static void describe_point(const ttbi_study *s, size_t point, char *buf, size_t size)
{
    int used = snprintf(buf, size, "point %zu (", point);
    for (int a = 0; a < s->n_axes + s->has_seeds && used > 0 && (size_t)used < size; a++)
        used += snprintf(buf + used, size - (size_t)used, "%s%s=%s", a ? ", " : "",
                         s->axes[a].name, level_of(s, point, a)->label);
    if (used > 0 && (size_t)used < size) snprintf(buf + used, size - (size_t)used, ")");
}

/* A case error of a point, located in the study file when an override of the point caused it. */
static ttbi_status point_error(const ttbi_study *s, size_t point, const study_override *const *o,
                               size_t n, const ttbi_error *e, ttbi_error *err)
{
    char where[320];
    describe_point(s, point, where, sizeof where);
    const char *msg = e->message;
    if (strcmp(e->file, YAML_OVERRIDE_ORIGIN) != 0) {
        error_set(err, e->file, e->line, e->column, "%s of study %s: %s", where, s->path, msg);
        return TTBI_ERR_INPUT;
    }
    size_t origin = strlen(YAML_OVERRIDE_ORIGIN " ");
    if (strncmp(msg, YAML_OVERRIDE_ORIGIN " ", origin) == 0) msg += origin;
    for (size_t i = 0; i < n; i++) {
        size_t len = strlen(o[i]->text);
        if (strncmp(msg, o[i]->text, len) == 0 && msg[len] == ':') {
            error_set(err, s->path, o[i]->line, o[i]->column, "%s: %s", where, msg);
            return TTBI_ERR_INPUT;
        }
    }
    error_set(err, s->path, 0, 0, "%s: %s", where, msg);
    return TTBI_ERR_INPUT;
}

ttbi_status ttbi_study_point_case(const ttbi_study *s, size_t point, ttbi_case **out,
                                  ttbi_error *err)
{
    error_clear(err);
    TRY(api_require(out, "ttbi_study_point_case", "out", err));
    *out = NULL;
    TRY(api_require(s, "ttbi_study_point_case", "s", err));
    if (point >= s->n_points) {
        error_set(err, s->path, 0, 0, "point %zu is beyond the study's %zu points", point,
                  s->n_points);
        return TTBI_ERR_INPUT;
    }
    const study_override *o[CASE_MAX_OVERRIDES];
    const char *texts[CASE_MAX_OVERRIDES];
    size_t n = point_overrides(s, point, o, CASE_MAX_OVERRIDES);
    if (n > CASE_MAX_OVERRIDES) {
        error_set(err, s->path, 0, 0, "point %zu has %zu overrides; expected at most %d", point,
                  n, CASE_MAX_OVERRIDES);
        return TTBI_ERR_INPUT;
    }
    for (size_t i = 0; i < n; i++) texts[i] = o[i]->text;
    ttbi_error e;
    ttbi_status status = ttbi_case_load(s->base, texts, n, out, &e);
    if (status == TTBI_OK) return TTBI_OK;
    if (status != TTBI_ERR_INPUT) {
        if (err != NULL) *err = e;
        return status;
    }
    return point_error(s, point, o, n, &e, err);
}

/* Load every point once: a bad value anywhere is an error before anything runs. */
static ttbi_status validate_points(ttbi_study *s, ttbi_error *err)
{
    s->seed_of_point = malloc(s->n_points * sizeof *s->seed_of_point);
    if (s->seed_of_point == NULL) return error_nomem(err, "the seeds of the study's points");
    for (size_t p = 0; p < s->n_points; p++) {
        ttbi_case *c;
        TRY(ttbi_study_point_case(s, p, &c, err));
        s->seed_of_point[p] = c->irregularity.kind == IRREG_PSD ? (long)c->irregularity.seed : -1;
        ttbi_case_free(c);
    }
    return TTBI_OK;
}

/* The study file read and every point validated, into s. */
static ttbi_status load_study(ttbi_study *s, ttbi_error *err)
{
    study_loader ld = {.s = s, .err = err};
    ttbi_status status = read_study_file(&ld);
    yaml_tree_free(&ld.tree);
    TRY(status);
    return validate_points(s, err);
}

/* ---- the API --------------------------------------------------------------------------------- */

ttbi_status ttbi_study_load(const char *path, ttbi_study **out, ttbi_error *err)
{
    error_clear(err);
    TRY(api_require(out, "ttbi_study_load", "out", err));
    *out = NULL;
    TRY(api_require(path, "ttbi_study_load", "path", err));
    if (strlen(path) >= CASE_PATH_MAX) {
        error_set(err, NULL, 0, 0, "the study path is longer than %d characters", CASE_PATH_MAX - 1);
        return TTBI_ERR_INPUT;
    }
    ttbi_study *s = calloc(1, sizeof *s);
    if (s == NULL) return error_nomem(err, "the study");
    snprintf(s->path, sizeof s->path, "%s", path);
    ttbi_status status = load_study(s, err);
    if (status != TTBI_OK) {
        ttbi_study_free(s);
        return status;
    }
    *out = s;
    return TTBI_OK;
}

void ttbi_study_free(ttbi_study *s)
{
    if (s == NULL) return;
    for (int i = 0; i < s->n_pool; i++) free(s->pool[i].text);
    free(s->pool);
    for (int a = 0; a <= STUDY_MAX_AXES; a++) free(s->axes[a].levels);
    free(s->seed_of_point);
    free(s);
}

const char *ttbi_study_name(const ttbi_study *s)
{
    return s != NULL ? s->name : NULL;
}

const char *ttbi_study_base(const ttbi_study *s)
{
    return s != NULL ? s->base : NULL;
}

size_t ttbi_study_point_count(const ttbi_study *s)
{
    return s != NULL ? s->n_points : 0;
}

size_t ttbi_study_group_count(const ttbi_study *s)
{
    return s != NULL ? s->n_groups : 0;
}

size_t ttbi_study_seed_count(const ttbi_study *s)
{
    return s != NULL && s->has_seeds ? s->n_seeds : 0;
}

size_t ttbi_study_axis_count(const ttbi_study *s)
{
    return s != NULL ? (size_t)s->n_axes : 0;
}

const char *ttbi_study_axis_name(const ttbi_study *s, size_t axis)
{
    return axis < ttbi_study_axis_count(s) ? s->axes[axis].name : NULL;
}

const char *ttbi_study_point_label(const ttbi_study *s, size_t point, size_t axis)
{
    if (point >= ttbi_study_point_count(s) || axis >= ttbi_study_axis_count(s)) return NULL;
    return level_of(s, point, (int)axis)->label;
}

long ttbi_study_point_seed(const ttbi_study *s, size_t point)
{
    return point < ttbi_study_point_count(s) ? s->seed_of_point[point] : -1;
}

ttbi_status ttbi_study_point_overrides(const ttbi_study *s, size_t point, const char **texts,
                                       size_t max, size_t *n_out, ttbi_error *err)
{
    error_clear(err);
    TRY(api_require(n_out, "ttbi_study_point_overrides", "n_out", err));
    *n_out = 0;
    TRY(api_require(s, "ttbi_study_point_overrides", "s", err));
    if (max > 0) TRY(api_require(texts, "ttbi_study_point_overrides", "texts", err));
    if (point >= s->n_points) {
        error_set(err, NULL, 0, 0, "ttbi_study_point_overrides: point is %zu; the study has %zu "
                  "points", point, s->n_points);
        return TTBI_ERR_INPUT;
    }
    const study_override *o[CASE_MAX_OVERRIDES];
    size_t n = point_overrides(s, point, o, CASE_MAX_OVERRIDES);
    for (size_t i = 0; i < n && i < max && i < CASE_MAX_OVERRIDES; i++) texts[i] = o[i]->text;
    *n_out = n;
    return TTBI_OK;
}
