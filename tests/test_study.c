/*
 * test_study.c — study files: the expansion of axes (product and zip) and seeds into
 * points in the documented order, each point's overrides and the case they make, and every
 * point validated before anything runs, with the error at the line and column of the study file.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "assert_close.h"
#include "scratch_dir.h"
#include "case/case.h"

/* Write text to DIR/name with every "@TOP@" replaced by the checkout's directory (the tests run
 * from it); the path into path. */
static void write_study(const char *name, const char *text, char *path, size_t size)
{
    char top[512];
    assert_non_null(getcwd(top, sizeof top));
    snprintf(path, size, "%s/%s", scratch_dir(), name);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    for (const char *at; (at = strstr(text, "@TOP@")) != NULL; text = at + 5)
        fprintf(f, "%.*s%s", (int)(at - text), text, top);
    fputs(text, f);
    fclose(f);
}

static ttbi_study *load_ok(const char *name, const char *text)
{
    char path[256];
    write_study(name, text, path, sizeof path);
    ttbi_study *s = NULL;
    ttbi_error err;
    if (ttbi_study_load(path, &s, &err) != TTBI_OK)
        fail_msg("%s:%ld:%ld: %s", err.file, err.line, err.column, err.message);
    return s;
}

/* The study must fail to load with the error at line:column of the study file and msg in it. */
static void load_bad(const char *text, long line, long column, const char *msg)
{
    char path[256];
    write_study("bad.yaml", text, path, sizeof path);
    ttbi_study *s = NULL;
    ttbi_error err;
    ttbi_status st = ttbi_study_load(path, &s, &err);
    if (st != TTBI_ERR_INPUT || strcmp(err.file, path) != 0 || err.line != line ||
        err.column != column || strstr(err.message, msg) == NULL)
        fail_msg("status %d at %s:%ld:%ld: %s\nexpected %s:%ld:%ld: ...%s...", st, err.file,
                 err.line, err.column, err.message, path, line, column, msg);
    assert_null(s);
}

static const char product_study[] =
    "base: base.yaml\n"
    "set: {solver.t_end_s: 0.5}\n"
    "axes:\n"
    "  - key: bridge.stiffness_factor\n"
    "    values: [1.0, 0.9, 0.8]\n"
    "  - name: load\n"
    "    variants:\n"
    "      - {name: light, set: {train.vehicle_types.0.m_c_kg: 8.0e4}}\n"
    "      - {name: heavy, set: {train.vehicle_types.0.m_c_kg: 1.0e5, train.speed_m_s: 20}}\n"
    "seeds: {count: 3, first: 5}\n";

static void test_product_order_and_overrides(void **state)
{
    (void)state;
    /* the base is relative to the study file's directory: the fixture copied beside it */
    char cmd[256];
    snprintf(cmd, sizeof cmd, "cp tests/data/case_psd.yaml '%s/base.yaml'", scratch_dir());
    assert_int_equal(system(cmd), 0);
    ttbi_study *s = load_ok("product.yaml", product_study);
    assert_int_equal(ttbi_study_point_count(s), 18);
    assert_int_equal(ttbi_study_group_count(s), 6);
    assert_int_equal(ttbi_study_seed_count(s), 3);
    assert_int_equal(ttbi_study_axis_count(s), 2);
    assert_string_equal(ttbi_study_name(s), "product");
    assert_string_equal(ttbi_study_axis_name(s, 0), "bridge.stiffness_factor");
    assert_string_equal(ttbi_study_axis_name(s, 1), "load");
    /* point 11 = group 3 (0.9, heavy), seed index 2 (seed 7) */
    assert_string_equal(ttbi_study_point_label(s, 11, 0), "0.9");
    assert_string_equal(ttbi_study_point_label(s, 11, 1), "heavy");
    assert_int_equal(ttbi_study_point_seed(s, 11), 7);
    assert_string_equal(ttbi_study_point_label(s, 0, 0), "1.0");
    assert_string_equal(ttbi_study_point_label(s, 3, 1), "heavy");
    assert_string_equal(ttbi_study_point_label(s, 17, 0), "0.8");
    const char *o[64];
    size_t n = 0;
    assert_int_equal(ttbi_study_point_overrides(s, 11, o, 64, &n, NULL), TTBI_OK);
    assert_int_equal(n, 5);
    assert_string_equal(o[0], "solver.t_end_s=0.5");
    assert_string_equal(o[1], "bridge.stiffness_factor=0.9");
    assert_string_equal(o[2], "train.vehicle_types.0.m_c_kg=1.0e5");
    assert_string_equal(o[3], "train.speed_m_s=20");
    assert_string_equal(o[4], "irregularity.seed=7");
    ttbi_case *c;
    ttbi_error err;
    assert_int_equal(ttbi_study_point_case(s, 11, &c, &err), TTBI_OK);
    assert_close(c->bridge.stiffness_factor, 0.9, 0, 0);
    assert_close(c->train.vehicle_types[0].m_c_kg, 1.0e5, 0, 0);
    assert_close(c->train.speed_m_s, 20, 0, 0);
    assert_close(c->solver.t_end_s, 0.5, 0, 0);
    assert_int_equal(c->irregularity.seed, 7);
    ttbi_case_free(c);
    assert_int_equal(ttbi_study_point_case(s, 18, &c, &err), TTBI_ERR_INPUT);
    ttbi_study_free(s);
}

