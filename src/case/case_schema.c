/*
 * case_schema.c — the tables of the case file's schema (case_schema.h): every key with its type,
 * presence, limits and plausibility bounds, default, unit, meaning and destination in the
 * structs of case.h.  cases/README.md documents the same keys (tests/test_case_docs.c checks it).
 */
#include "case/case_schema.h"

#include <math.h>

#define KM_H_PER_M_S 3.6

static const range R_ANY = {-HUGE_VAL, HUGE_VAL, 0, 0, 0, 0};
static const range R_POSITIVE = {0.0, HUGE_VAL, 1, 0, 0, 0};      /* > 0 */
static const range R_NONNEG = {0.0, HUGE_VAL, 0, 0, 0, 0};        /* >= 0 */
static const range R_FROM_1 = {1.0, HUGE_VAL, 0, 0, 0, 0};        /* >= 1 */
static const range R_RATIO = {0.0, 1.0, 0, 1, 0, 0};              /* [0, 1) */
static const range R_BETA = {0.0, 0.5, 1, 0, 0, 0};               /* (0, 0.5] */
static const range R_GAMMA = {0.5, 1.0, 0, 0, 0, 0};              /* [0.5, 1] */
static const range R_OPEN_UNIT = {0.0, 1.0, 1, 1, 0, 0};          /* (0, 1) */
static const range R_SEED = {0.0, 4294967295.0, 0, 0, 0, 0};      /* fits any unsigned long */
static const range R_BOGIE = {1.0, 2.0, 0, 0, 0, 0};
static const range R_WHEELSETS_PER_BOGIE = {2.0, 3.0, 0, 0, 0, 0};
/* The plausibility bounds (cases/README.md, "Plausibility bounds"), units in the names. */
#define POSITIVE_WITHIN(lo, hi) {0.0, HUGE_VAL, 1, 0, lo, hi}
#define NONNEG_WITHIN(lo, hi) {0.0, HUGE_VAL, 0, 0, lo, hi}
static const range R_MODULUS_PA = POSITIVE_WITHIN(1e6, 1e13);
static const range R_DENSITY_KG_M3 = POSITIVE_WITHIN(1.0, 1e5);
static const range R_AREA_M2 = POSITIVE_WITHIN(1e-6, 1e4);
static const range R_INERTIA_M4 = POSITIVE_WITHIN(1e-12, 1e6);
static const range R_SPAN_M = POSITIVE_WITHIN(0.1, 1e4);
static const range R_GIRDER_ELEMENT_M = POSITIVE_WITHIN(1e-3, 1e3);
static const range R_RAIL_ELEMENT_M = POSITIVE_WITHIN(1e-3, 100.0);
static const range R_FACTOR = POSITIVE_WITHIN(1e-3, 100.0);
static const range R_PIER_HEIGHT_M = POSITIVE_WITHIN(0.1, 1e3);
static const range R_FREQUENCY_HZ = NONNEG_WITHIN(0.0, 1e4);
static const range R_DAMPING_N_S_M2 = NONNEG_WITHIN(0.0, 1e10);
static const range R_RAIL_MASS_KG_M = POSITIVE_WITHIN(1.0, 1e4);
static const range R_BALLAST_N_M2 = POSITIVE_WITHIN(1e3, 1e12);
static const range R_TRACK_LENGTH_M = NONNEG_WITHIN(0.0, 1e5);
static const range R_MASS_KG = POSITIVE_WITHIN(1e-3, 1e7);
static const range R_ROTARY_INERTIA_KG_M2 = POSITIVE_WITHIN(1e-6, 1e10);
static const range R_VEHICLE_LENGTH_M = POSITIVE_WITHIN(1e-3, 1e3);
static const range R_VEHICLE_SPACING_M = NONNEG_WITHIN(0.0, 1e3);
static const range R_SUSPENSION_N_M = POSITIVE_WITHIN(1.0, 1e11);
static const range R_SUSPENSION_N_S_M = NONNEG_WITHIN(0.0, 1e10);
static const range R_CONTACT_N_M = POSITIVE_WITHIN(1e4, 1e12);
static const range R_FORCE_N = {-HUGE_VAL, HUGE_VAL, 0, 0, -1e8, 1e8};
static const range R_SPEED_M_S = POSITIVE_WITHIN(1e-3, 200.0);
static const range R_SPEED_KM_H = POSITIVE_WITHIN(3.6e-3, 720.0);
static const range R_POSITION_M = {-HUGE_VAL, HUGE_VAL, 0, 0, -1e6, 1e6};
static const range R_GRAVITY_M_S2 = NONNEG_WITHIN(0.0, 100.0);
static const range R_AMPLITUDE_M = {-HUGE_VAL, HUGE_VAL, 0, 0, -1.0, 1.0};
static const range R_WAVELENGTH_M = POSITIVE_WITHIN(1e-2, 1e5);
static const range R_DT_S = POSITIVE_WITHIN(1e-7, 1.0);
static const range R_DURATION_S = POSITIVE_WITHIN(1e-6, 1e7);
static const range R_DISTANCE_M = NONNEG_WITHIN(0.0, 1e6);
static const range R_AXLE_X_M = NONNEG_WITHIN(0.0, 1e4);
static const range R_AXLE_LOAD_N = POSITIVE_WITHIN(CASE_AXLE_LOAD_MIN_N, CASE_AXLE_LOAD_MAX_N);
static const range R_ACCELERATION_M_S2 = {-HUGE_VAL, HUGE_VAL, 0, 0, -10.0, 10.0};

/* DEST(T, member): where a field's value goes, the byte offset of member in T. */
#define DEST(T, member) offsetof(T, member)
#define MAP_SPEC(f, kinds, check, fit) {f, sizeof f / sizeof f[0], kinds, check, fit}
#define SPEC(f) MAP_SPEC(f, NULL, NULL, 0)
#define VALIDATED_SPEC(f, check) MAP_SPEC(f, NULL, check, 0)
#define KINDED_SPEC(f, kinds, check) MAP_SPEC(f, kinds, check, 0)
#define NO_KEYS {NULL, 0, NULL, NULL, 0}
#define FITTABLE 1 /* a section whose numbers a calibration may fit */

