/*
 * test_passage_consist.c — a monitoring passage's train as a consist of the base case's vehicle
 * types (README "Monitoring: the passage runner"; ttbi_passage's consist, the index's
 * axles_file field holding TYPE*COUNT+...): a 20 m beam whose base case has two sprung-mass
 * vehicle types (a locomotive and a wagon) and a train of one locomotive; a noiseless record
 * made at stiffness 0.9 by the case whose consist is 2 locomotives and 3 wagons; the campaign
 * given that consist as the text "loco*2+c80*3" fits what ttbi_calibrate fits on the case with
 * that consist in its YAML, bit for bit, and the truth; the passage with the base case's train
 * does not; a consist beside axles, of an unknown type, malformed, or on a base case without
 * vehicle types is refused (the campaign unchanged); and `ttbi passages` with a consist in the
 * index (fitted as the library does; a row of an unknown type fails alone, exit 1), and a
 * malformed consist in the index (exit 2 at its FILE:LINE:COLUMN, before anything runs).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "assert_close.h"
#include "assert_ok.h"
#include "cli_run.h"
#include "model_record.h"
#include "scratch_dir.h"
#include "text_file.h"
#include "ttbi.h"

static const double TRUTH = 0.9;
static const ttbi_fit_key stiffness_key = {.key = "bridge.stiffness_factor", .lo = 0.5,
                                           .hi = 2.0};
#define CASE_HEAD                                                                              \
    "name: consist-beam\n"                                                                     \
    "bridge:\n"                                                                                \
    "  girder: {E_Pa: 2.87e9, density_kg_m3: 2303}\n"                                          \
    "  spans_m: [20.0]\n"                                                                      \
    "  sections: [{x_m: 0, area_m2: 1.0, inertia_m4: 2.9}]\n"                                  \
    "  element_length_m: 1.0\n"                                                                \
    "  supports: [{x_m: 0, fix: [u, v]}, {x_m: 20, fix: [v]}]\n"                               \
    "  damping: {kind: rayleigh, ratio: 0.02}\n"                                               \
    "train:\n"                                                                                 \
    "  vehicle_types:\n"                                                                       \
    "    - {name: loco, kind: sprung_mass, mass_kg: 8.0e4, k_N_m: 5.0e6, length_m: 15.0}\n"     \
    "    - {name: c80, kind: sprung_mass, mass_kg: 4.0e4, k_N_m: 2.0e6, length_m: 12.0}\n"
#define CASE_TAIL                                                                              \
    "  speed_km_h: 75\n"                                                                       \
    "  start_x_m: 0.0\n"                                                                       \
    "solver: {dt_s: 2.0e-3, past_bridge_m: 0.0}\n"                                             \
    "outputs:\n"                                                                               \
    "  probes:\n"                                                                              \
    "    - {name: mid_disp, kind: bridge, x_m: 10.0, quantity: displacement}\n"

static const char base_case[] = CASE_HEAD "  consist: [{type: loco, count: 1}]\n" CASE_TAIL;
static const char consist_case[] =
    CASE_HEAD "  consist: [{type: loco, count: 2}, {type: c80, count: 3}]\n" CASE_TAIL;

static model_record made; /* the record */


/* The record: a run of the case with the consist in its YAML at the true stiffness, also as a
 * CSV. */
static int setup(void **state)
{
    if (scratch_dir_create(state) != 0) return -1;
    write_text_file_in(scratch_dir(), "base.yaml", base_case);
    write_text_file_in(scratch_dir(), "consist.yaml", consist_case);
    char path[512], csv[512];
    scratch_path(path, sizeof path, "consist.yaml");
    scratch_path(csv, sizeof csv, "record.csv");
    return model_record_make(path, TRUTH, "consist", "mid_disp_m", csv, &made);
}

static int teardown(void **state)
{
    model_record_free(&made);
    return scratch_dir_remove(state);
}

static ttbi_campaign *new_campaign(const char *case_path)
{
    ttbi_campaign_spec spec = {.size = sizeof spec, .case_path = case_path,
                               .keys = &stiffness_key, .n_keys = 1, .n_reference = 10,
                               .jobs = 1};
    ttbi_campaign *c = NULL;
    ttbi_error err;
    assert_ok(ttbi_campaign_create(&spec, &c, &err), &err);
    return c;
}

