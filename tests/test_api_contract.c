/*
 * test_api_contract.c — the contract at the top of ttbi.h, function by function: every public
 * function with a NULL handle and NULL required pointers (a status with "FUNCTION: NAME is NULL",
 * or 0, NULL, NAN, -1 as its comment says), an index beyond the count, growable structs with a
 * wrong size, and the versioning policy's layouts (README "Embedding"): a host's 0.3.0 struct is
 * filled exactly, a later library fills only the prefix an older host knows and reads an older
 * host's input with the new members 0, and a struct larger than the library's is refused.  The
 * list of functions is checked against the TTBI_API declarations of include/ttbi.h, so that a
 * function added to the header without a test here fails.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "assert_close.h"
#include "assert_ok.h"
#include "base/api_struct.h"
#include "scratch_dir.h"
#include "ttbi.h"

/* ---- fixtures: a case, a simulation after a complete run, a study (loaded once) ------------- */

static ttbi_case *the_case;
static ttbi_sim *the_sim;
static ttbi_study *the_study;
static double probe0_max = -INFINITY, probe0_min = INFINITY; /* probe 0 seen by the observer */

static int observe(void *user, double t_s, const double *values, size_t n_values)
{
    (void)user;
    (void)t_s;
    if (n_values > 0) {
        probe0_max = fmax(probe0_max, values[0]);
        probe0_min = fmin(probe0_min, values[0]);
    }
    return 0;
}

static int setup(void **state)
{
    if (scratch_dir_create(state) != 0) return -1;
    ttbi_error err;
    const char *sets[] = {"solver.t_end_s=0.3"};
    if (ttbi_case_load("cases/small-system.yaml", sets, 1, &the_case, &err) != TTBI_OK ||
        ttbi_sim_create(the_case, &the_sim, &err) != TTBI_OK ||
        ttbi_sim_set_observer(the_sim, observe, NULL, &err) != TTBI_OK ||
        ttbi_sim_run(the_sim, NULL, NULL, 0, NULL, NULL, &err) != TTBI_OK) {
        fprintf(stderr, "test_api_contract: %s\n", err.message);
        return -1;
    }
    char top[512], path[700];
    if (getcwd(top, sizeof top) == NULL) return -1;
    snprintf(path, sizeof path, "%s/study.yaml", scratch_dir());
    FILE *f = fopen(path, "w");
    if (f == NULL) return -1;
    fprintf(f, "base: %s/cases/small-system.yaml\n"
               "axes:\n"
               "  - key: bridge.stiffness_factor\n"
               "    values: [1.0, 0.9]\n", top);
    fclose(f);
    if (ttbi_study_load(path, &the_study, &err) != TTBI_OK) {
        fprintf(stderr, "test_api_contract: %s\n", err.message);
        return -1;
    }
    return 0;
}

static int teardown(void **state)
{
    ttbi_study_free(the_study);
    ttbi_sim_free(the_sim);
    ttbi_case_free(the_case);
    return scratch_dir_remove(state);
}

/* ---- NULL, function by function ------------------------------------------------------------ */

/* A status call with err in it must give TTBI_ERR_INPUT and exactly this message. */
#define EXPECT_INPUT_ERROR(call, expected_message)                                          \
    do {                                                                                    \
        ttbi_error err;                                                                     \
        memset(&err, 0, sizeof err);                                                        \
        snprintf(err.message, sizeof err.message, "stale");                                 \
        ttbi_status st_ = (call);                                                           \
        if (st_ != TTBI_ERR_INPUT || strcmp(err.message, (expected_message)) != 0)          \
            fail_msg("%s: status %d, message '%s'; expected TTBI_ERR_INPUT, '%s'", #call,   \
                     st_, err.message, (expected_message));                                 \
    } while (0)

static void null_version(void)
{
    assert_string_equal(ttbi_version(), TTBI_VERSION);
}

static void null_status_name(void)
{
    assert_string_equal(ttbi_status_name(TTBI_OK), "ok");
    assert_string_equal(ttbi_status_name((ttbi_status)-1000), "unknown status");
}

static void null_error_format(void)
{
    char buf[16] = "unchanged";
    ttbi_error_format(NULL, buf, sizeof buf);
    assert_string_equal(buf, "");
    ttbi_error err = {.message = "m"};
    ttbi_error_format(&err, NULL, 16);
    snprintf(buf, sizeof buf, "unchanged");
    ttbi_error_format(&err, buf, 0);
    assert_string_equal(buf, "unchanged");
}

static void null_case_load(void)
{
    ttbi_case *c = (ttbi_case *)1;
    EXPECT_INPUT_ERROR(ttbi_case_load(NULL, NULL, 0, &c, &err), "ttbi_case_load: path is NULL");
    assert_null(c);
    EXPECT_INPUT_ERROR(ttbi_case_load("x.yaml", NULL, 0, NULL, &err),
                       "ttbi_case_load: out is NULL");
    EXPECT_INPUT_ERROR(ttbi_case_load("x.yaml", NULL, 1, &c, &err),
                       "ttbi_case_load: overrides is NULL");
    assert_int_equal(ttbi_case_load(NULL, NULL, 0, &c, NULL), TTBI_ERR_INPUT); /* err NULL */
}

static void null_case_load_buffer(void)
{
    ttbi_case *c = (ttbi_case *)1;
    EXPECT_INPUT_ERROR(ttbi_case_load_buffer(NULL, 0, NULL, NULL, 0, &c, &err),
                       "ttbi_case_load_buffer: yaml is NULL");
    assert_null(c);
    EXPECT_INPUT_ERROR(ttbi_case_load_buffer("a: 1\n", 5, NULL, NULL, 0, NULL, &err),
                       "ttbi_case_load_buffer: out is NULL");
    EXPECT_INPUT_ERROR(ttbi_case_load_buffer("a: 1\n", 5, NULL, NULL, 2, &c, &err),
                       "ttbi_case_load_buffer: overrides is NULL");
}

static void null_case_free(void)
{
    ttbi_case_free(NULL);
}

static void null_case_name(void)
{
    assert_null(ttbi_case_name(NULL));
    assert_string_equal(ttbi_case_name(the_case), "small-system");
}

static void null_case_dominant_vehicle(void)
{
    double d_m = 0.0;
    const char *type = NULL;
    size_t n = 0;
    EXPECT_INPUT_ERROR(ttbi_case_dominant_vehicle(NULL, NULL, NULL, &d_m, &err),
                       "ttbi_case_dominant_vehicle: c is NULL");
    EXPECT_INPUT_ERROR(ttbi_case_dominant_vehicle(the_case, NULL, NULL, NULL, &err),
                       "ttbi_case_dominant_vehicle: length_m is NULL");
    assert_int_equal(ttbi_case_dominant_vehicle(the_case, &type, &n, &d_m, NULL), TTBI_OK);
    assert_string_equal(type, "c80"); /* cases/small-system.yaml: three 12 m wagons */
    assert_int_equal(n, 3);
    assert_close(d_m, 12.0, 0.0, 0.0);
}