#define NUMBER(k, pres, rng, def, unit_, doc_, dest)                                           \
    {.key = k, .type = V_NUMBER, .presence = pres, .range = rng, .default_value = def,         \
     .unit = unit_, .doc = doc_, .offset = dest}
/* A position x_m on the girder: in [0, L], checked once the numbers of its mapping are read. */
#define GIRDER_POSITION(doc_, T)                                                               \
    {.key = "x_m", .type = V_NUMBER, .presence = REQUIRED, .range = &R_ANY, .unit = "m",       \
     .doc = doc_, .offset = DEST(T, x_m), .on_girder = 1}
#define ONE_OF_NUMBER(k, other, rng, unit_, doc_, dest)                                        \
    {.key = k, .type = V_NUMBER, .presence = ONE_OF, .range = rng, .unit = unit_, .doc = doc_, \
     .exclusive = other, .offset = dest}
#define INTEGER(k, pres, rng, def, doc_, dest)                                                 \
    {.key = k, .type = V_INTEGER, .presence = pres, .range = rng, .default_value = def,        \
     .unit = "", .doc = doc_, .offset = dest}
#define CHOICE(k, pres, words, doc_, dest)                                                     \
    {.key = k, .type = V_CHOICE, .presence = pres, .unit = "", .doc = doc_, .choices = words,  \
     .offset = dest}
#define NAME(k, chars, doc_, dest)                                                             \
    {.key = k, .type = V_NAME, .presence = REQUIRED, .unit = "", .doc = doc_,                  \
     .name_chars = chars, .offset = dest}
#define UNIQUE_NAME(k, chars, doc_, dest)                                                      \
    {.key = k, .type = V_NAME, .presence = REQUIRED, .unit = "", .doc = doc_,                  \
     .name_chars = chars, .offset = dest, .unique = 1}
#define TEXT(k, doc_, T, member)                                                               \
    {.key = k, .type = V_TEXT, .presence = REQUIRED, .unit = "", .doc = doc_,                  \
     .offset = DEST(T, member), .text_size = sizeof((T *)0)->member}
/* A key read against other keys by reader (case_rules.c). */
#define CHECKED(k, type_, chars, doc_, reader)                                                 \
    {.key = k, .type = type_, .presence = REQUIRED, .unit = "", .doc = doc_,                   \
     .name_chars = chars, .offset = NO_DEST, .read = reader}
#define MAP(k, pres, spec, doc_, dest)                                                         \
    {.key = k, .type = V_MAP, .presence = pres, .unit = "", .doc = doc_, .sub = spec,          \
     .offset = dest}
/* An optional mapping whose struct has an int `present`: absent, it stays zero. */
#define FLAGGED_MAP(k, spec, doc_, T, member)                                                  \
    {.key = k, .type = V_MAP, .presence = OPTIONAL, .unit = "", .doc = doc_, .sub = spec,      \
     .offset = DEST(T, member), .flags_present = 1,                                              \
     .present_offset = offsetof(T, member.present) - offsetof(T, member)}
/* A list of mappings: the array T.items, its count T.count, at most max items. */
#define LIST(k, pres, spec, doc_, T, items, count, max)                                        \
    {.key = k, .type = V_LIST, .presence = pres, .unit = "", .doc = doc_, .sub = spec,         \
     .offset = DEST(T, items), .item_size = sizeof((T *)0)->items[0],                            \
     .count_offset = DEST(T, count), .max_items = max}
#define NUMBER_LIST(k, rng, unit_, doc_, T, items, count, max)                                 \
    {.key = k, .type = V_LIST, .presence = REQUIRED, .range = rng, .unit = unit_, .doc = doc_, \
     .offset = DEST(T, items), .item_size = sizeof((T *)0)->items[0],                            \
     .count_offset = DEST(T, count), .max_items = max}
/* A list of words each setting one of consecutive int flags, the first at T.first. */
#define FLAGS(k, words, doc_, T, first)                                                        \
    {.key = k, .type = V_FLAGS, .presence = REQUIRED, .unit = "", .doc = doc_,                 \
     .choices = words, .offset = DEST(T, first)}

/* Word lists in the order of the enums of case.h: a choice's index is its enum value (those
 * that the rules' messages name too, schema_vehicle_kinds and schema_quantities, are in
 * case_schema_lookup.c). */
static const char *const fix_names[] = {"u", "v", "theta", NULL};
static const char *const joint_names[] = {"rigid", "bearing", NULL};
static const char *const damping_kinds[] = {"none", "rayleigh", "viscous", NULL};
static const char *const irregularity_kinds[] = {"none", "sine", "psd", "file", NULL};
static const char *const spectra[] = {"german_low", "german_high", "fra1", "fra2", "fra3",
                                      "fra4", "fra5", "fra6", NULL};
static const char *const probe_kinds[] = {"bridge", "rail", "contact_force", "car_body", "bogie",
                                          "wheelset", NULL};
static const char *const integrators[] = {"newmark", "ida", NULL};

_Static_assert(PIER_JOINT_BEARING == 1 && DAMPING_VISCOUS == 2 && VEHICLE_BOGIE_VEHICLE == 3 &&
                   IRREG_FILE == 3 && PROBE_WHEELSET == 5 && QTY_STRESS == 6 &&
                   INTEGRATOR_IDA == 1,
               "the word lists above follow the enums of case.h");
_Static_assert(sizeof(case_pier_joint) == sizeof(int) && sizeof(case_damping_kind) == sizeof(int) &&
                   sizeof(case_vehicle_kind) == sizeof(int) &&
                   sizeof(case_irregularity_kind) == sizeof(int) &&
                   sizeof(case_probe_kind) == sizeof(int) && sizeof(case_quantity) == sizeof(int) &&
                   sizeof(case_integrator) == sizeof(int),
               "a choice is stored as an int");
_Static_assert(offsetof(case_support, fix_v) == offsetof(case_support, fix_u) + sizeof(int) &&
                   offsetof(case_support, fix_theta) == offsetof(case_support, fix_u) + 2 * sizeof(int),
               "the flags of fix are consecutive ints in the order of fix_names");