static ttbi_campaign *new_base_campaign(void)
{
    char path[512];
    scratch_path(path, sizeof path, "base.yaml");
    return new_campaign(path);
}

/* ttbi_calibrate on the case with the consist in its YAML. */
static double calibrated_consist_case(void)
{
    char path[512];
    scratch_path(path, sizeof path, "consist.yaml");
    return model_record_calibrated(&made, path, &stiffness_key);
}

static void consist_as_text_fits_as_the_case_with_it(void **state)
{
    (void)state;
    ttbi_error err;
    ttbi_campaign *c = new_base_campaign();
    ttbi_passage p = {.size = sizeof p, .id = "p1", .temperature_C = 10.0, .record = &made.record,
                      .consist = "loco*2+c80*3"};
    ttbi_passage_result r = {.size = sizeof r};
    assert_ok(ttbi_campaign_add_passage(c, &p, &r, &err), &err);
    double in_yaml = calibrated_consist_case();
    print_message("the campaign's consist text fits %.17g, the case with it in its YAML %.17g, "
                  "truth %g\n", r.fitted[0].value, in_yaml, TRUTH);
    assert_close(r.fitted[0].value, in_yaml, 0.0, 0.0); /* bit for bit */
    assert_close(r.fitted[0].value, TRUTH, 1e-4, 0.0);  /* a noiseless record */
    ttbi_campaign_free(c);
    /* the base case's train (one locomotive) is not that train */
    c = new_base_campaign();
    p = (ttbi_passage){.size = sizeof p, .id = "p2", .temperature_C = 10.0, .record = &made.record};
    assert_ok(ttbi_campaign_add_passage(c, &p, &r, &err), &err);
    print_message("with the base case's train: %.6f\n", r.fitted[0].value);
    assert_true(fabs(r.fitted[0].value - TRUTH) > 1e-2);
    ttbi_campaign_free(c);
}

static void expect_refused(ttbi_campaign *c, const ttbi_passage *p, const char *message)
{
    ttbi_passage_result r = {.size = sizeof r};
    ttbi_error err;
    assert_int_equal(ttbi_campaign_add_passage(c, p, &r, &err), TTBI_ERR_INPUT);
    print_message("%s\n", err.message);
    if (strstr(err.message, message) == NULL)
        fail_msg("expected '%s' in '%s'", message, err.message);
}

static void bad_consists_are_refused(void **state)
{
    (void)state;
    ttbi_campaign *c = new_base_campaign();
    const double x_m[] = {0.0, 2.5}, load_N[] = {1.5e5, 1.5e5};
    ttbi_passage p = {.size = sizeof p, .id = "p3", .temperature_C = 10.0, .record = &made.record,
                      .n_axles = 2, .axle_x_m = x_m, .axle_load_N = load_N,
                      .consist = "loco*2+c80*3"};
    expect_refused(c, &p, "passage p3: both n_axles (2) and a consist are given");
    p.n_axles = 0;
    p.consist = "loco*2+c99*3";
    expect_refused(c, &p, "passage p3: consist 'loco*2+c99*3' at character 8: unknown vehicle "
                          "type 'c99'; expected one of the base case's train.vehicle_types: "
                          "loco, c80");
    p.consist = "loco*2+";
    expect_refused(c, &p, "passage p3: consist 'loco*2+' at character 8: expected TYPE*COUNT");
    p.consist = "loco*0";
    expect_refused(c, &p, "at character 6: expected a whole number of vehicles >= 1");
    p.consist = "loco 2";
    expect_refused(c, &p, "at character 5: expected '*' after the type");
    p.consist = "";
    expect_refused(c, &p, "at character 1: expected a vehicle type's name");
    p.id = NULL;
    p.time = 7.0;
    p.consist = "loco*2,c80*3";
    expect_refused(c, &p, "the passage at time 7: consist 'loco*2,c80*3' at character 7: "
                          "expected '+'");
    assert_int_equal(ttbi_campaign_passage_count(c), 0);
    ttbi_campaign_free(c);
    /* a base case whose train is axles has no vehicle types */
    c = new_campaign("cases/monitoring/beam.yaml");
    p = (ttbi_passage){.size = sizeof p, .id = "p4", .temperature_C = 10.0, .record = &made.record,
                       .consist = "loco*2"};
    expect_refused(c, &p, "passage p4: a consist needs the base case's train.vehicle_types");
    assert_int_equal(ttbi_campaign_passage_count(c), 0);
    ttbi_campaign_free(c);
}