static void null_case_axle_spacing(void)
{
    double d_m = 0.0;
    size_t n = 0;
    EXPECT_INPUT_ERROR(ttbi_case_axle_spacing(NULL, &d_m, NULL, &err),
                       "ttbi_case_axle_spacing: c is NULL");
    EXPECT_INPUT_ERROR(ttbi_case_axle_spacing(the_case, NULL, NULL, &err),
                       "ttbi_case_axle_spacing: spacing_m is NULL");
    assert_int_equal(ttbi_case_axle_spacing(the_case, &d_m, NULL, NULL), TTBI_OK);
    assert_int_equal(ttbi_case_axle_spacing(the_case, &d_m, &n, NULL), TTBI_OK);
    assert_int_equal(n, 12);            /* cases/small-system.yaml: three wagons of 4 wheels */
    assert_close(d_m, 12.0, 0.0, 5e-4); /* their length, to the signature's grid step */
}

static void null_limits_default(void)
{
    EXPECT_INPUT_ERROR(ttbi_limits_default(NULL, &err), "ttbi_limits_default: out is NULL");
}

static void null_case_estimate(void)
{
    ttbi_estimate e = {.size = sizeof e};
    EXPECT_INPUT_ERROR(ttbi_case_estimate(NULL, &e, &err), "ttbi_case_estimate: c is NULL");
    EXPECT_INPUT_ERROR(ttbi_case_estimate(the_case, NULL, &err), "ttbi_case_estimate: out is NULL");
}

static void null_case_check_limits(void)
{
    ttbi_limits lim = {.size = sizeof lim};
    ttbi_error e0;
    assert_ok(ttbi_limits_default(&lim, &e0), &e0);
    EXPECT_INPUT_ERROR(ttbi_case_check_limits(NULL, &lim, NULL, &err),
                       "ttbi_case_check_limits: c is NULL");
    EXPECT_INPUT_ERROR(ttbi_case_check_limits(the_case, NULL, NULL, &err),
                       "ttbi_case_check_limits: limits is NULL");
    assert_int_equal(ttbi_case_check_limits(the_case, &lim, NULL, NULL), TTBI_OK); /* out NULL */
}

static void null_sim_create(void)
{
    ttbi_sim *sim = (ttbi_sim *)1;
    EXPECT_INPUT_ERROR(ttbi_sim_create(NULL, &sim, &err), "ttbi_sim_create: c is NULL");
    assert_null(sim);
    EXPECT_INPUT_ERROR(ttbi_sim_create(the_case, NULL, &err), "ttbi_sim_create: out is NULL");
}

static void null_sim_free(void)
{
    ttbi_sim_free(NULL);
}

static void null_sim_set_observer(void)
{
    EXPECT_INPUT_ERROR(ttbi_sim_set_observer(NULL, observe, NULL, &err),
                       "ttbi_sim_set_observer: sim is NULL");
}

static void null_sim_run(void)
{
    EXPECT_INPUT_ERROR(ttbi_sim_run(NULL, NULL, NULL, 0, NULL, NULL, &err),
                       "ttbi_sim_run: sim is NULL");
}

static void null_sim_advance(void)
{
    EXPECT_INPUT_ERROR(ttbi_sim_advance(NULL, 1.0, &err), "ttbi_sim_advance: sim is NULL");
}

static void null_sim_time_s(void)
{
    assert_true(isnan(ttbi_sim_time_s(NULL)));
    assert_close(ttbi_sim_time_s(the_sim), 0.3, 0, 1e-9);
}

static void null_sim_end_time_s(void)
{
    assert_true(isnan(ttbi_sim_end_time_s(NULL)));
    assert_close(ttbi_sim_end_time_s(the_sim), 0.3, 0, 1e-12);
}

static void null_sim_last_error(void)
{
    assert_null(ttbi_sim_last_error(NULL));
    assert_string_equal(ttbi_sim_last_error(the_sim)->message, "");
}

static void null_sim_stats(void)
{
    ttbi_stats st = {.size = sizeof st};
    EXPECT_INPUT_ERROR(ttbi_sim_stats(NULL, &st, &err), "ttbi_sim_stats: sim is NULL");
    EXPECT_INPUT_ERROR(ttbi_sim_stats(the_sim, NULL, &err), "ttbi_sim_stats: out is NULL");
}

static void null_sim_warning_count(void)
{
    assert_int_equal(ttbi_sim_warning_count(NULL), 0);
}

static void null_sim_warning(void)
{
    assert_null(ttbi_sim_warning(NULL, 0));
}

static void null_sim_probe_count(void)
{
    assert_int_equal(ttbi_sim_probe_count(NULL), 0);
}

static void null_sim_probe_name(void)
{
    assert_null(ttbi_sim_probe_name(NULL, 0));
}

static void null_sim_probe_unit(void)
{
    assert_null(ttbi_sim_probe_unit(NULL, 0));
}

static void null_sim_probe_values(void)
{
    double v[1];
    EXPECT_INPUT_ERROR(ttbi_sim_probe_values(NULL, v, 1, &err),
                       "ttbi_sim_probe_values: sim is NULL");
    EXPECT_INPUT_ERROR(ttbi_sim_probe_values(the_sim, NULL, 1, &err),
                       "ttbi_sim_probe_values: values is NULL");
    assert_int_equal(ttbi_sim_probe_values(the_sim, NULL, 0, NULL), TTBI_OK);
}

static void null_sim_probe_result(void)
{
    ttbi_probe_result r = {.size = sizeof r};
    EXPECT_INPUT_ERROR(ttbi_sim_probe_result(NULL, 0, &r, &err),
                       "ttbi_sim_probe_result: sim is NULL");
    EXPECT_INPUT_ERROR(ttbi_sim_probe_result(the_sim, 0, NULL, &err),
                       "ttbi_sim_probe_result: out is NULL");
}

static void null_sim_reference_count(void)
{
    assert_int_equal(ttbi_sim_reference_count(NULL), 0);
}

static void null_sim_reference_result(void)
{
    ttbi_reference_result r = {.size = sizeof r};
    EXPECT_INPUT_ERROR(ttbi_sim_reference_result(NULL, 0, &r, &err),
                       "ttbi_sim_reference_result: sim is NULL");
    EXPECT_INPUT_ERROR(ttbi_sim_reference_result(the_sim, 0, NULL, &err),
                       "ttbi_sim_reference_result: out is NULL");
}

static void null_sim_check_count(void)
{
    assert_int_equal(ttbi_sim_check_count(NULL), 0);
}

static void null_sim_check_result(void)
{
    ttbi_check_result r = {.size = sizeof r};
    EXPECT_INPUT_ERROR(ttbi_sim_check_result(NULL, 0, &r, &err),
                       "ttbi_sim_check_result: sim is NULL");
    EXPECT_INPUT_ERROR(ttbi_sim_check_result(the_sim, 0, NULL, &err),
                       "ttbi_sim_check_result: out is NULL");
}