static const char NAME_CHARS[] = "_.-";    /* names of the case and of vehicle types */
static const char PROBE_NAME_CHARS[] = "_"; /* probe names become CSV column names */

/* bridge */
static const field_spec girder_fields[] = {
    NUMBER("E_Pa", REQUIRED, &R_MODULUS_PA, 0, "Pa", "Young's modulus of the girder",
           DEST(case_bridge, E_Pa)),
    NUMBER("density_kg_m3", REQUIRED, &R_DENSITY_KG_M3, 0, "kg/m^3", "density of the girder",
           DEST(case_bridge, density_kg_m3)),
};
static const map_spec girder_spec = SPEC(girder_fields);

static const field_spec section_fields[] = {
    GIRDER_POSITION("position of the key section", case_section),
    NUMBER("area_m2", REQUIRED, &R_AREA_M2, 0, "m^2", "cross-section area",
           DEST(case_section, area_m2)),
    NUMBER("inertia_m4", REQUIRED, &R_INERTIA_M4, 0, "m^4", "second moment of area",
           DEST(case_section, inertia_m4)),
};
static const map_spec section_spec = VALIDATED_SPEC(section_fields, validate_section);

static const field_spec support_fields[] = {
    GIRDER_POSITION("position of the support", case_support),
    FLAGS("fix", fix_names, "fixed DOFs, a list of u, v, theta", case_support, fix_u),
};
static const map_spec support_spec = SPEC(support_fields);

static const field_spec pier_fields[] = {
    GIRDER_POSITION("position of the pier", case_pier),
    NUMBER("height_m", REQUIRED, &R_PIER_HEIGHT_M, 0, "m", "pier height", DEST(case_pier, height_m)),
    NUMBER("area_m2", REQUIRED, &R_AREA_M2, 0, "m^2", "pier cross-section area",
           DEST(case_pier, area_m2)),
    NUMBER("inertia_m4", REQUIRED, &R_INERTIA_M4, 0, "m^4", "pier second moment of area",
           DEST(case_pier, inertia_m4)),
    NUMBER("E_Pa", REQUIRED, &R_MODULUS_PA, 0, "Pa", "Young's modulus of the pier",
           DEST(case_pier, E_Pa)),
    NUMBER("density_kg_m3", REQUIRED, &R_DENSITY_KG_M3, 0, "kg/m^3", "density of the pier",
           DEST(case_pier, density_kg_m3)),
    INTEGER("elements", OPTIONAL, &R_FROM_1, 10, "number of pier elements",
            DEST(case_pier, n_elements)),
    CHOICE("joint", OPTIONAL, joint_names, "pier-girder joint: rigid or bearing",
           DEST(case_pier, joint)),
};
static const map_spec pier_spec = SPEC(pier_fields);

static const field_spec damping_fields[] = {
    CHOICE("kind", REQUIRED, damping_kinds, "damping model: none, rayleigh or viscous",
           DEST(case_bridge, damping)),
};
static const field_spec rayleigh_fields[] = {
    NUMBER("ratio", REQUIRED, &R_RATIO, 0, "", "damping ratio at f1 and f2",
           DEST(case_bridge, damping_ratio)),
    NUMBER("f1_Hz", OPTIONAL, &R_FREQUENCY_HZ, 0, "Hz", "first Rayleigh frequency",
           DEST(case_bridge, damping_f1_Hz)),
    NUMBER("f2_Hz", OPTIONAL, &R_FREQUENCY_HZ, 0, "Hz", "second Rayleigh frequency",
           DEST(case_bridge, damping_f2_Hz)),
};
static const field_spec viscous_fields[] = {
    NUMBER("c_N_s_m2", REQUIRED, &R_DAMPING_N_S_M2, 0, "N s/m^2", "viscous damping per metre of girder",
           DEST(case_bridge, damping_viscous_N_s_m2)),
};
static const map_spec damping_kind_specs[] = {NO_KEYS, SPEC(rayleigh_fields),
                                              SPEC(viscous_fields)};
static const map_spec damping_spec = KINDED_SPEC(damping_fields, damping_kind_specs,
                                                 validate_damping);

/* A modal bridge: its shapes with one mode per column, or the first modes of its own frame. */
static const range R_MODE_FREQUENCY_HZ = POSITIVE_WITHIN(1e-3, 1e4);
static const range R_MODE_COUNT = {1.0, CASE_MAX_MODES, 0, 0, 0, 0};
static const field_spec mode_fields[] = {
    NUMBER("f_Hz", REQUIRED, &R_MODE_FREQUENCY_HZ, 0, "Hz", "natural frequency",
           DEST(case_mode, f_Hz)),
    NUMBER("damping_ratio", REQUIRED, &R_RATIO, 0, "", "modal damping ratio",
           DEST(case_mode, damping_ratio)),
    NUMBER("modal_mass_kg", REQUIRED, &R_POSITIVE, 0, "kg", "modal mass of the shape as given",
           DEST(case_mode, modal_mass_kg)),
};
static const map_spec mode_spec = SPEC(mode_fields);
static const field_spec modal_fields[] = {
    {.key = "shapes_file", .type = V_PATH, .presence = ONE_OF, .unit = "",
     .doc = "CSV of the vertical mode shapes along the track line", .exclusive = "from_frame",
     .offset = DEST(case_modal, shapes_file), .text_size = sizeof((case_modal *)0)->shapes_file},
    LIST("modes", OPTIONAL, &mode_spec, "the modes {f_Hz, damping_ratio, modal_mass_kg}, one per "
         "column of the shapes file", case_modal, modes, n_modes, CASE_MAX_MODES),
    INTEGER("count", OPTIONAL, &R_MODE_COUNT, 0, "the first modes only",
            DEST(case_modal, count)),
    {.key = "from_frame", .type = V_INTEGER, .presence = ONE_OF, .range = &R_MODE_COUNT,
     .unit = "", .doc = "the first vertical modes of the case's own frame",
     .exclusive = "shapes_file", .offset = DEST(case_modal, from_frame)},
};
static const map_spec modal_spec = VALIDATED_SPEC(modal_fields, validate_modal);

