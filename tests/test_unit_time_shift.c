/*
 * test_unit_time_shift.c — the model history between and beyond output steps and the initial
 * time shift of a record (src/fit/time_shift.c), against closed forms: linear interpolation of
 * a linear and of a quadratic column on an uneven time grid, its slope, the values held beyond
 * the run; the overlap range [t_0 − t_last, t_end − t_first]; and a record that is the model's
 * pulse seen 3.437 s later, whose shift the scan finds within one output step.  End to end a
 * shift a period off only slows the fit, or ends it in a local minimum that still "converges".
 */
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>
#include <setjmp.h>
#include <cmocka.h>

#include "assert_close.h"
#include "fit/fit.h"

static void test_history_between_and_beyond_steps(void **state)
{
    (void)state;
    double t[] = {0.0, 0.1, 0.3, 0.35, 1.0}, v[10];
    for (int i = 0; i < 5; i++) {
        v[2 * i] = 3.0 * t[i] - 1.0;
        v[2 * i + 1] = t[i] * t[i];
    }
    model_history h = {.n_steps = 5, .capacity = 5, .n_columns = 2, .t_s = t, .values = v};
    double slope;
    for (double x = 0.0; x <= 1.0; x += 0.0125) {
        assert_close(history_at(&h, 0, x, &slope), 3.0 * x - 1.0, 1e-13, 1e-13);
        if (x > 0.0 && x < 1.0) assert_close(slope, 3.0, 1e-12, 0.0);
    }
    /* t² between 0.35 and 1.0: the chord 0.1225 + 1.35 (x − 0.35), slope 1.35 */
    assert_close(history_at(&h, 1, 0.6, &slope), 0.1225 + 1.35 * 0.25, 1e-13, 0.0);
    assert_close(slope, 1.35, 1e-12, 0.0);
    assert_close(history_at(&h, 1, 0.2, &slope), 0.01 + 0.4 * 0.1, 1e-13, 0.0); /* 0.1 .. 0.3 */
    assert_close(slope, 0.4, 1e-12, 0.0);
    assert_close(history_at(&h, 1, -2.0, &slope), 0.0, 0.0, 1e-15);
    assert_close(slope, 0.0, 0.0, 0.0);
    assert_close(history_at(&h, 0, 7.0, &slope), 2.0, 1e-15, 0.0);
    assert_close(slope, 0.0, 0.0, 0.0);
}

static double pulse(double t_s)
{
    return exp(-pow((t_s - 6.0) / 0.3, 2));
}

static void test_initial_shift_of_a_delayed_pulse(void **state)
{
    (void)state;
    enum { N_MODEL = 1001, N_RECORD = 251 };
    const double shift_s = 3.437;
    double *tm = malloc(N_MODEL * sizeof *tm), *vm = malloc(N_MODEL * sizeof *vm);
    double *tr = malloc(N_RECORD * sizeof *tr), *vr = malloc(N_RECORD * sizeof *vr);
    assert_true(tm && vm && tr && vr);
    for (int i = 0; i < N_MODEL; i++) vm[i] = pulse(tm[i] = 0.01 * i); /* run: 0 .. 10 s */
    for (int j = 0; j < N_RECORD; j++) vr[j] = pulse((tr[j] = 20.0 + 0.02 * j) + shift_s - 20.0);
    /* the record's clock starts at 20 s: model(t + s) = record(t) for s = shift_s − 20 */
    const char *columns[] = {"bridge_midspan_disp_m"};
    ttbi_record rec = {.name = "pulse", .n_columns = 1, .n_samples = N_RECORD, .columns = columns,
                       .t_s = tr, .values = vr};
    model_history h = {.n_steps = N_MODEL, .capacity = N_MODEL, .n_columns = 1, .t_s = tm,
                       .values = vm};
    fit_target target = {.record = &rec, .n_columns = 1, .n_residuals = N_RECORD};
    target.record_column[0] = 0;
    target.scale[0] = 1.0;
    double lo, hi;
    target_shift_range(&target, &h, &lo, &hi);
    assert_close(lo, 0.0 - tr[N_RECORD - 1], 1e-15, 0.0);
    assert_close(hi, 10.0 - 20.0, 1e-15, 0.0);
    assert_close(target_initial_shift(&target, &h), shift_s - 20.0, 0.0, 0.01);
    free(tm);
    free(vm);
    free(tr);
    free(vr);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_history_between_and_beyond_steps),
        cmocka_unit_test(test_initial_shift_of_a_delayed_pulse),
    };
    return cmocka_run_group_tests_name("unit_time_shift", tests, NULL, NULL);
}