static void null_sim_fatigue_count(void)
{
    assert_int_equal(ttbi_sim_fatigue_count(NULL), 0);
}

static void null_sim_fatigue_result(void)
{
    ttbi_fatigue_result r = {.size = sizeof r};
    EXPECT_INPUT_ERROR(ttbi_sim_fatigue_result(NULL, 0, &r, &err),
                       "ttbi_sim_fatigue_result: sim is NULL");
    EXPECT_INPUT_ERROR(ttbi_sim_fatigue_result(the_sim, 0, NULL, &err),
                       "ttbi_sim_fatigue_result: out is NULL");
}

static void null_sim_span_count(void)
{
    assert_int_equal(ttbi_sim_span_count(NULL), 0);
}

static void null_sim_span_result(void)
{
    ttbi_span_result r = {.size = sizeof r};
    EXPECT_INPUT_ERROR(ttbi_sim_span_result(NULL, 0, &r, &err),
                       "ttbi_sim_span_result: sim is NULL");
    EXPECT_INPUT_ERROR(ttbi_sim_span_result(the_sim, 0, NULL, &err),
                       "ttbi_sim_span_result: out is NULL");
}

static void null_sim_deck_filter(void)
{
    ttbi_deck_filter f = {.size = sizeof f};
    EXPECT_INPUT_ERROR(ttbi_sim_deck_filter(NULL, &f, &err), "ttbi_sim_deck_filter: sim is NULL");
    EXPECT_INPUT_ERROR(ttbi_sim_deck_filter(the_sim, NULL, &err),
                       "ttbi_sim_deck_filter: out is NULL");
}

static void null_study_load(void)
{
    ttbi_study *s = (ttbi_study *)1;
    EXPECT_INPUT_ERROR(ttbi_study_load(NULL, &s, &err), "ttbi_study_load: path is NULL");
    assert_null(s);
    EXPECT_INPUT_ERROR(ttbi_study_load("x.yaml", NULL, &err), "ttbi_study_load: out is NULL");
}

static void null_study_free(void)
{
    ttbi_study_free(NULL);
}

static void null_study_name(void)
{
    assert_null(ttbi_study_name(NULL));
}

static void null_study_base(void)
{
    assert_null(ttbi_study_base(NULL));
}

static void null_study_point_count(void)
{
    assert_int_equal(ttbi_study_point_count(NULL), 0);
    assert_int_equal(ttbi_study_point_count(the_study), 2);
}

static void null_study_group_count(void)
{
    assert_int_equal(ttbi_study_group_count(NULL), 0);
}

static void null_study_seed_count(void)
{
    assert_int_equal(ttbi_study_seed_count(NULL), 0);
}

static void null_study_axis_count(void)
{
    assert_int_equal(ttbi_study_axis_count(NULL), 0);
}

static void null_study_axis_name(void)
{
    assert_null(ttbi_study_axis_name(NULL, 0));
}

static void null_study_point_label(void)
{
    assert_null(ttbi_study_point_label(NULL, 0, 0));
}

static void null_study_point_seed(void)
{
    assert_int_equal(ttbi_study_point_seed(NULL, 0), -1);
}

static void null_study_point_per_day(void)
{
    assert_true(isnan(ttbi_study_point_per_day(NULL, 0)));
    assert_true(isnan(ttbi_study_point_per_day(the_study, 0))); /* no traffic block */
}

static void null_study_damage_used(void)
{
    assert_true(isnan(ttbi_study_damage_used(NULL)));
    assert_true(isnan(ttbi_study_damage_used(the_study)));
}

static void null_study_point_overrides(void)
{
    const char *texts[4];
    size_t n = 99;
    EXPECT_INPUT_ERROR(ttbi_study_point_overrides(NULL, 0, texts, 4, &n, &err),
                       "ttbi_study_point_overrides: s is NULL");
    assert_int_equal(n, 0);
    EXPECT_INPUT_ERROR(ttbi_study_point_overrides(the_study, 0, texts, 4, NULL, &err),
                       "ttbi_study_point_overrides: n_out is NULL");
    EXPECT_INPUT_ERROR(ttbi_study_point_overrides(the_study, 0, NULL, 4, &n, &err),
                       "ttbi_study_point_overrides: texts is NULL");
    /* max 0 with texts NULL: only the number */
    assert_int_equal(ttbi_study_point_overrides(the_study, 1, NULL, 0, &n, NULL), TTBI_OK);
    assert_int_equal(n, 1);
}

static void null_study_point_case(void)
{
    ttbi_case *c = (ttbi_case *)1;
    EXPECT_INPUT_ERROR(ttbi_study_point_case(NULL, 0, &c, &err),
                       "ttbi_study_point_case: s is NULL");
    assert_null(c);
    EXPECT_INPUT_ERROR(ttbi_study_point_case(the_study, 0, NULL, &err),
                       "ttbi_study_point_case: out is NULL");
}

static void null_irregularity_write(void)
{
    EXPECT_INPUT_ERROR(ttbi_irregularity_write(NULL, "/tmp", &err),
                       "ttbi_irregularity_write: c is NULL");
    EXPECT_INPUT_ERROR(ttbi_irregularity_write(the_case, NULL, &err),
                       "ttbi_irregularity_write: dir is NULL");
}

static void null_bridge_modes(void)
{
    double f[3];
    size_t n = 99;
    EXPECT_INPUT_ERROR(ttbi_bridge_modes(NULL, 3, f, NULL, &n, NULL, &err),
                       "ttbi_bridge_modes: c is NULL");
    assert_int_equal(n, 0);
    EXPECT_INPUT_ERROR(ttbi_bridge_modes(the_case, 3, NULL, NULL, &n, NULL, &err),
                       "ttbi_bridge_modes: freq_Hz is NULL");
    EXPECT_INPUT_ERROR(ttbi_bridge_modes(the_case, 3, f, NULL, NULL, NULL, &err),
                       "ttbi_bridge_modes: n_out is NULL");
}

static void null_record_load(void)
{
    ttbi_record *r = (ttbi_record *)1;
    EXPECT_INPUT_ERROR(ttbi_record_load(NULL, &r, &err), "ttbi_record_load: path is NULL");
    assert_null(r);
    EXPECT_INPUT_ERROR(ttbi_record_load("x.csv", NULL, &err), "ttbi_record_load: out is NULL");
}

static void null_record_free(void)
{
    ttbi_record_free(NULL);
}

static void null_calibrate(void)
{
    ttbi_calibration_spec spec = {.size = sizeof spec};
    ttbi_calibration_result r = {.size = sizeof r};
    EXPECT_INPUT_ERROR(ttbi_calibrate(NULL, &r, &err), "ttbi_calibrate: spec is NULL");
    EXPECT_INPUT_ERROR(ttbi_calibrate(&spec, NULL, &err), "ttbi_calibrate: out is NULL");
    ttbi_calibration_result_free(&r);
}

