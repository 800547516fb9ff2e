/*
 * test_passage_speed.c — a monitoring passage whose speed changes (README "Monitoring: the
 * passage runner"; ttbi_passage's speed profile, the index's speed-profile file): the
 * monitoring beam (cases/monitoring/beam.yaml, constant 75 km/h) crossed by its train braking
 * from 83 to 61 km/h, a noiseless record made at stiffness 0.9 with the profile in t as a
 * case's speed_profile_file; the campaign given the profile as arrays (in t, then the same
 * knots in x) fits what ttbi_calibrate fits on the case with the file, and the truth; the same
 * passage at its mean speed does not; a profile beside a constant speed, with both coordinates,
 * without speeds or not increasing is refused; and `ttbi passages` with one passage's profile
 * as a file of the index (fitted as the library does), one whose file is missing and one whose
 * file is malformed (those two fail, exit 1).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "assert_close.h"
#include "assert_ok.h"
#include "cli_run.h"
#include "model_record.h"
#include "scratch_dir.h"
#include "text_file.h"
#include "ttbi.h"

enum { N_KNOTS = 3 };
static const double TRUTH = 0.9;
/* braking from 23 to 17 m/s: in t, and the same knots in x (s = ∫ v dt, exact for v linear) */
static const double knot_t_s[N_KNOTS] = {0.0, 1.0, 2.5};
static const double knot_v_m_s[N_KNOTS] = {23.0, 21.0, 17.0};
static double knot_x_m[N_KNOTS];
static const ttbi_fit_key stiffness_key = {.key = "bridge.stiffness_factor", .lo = 0.5,
                                           .hi = 2.0};

static model_record made; /* the record */


/* The profile as a table, in t or in x. */
static void write_profile(const char *name, int by_position)
{
    char text[512];
    size_t n = (size_t)snprintf(text, sizeof text, "%s,v_m_s\n", by_position ? "x_m" : "t_s");
    for (int k = 0; k < N_KNOTS; k++)
        n += (size_t)snprintf(text + n, sizeof text - n, "%.17g,%.17g\n",
                              by_position ? knot_x_m[k] : knot_t_s[k], knot_v_m_s[k]);
    write_text_file_in(scratch_dir(), name, text);
}

/* The monitoring beam with its speed given by the table `file` (in the scratch directory). */
static void write_profile_case(const char *name, const char *file)
{
    char *base = read_text_file("cases/monitoring/beam.yaml");
    assert_non_null(base);
    char *speed = strstr(base, "  speed_km_h: 75\n");
    assert_non_null(speed);
    char text[8192];
    snprintf(text, sizeof text, "%.*s  speed_profile_file: %s\n%s", (int)(speed - base), base,
             file, speed + strlen("  speed_km_h: 75\n"));
    write_text_file_in(scratch_dir(), name, text);
    free(base);
}

/* The record: a run of the case with the profile file at the true stiffness, also as a CSV. */
static int setup(void **state)
{
    if (scratch_dir_create(state) != 0) return -1;
    for (int k = 1; k < N_KNOTS; k++)
        knot_x_m[k] = knot_x_m[k - 1] + 0.5 * (knot_v_m_s[k - 1] + knot_v_m_s[k]) *
                                            (knot_t_s[k] - knot_t_s[k - 1]);
    write_profile("profile_t.csv", 0);
    write_profile("profile_x.csv", 1);
    write_profile_case("profile_t.yaml", "profile_t.csv");
    write_profile_case("profile_x.yaml", "profile_x.csv");
    char path[512], csv[512];
    scratch_path(path, sizeof path, "profile_t.yaml");
    scratch_path(csv, sizeof csv, "record.csv");
    return model_record_make(path, TRUTH, "braking", "mid_disp_m", csv, &made);
}

static int teardown(void **state)
{
    model_record_free(&made);
    return scratch_dir_remove(state);
}

static ttbi_campaign *new_campaign(void)
{
    ttbi_campaign_spec spec = {.size = sizeof spec, .case_path = "cases/monitoring/beam.yaml",
                               .keys = &stiffness_key, .n_keys = 1, .n_reference = 10,
                               .jobs = 1};
    ttbi_campaign *c = NULL;
    ttbi_error err;
    assert_ok(ttbi_campaign_create(&spec, &c, &err), &err);
    return c;
}

/* ttbi_calibrate on the case whose train.speed_profile_file is `name`. */
static double calibrated_with_file(const char *name)
{
    char path[512];
    scratch_path(path, sizeof path, name);
    return model_record_calibrated(&made, path, &stiffness_key);
}

