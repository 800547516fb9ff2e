/*
 * test_fatigue_traffic.c — the yearly fatigue of a traffic study (cases/README.md, "Traffic"):
 * `ttbi sweep` on the small PSD case with a fatigue block, two trains (variants with per_day)
 * times a second axis of variants (per_day as a factor, one without: 1) times two seeds.  The
 * yearly damage of DIR/fatigue.yaml equals 365 Σ_g n_g · (mean over the seeds of the damage of
 * each point's summary.yaml), computed here from the points read back; the remaining life is
 * (1 − damage_used) / D_year; the cycles per day of fatigue_ranges.csv sum to Σ n_g · the mean
 * number of cycles of the group's cycles.csv; `ttbi plot DIR` draws the two fatigue figures.
 * Bad traffic keys, and a traffic study of a case without a fatigue block, exit 2 with the study
 * file's line and column.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "assert_close.h"
#include "cli_run.h"
#include "scratch_dir.h"
#include "text_file.h"

enum { TEXT_MAX = 1 << 16 };

/* The group's trains per day: the train's per_day times the factor's (the second axis). */
static const double train_per_day[2] = {6.0, 1.5}, factor_per_day[2] = {2.0, 1.0};
static const double damage_used = 0.25;

static void write_study(const char *path, const char *traffic)
{
    char top[512], text[4096];
    assert_non_null(getcwd(top, sizeof top));
    snprintf(text, sizeof text,
             "base: %s/tests/data/case_fatigue.yaml\n"
             "set: {solver.t_end_s: 3.0}\n"
             "axes:\n"
             "  - name: train\n"
             "    variants:\n"
             "      - {name: fast, per_day: 6, set: {train.speed_km_h: 80}}\n"
             "      - {name: slow, per_day: 1.5, set: {train.speed_km_h: 60}}\n"
             "  - name: share\n"
             "    variants:\n"
             "      - {name: doubled, per_day: 2}\n"
             "      - {name: once, set: {}}\n"
             "seeds: {count: 2, first: 1}\n"
             "%s\n", top, traffic);
    write_text_file(path, text);
}

/* The number after the first "key" at or after from in text. */
static double number_after(const char *text, const char *key)
{
    const char *p = text ? strstr(text, key) : NULL;
    if (p == NULL) fail_msg("'%s' not found", key);
    return strtod(p + strlen(key), NULL);
}

static double point_damage(const char *dir, int point)
{
    char path[1024];
    static char text[TEXT_MAX];
    snprintf(path, sizeof path, "%s/points/%04d/summary.yaml", dir, point);
    assert_int_equal(cli_read_file(path, text, sizeof text), 0);
    const char *line = strstr(text, "probe: midspan_bottom_stress,");
    return number_after(line, "damage: ");
}

/* The sum of the counts of a point's cycles.csv. */
static double point_cycles(const char *dir, int point)
{
    char path[1024], line[512];
    snprintf(path, sizeof path, "%s/points/%04d/cycles.csv", dir, point);
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    double sum = 0;
    assert_non_null(fgets(line, sizeof line, f));
    while (fgets(line, sizeof line, f) != NULL) sum += strtod(strrchr(line, ',') + 1, NULL);
    fclose(f);
    return sum;
}