/* The girder's and the damping's keys are stored in case_bridge itself (offset 0). */
static const field_spec bridge_fields[] = {
    MAP("girder", OPTIONAL, &girder_spec, "girder material", 0),
    {.key = "spans_m", .type = V_LIST, .presence = ONE_OF, .range = &R_SPAN_M, .unit = "m",
     .doc = "span lengths", .exclusive = "length_m", .offset = DEST(case_bridge, spans_m),
     .item_size = sizeof(double), .count_offset = DEST(case_bridge, n_spans),
     .max_items = CASE_MAX_SPANS},
    {.key = "length_m", .type = V_NUMBER, .presence = ONE_OF, .range = &R_SPAN_M, .unit = "m",
     .doc = "the deck's length, one span", .exclusive = "spans_m", .offset = NO_DEST,
     .read = read_bridge_length},
    LIST("sections", OPTIONAL, &section_spec, "key sections {x_m, area_m2, inertia_m4}",
         case_bridge, sections, n_sections, CASE_MAX_SECTIONS),
    NUMBER("element_length_m", OPTIONAL, &R_GIRDER_ELEMENT_M, 2.0, "m", "largest girder element",
           DEST(case_bridge, element_length_m)),
    NUMBER("stiffness_factor", OPTIONAL, &R_FACTOR, 1.0, "", "factor on E of girder and piers",
           DEST(case_bridge, stiffness_factor)),
    LIST("supports", OPTIONAL, &support_spec, "supports {x_m, fix}", case_bridge, supports,
         n_supports, CASE_MAX_SUPPORTS),
    LIST("piers", OPTIONAL, &pier_spec, "piers", case_bridge, piers, n_piers, CASE_MAX_PIERS),
    MAP("damping", OPTIONAL, &damping_spec, "bridge damping", 0),
    FLAGGED_MAP("modal", &modal_spec, "a bridge given by its modes", case_bridge, modal),
};
static const map_spec bridge_spec = MAP_SPEC(bridge_fields, NULL, validate_bridge, FITTABLE);

/* track */
static const field_spec rail_fields[] = {
    NUMBER("E_Pa", REQUIRED, &R_MODULUS_PA, 0, "Pa", "Young's modulus of the rail",
           DEST(case_track, E_Pa)),
    NUMBER("inertia_m4", REQUIRED, &R_INERTIA_M4, 0, "m^4", "second moment of area of the rail",
           DEST(case_track, inertia_m4)),
    NUMBER("mass_kg_m", REQUIRED, &R_RAIL_MASS_KG_M, 0, "kg/m", "rail mass per metre",
           DEST(case_track, mass_kg_m)),
};
static const map_spec rail_spec = SPEC(rail_fields);

static const field_spec ballast_fields[] = {
    NUMBER("k_N_m2", REQUIRED, &R_BALLAST_N_M2, 0, "N/m^2", "ballast stiffness per metre of track",
           DEST(case_track, k_rb_N_m2)),
    NUMBER("c_N_s_m2", REQUIRED, &R_DAMPING_N_S_M2, 0, "N s/m^2", "ballast damping per metre of track",
           DEST(case_track, c_rb_N_s_m2)),
};
static const map_spec ballast_spec = SPEC(ballast_fields);

static const field_spec track_fields[] = {
    MAP("rail", REQUIRED, &rail_spec, "rail properties", 0),
    NUMBER("element_length_m", OPTIONAL, &R_RAIL_ELEMENT_M, 0.5, "m", "largest rail element",
           DEST(case_track, element_length_m)),
    MAP("ballast", REQUIRED, &ballast_spec, "ballast properties", 0),
    NUMBER("approach_left_m", OPTIONAL, &R_TRACK_LENGTH_M, 30.0, "m", "track length before the girder",
           DEST(case_track, approach_left_m)),
    NUMBER("approach_right_m", OPTIONAL, &R_TRACK_LENGTH_M, 30.0, "m", "track length after the girder",
           DEST(case_track, approach_right_m)),
    NUMBER("end_ramp_m", OPTIONAL, &R_TRACK_LENGTH_M, 10.0, "m",
           "length over which a wheel entering or leaving the rail loads it gradually",
           DEST(case_track, end_ramp_m)),
};
static const map_spec track_spec = MAP_SPEC(track_fields, NULL, NULL, FITTABLE);

/* train */
#define VEHICLE_NUMBER(k, rng, unit_, doc_, member) \
    NUMBER(k, REQUIRED, rng, 0, unit_, doc_, DEST(case_vehicle_type, member))