static void test_zip_and_no_seeds(void **state)
{
    (void)state;
    ttbi_study *s = load_ok("zip.yaml",
                            "name: zipped\n"
                            "base: @TOP@/cases/small-system.yaml\n"
                            "axes:\n"
                            "  - {key: train.speed_km_h, values: [60, 80, 100], name: speed}\n"
                            "  - {key: bridge.damping.ratio, values: [0.01, 0.02, 0.03]}\n"
                            "combine: zip\n");
    assert_int_equal(ttbi_study_point_count(s), 3);
    assert_int_equal(ttbi_study_group_count(s), 3);
    assert_int_equal(ttbi_study_seed_count(s), 0);
    assert_string_equal(ttbi_study_name(s), "zipped");
    assert_string_equal(ttbi_study_axis_name(s, 0), "speed");
    assert_string_equal(ttbi_study_point_label(s, 2, 0), "100");
    assert_string_equal(ttbi_study_point_label(s, 2, 1), "0.03");
    assert_int_equal(ttbi_study_point_seed(s, 1), -1); /* a sine irregularity has no seed */
    ttbi_case *c;
    ttbi_error err;
    assert_int_equal(ttbi_study_point_case(s, 1, &c, &err), TTBI_OK);
    assert_close(c->train.speed_m_s, 80 / 3.6, 1e-15, 0);
    assert_close(c->bridge.damping_ratio, 0.02, 0, 0);
    ttbi_case_free(c);
    ttbi_study_free(s);
}

/* The labels and the overrides of axis 0 of s, "key=label", at the first n points. */
static void assert_range_points(const ttbi_study *s, const char *key, const char *const *labels,
                                size_t n)
{
    assert_int_equal(ttbi_study_point_count(s), n);
    for (size_t i = 0; i < n; i++) {
        const char *o[64];
        size_t n_o = 0;
        char expected[128];
        assert_string_equal(ttbi_study_point_label(s, i, 0), labels[i]);
        assert_int_equal(ttbi_study_point_overrides(s, i, o, 64, &n_o, NULL), TTBI_OK);
        assert_int_equal(n_o, 1);
        snprintf(expected, sizeof expected, "%s=%s", key, labels[i]);
        assert_string_equal(o[0], expected);
    }
}

/* An axis over a range {from, to, step}: from + i step written with %.12g, `to` included when on
 * the grid; zipped with a list of the same length. */