static void profile_as_arrays_fits_as_the_case_with_the_file(void **state)
{
    (void)state;
    ttbi_error err;
    for (int by_position = 0; by_position < 2; by_position++) {
        ttbi_campaign *c = new_campaign();
        ttbi_passage p = {.size = sizeof p, .id = "p1", .temperature_C = 10.0,
                          .record = &made.record, .n_speed_points = N_KNOTS,
                          .speed_t_s = by_position ? NULL : knot_t_s,
                          .speed_x_m = by_position ? knot_x_m : NULL,
                          .speed_v_m_s = knot_v_m_s};
        ttbi_passage_result r = {.size = sizeof r};
        assert_ok(ttbi_campaign_add_passage(c, &p, &r, &err), &err);
        double file = calibrated_with_file(by_position ? "profile_x.yaml" : "profile_t.yaml");
        print_message("profile in %s: the campaign's arrays fit %.17g, the case's file %.17g, "
                      "truth %g\n", by_position ? "x" : "t", r.fitted[0].value, file, TRUTH);
        assert_close(r.fitted[0].value, file, 0.0, 0.0); /* bit for bit */
        /* a noiseless record made in t; in x, v is linear in x between the same knots, another
         * law, so only near the truth */
        assert_close(r.fitted[0].value, TRUTH, by_position ? 1e-2 : 1e-4, 0.0);
        ttbi_campaign_free(c);
    }
    /* the same passage at its mean speed (20 m/s) is not that train */
    ttbi_campaign *c = new_campaign();
    ttbi_passage p = {.size = sizeof p, .id = "p2", .temperature_C = 10.0, .record = &made.record,
                      .speed_m_s = 20.0};
    ttbi_passage_result r = {.size = sizeof r};
    assert_ok(ttbi_campaign_add_passage(c, &p, &r, &err), &err);
    print_message("at the constant mean speed: %.6f\n", r.fitted[0].value);
    assert_true(fabs(r.fitted[0].value - TRUTH) > 1e-2); /* measured: 3.8 % off */
    /* refused, the campaign unchanged: a profile beside a constant speed, both coordinates, no
     * speeds */
    p = (ttbi_passage){.size = sizeof p, .id = "p3", .temperature_C = 10.0, .record = &made.record,
                       .speed_m_s = 20.0, .n_speed_points = N_KNOTS, .speed_t_s = knot_t_s,
                       .speed_v_m_s = knot_v_m_s};
    assert_int_equal(ttbi_campaign_add_passage(c, &p, &r, &err), TTBI_ERR_INPUT);
    assert_non_null(strstr(err.message, "passage p3: speed_m_s is not 0 beside a speed profile"));
    p.speed_m_s = 0.0;
    p.speed_x_m = knot_x_m;
    assert_int_equal(ttbi_campaign_add_passage(c, &p, &r, &err), TTBI_ERR_INPUT);
    assert_non_null(strstr(err.message, "speed_t_s and speed_x_m are both given"));
    p.speed_x_m = NULL;
    p.speed_v_m_s = NULL;
    assert_int_equal(ttbi_campaign_add_passage(c, &p, &r, &err), TTBI_ERR_INPUT);
    assert_non_null(strstr(err.message, "speed_v_m_s is NULL"));
    /* a profile the case loader refuses (not increasing) */
    const double unsorted[N_KNOTS] = {0.0, 2.5, 1.0};
    p.speed_v_m_s = knot_v_m_s;
    p.speed_t_s = unsorted;
    assert_int_equal(ttbi_campaign_add_passage(c, &p, &r, &err), TTBI_ERR_INPUT);
    assert_non_null(strstr(err.message, "not greater than the previous item's"));
    assert_int_equal(ttbi_campaign_passage_count(c), 1);
    ttbi_campaign_free(c);
}


static void the_index_gives_a_profile_file(void **state)
{
    (void)state;
    char cwd[512], text[2048], args[2048], err[8192];
    assert_non_null(getcwd(cwd, sizeof cwd));
    write_text_file_in(scratch_dir(), "bad_profile.csv", "time,speed\n0,20\n1,20\n");
    write_text_file_in(scratch_dir(), "index.csv", "id,time,temperature_C,axles_file,speed_km_h,record_file\n"
                            "a,0,10,,profile_t.csv,record.csv\n"
                            "b,1,10,,missing_profile.csv,record.csv\n"
                            "c,2,10,,bad_profile.csv,record.csv\n");
    snprintf(text, sizeof text, "case: %s/cases/monitoring/beam.yaml\nfit: [{key: "
             "bridge.stiffness_factor, lo: 0.5, hi: 2}]\nreference_passages: 10\npassages: "
             "index.csv\n", cwd);
    write_text_file_in(scratch_dir(), "campaign.yaml", text);
    snprintf(args, sizeof args, "passages %s/campaign.yaml -o %s/out", scratch_dir(),
             scratch_dir());
    assert_int_equal(cli_run(args, err, sizeof err), 1);
    print_message("%s", err);
    assert_non_null(strstr(err, "passage b failed"));
    assert_non_null(strstr(err, "missing_profile.csv: cannot open the speed-profile file"));
    assert_non_null(strstr(err, "passage c failed"));
    assert_non_null(strstr(err, "expected the header t_s,v_m_s or x_m,v_m_s"));
    char path[600], csv[16384];
    scratch_path(path, sizeof path, "out/passages.csv");
    assert_int_equal(cli_read_file(path, csv, sizeof csv), 0);
    char *header = csv, *a = strchr(csv, '\n') + 1, *b = strchr(a, '\n') + 1;
    char *c = strchr(b, '\n') + 1;
    assert_int_equal(strncmp(a, "a,", 2), 0);
    assert_non_null(strstr(a, ",ok,"));
    assert_close(csv_column_value(header, a, "speed_km_h"), 3.6 * knot_v_m_s[0], 1e-12, 0.0);
    double fitted = csv_column_value(header, a, "bridge.stiffness_factor");
    assert_close(fitted, calibrated_with_file("profile_t.yaml"), 1e-9, 0.0); /* %.10g */
    assert_close(fitted, TRUTH, 1e-4, 0.0);
    assert_int_equal(strncmp(b, "b,", 2), 0);
    assert_non_null(strstr(b, ",failed,"));
    assert_int_equal(strncmp(c, "c,", 2), 0);
    assert_non_null(strstr(c, ",failed,"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(profile_as_arrays_fits_as_the_case_with_the_file),
        cmocka_unit_test(the_index_gives_a_profile_file),
    };
    return cmocka_run_group_tests_name("passage_speed", tests, setup, teardown);
}
