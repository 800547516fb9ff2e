/*
 * campaign_train.c — a passage's train in the base case (README "Monitoring: the passage
 * runner"): the base case's YAML text with its train's axles, axles_file, vehicle_types and
 * consist removed and the passage's axles written in their place (`train.axles`, cases/README.md
 * "A train as its axles"), or with its train's consist replaced by the passage's consist text
 * (base/consist_text.h) as a `train.consist` list of the base case's vehicle types, and with its
 * speed keys removed and the passage's speed profile written in their place
 * (`train.speed_profile`, cases/README.md "Speeds that change"), as libyaml parses and emits it.
 * So a passage may have any number of axles or vehicles whatever the base case's train is, and
 * any speed whatever the base case's; the case loader then checks them as any case's.  Numbers
 * are written as %.17g (the caller holds the C numeric locale).
 */
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

#include "base/consist_text.h"
#include "base/error.h"
#include "fit/campaign.h"

typedef struct {
    char *text;
    size_t len, capacity;
    int failed;
} text_buffer;

static int append(void *user, unsigned char *bytes, size_t size)
{
    text_buffer *b = user;
    if (b->len + size + 1 > b->capacity) {
        size_t capacity = 2 * (b->len + size + 1);
        char *t = realloc(b->text, capacity);
        if (t == NULL) return b->failed = 1, 0;
        b->text = t;
        b->capacity = capacity;
    }
    memcpy(b->text + b->len, bytes, size);
    b->len += size;
    b->text[b->len] = '\0';
    return 1;
}

/* The value node of key in mapping map, 0 if none. */
static int value_of(yaml_document_t *d, int map, const char *key)
{
    yaml_node_t *m = yaml_document_get_node(d, map);
    for (yaml_node_pair_t *p = m->data.mapping.pairs.start; p < m->data.mapping.pairs.top; p++) {
        yaml_node_t *k = yaml_document_get_node(d, p->key);
        if (k->type == YAML_SCALAR_NODE && !strcmp((const char *)k->data.scalar.value, key))
            return p->value;
    }
    return 0;
}

static void remove_key(yaml_document_t *d, int map, const char *key)
{
    yaml_node_t *m = yaml_document_get_node(d, map);
    yaml_node_pair_t *p = m->data.mapping.pairs.start;
    while (p < m->data.mapping.pairs.top) {
        yaml_node_t *k = yaml_document_get_node(d, p->key);
        if (k->type == YAML_SCALAR_NODE && !strcmp((const char *)k->data.scalar.value, key)) {
            memmove(p, p + 1, (size_t)(m->data.mapping.pairs.top - p - 1) * sizeof *p);
            m->data.mapping.pairs.top--;
        } else {
            p++;
        }
    }
}

static int add_text(yaml_document_t *d, const char *text)
{
    return yaml_document_add_scalar(d, NULL, (yaml_char_t *)(uintptr_t)text, -1,
                                    YAML_PLAIN_SCALAR_STYLE);
}

static int add_number(yaml_document_t *d, double v)
{
    char text[40];
    snprintf(text, sizeof text, "%.17g", v);
    return add_text(d, text);
}

/* The axles as a flow list of {x_m, load_N} under train; 0 when libyaml ran out of memory. */
static int add_axles(yaml_document_t *d, int train, size_t n, const double *x_m,
                     const double *load_N)
{
    int list = yaml_document_add_sequence(d, NULL, YAML_BLOCK_SEQUENCE_STYLE);
    int key = add_text(d, "axles");
    if (!list || !key || !yaml_document_append_mapping_pair(d, train, key, list)) return 0;
    for (size_t i = 0; i < n; i++) {
        int axle = yaml_document_add_mapping(d, NULL, YAML_FLOW_MAPPING_STYLE);
        int kx = add_text(d, "x_m"), vx = add_number(d, x_m[i]);
        int kl = add_text(d, "load_N"), vl = add_number(d, load_N[i]);
        if (!axle || !kx || !vx || !kl || !vl || !yaml_document_append_mapping_pair(d, axle, kx, vx) ||
            !yaml_document_append_mapping_pair(d, axle, kl, vl) ||
            !yaml_document_append_sequence_item(d, list, axle))
            return 0;
    }
    return 1;
}