static void write_campaign(void)
{
    char text[1024];
    snprintf(text, sizeof text, "case: base.yaml\nfit: [{key: bridge.stiffness_factor, lo: 0.5, "
             "hi: 2}]\nreference_passages: 10\npassages: index.csv\n");
    write_text_file_in(scratch_dir(), "campaign.yaml", text);
}

static void the_index_gives_a_consist(void **state)
{
    (void)state;
    char args[2048], err[8192];
    write_text_file_in(scratch_dir(), "index.csv", "id,time,temperature_C,axles_file,speed_km_h,record_file\n"
                            "a,0,10,loco*2+c80*3,,record.csv\n"
                            "b,1,10,loco*2+c99*3,,record.csv\n");
    write_campaign();
    snprintf(args, sizeof args, "passages %s/campaign.yaml -o %s/out", scratch_dir(),
             scratch_dir());
    assert_int_equal(cli_run(args, err, sizeof err), 1);
    print_message("%s", err);
    assert_non_null(strstr(err, "passage b failed"));
    assert_non_null(strstr(err, "unknown vehicle type 'c99'"));
    char path[600], csv[16384];
    scratch_path(path, sizeof path, "out/passages.csv");
    assert_int_equal(cli_read_file(path, csv, sizeof csv), 0);
    char *header = csv, *a = strchr(csv, '\n') + 1, *b = strchr(a, '\n') + 1;
    assert_int_equal(strncmp(a, "a,", 2), 0);
    assert_non_null(strstr(a, ",ok,"));
    double fitted = csv_column_value(header, a, "bridge.stiffness_factor");
    assert_close(fitted, calibrated_consist_case(), 1e-9, 0.0); /* %.10g */
    assert_close(fitted, TRUTH, 1e-4, 0.0);
    assert_int_equal(strncmp(b, "b,", 2), 0);
    assert_non_null(strstr(b, ",failed,"));
}

static void a_malformed_consist_in_the_index_is_located(void **state)
{
    (void)state;
    char args[2048], err[8192], where[700];
    /* the field begins at column 8; its 12th character is wrong */
    write_text_file_in(scratch_dir(), "index.csv", "id,time,temperature_C,axles_file,speed_km_h,record_file\n"
                            "a,0,10,loco*2+c80*x,,record.csv\n");
    write_campaign();
    snprintf(args, sizeof args, "passages %s/campaign.yaml -o %s/out_bad", scratch_dir(),
             scratch_dir());
    assert_int_equal(cli_run(args, err, sizeof err), 2);
    print_message("%s", err);
    snprintf(where, sizeof where, "%s/index.csv:2:19: axles_file 'loco*2+c80*x' is taken as a "
             "consist", scratch_dir());
    assert_non_null(strstr(err, where));
    assert_non_null(strstr(err, "expected a whole number of vehicles >= 1"));
    char dir[600];
    scratch_path(dir, sizeof dir, "out_bad");
    assert_int_equal(access(dir, F_OK), -1); /* nothing ran */
    /* a type of other characters */
    write_text_file_in(scratch_dir(), "index.csv", "id,time,temperature_C,axles_file,speed_km_h,record_file\n"
                            "a,0,10,lo.co*2,,record.csv\n");
    assert_int_equal(cli_run(args, err, sizeof err), 2);
    snprintf(where, sizeof where, "%s/index.csv:2:10: ", scratch_dir());
    assert_non_null(strstr(err, where));
    assert_non_null(strstr(err, "expected '*' after the type"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(consist_as_text_fits_as_the_case_with_it),
        cmocka_unit_test(bad_consists_are_refused),
        cmocka_unit_test(the_index_gives_a_consist),
        cmocka_unit_test(a_malformed_consist_in_the_index_is_located),
    };
    return cmocka_run_group_tests_name("passage_consist", tests, setup, teardown);
}
