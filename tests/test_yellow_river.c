/*
 * test_yellow_river.c — the paper's case: the full Yellow River run
 * completes, its summary has every probe, the peak mid-span displacement is within ±15 % of the
 * measured 17.13 mm, the timing is recorded; and, on a shortened train, halving dt or the rail
 * element length changes the peak mid-span displacement by < 0.5 % and acceleration by < 3 %.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "assert_close.h"
#include "run_dir.h"
#include "ttbi.h"

static const char *const probes[] = {"bridge_midspan_disp", "bridge_midspan_acc",
                                     "rail_transition_disp", "rail_transition_acc",
                                     "wheel1_force", "wheel2_force", "wheel3_force",
                                     "wheel4_force", "carbody_disp", "carbody_acc"};

/* Run the case with overrides; the probes' absolute maxima (mid-span disp, acc) and the summary. */
static void run(const char *const *sets, size_t n_sets, double *disp, double *acc, char *summary,
                size_t size)
{
    ttbi_case *c;
    ttbi_sim *sim;
    ttbi_error err;
    ttbi_status st = ttbi_case_load("cases/yellow-river.yaml", sets, n_sets, &c, &err);
    if (st != TTBI_OK) fail_msg("%s:%ld:%ld: %s", err.file, err.line, err.column, err.message);
    char dir[] = "/tmp/ttbi_yr_XXXXXX";
    assert_non_null(mkdtemp(dir));
    assert_int_equal(ttbi_sim_create(c, &sim, &err), TTBI_OK);
    st = ttbi_sim_run(sim, dir, sets, n_sets, NULL, NULL, &err);
    if (st != TTBI_OK) fail_msg("%s", err.message);
    for (size_t i = 0; i < ttbi_sim_probe_count(sim); i++) {
        ttbi_probe_result r = {.size = sizeof r};
        assert_int_equal(ttbi_sim_probe_result(sim, i, &r, NULL), TTBI_OK);
        if (!strcmp(r.name, "bridge_midspan_disp")) *disp = r.abs_max;
        if (!strcmp(r.name, "bridge_midspan_acc")) *acc = r.abs_max;
    }
    if (summary) {
        char path[256];
        snprintf(path, sizeof path, "%s/summary.yaml", dir);
        FILE *f = fopen(path, "r");
        assert_non_null(f);
        summary[fread(summary, 1, size - 1, f)] = '\0';
        fclose(f);
    }
    run_dir_remove(dir);
    ttbi_sim_free(sim);
    ttbi_case_free(c);
}

static void test_full_case(void **state)
{
    (void)state;
    static char summary[65536];
    double disp = NAN, acc = NAN;
    run(NULL, 0, &disp, &acc, summary, sizeof summary);
    for (size_t i = 0; i < sizeof probes / sizeof *probes; i++) {
        char key[96];
        snprintf(key, sizeof key, "\n  %s:\n", probes[i]);
        if (!strstr(summary, key)) fail_msg("summary.yaml lacks probe %s", probes[i]);
    }
    assert_non_null(strstr(summary, "time_per_step_s:"));
    assert_non_null(strstr(summary, "wall_time_s:"));
    assert_non_null(strstr(summary, "references:"));
    print_message("peak mid-span displacement %.3f mm: %+.1f %% from the paper's simulated 16.96 mm, "
                  "%+.1f %% from the measured 17.13 mm; peak acceleration %.3f m/s^2 (paper 1.56 "
                  "simulated, 1.95 measured)\n", 1e3 * disp, 100 * (disp / 16.96e-3 - 1),
                  100 * (disp / 17.13e-3 - 1), acc);
    assert_close(disp, 17.13e-3, 0.15, 0);
}

static void test_convergence_shortened(void **state)
{
    (void)state;
    /* three wagons until the first has passed mid-span of the 132 m span */
    const char *base[] = {"train.consist.0.count=3", "solver.t_end_s=11",
                          "outputs.probes.4.wagon=2", "outputs.probes.5.wagon=2",
                          "outputs.probes.6.wagon=2", "outputs.probes.7.wagon=2",
                          "outputs.probes.8.wagon=2", "outputs.probes.9.wagon=2", NULL};
    const char *sets[10];
    memcpy(sets, base, sizeof base);
    double d0, a0, d1, a1, d2, a2;
    run(sets, 8, &d0, &a0, NULL, 0);
    sets[8] = "solver.dt_s=5e-4";
    run(sets, 9, &d1, &a1, NULL, 0);
    sets[8] = "track.element_length_m=0.25";
    run(sets, 9, &d2, &a2, NULL, 0);
    print_message("shipped: %.4f mm %.4f m/s^2; dt/2: %+.3f %% %+.3f %%; rail element/2: %+.3f %% "
                  "%+.3f %%\n", 1e3 * d0, a0, 100 * (d1 / d0 - 1), 100 * (a1 / a0 - 1),
                  100 * (d2 / d0 - 1), 100 * (a2 / a0 - 1));
    assert_close(d1, d0, 0.005, 0);
    assert_close(a1, a0, 0.03, 0);
    assert_close(d2, d0, 0.005, 0);
    assert_close(a2, a0, 0.03, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_full_case),
        cmocka_unit_test(test_convergence_shortened),
    };
    return cmocka_run_group_tests_name("yellow_river", tests, NULL, NULL);
}