/* The profile as a block list of {t_s, v_m_s} or {x_m, v_m_s} under train (exactly one of t_s
 * and x_m non-NULL); 0 when libyaml ran out of memory. */
static int add_speed_profile(yaml_document_t *d, int train, const ttbi_passage *p)
{
    int list = yaml_document_add_sequence(d, NULL, YAML_BLOCK_SEQUENCE_STYLE);
    int key = add_text(d, "speed_profile");
    if (!list || !key || !yaml_document_append_mapping_pair(d, train, key, list)) return 0;
    const double *u = p->speed_t_s != NULL ? p->speed_t_s : p->speed_x_m;
    const char *u_key = p->speed_t_s != NULL ? "t_s" : "x_m";
    for (size_t i = 0; i < p->n_speed_points; i++) {
        int point = yaml_document_add_mapping(d, NULL, YAML_FLOW_MAPPING_STYLE);
        int ku = add_text(d, u_key), vu = add_number(d, u[i]);
        int kv = add_text(d, "v_m_s"), vv = add_number(d, p->speed_v_m_s[i]);
        if (!point || !ku || !vu || !kv || !vv ||
            !yaml_document_append_mapping_pair(d, point, ku, vu) ||
            !yaml_document_append_mapping_pair(d, point, kv, vv) ||
            !yaml_document_append_sequence_item(d, list, point))
            return 0;
    }
    return 1;
}

/* TTBI_ERR_INPUT with "ttbi_campaign_add_passage: passage ID: WHAT" (or the passage's time
 * when it has no id). */
TTBI_PRINTF(3, 4)
static ttbi_status passage_fail(const ttbi_passage *p, ttbi_error *err, const char *fmt, ...)
{
    char what[900];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    if (p->id != NULL)
        error_set(err, NULL, 0, 0, "ttbi_campaign_add_passage: passage %s: %s", p->id, what);
    else
        error_set(err, NULL, 0, 0, "ttbi_campaign_add_passage: the passage at time %g: %s",
                  p->time, what);
    return TTBI_ERR_INPUT;
}

/* A profile as ttbi_passage says: its arrays, exactly one coordinate, no constant speed. */
static ttbi_status check_profile(const ttbi_passage *p, ttbi_error *err)
{
    const char *what = NULL;
    if (p->n_speed_points == 0) return TTBI_OK;
    if (p->speed_v_m_s == NULL) what = "speed_v_m_s is NULL";
    else if ((p->speed_t_s == NULL) == (p->speed_x_m == NULL))
        what = p->speed_t_s == NULL ? "speed_t_s and speed_x_m are both NULL; expected one of them"
                                    : "speed_t_s and speed_x_m are both given; expected one of "
                                      "them (the profile against time or against x)";
    else if (p->speed_m_s != 0)
        what = "speed_m_s is not 0 beside a speed profile; expected one or the other";
    return what == NULL ? TTBI_OK : passage_fail(p, err, "%s", what);
}

/* A consist as ttbi_passage says: not beside axles, its text well formed. */
static ttbi_status check_consist(const ttbi_passage *p, ttbi_error *err)
{
    consist_text_item item;
    const char *expected;
    size_t at = 0;
    int got;
    if (p->consist == NULL) return TTBI_OK;
    if (p->n_axles > 0)
        return passage_fail(p, err, "both n_axles (%zu) and a consist are given; expected one "
                            "train: its axles or its consist", p->n_axles);
    while ((got = consist_text_next(p->consist, &at, &item, &expected)) == 1) continue;
    if (got == 0) return TTBI_OK;
    return passage_fail(p, err, "consist '%.300s' at character %zu: expected %s", p->consist,
                        at + 1, expected);
}