/* A campaign of the small system (no passage: creating it runs nothing). */
static const ttbi_fit_key campaign_key = {.key = "bridge.stiffness_factor", .lo = NAN,
                                          .hi = NAN};
static const ttbi_campaign_spec campaign_spec = {.size = sizeof campaign_spec,
                                                 .case_path = "cases/small-system.yaml",
                                                 .keys = &campaign_key, .n_keys = 1,
                                                 .n_reference = 10};

static ttbi_campaign *new_campaign(void)
{
    ttbi_campaign *c = NULL;
    ttbi_error err;
    assert_ok(ttbi_campaign_create(&campaign_spec, &c, &err), &err);
    return c;
}

static void null_campaign_create(void)
{
    ttbi_campaign *c = (ttbi_campaign *)1;
    EXPECT_INPUT_ERROR(ttbi_campaign_create(NULL, &c, &err), "ttbi_campaign_create: spec is NULL");
    EXPECT_INPUT_ERROR(ttbi_campaign_create(&campaign_spec, NULL, &err),
                       "ttbi_campaign_create: out is NULL");
}

static void null_campaign_add_passage(void)
{
    ttbi_passage p = {.size = sizeof p};
    ttbi_passage_result r = {.size = sizeof r};
    EXPECT_INPUT_ERROR(ttbi_campaign_add_passage(NULL, &p, &r, &err),
                       "ttbi_campaign_add_passage: c is NULL");
    ttbi_campaign *c = new_campaign();
    EXPECT_INPUT_ERROR(ttbi_campaign_add_passage(c, NULL, &r, &err),
                       "ttbi_campaign_add_passage: passage is NULL");
    EXPECT_INPUT_ERROR(ttbi_campaign_add_passage(c, &p, NULL, &err),
                       "ttbi_campaign_add_passage: out is NULL");
    EXPECT_INPUT_ERROR(ttbi_campaign_add_passage(c, &p, &r, &err),
                       "ttbi_campaign_add_passage: passage 1: record is NULL");
    assert_int_equal(ttbi_campaign_passage_count(c), 0);
    ttbi_campaign_free(c);
}

static void null_campaign_fit(void)
{
    ttbi_passage p = {.size = sizeof p, .id = "a"};
    ttbi_passage_result r = {.size = sizeof r};
    EXPECT_INPUT_ERROR(ttbi_campaign_fit(NULL, &p, 0, &r, &err), "ttbi_campaign_fit: c is NULL");
    ttbi_campaign *c = new_campaign();
    EXPECT_INPUT_ERROR(ttbi_campaign_fit(c, NULL, 0, &r, &err),
                       "ttbi_campaign_fit: passage is NULL");
    EXPECT_INPUT_ERROR(ttbi_campaign_fit(c, &p, 0, NULL, &err), "ttbi_campaign_fit: out is NULL");
    EXPECT_INPUT_ERROR(ttbi_campaign_fit(c, &p, -1, &r, &err),
                       "ttbi_campaign_fit: jobs is -1; expected 0 (the campaign's) or more");
    EXPECT_INPUT_ERROR(ttbi_campaign_fit(c, &p, 0, &r, &err),
                       "ttbi_campaign_fit: passage (a): record is NULL");
    ttbi_campaign_free(c);
}

static void null_campaign_record(void)
{
    ttbi_passage p = {.size = sizeof p};
    ttbi_passage_result r = {.size = sizeof r};
    EXPECT_INPUT_ERROR(ttbi_campaign_record(NULL, &p, &r, &err),
                       "ttbi_campaign_record: c is NULL");
    ttbi_campaign *c = new_campaign();
    EXPECT_INPUT_ERROR(ttbi_campaign_record(c, NULL, &r, &err),
                       "ttbi_campaign_record: passage is NULL");
    EXPECT_INPUT_ERROR(ttbi_campaign_record(c, &p, NULL, &err),
                       "ttbi_campaign_record: result is NULL");
    EXPECT_INPUT_ERROR(ttbi_campaign_record(c, &p, &r, &err),
                       "ttbi_campaign_record: passage 1: the result is not a fit of this "
                       "campaign's keys (from ttbi_campaign_fit)");
    assert_int_equal(ttbi_campaign_passage_count(c), 0);
    ttbi_campaign_free(c);
}

static void null_campaign_fits_independent(void)
{
    assert_int_equal(ttbi_campaign_fits_independent(NULL), 0);
}

static void null_campaign_passage_count(void)
{
    assert_int_equal(ttbi_campaign_passage_count(NULL), 0);
}

static void null_campaign_alarm(void)
{
    size_t first = 7;
    EXPECT_INPUT_ERROR(ttbi_campaign_alarm(NULL, &first, NULL, &err),
                       "ttbi_campaign_alarm: c is NULL");
    ttbi_campaign *c = new_campaign();
    EXPECT_INPUT_ERROR(ttbi_campaign_alarm(c, NULL, NULL, &err),
                       "ttbi_campaign_alarm: first_alarm is NULL");
    ttbi_error e;
    assert_ok(ttbi_campaign_alarm(c, &first, NULL, &e), &e);
    assert_int_equal(first, 0);
    ttbi_campaign_free(c);
}

static void null_campaign_save(void)
{
    EXPECT_INPUT_ERROR(ttbi_campaign_save(NULL, "x.state", &err), "ttbi_campaign_save: c is NULL");
    ttbi_campaign *c = new_campaign();
    EXPECT_INPUT_ERROR(ttbi_campaign_save(c, NULL, &err), "ttbi_campaign_save: path is NULL");
    ttbi_campaign_free(c);
}

static void null_campaign_restore(void)
{
    ttbi_campaign *c = (ttbi_campaign *)1;
    EXPECT_INPUT_ERROR(ttbi_campaign_restore(NULL, &campaign_spec, &c, &err),
                       "ttbi_campaign_restore: path is NULL");
    EXPECT_INPUT_ERROR(ttbi_campaign_restore("x.state", NULL, &c, &err),
                       "ttbi_campaign_restore: spec is NULL");
    EXPECT_INPUT_ERROR(ttbi_campaign_restore("x.state", &campaign_spec, NULL, &err),
                       "ttbi_campaign_restore: out is NULL");
}

static void null_campaign_trend_of(void)
{
    ttbi_campaign_trend t = {.size = sizeof t};
    EXPECT_INPUT_ERROR(ttbi_campaign_trend_of(NULL, 0, &t, &err),
                       "ttbi_campaign_trend_of: c is NULL");
    ttbi_campaign *c = new_campaign();
    EXPECT_INPUT_ERROR(ttbi_campaign_trend_of(c, 0, NULL, &err),
                       "ttbi_campaign_trend_of: out is NULL");
    EXPECT_INPUT_ERROR(ttbi_campaign_trend_of(c, 1, &t, &err),
                       "ttbi_campaign_trend_of: i is 1; c has 1 keys");
    ttbi_campaign_free(c);
}

