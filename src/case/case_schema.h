/*
 * case_schema.h — the case file's schema as tables (internal; case_schema.c holds them, the
 * generic reader case_reader.c reads a document with them, tests/test_case_docs.c checks
 * cases/README.md against them).
 *
 * Each mapping is a map_spec: a table of field_spec (key, type, required or not, limits,
 * default, unit, meaning, and where the value is stored: an offset into the mapping's struct),
 * the extra keys of each kind when the mapping has a "kind", and a validate function for what
 * involves several keys.  A list field carries its items' table, item size, count offset and
 * maximum.  A new section of the case is a struct in case.h and a few rows here.  A study
 * file's tables (study_file.c) are read by the same reader.
 */
#ifndef TTBI_CASE_SCHEMA_H
#define TTBI_CASE_SCHEMA_H

#include <stddef.h>

#include "case/case.h"

typedef enum {
    V_NUMBER,  /* a finite YAML int or float, stored as double (divided by .si_divisor if > 0) */
    V_INTEGER, /* a YAML int, stored as int */
    V_SEED,    /* a YAML int within .range, stored as unsigned long */
    V_NAME,    /* 1 to CASE_NAME_MAX - 1 characters of [A-Za-z0-9] and .name_chars (any if NULL) */
    V_TEXT,    /* a string shorter than .text_size characters */
    V_PATH,    /* a non-empty file path, relative to the case file's directory */
    V_CHOICE,  /* one of .choices, stored as its index (an int), or its word if .text_size > 0 */
    V_FLAGS,   /* a non-empty list of .choices, each at most once: consecutive int flags */
    V_MAP,     /* a mapping described by .sub, its struct at .offset */
    V_LIST,    /* a list of mappings (.sub) or of numbers (.range, .unit) */
    V_OVERRIDES /* a mapping of key paths to values, overrides of a case (a study file's set) */
} value_type;

typedef enum { OPTIONAL, REQUIRED, ONE_OF /* exactly one of this key and .exclusive */ } presence;

/* Valid values lie in lo..hi (open or closed ends).  Where plausible_lo < plausible_hi, a valid
 * value outside [plausible_lo, plausible_hi] is beyond any railway and refused as well (the
 * plausibility bounds of cases/README.md); they are generous on purpose. */
typedef struct {
    double lo, hi;
    int lo_open, hi_open;
    double plausible_lo, plausible_hi;
} range;

typedef struct loader loader;
typedef struct map_spec map_spec;
typedef struct field_spec field_spec;

/* A mapping being read: its node, path, struct, kind (NO_KIND if it has none) and, for a list
 * item, its index; top is the struct of the document's top level as read so far (the ttbi_case
 * of a case file, the ttbi_study of a study file). */
typedef struct {
    const loader *ld;
    int map;
    const char *path;
    void *dest;
    int kind;
    int index;
    void *top;
} map_read;

enum { NO_KIND = -1 };
#define NO_DEST ((size_t)-1)

struct field_spec {
    const char *key;
    value_type type;
    presence presence;
    const range *range;         /* V_NUMBER, V_INTEGER, V_SEED, items of a list of numbers */
    double default_value;       /* OPTIONAL V_NUMBER, V_INTEGER, V_SEED (an optional V_CHOICE:
                                 * choice 0) */
    const char *unit;           /* "" if dimensionless or not a number */
    const char *doc;            /* what it is, for "missing required key" */
    const char *const *choices; /* V_CHOICE, V_FLAGS: NULL-terminated */
    const map_spec *sub;        /* V_MAP, lists of mappings */
    const map_spec *or_map;     /* V_LIST: the mapping it may be instead (a range of values) */
    const char *exclusive;      /* the other key of a mutually exclusive pair */
    size_t offset;              /* where the value is stored in the mapping's struct; NO_DEST */
    double si_divisor;          /* V_NUMBER in another unit: stored as value / si_divisor */
    int on_girder;              /* V_NUMBER: a position within [0, L] */
    const char *name_chars;     /* V_NAME: the characters allowed beyond [A-Za-z0-9] */
    int unique;                 /* V_NAME of a list's items: no two items have the same */
    size_t text_size;           /* V_TEXT, V_PATH, a V_CHOICE stored as its word: char[] size */
    size_t count_offset;        /* V_LIST: the int count of items */
    size_t item_size;           /* V_LIST: bytes per item of the array at .offset */
    int max_items;              /* V_LIST (at least one item if REQUIRED) */
    int flags_present;          /* V_MAP: absent, the struct stays zero (no defaults); given, */
    size_t present_offset;      /* the int at this offset of the struct is set to 1 */
    /* A key whose value is checked against other keys, or stored where no offset reaches (a
     * study's overrides): read by this function instead, called whether the key is given or
     * not. */
    ttbi_status (*read)(const map_read *m, const field_spec *f);
    /* ONE_OF: not required when one of these other keys of the mapping is given, NULL-terminated
     * (train.speed_m_s and speed_km_h when train.speed_profile or speed_profile_file gives the
     * speed). */
    const char *const *waived_by;
};