/* The base case's vehicle types' names, "A, B, ..." into names. */
static void type_names(yaml_document_t *d, int types, char *names, size_t size)
{
    yaml_node_t *list = yaml_document_get_node(d, types);
    size_t n = 0;
    names[0] = '\0';
    for (yaml_node_item_t *i = list->data.sequence.items.start;
         i < list->data.sequence.items.top && n < size; i++) {
        yaml_node_t *type = yaml_document_get_node(d, *i);
        int name = type->type == YAML_MAPPING_NODE ? value_of(d, *i, "name") : 0;
        yaml_node_t *v = name ? yaml_document_get_node(d, name) : NULL;
        if (v != NULL && v->type == YAML_SCALAR_NODE)
            n += (size_t)snprintf(names + n, size - n, "%s%s", n > 0 ? ", " : "",
                                  (const char *)v->data.scalar.value);
    }
}

/* Whether the base case has a vehicle type named by item. */
static int has_type(yaml_document_t *d, int types, const consist_text_item *item)
{
    yaml_node_t *list = yaml_document_get_node(d, types);
    for (yaml_node_item_t *i = list->data.sequence.items.start;
         i < list->data.sequence.items.top; i++) {
        yaml_node_t *type = yaml_document_get_node(d, *i);
        int name = type->type == YAML_MAPPING_NODE ? value_of(d, *i, "name") : 0;
        yaml_node_t *v = name ? yaml_document_get_node(d, name) : NULL;
        if (v != NULL && v->type == YAML_SCALAR_NODE && v->data.scalar.length == item->type_len &&
            !memcmp(v->data.scalar.value, item->type, item->type_len))
            return 1;
    }
    return 0;
}

/* The passage's consist (checked by check_consist) as train.consist, a block list of
 * {type, count} of the base case's vehicle types, in place of the base case's. */
static ttbi_status replace_consist(yaml_document_t *d, int train, const ttbi_passage *p,
                                   ttbi_error *err)
{
    int types = value_of(d, train, "vehicle_types");
    if (types == 0 || yaml_document_get_node(d, types)->type != YAML_SEQUENCE_NODE)
        return passage_fail(p, err, "a consist needs the base case's train.vehicle_types; the "
                            "base case's train has none (a train given as its axles?)");
    consist_text_item item;
    const char *expected;
    size_t at = 0, item_at = 0;
    for (; consist_text_next(p->consist, &at, &item, &expected) == 1; item_at = at) {
        if (has_type(d, types, &item)) continue;
        char names[400];
        type_names(d, types, names, sizeof names);
        return passage_fail(p, err, "consist '%.300s' at character %zu: unknown vehicle type "
                            "'%.*s'; expected one of the base case's train.vehicle_types: %s",
                            p->consist, item_at + 1, (int)item.type_len, item.type, names);
    }
    remove_key(d, train, "consist");
    int list = yaml_document_add_sequence(d, NULL, YAML_BLOCK_SEQUENCE_STYLE);
    int key = add_text(d, "consist");
    if (!list || !key || !yaml_document_append_mapping_pair(d, train, key, list))
        return error_nomem(err, "a passage's consist");
    at = 0;
    while (consist_text_next(p->consist, &at, &item, &expected) == 1) {
        char count[24];
        snprintf(count, sizeof count, "%ld", item.count);
        int vehicles = yaml_document_add_mapping(d, NULL, YAML_FLOW_MAPPING_STYLE);
        int kt = add_text(d, "type");
        int vt = yaml_document_add_scalar(d, NULL, (yaml_char_t *)(uintptr_t)item.type,
                                          (int)item.type_len, YAML_PLAIN_SCALAR_STYLE);
        int kc = add_text(d, "count"), vc = add_text(d, count);
        if (!vehicles || !kt || !vt || !kc || !vc ||
            !yaml_document_append_mapping_pair(d, vehicles, kt, vt) ||
            !yaml_document_append_mapping_pair(d, vehicles, kc, vc) ||
            !yaml_document_append_sequence_item(d, list, vehicles))
            return error_nomem(err, "a passage's consist");
    }
    return TTBI_OK;
}