static void test_range_axis(void **state)
{
    (void)state;
    ttbi_study *s = load_ok("speeds.yaml",
                            "base: @TOP@/cases/small-system.yaml\n"
                            "axes:\n"
                            "  - {key: train.speed_km_h, values: {from: 40, to: 120, step: 2}}\n");
    assert_int_equal(ttbi_study_point_count(s), 41);
    assert_string_equal(ttbi_study_axis_name(s, 0), "train.speed_km_h");
    assert_string_equal(ttbi_study_point_label(s, 0, 0), "40");
    assert_string_equal(ttbi_study_point_label(s, 1, 0), "42");
    assert_string_equal(ttbi_study_point_label(s, 40, 0), "120");
    ttbi_case *c;
    ttbi_error err;
    assert_int_equal(ttbi_study_point_case(s, 40, &c, &err), TTBI_OK);
    assert_close(c->train.speed_m_s, 120 / 3.6, 1e-15, 0);
    ttbi_case_free(c);
    ttbi_study_free(s);

    /* 0.1 steps: 0 + 3 * 0.1 is 0.30000000000000004, written "0.3"; 1 is on the grid */
    static const char *const tenths[] = {"0", "0.1", "0.2", "0.3", "0.4", "0.5",
                                         "0.6", "0.7", "0.8", "0.9", "1"};
    s = load_ok("tenths.yaml", "base: @TOP@/cases/small-system.yaml\n"
                               "axes: [{key: irregularity.x0_m,\n"
                               "        values: {from: 0, to: 1, step: 0.1}}]\n");
    assert_range_points(s, "irregularity.x0_m", tenths, 11);
    ttbi_study_free(s);

    /* a `to` not on the grid: the last value below it */
    static const char *const off_grid[] = {"0", "0.3", "0.6", "0.9"};
    s = load_ok("offgrid.yaml", "base: @TOP@/cases/small-system.yaml\n"
                                "axes: [{key: irregularity.x0_m,\n"
                                "        values: {from: 0, to: 1, step: 0.3}}]\n");
    assert_range_points(s, "irregularity.x0_m", off_grid, 4);
    ttbi_study_free(s);

    /* from = to: one value */
    static const char *const one[] = {"2.5"};
    s = load_ok("one.yaml",
                "base: @TOP@/cases/small-system.yaml\n"
                "axes: [{key: train.speed_m_s, values: {from: 2.5, to: 2.5, step: 1}}]\n");
    assert_range_points(s, "train.speed_m_s", one, 1);
    ttbi_study_free(s);

    /* zipped with a list of the same length */
    s = load_ok("ziprange.yaml",
                "base: @TOP@/cases/small-system.yaml\n"
                "axes:\n"
                "  - {key: train.speed_km_h, values: {from: 60, to: 100, step: 20}}\n"
                "  - {key: bridge.damping.ratio, values: [0.01, 0.02, 0.03]}\n"
                "combine: zip\n");
    assert_int_equal(ttbi_study_point_count(s), 3);
    assert_string_equal(ttbi_study_point_label(s, 1, 0), "80");
    assert_string_equal(ttbi_study_point_label(s, 1, 1), "0.02");
    const char *o[64];
    size_t n = 0;
    assert_int_equal(ttbi_study_point_overrides(s, 2, o, 64, &n, NULL), TTBI_OK);
    assert_int_equal(n, 2);
    assert_string_equal(o[0], "train.speed_km_h=100");
    assert_string_equal(o[1], "bridge.damping.ratio=0.03");
    assert_int_equal(ttbi_study_point_case(s, 1, &c, &err), TTBI_OK);
    assert_close(c->train.speed_m_s, 80 / 3.6, 1e-15, 0);
    assert_close(c->bridge.damping_ratio, 0.02, 0, 0);
    ttbi_case_free(c);
    ttbi_study_free(s);
}

/* Each error of a range at its line and column. */
static void test_range_errors(void **state)
{
    (void)state;
    static const char head[] = "base: @TOP@/cases/small-system.yaml\naxes:\n";
    char text[512];
#define RANGE_BAD(values, column, msg)                                                          \
    (snprintf(text, sizeof text, "%s  - {key: train.speed_km_h, values: %s}\n", head, values), \
     load_bad(text, 3, column, msg))
    RANGE_BAD("{from: 40, to: 120, step: 0}", 63,
              "axes[0].values.step: 0 is not a positive step; expected a number > 0");
    RANGE_BAD("{from: 40, to: 120, step: -2}", 63, "axes[0].values.step: -2 is not a positive");
    RANGE_BAD("{from: 120, to: 40, step: 2}", 53,
              "axes[0].values.to: 40 is below from (120); expected to >= from");
    RANGE_BAD("{from: 0, to: 1e7, step: 1}", 37,
              "axes[0].values: from 0 to 10000000 in steps of 1 are 10000001 values; expected at "
              "most 1000000 values of an axis");
    RANGE_BAD("{from: 40, to: 120, stp: 2}", 57, "unknown key 'stp'");
    RANGE_BAD("{from: 40, to: 120}", 37, "axes[0].values: missing required key 'step'");
    RANGE_BAD("{from: forty, to: 120, step: 2}", 44, "axes[0].values.from: expected a number");
    RANGE_BAD("{from: 40, to: .inf, step: 2}", 52,
              "axes[0].values.to: expected a finite number, got '.inf'");
    RANGE_BAD("{from: 40, to: 120, step: [2]}", 63, "axes[0].values.step: expected a number");
    /* a value of the range that the key refuses: at the range, naming the point */
    RANGE_BAD("{from: -20, to: 20, step: 20}", 37,
              "point 0 (train.speed_km_h=-20): train.speed_km_h=-20:");
#undef RANGE_BAD
}