static void null_campaign_free(void)
{
    ttbi_campaign_free(NULL);
}

static void null_calibration_result_free(void)
{
    ttbi_calibration_result_free(NULL);
    ttbi_calibration_result r = {0};
    ttbi_calibration_result_free(&r); /* a zeroed result */
    ttbi_calibration_result s = {.size = sizeof s};
    ttbi_calibration_result_free(&s);
    assert_int_equal(s.size, sizeof s); /* kept, for the next ttbi_calibrate */
}

static void null_lowpass_zero_phase(void)
{
    EXPECT_INPUT_ERROR(ttbi_lowpass_zero_phase(NULL, 4, 1, 10.0, 1e-3, &err),
                       "ttbi_lowpass_zero_phase: x is NULL");
    ttbi_error err;
    assert_int_equal(ttbi_lowpass_zero_phase(NULL, 0, 1, 10.0, 1e-3, &err), TTBI_OK);
}

static void null_rainflow(void)
{
    const double x[] = {0, 1, 0};
    ttbi_cycle c[2];
    size_t n = 99;
    EXPECT_INPUT_ERROR(ttbi_rainflow(NULL, 3, 0, c, 2, &n, &err), "ttbi_rainflow: x is NULL");
    EXPECT_INPUT_ERROR(ttbi_rainflow(x, 3, 0, NULL, 2, &n, &err),
                       "ttbi_rainflow: cycles is NULL");
    EXPECT_INPUT_ERROR(ttbi_rainflow(x, 3, 0, c, 2, NULL, &err),
                       "ttbi_rainflow: n_cycles is NULL");
    ttbi_error err;
    assert_int_equal(ttbi_rainflow(NULL, 0, 0, NULL, 0, &n, &err), TTBI_OK); /* no history */
    assert_int_equal(n, 0);
}

static void null_rainflow_histogram(void)
{
    const ttbi_cycle c = {1.0, 0.0, 1.0};
    double counts[2];
    EXPECT_INPUT_ERROR(ttbi_rainflow_histogram(NULL, 1, 1.0, 0.0, 0.0, 2, 1, counts, NULL, &err),
                       "ttbi_rainflow_histogram: cycles is NULL");
    EXPECT_INPUT_ERROR(ttbi_rainflow_histogram(&c, 1, 1.0, 0.0, 0.0, 2, 1, NULL, NULL, &err),
                       "ttbi_rainflow_histogram: counts is NULL");
}

static void null_sn_curve_en1993(void)
{
    EXPECT_INPUT_ERROR(ttbi_sn_curve_en1993(71.0, 1.0, 1.0, NULL, &err),
                       "ttbi_sn_curve_en1993: out is NULL");
}

static void null_sn_cycles_to_failure(void)
{
    ttbi_sn_curve c;
    double N;
    ttbi_error e;
    assert_ok(ttbi_sn_curve_en1993(71.0, 1.0, 1.0, &c, &e), &e);
    EXPECT_INPUT_ERROR(ttbi_sn_cycles_to_failure(NULL, 1e6, &N, &err),
                       "ttbi_sn_cycles_to_failure: c is NULL");
    EXPECT_INPUT_ERROR(ttbi_sn_cycles_to_failure(&c, 1e6, NULL, &err),
                       "ttbi_sn_cycles_to_failure: N_out is NULL");
}

static void null_miner_damage(void)
{
    ttbi_sn_curve c;
    double D;
    ttbi_error e;
    assert_ok(ttbi_sn_curve_en1993(71.0, 1.0, 1.0, &c, &e), &e);
    EXPECT_INPUT_ERROR(ttbi_miner_damage(NULL, NULL, 0, &D, &err),
                       "ttbi_miner_damage: c is NULL");
    EXPECT_INPUT_ERROR(ttbi_miner_damage(&c, NULL, 1, &D, &err),
                       "ttbi_miner_damage: cycles is NULL");
    EXPECT_INPUT_ERROR(ttbi_miner_damage(&c, NULL, 0, NULL, &err),
                       "ttbi_miner_damage: damage is NULL");
}

static void null_sim_speed_m_s(void)
{
    assert_true(isnan(ttbi_sim_speed_m_s(NULL, 0.1)));
    assert_true(isnan(ttbi_sim_speed_m_s(the_sim, -1.0)));
    assert_true(isnan(ttbi_sim_speed_m_s(the_sim, NAN)));
    assert_close(ttbi_sim_speed_m_s(the_sim, 0.1), 80.0 / 3.6, 1e-15, 0); /* small-system */
}

/* Every public function of ttbi.h and its NULL test. */
static const struct {
    const char *name;
    void (*test)(void);
} contract[] = {
    {"ttbi_version", null_version},
    {"ttbi_status_name", null_status_name},
    {"ttbi_error_format", null_error_format},
    {"ttbi_case_load", null_case_load},
    {"ttbi_case_load_buffer", null_case_load_buffer},
    {"ttbi_case_free", null_case_free},
    {"ttbi_case_name", null_case_name},
    {"ttbi_limits_default", null_limits_default},
    {"ttbi_case_estimate", null_case_estimate},
    {"ttbi_case_check_limits", null_case_check_limits},
    {"ttbi_sim_create", null_sim_create},
    {"ttbi_sim_free", null_sim_free},
    {"ttbi_sim_set_observer", null_sim_set_observer},
    {"ttbi_sim_run", null_sim_run},
    {"ttbi_sim_advance", null_sim_advance},
    {"ttbi_sim_time_s", null_sim_time_s},
    {"ttbi_sim_end_time_s", null_sim_end_time_s},
    {"ttbi_sim_last_error", null_sim_last_error},
    {"ttbi_sim_stats", null_sim_stats},
    {"ttbi_sim_warning_count", null_sim_warning_count},
    {"ttbi_sim_warning", null_sim_warning},
    {"ttbi_sim_probe_count", null_sim_probe_count},
    {"ttbi_sim_probe_name", null_sim_probe_name},
    {"ttbi_sim_probe_unit", null_sim_probe_unit},
    {"ttbi_sim_probe_values", null_sim_probe_values},
    {"ttbi_sim_probe_result", null_sim_probe_result},
    {"ttbi_sim_reference_count", null_sim_reference_count},
    {"ttbi_sim_reference_result", null_sim_reference_result},
    {"ttbi_sim_check_count", null_sim_check_count},
    {"ttbi_sim_check_result", null_sim_check_result},
    {"ttbi_sim_span_count", null_sim_span_count},
    {"ttbi_sim_span_result", null_sim_span_result},
    {"ttbi_sim_deck_filter", null_sim_deck_filter},
    {"ttbi_study_load", null_study_load},
    {"ttbi_study_free", null_study_free},
    {"ttbi_study_name", null_study_name},
    {"ttbi_study_base", null_study_base},
    {"ttbi_study_point_count", null_study_point_count},
    {"ttbi_study_group_count", null_study_group_count},
    {"ttbi_study_seed_count", null_study_seed_count},
    {"ttbi_study_axis_count", null_study_axis_count},
    {"ttbi_study_axis_name", null_study_axis_name},
    {"ttbi_study_point_label", null_study_point_label},
    {"ttbi_study_point_seed", null_study_point_seed},
    {"ttbi_study_point_overrides", null_study_point_overrides},
    {"ttbi_study_point_case", null_study_point_case},
    {"ttbi_irregularity_write", null_irregularity_write},
    {"ttbi_bridge_modes", null_bridge_modes},
    {"ttbi_lowpass_zero_phase", null_lowpass_zero_phase},
    {"ttbi_record_load", null_record_load},
    {"ttbi_record_free", null_record_free},
    {"ttbi_calibrate", null_calibrate},
    {"ttbi_calibration_result_free", null_calibration_result_free},
    {"ttbi_rainflow", null_rainflow},
    {"ttbi_rainflow_histogram", null_rainflow_histogram},
    {"ttbi_sn_curve_en1993", null_sn_curve_en1993},
    {"ttbi_sn_cycles_to_failure", null_sn_cycles_to_failure},
    {"ttbi_miner_damage", null_miner_damage},
    {"ttbi_sim_fatigue_count", null_sim_fatigue_count},
    {"ttbi_sim_fatigue_result", null_sim_fatigue_result},
    {"ttbi_study_point_per_day", null_study_point_per_day},
    {"ttbi_study_damage_used", null_study_damage_used},
    {"ttbi_sim_speed_m_s", null_sim_speed_m_s},
    {"ttbi_case_dominant_vehicle", null_case_dominant_vehicle},
    {"ttbi_campaign_create", null_campaign_create},
    {"ttbi_campaign_add_passage", null_campaign_add_passage},
    {"ttbi_campaign_passage_count", null_campaign_passage_count},
    {"ttbi_campaign_fit", null_campaign_fit},
    {"ttbi_campaign_record", null_campaign_record},
    {"ttbi_campaign_fits_independent", null_campaign_fits_independent},
    {"ttbi_campaign_alarm", null_campaign_alarm},
    {"ttbi_campaign_save", null_campaign_save},
    {"ttbi_campaign_restore", null_campaign_restore},
    {"ttbi_campaign_trend_of", null_campaign_trend_of},
    {"ttbi_campaign_free", null_campaign_free},
    {"ttbi_case_axle_spacing", null_case_axle_spacing},
};
enum { N_CONTRACT = sizeof contract / sizeof *contract };