static ttbi_status emit(yaml_document_t *d, text_buffer *b, ttbi_error *err)
{
    yaml_emitter_t e;
    if (!yaml_emitter_initialize(&e)) {
        yaml_document_delete(d);
        return error_nomem(err, "a passage's case");
    }
    yaml_emitter_set_output(&e, append, b);
    yaml_emitter_set_unicode(&e, 1);
    yaml_emitter_set_width(&e, -1);
    int ok = yaml_emitter_open(&e) && yaml_emitter_dump(&e, d) && yaml_emitter_close(&e);
    yaml_emitter_delete(&e);
    if (ok && !b->failed) return TTBI_OK;
    if (b->failed) return error_nomem(err, "a passage's case");
    error_set(err, NULL, 0, 0, "writing a passage's case: %s", e.problem ? e.problem : "?");
    return TTBI_ERR_INPUT;
}

ttbi_status campaign_train_yaml(const char *yaml, size_t len, const char *name,
                                const ttbi_passage *p, char **out, size_t *out_len,
                                ttbi_error *err)
{
    yaml_parser_t parser;
    yaml_document_t doc;
    *out = NULL;
    TRY(check_profile(p, err));
    TRY(check_consist(p, err));
    if (!yaml_parser_initialize(&parser)) return error_nomem(err, "a passage's case");
    yaml_parser_set_input_string(&parser, (const unsigned char *)yaml, len);
    if (!yaml_parser_load(&parser, &doc)) {
        error_set(err, name, (long)parser.problem_mark.line + 1,
                  (long)parser.problem_mark.column + 1, "%s", parser.problem);
        yaml_parser_delete(&parser);
        return TTBI_ERR_INPUT;
    }
    yaml_parser_delete(&parser);
    yaml_node_t *root = yaml_document_get_root_node(&doc);
    int train = root != NULL && root->type == YAML_MAPPING_NODE ? value_of(&doc, 1, "train") : 0;
    if (train == 0 || yaml_document_get_node(&doc, train)->type != YAML_MAPPING_NODE) {
        yaml_document_delete(&doc);
        error_set(err, name, 1, 1, "the base case has no train mapping; expected one, whose "
                  "axles the passages replace");
        return TTBI_ERR_INPUT;
    }
    const char *train_keys[] = {"axles", "axles_file", "vehicle_types", "consist"};
    const char *speed_keys[] = {"speed_m_s", "speed_km_h", "acceleration_m_s2",
                                "speed_profile_file", "speed_profile"};
    for (size_t i = 0; p->n_axles > 0 && i < sizeof train_keys / sizeof *train_keys; i++)
        remove_key(&doc, train, train_keys[i]);
    for (size_t i = 0; p->n_speed_points > 0 && i < sizeof speed_keys / sizeof *speed_keys; i++)
        remove_key(&doc, train, speed_keys[i]);
    if ((p->n_axles > 0 && !add_axles(&doc, train, p->n_axles, p->axle_x_m, p->axle_load_N)) ||
        (p->n_speed_points > 0 && !add_speed_profile(&doc, train, p))) {
        yaml_document_delete(&doc);
        return error_nomem(err, "a passage's train");
    }
    ttbi_status st = p->consist != NULL ? replace_consist(&doc, train, p, err) : TTBI_OK;
    if (st != TTBI_OK) {
        yaml_document_delete(&doc);
        return st;
    }
    text_buffer b = {0};
    st = emit(&doc, &b, err); /* the emitter deletes the document */
    if (st != TTBI_OK) {
        free(b.text);
        return st;
    }
    *out = b.text;
    *out_len = b.len;
    return TTBI_OK;
}