/* A bad value in the last point, a key no case has, a seed for a sine, and the file's own errors:
 * each is reported at once, at the study file's line and column. */
static void test_validation_errors(void **state)
{
    (void)state;
    load_bad("base: @TOP@/cases/small-system.yaml\n"
             "axes:\n"
             "  - key: train.speed_km_h\n"
             "    values: [60, 80, 100, 120, -5]\n",
             4, 32, "point 4 (train.speed_km_h=-5): train.speed_km_h=-5:");
    load_bad("base: @TOP@/cases/small-system.yaml\n"
             "axes:\n"
             "  - name: v\n"
             "    variants:\n"
             "      - {name: a, set: {bridge.stifness_factor: 0.9}}\n",
             5, 49, "unknown key 'stifness_factor'");
    load_bad("base: @TOP@/cases/small-system.yaml\n"
             "axes: [{key: bridge.stiffness_factor, values: [1]}]\n"
             "seeds: {count: 2}\n",
             3, 16, "unknown key 'seed' in irregularity");
    load_bad("base: @TOP@/cases/small-system.yaml\n"
             "axes:\n"
             "  - {key: train.speed_km_h, values: [60, 80]}\n"
             "  - {key: bridge.damping.ratio, values: [0.01]}\n"
             "combine: zip\n",
             3, 3, "same number of values");
    load_bad("base: @TOP@/cases/small-system.yaml\n"
             "axis: []\n",
             2, 1, "unknown key 'axis'");
    load_bad("base: @TOP@/cases/small-system.yaml\n"
             "axes: [{key: train.speed_km_h, values: []}]\n",
             2, 40, "axes[0].values: empty list; expected at least one item");
    load_bad("base: @TOP@/cases/small-system.yaml\n"
             "axes: [{key: train.speed_km_h, values: [80]}]\n"
             "seeds: {count: 0}\n",
             3, 16, "seeds.count: 0 is out of range; expected an integer in [1, 1000000]");
    load_bad("base: @TOP@/cases/small-system.yaml\n"
             "axes: [{key: train.speed_km_h, values: [[80]]}]\n",
             2, 41, "expected a single value");
    load_bad("base: @TOP@/cases/small-system.yaml\n"
             "axes: [{key: train.speed_km_h, values: [80]}]\n"
             "combine: cross\n",
             3, 10, "combine: expected one of: product, zip");
    /* the generic reader of case files reads study files: the same checks of keys */
    load_bad("base: @TOP@/cases/small-system.yaml\n"
             "axes: [{name: v, key: bridge.stiffness_factor, variants: [{name: a}]}]\n",
             2, 48, "axes[0]: 'key' and 'variants' are mutually exclusive");
    load_bad("base: @TOP@/cases/small-system.yaml\n"
             "axes: [{variants: [{name: a, set: {}}]}]\n",
             2, 8, "axes[0]: missing required key 'name' of an axis of variants");
    load_bad("base: @TOP@/cases/small-system.yaml\n"
             "axes: [{key: train.speed_km_h, values: [80]}]\n"
             "base: other.yaml\n",
             3, 1, "duplicate key 'base' (first given at line 1)");
    load_bad("base: @TOP@/cases/small-system.yaml\n"
             "axes: [{key: train.speed_km_h, values: [80]}]\n"
             "seeds: {count: 3, first: 4294967294}\n",
             3, 26, "seeds.first: 4294967294 is too large for 3 seeds");
    /* an error of the base case itself is reported in the base case, naming the point */
    char path[256];
    write_study("nobase.yaml", "base: no-such-case.yaml\naxes: [{key: a.b, values: [1]}]\n",
                path, sizeof path);
    ttbi_study *s;
    ttbi_error err;
    assert_int_not_equal(ttbi_study_load(path, &s, &err), TTBI_OK);
    assert_non_null(strstr(err.file, "no-such-case.yaml"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_product_order_and_overrides),
        cmocka_unit_test(test_zip_and_no_seeds),
        cmocka_unit_test(test_validation_errors),
        cmocka_unit_test(test_range_axis),
        cmocka_unit_test(test_range_errors),
    };
    return cmocka_run_group_tests_name("study", tests, scratch_dir_create, scratch_dir_remove);
}