static const field_spec vehicle_fields[] = {
    UNIQUE_NAME("name", NAME_CHARS, "vehicle type name", DEST(case_vehicle_type, name)),
    CHOICE("kind", REQUIRED, schema_vehicle_kinds, "wagon, sprung_mass, moving_force or bogie_vehicle",
           DEST(case_vehicle_type, kind)),
};
static const field_spec wagon_fields[] = {
    VEHICLE_NUMBER("m_c_kg", &R_MASS_KG, "kg", "car-body mass", m_c_kg),
    VEHICLE_NUMBER("I_c_kg_m2", &R_ROTARY_INERTIA_KG_M2, "kg m^2", "car-body pitch inertia", I_c_kg_m2),
    VEHICLE_NUMBER("m_t_kg", &R_MASS_KG, "kg", "bogie mass", m_t_kg),
    VEHICLE_NUMBER("I_t_kg_m2", &R_ROTARY_INERTIA_KG_M2, "kg m^2", "bogie pitch inertia", I_t_kg_m2),
    VEHICLE_NUMBER("m_w_kg", &R_MASS_KG, "kg", "wheelset mass", m_w_kg),
    VEHICLE_NUMBER("L_c_m", &R_VEHICLE_LENGTH_M, "m", "half bogie spacing", L_c_m),
    VEHICLE_NUMBER("l_t_m", &R_VEHICLE_LENGTH_M, "m", "half axle base", l_t_m),
    VEHICLE_NUMBER("length_m", &R_VEHICLE_LENGTH_M, "m", "wagon length", length_m),
    VEHICLE_NUMBER("k2_N_m", &R_SUSPENSION_N_M, "N/m", "secondary suspension stiffness", k2_N_m),
    VEHICLE_NUMBER("c2_N_s_m", &R_SUSPENSION_N_S_M, "N s/m", "secondary suspension damping", c2_N_s_m),
    VEHICLE_NUMBER("k_wr_N_m", &R_CONTACT_N_M, "N/m", "wheel-rail contact stiffness", k_wr_N_m),
};
static const field_spec sprung_mass_fields[] = {
    VEHICLE_NUMBER("mass_kg", &R_MASS_KG, "kg", "sprung mass", mass_kg),
    VEHICLE_NUMBER("k_N_m", &R_SUSPENSION_N_M, "N/m", "spring stiffness", k_N_m),
    NUMBER("length_m", OPTIONAL, &R_VEHICLE_SPACING_M, 0, "m", "spacing to the next vehicle",
           DEST(case_vehicle_type, length_m)),
};
static const field_spec moving_force_fields[] = {
    VEHICLE_NUMBER("force_N", &R_FORCE_N, "N", "force, positive downward", force_N),
    NUMBER("length_m", OPTIONAL, &R_VEHICLE_SPACING_M, 0, "m", "spacing to the next vehicle",
           DEST(case_vehicle_type, length_m)),
};
static const field_spec bogie_vehicle_fields[] = {
    VEHICLE_NUMBER("m_c_kg", &R_MASS_KG, "kg", "car-body mass", m_c_kg),
    VEHICLE_NUMBER("I_c_kg_m2", &R_ROTARY_INERTIA_KG_M2, "kg m^2", "car-body pitch inertia", I_c_kg_m2),
    VEHICLE_NUMBER("m_t_kg", &R_MASS_KG, "kg", "bogie frame mass", m_t_kg),
    VEHICLE_NUMBER("I_t_kg_m2", &R_ROTARY_INERTIA_KG_M2, "kg m^2", "bogie frame pitch inertia", I_t_kg_m2),
    VEHICLE_NUMBER("m_w_kg", &R_MASS_KG, "kg", "wheelset mass", m_w_kg),
    VEHICLE_NUMBER("L_c_m", &R_VEHICLE_LENGTH_M, "m", "half bogie spacing", L_c_m),
    VEHICLE_NUMBER("l_t_m", &R_VEHICLE_LENGTH_M, "m", "axle spacing from the bogie centre", l_t_m),
    VEHICLE_NUMBER("length_m", &R_VEHICLE_LENGTH_M, "m", "vehicle length", length_m),
    INTEGER("wheelsets_per_bogie", OPTIONAL, &R_WHEELSETS_PER_BOGIE, 2, "wheelsets per bogie: 2 or 3",
            DEST(case_vehicle_type, wheelsets_per_bogie)),
    VEHICLE_NUMBER("k1_N_m", &R_SUSPENSION_N_M, "N/m", "primary suspension stiffness per wheelset", k1_N_m),
    VEHICLE_NUMBER("c1_N_s_m", &R_SUSPENSION_N_S_M, "N s/m", "primary suspension damping per wheelset", c1_N_s_m),
    VEHICLE_NUMBER("k2_N_m", &R_SUSPENSION_N_M, "N/m", "secondary suspension stiffness per bogie", k2_N_m),
    VEHICLE_NUMBER("c2_N_s_m", &R_SUSPENSION_N_S_M, "N s/m", "secondary suspension damping per bogie", c2_N_s_m),
    VEHICLE_NUMBER("k_wr_N_m", &R_CONTACT_N_M, "N/m", "wheel-rail contact stiffness", k_wr_N_m),
};
static const map_spec vehicle_kind_specs[] = {SPEC(wagon_fields), SPEC(sprung_mass_fields),
                                              SPEC(moving_force_fields), SPEC(bogie_vehicle_fields)};
static const map_spec vehicle_spec = KINDED_SPEC(vehicle_fields, vehicle_kind_specs,
                                                 validate_vehicle_type);

static const field_spec consist_fields[] = {
    CHECKED("type", V_NAME, NAME_CHARS, "name of a vehicle type", read_consist_type),
    INTEGER("count", REQUIRED, &R_FROM_1, 0, "number of vehicles",
            DEST(case_consist_item, count)),
};
static const map_spec consist_spec = SPEC(consist_fields);

static const field_spec axle_fields[] = {
    NUMBER("x_m", REQUIRED, &R_AXLE_X_M, 0, "m", "distance behind the first axle",
           DEST(case_axle, x_m)),
    NUMBER("load_N", REQUIRED, &R_AXLE_LOAD_N, 0, "N", "static axle load, downward",
           DEST(case_axle, load_N)),
};
static const map_spec axle_spec = VALIDATED_SPEC(axle_fields, validate_axle);

/* a point of train.speed_profile: the speed against time or against the front axle's x; the
 * checks of a profile file's rows (case_traffic.c) */
static const field_spec speed_point_fields[] = {
    {.key = "t_s", .type = V_NUMBER, .presence = ONE_OF, .range = &R_ANY, .unit = "s",
     .doc = "time from t = 0", .exclusive = "x_m", .offset = DEST(case_speed_point, t_s)},
    {.key = "x_m", .type = V_NUMBER, .presence = ONE_OF, .range = &R_ANY, .unit = "m",
     .doc = "the front axle's position", .exclusive = "t_s",
     .offset = DEST(case_speed_point, s_m)},
    NUMBER("v_m_s", REQUIRED, &R_ANY, 0, "m/s", "speed", DEST(case_speed_point, v_m_s)),
};
static const map_spec speed_point_spec = SPEC(speed_point_fields);
static const char *const speed_profiles[] = {"speed_profile", "speed_profile_file", NULL};