struct map_spec {
    const field_spec *fields;
    size_t n_fields;
    const map_spec *kinds; /* the extra keys of each choice of the field "kind", or NULL */
    /* After every key is read: the checks that involve several keys, NULL if none. */
    ttbi_status (*validate)(const map_read *m);
    /* A top-level section that describes the system (the structure, the track, the train, the
     * irregularity): its numbers may be fitted by a calibration; 0 for the settings of the
     * computation (solver, outputs, checks, reference). */
    int fittable;
};

/* The top level of a case file. */
extern const map_spec case_spec;
/* The words of a vehicle's kind and of a probe's quantity (case_schema_lookup.c), in the order
 * of the enums of case.h. */
extern const char *const schema_vehicle_kinds[];
extern const char *const schema_quantities[];

/* The table of keys a mapping of kind `kind` has beyond the common ones (NULL if none). */
const map_spec *schema_kind_keys(const map_spec *spec, int kind);
/* The field of key among spec's own fields (not those of a kind), NULL if there is none. */
const field_spec *schema_find(const map_spec *spec, const char *key);
/* The field of key in a mapping of this kind, NULL if the key is not allowed there. */
const field_spec *schema_field(const map_spec *spec, int kind, const char *key);
/* The field of key in a mapping of any kind (the kind is not known on an override's path). */
const field_spec *schema_field_any_kind(const map_spec *spec, const char *key);
/* The number of kinds of a mapping with a "kind" (0 without). */
int schema_kind_count(const map_spec *spec);
/* The words of a vehicle kind and of a probe's quantity (not QTY_FORCE). */
const char *schema_vehicle_kind_word(case_vehicle_kind kind);
const char *schema_quantity_word(case_quantity quantity);
/* The quantity a unit measures, for "is not a positive mass". */
const char *schema_unit_noun(const char *unit);

/* The checks that involve several keys and the keys read against others (case_rules.c). */
ttbi_status validate_case(const map_read *m);
ttbi_status validate_section(const map_read *m);
ttbi_status validate_damping(const map_read *m);
ttbi_status validate_vehicle_type(const map_read *m);
ttbi_status validate_train(const map_read *m);
ttbi_status validate_irregularity(const map_read *m);
ttbi_status validate_solver(const map_read *m);
ttbi_status validate_probe(const map_read *m);
ttbi_status read_consist_type(const map_read *m, const field_spec *f);
ttbi_status read_reference_probe(const map_read *m, const field_spec *f);
ttbi_status read_reference_unit(const map_read *m, const field_spec *f);
ttbi_status read_fatigue_probes(const map_read *m, const field_spec *f);
ttbi_status validate_fatigue(const map_read *m);
/* The train as its axles and its speed profile (case_traffic.c). */
ttbi_status validate_axle(const map_read *m);
ttbi_status validate_train_traffic(const map_read *m);
/* train.speed_profile: its {t_s, v_m_s} or {x_m, v_m_s} items into the train's speed points
 * (case_traffic.c). */
ttbi_status read_speed_profile(const map_read *m, const field_spec *f);
ttbi_status read_bridge_length(const map_read *m, const field_spec *f);
ttbi_status validate_modal(const map_read *m);
ttbi_status validate_bridge(const map_read *m);

#endif /* TTBI_CASE_SCHEMA_H */