static int in_contract(const char *name)
{
    for (size_t i = 0; i < N_CONTRACT; i++)
        if (strcmp(contract[i].name, name) == 0) return 1;
    return 0;
}

/* Every function declared TTBI_API in include/ttbi.h has its entry above, and every entry is a
 * function of the header. */
static void test_every_public_function_is_listed(void **state)
{
    (void)state;
    FILE *f = fopen("include/ttbi.h", "r");
    assert_non_null(f);
    char line[512], missing[2048] = "";
    size_t n_declared = 0, n_missing = 0;
    while (fgets(line, sizeof line, f) != NULL) {
        if (strncmp(line, "TTBI_API ", 9) != 0) continue;
        const char *p = line + 9;
        char name[128] = "";
        /* the name is the identifier right before the first '(' */
        const char *paren = strchr(p, '(');
        if (paren == NULL) fail_msg("a TTBI_API line without '(': %s", line);
        const char *b = paren;
        while (b > p && (b[-1] == '_' || (b[-1] >= 'a' && b[-1] <= 'z') ||
                         (b[-1] >= '0' && b[-1] <= '9')))
            b--;
        snprintf(name, sizeof name, "%.*s", (int)(paren - b), b);
        assert_true(strncmp(name, "ttbi_", 5) == 0);
        n_declared++;
        if (!in_contract(name)) {
            n_missing++;
            strncat(missing, " ", sizeof missing - strlen(missing) - 1);
            strncat(missing, name, sizeof missing - strlen(missing) - 1);
        }
    }
    fclose(f);
    if (n_missing > 0) fail_msg("no contract test for:%s", missing);
    assert_int_equal(n_declared, N_CONTRACT); /* no entry for a function the header lost */
}

static void test_null_handles_and_pointers(void **state)
{
    (void)state;
    for (size_t i = 0; i < N_CONTRACT; i++) contract[i].test();
}

/* ---- an index beyond the count ------------------------------------------------------------- */

static void expect_index_error(ttbi_status st, const ttbi_error *err, const char *function,
                               size_t i, size_t n)
{
    char index[64], count[64];
    snprintf(index, sizeof index, "i is %zu", i);
    snprintf(count, sizeof count, "has %zu ", n);
    if (st != TTBI_ERR_INPUT || strncmp(err->message, function, strlen(function)) != 0 ||
        strstr(err->message, index) == NULL || strstr(err->message, count) == NULL)
        fail_msg("%s(i = %zu of %zu): status %d, '%s'", function, i, n, st, err->message);
}

static void test_index_beyond_the_count(void **state)
{
    (void)state;
    ttbi_error err;
    size_t n = ttbi_sim_probe_count(the_sim);
    assert_int_equal(n, 6);
    assert_non_null(ttbi_sim_probe_name(the_sim, n - 1));
    assert_null(ttbi_sim_probe_name(the_sim, n));
    assert_null(ttbi_sim_probe_unit(the_sim, n));
    assert_null(ttbi_sim_warning(the_sim, ttbi_sim_warning_count(the_sim)));
    ttbi_probe_result pr = {.size = sizeof pr};
    expect_index_error(ttbi_sim_probe_result(the_sim, n, &pr, &err), &err,
                       "ttbi_sim_probe_result", n, n);
    ttbi_reference_result rr = {.size = sizeof rr};
    size_t n_ref = ttbi_sim_reference_count(the_sim);
    expect_index_error(ttbi_sim_reference_result(the_sim, n_ref, &rr, &err), &err,
                       "ttbi_sim_reference_result", n_ref, n_ref);
    ttbi_check_result cr = {.size = sizeof cr};
    size_t n_checks = ttbi_sim_check_count(the_sim);
    assert_true(n_checks > 0); /* a complete run */
    assert_ok(ttbi_sim_check_result(the_sim, n_checks - 1, &cr, &err), &err);
    expect_index_error(ttbi_sim_check_result(the_sim, n_checks, &cr, &err), &err,
                       "ttbi_sim_check_result", n_checks, n_checks);
    ttbi_span_result sr = {.size = sizeof sr};
    size_t n_spans = ttbi_sim_span_count(the_sim);
    assert_int_equal(n_spans, 1);
    expect_index_error(ttbi_sim_span_result(the_sim, n_spans, &sr, &err), &err,
                       "ttbi_sim_span_result", n_spans, n_spans);
    ttbi_fatigue_result fr = {.size = sizeof fr};
    assert_int_equal(ttbi_sim_fatigue_count(the_sim), 0); /* the case has no fatigue block */
    expect_index_error(ttbi_sim_fatigue_result(the_sim, 0, &fr, &err), &err,
                       "ttbi_sim_fatigue_result", 0, 0);
    double values[8];
    assert_int_equal(ttbi_sim_probe_values(the_sim, values, n + 1, &err), TTBI_ERR_INPUT);
    assert_string_equal(err.message, "ttbi_sim_probe_values: n is 7; sim has 6 probes");

    /* the study: 2 points on 1 axis */
    assert_non_null(ttbi_study_axis_name(the_study, 0));
    assert_null(ttbi_study_axis_name(the_study, 1));
    assert_string_equal(ttbi_study_point_label(the_study, 1, 0), "0.9");
    assert_null(ttbi_study_point_label(the_study, 2, 0));
    assert_null(ttbi_study_point_label(the_study, 0, 1));
    assert_int_equal(ttbi_study_point_seed(the_study, 2), -1);
    const char *texts[4];
    size_t n_texts = 99;
    assert_int_equal(ttbi_study_point_overrides(the_study, 2, texts, 4, &n_texts, &err),
                     TTBI_ERR_INPUT);
    assert_string_equal(err.message, "ttbi_study_point_overrides: point is 2; the study has 2 "
                                     "points");
    assert_int_equal(n_texts, 0);
    ttbi_case *c;
    assert_int_equal(ttbi_study_point_case(the_study, 2, &c, &err), TTBI_ERR_INPUT);
    assert_non_null(strstr(err.message, "point 2 is beyond the study's 2 points"));
    assert_null(c);
}