static void test_yearly_damage(void **state)
{
    (void)state;
    char study[512], dir[512], args[2048], err[8192];
    snprintf(study, sizeof study, "%s/traffic.yaml", scratch_dir());
    snprintf(dir, sizeof dir, "%s/traffic", scratch_dir());
    write_study(study, "traffic: {damage_used: 0.25}");
    snprintf(args, sizeof args, "sweep '%s' -o '%s' -j 2", study, dir);
    if (cli_run(args, err, sizeof err) != 0) fail_msg("ttbi %s failed:\n%s", args, err);

    double expected = 0.0, cycles_per_day = 0.0;
    for (int g = 0; g < 4; g++) {
        double n_day = train_per_day[g / 2] * factor_per_day[g % 2];
        double d0 = point_damage(dir, 2 * g), d1 = point_damage(dir, 2 * g + 1);
        assert_true(d0 > 1e-12 && d1 > 1e-12); /* far above round-off */
        expected += n_day * 0.5 * (d0 + d1);
        cycles_per_day += n_day * 0.5 * (point_cycles(dir, 2 * g) + point_cycles(dir, 2 * g + 1));
    }
    expected *= 365.0;

    char path[1024];
    static char text[TEXT_MAX];
    snprintf(path, sizeof path, "%s/fatigue.yaml", dir);
    assert_int_equal(cli_read_file(path, text, sizeof text), 0);
    const char *probe = strstr(text, "- probe: midspan_bottom_stress");
    double d_year = number_after(probe, "damage_per_year: ");
    assert_close(d_year, expected, 1e-8, 0.0);
    assert_close(number_after(probe, "remaining_life_years: "), (1.0 - damage_used) / expected,
                 1e-8, 0.0);
    assert_close(number_after(text, "damage_used: "), damage_used, 0.0, 0.0);
    /* the slow train's doubled group: 3 a day */
    const char *group = strstr(text, "{group: 2,");
    assert_close(number_after(group, "per_day: "), 3.0, 0.0, 0.0);
    assert_close(number_after(group, "seeds_run: "), 2.0, 0.0, 0.0);

    /* fatigue_ranges.csv: the cycles of a day */
    snprintf(path, sizeof path, "%s/fatigue_ranges.csv", dir);
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    char line[512];
    double sum = 0;
    assert_non_null(fgets(line, sizeof line, f));
    assert_string_equal(line, "probe,range_lo_MPa,range_hi_MPa,cycles_per_day\n");
    while (fgets(line, sizeof line, f) != NULL) sum += strtod(strrchr(line, ',') + 1, NULL);
    fclose(f);
    assert_close(sum, cycles_per_day, 1e-6, 0.0);

    /* the figures */
    snprintf(args, sizeof args, "plot '%s'", dir);
    if (cli_run(args, err, sizeof err) != 0) fail_msg("ttbi %s failed:\n%s", args, err);
    assert_true(cli_file_exists(dir, "fig_fatigue_damage.png"));
    assert_true(cli_file_exists(dir, "fig_fatigue_ranges.png"));
}

static void expect_bad(const char *traffic, const char *variant_per_day, long line, long column,
                       const char *words)
{
    char study[512], dir[512], args[2048], err[8192], where[640];
    snprintf(study, sizeof study, "%s/bad_traffic.yaml", scratch_dir());
    snprintf(dir, sizeof dir, "%s/bad_traffic", scratch_dir());
    write_study(study, traffic);
    if (variant_per_day != NULL) { /* replace the fast train's per_day */
        static char text[TEXT_MAX];
        assert_int_equal(cli_read_file(study, text, sizeof text), 0);
        char *p = strstr(text, "per_day: 6");
        assert_non_null(p);
        char fixed[TEXT_MAX];
        snprintf(fixed, sizeof fixed, "%.*sper_day: %s%s", (int)(p - text), text, variant_per_day,
                 p + strlen("per_day: 6"));
        write_text_file(study, fixed);
    }
    snprintf(args, sizeof args, "sweep '%s' -o '%s'", study, dir);
    int rc = cli_run(args, err, sizeof err);
    snprintf(where, sizeof where, "%s:%ld:%ld:", study, line, column);
    if (rc != 2 || strstr(err, where) == NULL || strstr(err, words) == NULL)
        fail_msg("exit %d, stderr '%s'; expected exit 2, '%s' and '%s'", rc, err, where, words);
    assert_false(cli_file_exists(scratch_dir(), "bad_traffic"));
}

static void test_bad_traffic(void **state)
{
    (void)state;
    expect_bad("traffic: {damage_used: 0.25}", "-1", 6, 31, "per_day");
    expect_bad("traffic: {damage_used: 0.25}", "many", 6, 31, "per_day");
    expect_bad("traffic: {damage_used: 1.5}", NULL, 13, 24, "damage_used");
    expect_bad("traffic: {damage_used: 0, days: 300}", NULL, 13, 27, "unknown key 'days'");
    /* a traffic study of a base case without a fatigue block */
    char study[512], args[1024], err[8192], where[640], top[512], text[1024];
    assert_non_null(getcwd(top, sizeof top));
    snprintf(study, sizeof study, "%s/no_fatigue.yaml", scratch_dir());
    snprintf(text, sizeof text, "base: %s/tests/data/case_psd.yaml\n"
                                "axes: [{name: train, variants: [{name: a, per_day: 2}]}]\n"
                                "traffic: {}\n", top);
    write_text_file(study, text);
    snprintf(args, sizeof args, "sweep '%s' -o '%s/no_fatigue'", study, scratch_dir());
    assert_int_equal(cli_run(args, err, sizeof err), 2);
    snprintf(where, sizeof where, "%s:3:10:", study);
    if (strstr(err, where) == NULL || strstr(err, "no fatigue block") == NULL)
        fail_msg("stderr '%s'; expected '%s' and 'no fatigue block'", err, where);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_yearly_damage),
        cmocka_unit_test(test_bad_traffic),
    };
    return cmocka_run_group_tests(tests, scratch_dir_create, scratch_dir_remove);
}