/* vehicle_types and consist, or axles (or axles_file), validate_train_traffic says which */
static const field_spec train_fields[] = {
    LIST("vehicle_types", OPTIONAL, &vehicle_spec, "vehicle types", case_train, vehicle_types,
         n_vehicle_types, CASE_MAX_VEHICLE_TYPES),
    LIST("consist", OPTIONAL, &consist_spec, "consist {type, count}, front first", case_train,
         consist, n_consist, CASE_MAX_CONSIST),
    {.key = "speed_m_s", .type = V_NUMBER, .presence = ONE_OF, .range = &R_SPEED_M_S,
     .unit = "m/s", .doc = "train speed", .exclusive = "speed_km_h",
     .offset = DEST(case_train, speed_m_s), .waived_by = speed_profiles},
    {.key = "speed_km_h", .type = V_NUMBER, .presence = ONE_OF, .range = &R_SPEED_KM_H,
     .unit = "km/h", .doc = "train speed", .exclusive = "speed_m_s",
     .offset = DEST(case_train, speed_m_s), .si_divisor = KM_H_PER_M_S,
     .waived_by = speed_profiles},
    NUMBER("start_x_m", REQUIRED, &R_POSITION_M, 0, "m", "x of the front wheel at t = 0",
           DEST(case_train, start_x_m)),
    NUMBER("gravity_m_s2", OPTIONAL, &R_GRAVITY_M_S2, 9.81, "m/s^2", "gravitational acceleration",
           DEST(case_train, gravity_m_s2)),
    {.key = "axles", .type = V_LIST, .presence = OPTIONAL, .unit = "",
     .doc = "axles {x_m, load_N}, front first", .sub = &axle_spec, .exclusive = "axles_file",
     .offset = DEST(case_train, axles), .item_size = sizeof(case_axle),
     .count_offset = DEST(case_train, n_axles), .max_items = CASE_MAX_AXLES},
    {.key = "axles_file", .type = V_PATH, .presence = OPTIONAL, .unit = "",
     .doc = "the axles as an x_m,load_N CSV file", .exclusive = "axles",
     .offset = DEST(case_train, axles_file), .text_size = sizeof((case_train *)0)->axles_file},
    NUMBER("acceleration_m_s2", OPTIONAL, &R_ACCELERATION_M_S2, 0, "m/s^2",
           "constant acceleration from the initial speed, < 0 braking",
           DEST(case_train, acceleration_m_s2)),
    {.key = "speed_profile_file", .type = V_PATH, .presence = OPTIONAL, .unit = "",
     .doc = "the speed as a t_s,v_m_s or x_m,v_m_s CSV file",
     .offset = DEST(case_train, speed_profile_file),
     .text_size = sizeof((case_train *)0)->speed_profile_file, .exclusive = "speed_profile"},
    {.key = "speed_profile", .type = V_LIST, .presence = OPTIONAL, .unit = "",
     .doc = "the speed as {t_s, v_m_s} or {x_m, v_m_s} items", .sub = &speed_point_spec,
     .exclusive = "speed_profile_file", .offset = NO_DEST, .read = read_speed_profile,
     .max_items = CASE_MAX_SPEED_POINTS - 1},
};
static const map_spec train_spec = MAP_SPEC(train_fields, NULL, validate_train_traffic, FITTABLE);

/* irregularity */
static const field_spec irregularity_fields[] = {
    CHOICE("kind", REQUIRED, irregularity_kinds, "none, sine, psd or file",
           DEST(case_irregularity, kind)),
};
static const field_spec sine_fields[] = {
    NUMBER("amplitude_m", REQUIRED, &R_AMPLITUDE_M, 0, "m", "amplitude",
           DEST(case_irregularity, amplitude_m)),
    NUMBER("wavelength_m", REQUIRED, &R_WAVELENGTH_M, 0, "m", "wavelength",
           DEST(case_irregularity, wavelength_m)),
    NUMBER("x0_m", OPTIONAL, &R_ANY, 0, "m", "start of the sine", DEST(case_irregularity, x0_m)),
};
static const field_spec psd_fields[] = {
    {.key = "spectrum", .type = V_CHOICE, .presence = REQUIRED, .unit = "",
     .doc = "spectrum name", .choices = spectra, .offset = DEST(case_irregularity, spectrum),
     .text_size = sizeof((case_irregularity *)0)->spectrum},
    NUMBER("lambda_min_m", REQUIRED, &R_WAVELENGTH_M, 0, "m", "shortest wavelength",
           DEST(case_irregularity, lambda_min_m)),
    NUMBER("lambda_max_m", REQUIRED, &R_WAVELENGTH_M, 0, "m", "longest wavelength",
           DEST(case_irregularity, lambda_max_m)),
    {.key = "seed", .type = V_SEED, .presence = OPTIONAL, .range = &R_SEED, .default_value = 1,
     .unit = "", .doc = "random seed", .offset = DEST(case_irregularity, seed)},
    NUMBER("ramp_m", OPTIONAL, &R_TRACK_LENGTH_M, 10.0, "m", "fade-in over the first metres travelled",
           DEST(case_irregularity, ramp_m)),
    NUMBER("scale", OPTIONAL, &R_NONNEG, 1.0, "", "factor on the sampled profile",
           DEST(case_irregularity, scale)),
};
static const field_spec file_fields[] = {
    {.key = "file", .type = V_PATH, .presence = REQUIRED, .unit = "", .doc = "profile CSV file",
     .offset = DEST(case_irregularity, file), .text_size = sizeof((case_irregularity *)0)->file},
    NUMBER("scale", OPTIONAL, &R_NONNEG, 1.0, "", "factor on the profile",
           DEST(case_irregularity, scale)),
};
static const map_spec irregularity_kind_specs[] = {NO_KEYS, SPEC(sine_fields), SPEC(psd_fields),
                                                   SPEC(file_fields)};
static const map_spec irregularity_spec = MAP_SPEC(irregularity_fields, irregularity_kind_specs,
                                                   validate_irregularity, FITTABLE);