/* ---- growable structs ---------------------------------------------------------------------- */

/* A call on a growable struct of the wrong size gives TTBI_ERR_INPUT with the documented
 * message and writes nothing into the struct. */
#define EXPECT_SIZE_ERROR(T, call_with_p)                                                     \
    do {                                                                                      \
        size_t sizes[] = {0, sizeof(size_t), API_MIN_##T - 1, sizeof(T) + 8};                 \
        for (size_t k = 0; k < sizeof sizes / sizeof *sizes; k++) {                           \
            struct {                                                                          \
                T s;                                                                          \
                unsigned char after[16];                                                      \
            } buf;                                                                            \
            memset(&buf, 0xA5, sizeof buf);                                                   \
            buf.s.size = sizes[k];                                                            \
            T *p = &buf.s;                                                                    \
            ttbi_error err;                                                                   \
            ttbi_status st_ = (call_with_p);                                                  \
            char expected[256];                                                               \
            snprintf(expected, sizeof expected, ": " #T ".size is %zu; this library expects " \
                     "%zu..%zu (built against another ttbi.h?)", sizes[k],                    \
                     (size_t)API_MIN_##T, sizeof(T));                                         \
            if (st_ != TTBI_ERR_INPUT || strstr(err.message, expected) == NULL)               \
                fail_msg("%s with size %zu: status %d, '%s'", #call_with_p, sizes[k], st_,    \
                         err.message);                                                        \
            unsigned char *bytes = (unsigned char *)&buf;                                     \
            for (size_t b = sizeof(size_t); b < sizeof buf; b++)                              \
                if (bytes[b] != 0xA5) fail_msg("%s wrote byte %zu", #call_with_p, b);        \
        }                                                                                     \
    } while (0)

static void test_growable_structs_of_a_wrong_size(void **state)
{
    (void)state;
    EXPECT_SIZE_ERROR(ttbi_limits, ttbi_limits_default(p, &err));
    EXPECT_SIZE_ERROR(ttbi_estimate, ttbi_case_estimate(the_case, p, &err));
    EXPECT_SIZE_ERROR(ttbi_estimate, ttbi_case_check_limits(the_case, &(ttbi_limits){
                          .size = sizeof(ttbi_limits), .max_memory_bytes = 1e30,
                          .max_dof_steps = 1e30}, p, &err));
    EXPECT_SIZE_ERROR(ttbi_limits, ttbi_case_check_limits(the_case, p, NULL, &err));
    EXPECT_SIZE_ERROR(ttbi_stats, ttbi_sim_stats(the_sim, p, &err));
    EXPECT_SIZE_ERROR(ttbi_probe_result, ttbi_sim_probe_result(the_sim, 0, p, &err));
    EXPECT_SIZE_ERROR(ttbi_reference_result, ttbi_sim_reference_result(the_sim, 0, p, &err));
    EXPECT_SIZE_ERROR(ttbi_check_result, ttbi_sim_check_result(the_sim, 0, p, &err));
    EXPECT_SIZE_ERROR(ttbi_span_result, ttbi_sim_span_result(the_sim, 0, p, &err));
    EXPECT_SIZE_ERROR(ttbi_deck_filter, ttbi_sim_deck_filter(the_sim, p, &err));
    ttbi_calibration_result result = {.size = sizeof result};
    EXPECT_SIZE_ERROR(ttbi_calibration_spec, ttbi_calibrate(p, &result, &err));
    ttbi_calibration_spec spec = {.size = sizeof spec};
    EXPECT_SIZE_ERROR(ttbi_calibration_result, ttbi_calibrate(&spec, p, &err));
    ttbi_campaign *c = NULL;
    EXPECT_SIZE_ERROR(ttbi_campaign_spec, ttbi_campaign_create(p, &c, &err));
    assert_null(c);
    c = new_campaign();
    ttbi_passage passage = {.size = sizeof passage};
    ttbi_passage_result pr = {.size = sizeof pr};
    EXPECT_SIZE_ERROR(ttbi_passage, ttbi_campaign_add_passage(c, p, &pr, &err));
    EXPECT_SIZE_ERROR(ttbi_passage_result, ttbi_campaign_add_passage(c, &passage, p, &err));
    EXPECT_SIZE_ERROR(ttbi_passage, ttbi_campaign_fit(c, p, 0, &pr, &err));
    EXPECT_SIZE_ERROR(ttbi_passage_result, ttbi_campaign_fit(c, &passage, 0, p, &err));
    EXPECT_SIZE_ERROR(ttbi_passage, ttbi_campaign_record(c, p, &pr, &err));
    EXPECT_SIZE_ERROR(ttbi_passage_result, ttbi_campaign_record(c, &passage, p, &err));
    EXPECT_SIZE_ERROR(ttbi_campaign_trend, ttbi_campaign_trend_of(c, 0, p, &err));
    ttbi_campaign_free(c);
}

/* ttbi_probe_result as a host compiled against the 0.3.0 ttbi.h declares it, its own copy. */
typedef struct {
    size_t size;
    const char *name, *unit;
    double max, min, abs_max, t_abs_max_s;
} host_probe_result_0_3_0;

/* A 0.3.0 host's struct is filled exactly: the bytes after it stay, the values are those the
 * observer saw. */
static void test_a_0_3_0_host_struct_is_filled_exactly(void **state)
{
    (void)state;
    assert_int_equal(sizeof(host_probe_result_0_3_0), API_MIN_ttbi_probe_result);
    struct {
        host_probe_result_0_3_0 r;
        unsigned char canary[32];
    } buf;
    memset(&buf, 0xA5, sizeof buf);
    buf.r.size = sizeof buf.r;
    ttbi_error err;
    assert_ok(ttbi_sim_probe_result(the_sim, 0, (ttbi_probe_result *)(void *)&buf.r, &err), &err);
    for (size_t b = 0; b < sizeof buf.canary; b++) assert_int_equal(buf.canary[b], 0xA5);
    assert_int_equal(buf.r.size, sizeof buf.r);
    assert_string_equal(buf.r.name, ttbi_sim_probe_name(the_sim, 0));
    assert_string_equal(buf.r.unit, "m");
    assert_true(buf.r.max == probe0_max);
    assert_true(buf.r.min == probe0_min);
    assert_true(buf.r.abs_max == fmax(fabs(probe0_max), fabs(probe0_min)));
    assert_true(buf.r.abs_max > 0.0); /* the girder under its own weight, not zeros */

    /* the same for the counters: the steps done are the run's 0.3 s at 1 ms */
    struct {
        ttbi_stats st;
        unsigned char canary[32];
    } sbuf;
    memset(&sbuf, 0xA5, sizeof sbuf);
    sbuf.st.size = sizeof sbuf.st;
    assert_ok(ttbi_sim_stats(the_sim, &sbuf.st, &err), &err);
    for (size_t b = 0; b < sizeof sbuf.canary; b++) assert_int_equal(sbuf.canary[b], 0xA5);
    assert_int_equal(sbuf.st.n_steps_done, 300);
    assert_int_equal(sbuf.st.n_steps_planned, 300);
    assert_string_equal(sbuf.st.integrator, "newmark");
    assert_string_equal(err.message, ""); /* a success clears err */
}

/* A host compiled against a later ttbi.h (its struct larger than this library's) is refused,
 * without a byte written. */
static void test_a_struct_from_a_later_header_is_refused(void **state)
{
    (void)state;
    struct {
        ttbi_stats st;
        double added_later;
    } future;
    memset(&future, 0x5A, sizeof future);
    future.st.size = sizeof future;
    ttbi_error err;
    assert_int_equal(ttbi_sim_stats(the_sim, &future.st, &err), TTBI_ERR_INPUT);
    char expected[200];
    snprintf(expected, sizeof expected, "ttbi_sim_stats: ttbi_stats.size is %zu; this library "
             "expects %zu..%zu (built against another ttbi.h?)", sizeof future,
             (size_t)API_MIN_ttbi_stats, sizeof(ttbi_stats));
    assert_string_equal(err.message, expected);
    unsigned char *bytes = (unsigned char *)&future;
    for (size_t b = sizeof(size_t); b < sizeof future; b++) assert_int_equal(bytes[b], 0x5A);
}

/* What a later library (0.4, with a member appended) does for a 0.3.0 host, with the
 * library's own mechanism: the output's prefix only; the input's new member 0, its default. */
typedef struct {
    size_t size;
    double a_m, b_s;
} struct_0_3_0;
typedef struct {
    size_t size;
    double a_m, b_s;
    double added_Hz; /* appended in the later minor version */
} struct_0_4_0;

static void test_a_later_library_and_an_older_host(void **state)
{
    (void)state;
    const size_t min = API_SIZE_THROUGH(struct_0_4_0, b_s);
    assert_int_equal(min, sizeof(struct_0_3_0));
    struct {
        struct_0_3_0 host;
        unsigned char canary[16];
    } buf;
    memset(&buf, 0xA5, sizeof buf);
    buf.host.size = sizeof buf.host;
    ttbi_error err;
    assert_ok(api_struct_check(&buf.host, min, sizeof(struct_0_4_0), "f", "out", "struct_0_4_0",
                           &err), &err);
    struct_0_4_0 library = {.size = sizeof library, .a_m = 1.5, .b_s = -2.25, .added_Hz = 30};
    api_struct_copy_out(&buf.host, &library, buf.host.size);
    assert_int_equal(buf.host.size, sizeof(struct_0_3_0));
    assert_true(buf.host.a_m == 1.5 && buf.host.b_s == -2.25);
    for (size_t b = 0; b < sizeof buf.canary; b++) assert_int_equal(buf.canary[b], 0xA5);

    /* an input: what the old host does not know is 0 */
    struct_0_3_0 in = {.size = sizeof in, .a_m = 4.0, .b_s = 5.0};
    struct_0_4_0 full;
    memset(&full, 0x77, sizeof full);
    api_struct_copy_in(&full, sizeof full, &in);
    assert_int_equal(full.size, sizeof full);
    assert_true(full.a_m == 4.0 && full.b_s == 5.0 && full.added_Hz == 0.0);

    /* smaller than 0.3.0's, larger than the library's */
    struct_0_4_0 bad = {.size = min - 1};
    assert_int_equal(api_struct_check(&bad, min, sizeof bad, "f", "out", "struct_0_4_0", &err),
                     TTBI_ERR_INPUT);
    bad.size = sizeof bad + 1;
    assert_int_equal(api_struct_check(&bad, min, sizeof bad, "f", "out", "struct_0_4_0", &err),
                     TTBI_ERR_INPUT);
    assert_string_equal(err.message, "f: struct_0_4_0.size is 33; this library expects 24..32 "
                                     "(built against another ttbi.h?)");
}

/* An input struct is read as its caller gave it: these limits refuse the run, and the estimate
 * that comes with the refusal is ttbi_case_estimate's. */
static void test_limits_are_read_as_given(void **state)
{
    (void)state;
    ttbi_limits lim = {.size = sizeof lim, .max_memory_bytes = 1e30, .max_dof_steps = 1.0};
    ttbi_estimate e = {.size = sizeof e};
    ttbi_error err;
    assert_int_equal(ttbi_case_check_limits(the_case, &lim, &e, &err), TTBI_ERR_INPUT);
    assert_non_null(strstr(err.message, "DOF-steps"));
    /* the estimate is filled also when a limit refuses the run: 300 steps of the 0.3 s */
    assert_close(e.n_steps, 300, 0, 0.5);
    ttbi_estimate e2 = {.size = sizeof e2};
    assert_ok(ttbi_case_estimate(the_case, &e2, &err), &err);
    assert_memory_equal(&e, &e2, sizeof e);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_public_function_is_listed),
        cmocka_unit_test(test_null_handles_and_pointers),
        cmocka_unit_test(test_index_beyond_the_count),
        cmocka_unit_test(test_growable_structs_of_a_wrong_size),
        cmocka_unit_test(test_a_0_3_0_host_struct_is_filled_exactly),
        cmocka_unit_test(test_a_struct_from_a_later_header_is_refused),
        cmocka_unit_test(test_a_later_library_and_an_older_host),
        cmocka_unit_test(test_limits_are_read_as_given),
    };
    return cmocka_run_group_tests_name("api_contract", tests, setup, teardown);
}