/* solver */
static const field_spec solver_fields[] = {
    CHOICE("integrator", OPTIONAL, integrators, "newmark (default) or ida (the cross-check)",
           DEST(case_solver, integrator)),
    NUMBER("dt_s", REQUIRED, &R_DT_S, 0, "s", "time step", DEST(case_solver, dt_s)),
    NUMBER("beta", OPTIONAL, &R_BETA, 0.25, "", "Newmark beta",
           DEST(case_solver, beta)),
    NUMBER("gamma", OPTIONAL, &R_GAMMA, 0.5, "", "Newmark gamma",
           DEST(case_solver, gamma)),
    ONE_OF_NUMBER("t_end_s", "past_bridge_m", &R_DURATION_S, "s", "end time",
                  DEST(case_solver, t_end_s)),
    ONE_OF_NUMBER("past_bridge_m", "t_end_s", &R_DISTANCE_M, "m",
                  "distance of the last wheel past the girder end at the end",
                  DEST(case_solver, past_bridge_m)),
    NUMBER("contact_window_m", OPTIONAL, &R_POSITIVE, 5.0, "m", "contact pattern reach",
           DEST(case_solver, contact_window_m)),
    INTEGER("max_contact_iterations", OPTIONAL, &R_FROM_1, 20, "contact re-solves per step",
            DEST(case_solver, max_contact_iterations)),
    NUMBER("rcond_min", OPTIONAL, &R_OPEN_UNIT, 1e-12, "",
           "refactorisation rcond threshold", DEST(case_solver, rcond_min)),
    NUMBER("rtol", OPTIONAL, &R_OPEN_UNIT, 1e-5, "", "IDA relative tolerance",
           DEST(case_solver, rtol)),
    NUMBER("atol", OPTIONAL, &R_POSITIVE, 1e-8, "m, m/s", "IDA absolute tolerance",
           DEST(case_solver, atol)),
    NUMBER("atol_rail", OPTIONAL, &R_POSITIVE, 1e-4, "m, m/s",
           "IDA absolute tolerance of the rail DOFs", DEST(case_solver, atol_rail)),
    NUMBER("max_step_s", OPTIONAL, &R_NONNEG, 0, "s", "IDA's largest step, 0 = dt_s",
           DEST(case_solver, max_step_s)),
};
static const map_spec solver_spec = VALIDATED_SPEC(solver_fields, validate_solver);

/* outputs */
#define PROBE_QUANTITY CHOICE("quantity", REQUIRED, schema_quantities, \
                              "displacement, velocity, acceleration, or on the girder moment, " \
                              "shear, axial or stress", DEST(case_probe, quantity))
#define PROBE_LOWPASS NUMBER("lowpass_Hz", OPTIONAL, &R_NONNEG, 0, "Hz", "low-pass cut-off", \
                             DEST(case_probe, lowpass_Hz))
#define PROBE_X NUMBER("x_m", REQUIRED, &R_ANY, 0, "m", "probe position", DEST(case_probe, x_m))
#define PROBE_WAGON INTEGER("wagon", REQUIRED, &R_FROM_1, 0, "vehicle number, 1 = front", \
                            DEST(case_probe, wagon))
static const field_spec probe_fields[] = {
    UNIQUE_NAME("name", PROBE_NAME_CHARS, "probe name", DEST(case_probe, name)),
    CHOICE("kind", REQUIRED, probe_kinds, "bridge, rail, contact_force, car_body, bogie or wheelset",
           DEST(case_probe, kind)),
};
static const field_spec bridge_probe_fields[] = {
    PROBE_X, PROBE_QUANTITY, PROBE_LOWPASS,
    NUMBER("y_m", OPTIONAL, &R_ANY, 0, "m", "stress: fibre distance below the centroid",
           DEST(case_probe, y_m)),
};
static const field_spec position_probe_fields[] = {PROBE_X, PROBE_QUANTITY, PROBE_LOWPASS};
static const field_spec contact_probe_fields[] = {
    PROBE_WAGON,
    INTEGER("wheel", REQUIRED, &R_FROM_1, 0, "wheel of the vehicle, 1 = front",
            DEST(case_probe, wheel)),
};
static const field_spec car_body_probe_fields[] = {PROBE_WAGON, PROBE_QUANTITY, PROBE_LOWPASS};
static const field_spec bogie_probe_fields[] = {
    PROBE_WAGON,
    INTEGER("bogie", REQUIRED, &R_BOGIE, 0, "bogie: 1 front, 2 rear",
            DEST(case_probe, bogie)),
    PROBE_QUANTITY,
    PROBE_LOWPASS,
};
static const field_spec wheelset_probe_fields[] = {
    PROBE_WAGON,
    INTEGER("wheelset", REQUIRED, &R_FROM_1, 0, "wheelset of the bogie_vehicle, 1 = front",
            DEST(case_probe, wheelset)),
    PROBE_QUANTITY,
    PROBE_LOWPASS,
};
static const map_spec probe_kind_specs[] = {SPEC(bridge_probe_fields),
                                            SPEC(position_probe_fields),
                                            SPEC(contact_probe_fields),
                                            SPEC(car_body_probe_fields),
                                            SPEC(bogie_probe_fields),
                                            SPEC(wheelset_probe_fields)};
static const map_spec probe_spec = KINDED_SPEC(probe_fields, probe_kind_specs, validate_probe);

static const char *const no_yes[] = {"false", "true", NULL};
static const field_spec outputs_fields[] = {
    INTEGER("every", OPTIONAL, &R_FROM_1, 1, "write every n-th step", DEST(case_outputs, every)),
    LIST("probes", OPTIONAL, &probe_spec, "probes", case_outputs, probes, n_probes,
         CASE_MAX_PROBES),
    CHOICE("moment_envelope", OPTIONAL, no_yes, "the bending moment's envelope along the girder",
           DEST(case_outputs, moment_envelope)),
};
static const map_spec outputs_spec = SPEC(outputs_fields);

/* checks: the limits of the code checks; cases/README.md cites each default */
static const char *const deck_kinds[] = {"ballasted", "direct_fastening", NULL};
static const range R_CHECK_M_S2 = NONNEG_WITHIN(0.0, 1e3);
static const range R_CHECK_RATIO = NONNEG_WITHIN(0.0, 1.0);
static const range R_CHECK_INDEX = NONNEG_WITHIN(0.0, 10.0);
static const field_spec checks_fields[] = {
    CHOICE("deck", OPTIONAL, deck_kinds, "ballasted (default) or direct_fastening",
           DEST(case_checks, deck)),
    NUMBER("deck_acceleration_m_s2", OPTIONAL, &R_CHECK_M_S2, 0, "m/s^2",
           "deck acceleration limit, 0 = EN 1990 for the deck kind",
           DEST(case_checks, deck_acceleration_m_s2)),
    NUMBER("deck_lowpass_Hz", OPTIONAL, &R_FREQUENCY_HZ, 0, "Hz",
           "deck acceleration cut-off, 0 = max(30 Hz, 1.5 f1, f3)",
           DEST(case_checks, deck_lowpass_Hz)),
    NUMBER("wheel_unloading", OPTIONAL, &R_CHECK_RATIO, CHECK_DEFAULT_WHEEL_UNLOADING, "",
           "wheel-load reduction limit", DEST(case_checks, wheel_unloading)),
    NUMBER("car_body_acceleration_m_s2", OPTIONAL, &R_CHECK_M_S2, CHECK_DEFAULT_CAR_BODY_M_S2,
           "m/s^2", "car-body vertical acceleration limit",
           DEST(case_checks, car_body_acceleration_m_s2)),
    NUMBER("sperling", OPTIONAL, &R_CHECK_INDEX, CHECK_DEFAULT_SPERLING, "",
           "Sperling index limit", DEST(case_checks, sperling)),
    NUMBER("sperling_window_s", OPTIONAL, &R_DURATION_S, CHECK_DEFAULT_SPERLING_WINDOW_S, "s",
           "record length of one Sperling value", DEST(case_checks, sperling_window_s)),
    NUMBER("static_step_m", OPTIONAL, &R_DISTANCE_M, 0, "m",
           "train advance between quasi-static solves, 0 = half the shortest girder element",
           DEST(case_checks, static_step_m)),
};
static const map_spec checks_spec = SPEC(checks_fields);

/* reference */
static const field_spec reference_fields[] = {
    CHECKED("probe", V_NAME, PROBE_NAME_CHARS, "the probe whose absolute maximum is compared",
            read_reference_probe),
    NUMBER("value", REQUIRED, &R_ANY, 0, "", "reference value of the probe's absolute maximum",
           DEST(case_reference, value)),
    CHECKED("unit", V_TEXT, NULL, "the probe's unit: m, m/s, m/s^2, N, N m or Pa", read_reference_unit),
    TEXT("source", "where the value comes from", case_reference, source),
};
static const map_spec reference_spec = SPEC(reference_fields);

/* fatigue */
static const range R_PARTIAL_FACTOR = {1.0, HUGE_VAL, 0, 0, 0, 0}; /* >= 1 */
static const range R_SN_SLOPE = {0.0, HUGE_VAL, 1, 0, 1.0, 20.0};
static const range R_SN_CYCLES = {0.0, HUGE_VAL, 1, 0, 1e3, 1e12};
static const field_spec fatigue_fields[] = {
    CHECKED("probes", V_LIST, PROBE_NAME_CHARS, "names of stress probes", read_fatigue_probes),
    NUMBER("detail_category_MPa", REQUIRED, &R_POSITIVE, 0, "MPa",
           "detail category: the stress range at 2e6 cycles",
           DEST(case_fatigue, detail_category_MPa)),
    NUMBER("gamma_Ff", OPTIONAL, &R_PARTIAL_FACTOR, 1.0, "", "partial factor on the stress range",
           DEST(case_fatigue, gamma_Ff)),
    NUMBER("gamma_Mf", OPTIONAL, &R_PARTIAL_FACTOR, 1.0, "", "partial factor on the resistance",
           DEST(case_fatigue, gamma_Mf)),
    NUMBER("m1", OPTIONAL, &R_SN_SLOPE, 3.0, "", "slope above N_D", DEST(case_fatigue, m1)),
    NUMBER("m2", OPTIONAL, &R_SN_SLOPE, 5.0, "", "slope between N_D and N_L",
           DEST(case_fatigue, m2)),
    NUMBER("N_D", OPTIONAL, &R_SN_CYCLES, 5e6, "", "cycles at the constant-amplitude limit",
           DEST(case_fatigue, N_D)),
    NUMBER("N_L", OPTIONAL, &R_SN_CYCLES, 1e8, "", "cycles at the cut-off limit",
           DEST(case_fatigue, N_L)),
    NUMBER("range_bin_MPa", OPTIONAL, &R_POSITIVE, 1.0, "MPa", "range bin width of cycles.csv",
           DEST(case_fatigue, range_bin_MPa)),
    NUMBER("mean_bin_MPa", OPTIONAL, &R_POSITIVE, 5.0, "MPa", "mean bin width of cycles.csv",
           DEST(case_fatigue, mean_bin_MPa)),
};
static const map_spec fatigue_spec = VALIDATED_SPEC(fatigue_fields, validate_fatigue);

/* the top level */
static const field_spec case_fields[] = {
    NAME("name", NAME_CHARS, "case name", DEST(ttbi_case, name)),
    MAP("bridge", REQUIRED, &bridge_spec, "the bridge", DEST(ttbi_case, bridge)),
    FLAGGED_MAP("track", &track_spec, "the track", ttbi_case, track),
    MAP("train", REQUIRED, &train_spec, "the train", DEST(ttbi_case, train)),
    MAP("irregularity", OPTIONAL, &irregularity_spec, "track irregularity",
        DEST(ttbi_case, irregularity)),
    MAP("solver", REQUIRED, &solver_spec, "time integration", DEST(ttbi_case, solver)),
    MAP("outputs", OPTIONAL, &outputs_spec, "outputs", DEST(ttbi_case, outputs)),
    LIST("reference", OPTIONAL, &reference_spec, "reference values of probes", ttbi_case,
         references, n_references, CASE_MAX_REFERENCES),
    MAP("checks", OPTIONAL, &checks_spec, "limits of the code checks", DEST(ttbi_case, checks)),
    FLAGGED_MAP("fatigue", &fatigue_spec, "fatigue at stress probes", ttbi_case, fatigue),
};
const map_spec case_spec = VALIDATED_SPEC(case_fields, validate_case);
