/*
 * test_rainflow.c — rainflow counting (src/MODEL.md "Fatigue"), through ttbi_rainflow:
 *   ASTM E1049-85's example history (Fig. 6: −2, 1, −3, 5, −1, 3, −4, 4, −2) gives its published
 *   counts (range 9: 0.5, 8: 1.0, 6: 0.5, 4: 1.5, 3: 0.5), counted here by hand step by step,
 *   also with plateaus and points inside the runs added;
 *   10⁵ random points give the same cycles as the four-point method written below (a second,
 *   independent counting: a range is a cycle when it lies inside both of its neighbours);
 *   a periodic history with its residue closed: the hand count of the example, the same cycles
 *   whatever the cut of the period, and the cycles one more period adds to an open count;
 *   the range–mean histogram; bad input.
 */
#include <stdlib.h>
#include <string.h>

#include "assert_close.h"
#include "ttbi.h"

static const double astm_x[] = {-2, 1, -3, 5, -1, 3, -4, 4, -2};
#define ASTM_N (sizeof astm_x / sizeof astm_x[0])

static size_t count_of(const double *x, size_t n, int closed, ttbi_cycle *c, size_t max)
{
    size_t n_cycles = 99;
    ttbi_error err;
    assert_int_equal(ttbi_rainflow(x, n, closed, c, max, &n_cycles, &err), TTBI_OK);
    assert_true(n < 2 ? n_cycles == 0 : n_cycles <= n - 1);
    return n_cycles;
}

/* The counts of the cycles of range r. */
static double count_at(const ttbi_cycle *c, size_t n, double range)
{
    double sum = 0.0;
    for (size_t i = 0; i < n; i++)
        if (c[i].range == range) sum += c[i].count;
    return sum;
}

/* The hand count of the three-point rule on the example (S the starting point):
 *   [−2 1 −3]: X 4 >= Y 3, Y holds S: half 3 (−2, 1), S = 1
 *   [1 −3 5]: X 8 >= Y 4, Y holds S: half 4 (1, −3), S = −3
 *   [−3 5 −1 3 −4]: X 7 >= Y 4: full 4 (−1, 3); [−3 5 −4]: X 9 >= Y 8, holds S: half 8, S = 5
 *   [5 −4 4 −2]: X 8 < Y 9, X 6 < Y 8; the residue: half 9 (5, −4), 8 (−4, 4), 6 (4, −2). */
static void check_astm_cycles(const ttbi_cycle *c, size_t n)
{
    static const ttbi_cycle expected[] = {{3, -0.5, 0.5}, {4, -1, 0.5}, {4, 1, 1}, {8, 1, 0.5},
                                          {9, 0.5, 0.5},  {8, 0, 0.5},  {6, 1, 0.5}};
    assert_int_equal(n, sizeof expected / sizeof expected[0]);
    for (size_t i = 0; i < n; i++) {
        assert_true(c[i].range == expected[i].range);
        assert_true(c[i].mean == expected[i].mean);
        assert_true(c[i].count == expected[i].count);
    }
    /* The standard's table. */
    assert_true(count_at(c, n, 10) == 0.0 && count_at(c, n, 9) == 0.5);
    assert_true(count_at(c, n, 8) == 1.0 && count_at(c, n, 7) == 0.0);
    assert_true(count_at(c, n, 6) == 0.5 && count_at(c, n, 5) == 0.0);
    assert_true(count_at(c, n, 4) == 1.5 && count_at(c, n, 3) == 0.5);
}

static void test_astm_example(void **state)
{
    (void)state;
    ttbi_cycle c[ASTM_N];
    size_t n = count_of(astm_x, ASTM_N, 0, c, ASTM_N);
    check_astm_cycles(c, n);
    /* Only counting, to size an array. */
    assert_int_equal(count_of(astm_x, ASTM_N, 0, NULL, 0), n);
}

static void test_astm_example_with_plateaus(void **state)
{
    (void)state;
    static const double x[] = {-2, -2, 0, 1, 1, 1, -3, 5, 2, -1, -1, 3, 0, -4, 4, 4, 3, -2, -2};
    ttbi_cycle c[sizeof x / sizeof x[0]];
    size_t n = count_of(x, sizeof x / sizeof x[0], 0, c, sizeof x / sizeof x[0]);
    check_astm_cycles(c, n);
}

/* ---- the four-point method, for comparison --------------------------------------------------- */

static int cycle_order(const void *pa, const void *pb)
{
    const ttbi_cycle *a = pa, *b = pb;
    if (a->range != b->range) return a->range < b->range ? -1 : 1;
    if (a->mean != b->mean) return a->mean < b->mean ? -1 : 1;
    return (a->count > b->count) - (a->count < b->count);
}

/* The strict local extrema of x (no two neighbours equal), with its ends. */
static size_t extrema(const double *x, size_t n, double *out)
{
    size_t k = 0;
    for (size_t i = 0; i < n; i++)
        if (i == 0 || i == n - 1 || (x[i] - x[i - 1]) * (x[i + 1] - x[i]) < 0.0) out[k++] = x[i];
    return k;
}

static void add_cycle(ttbi_cycle *c, size_t *n, double a, double b, double count)
{
    c[*n].range = fabs(a - b);
    c[*n].mean = (a + b) / 2.0;
    c[*n].count = count;
    (*n)++;
}

/* Four points a b c d: |b − c| <= |a − b| and <= |c − d| closes the cycle b–c; the points left
 * are half cycles. */
static size_t four_point(const double *p, size_t k, ttbi_cycle *c)
{
    double *s = malloc(k * sizeof *s);
    assert_non_null(s);
    size_t d = 0, n = 0;
    for (size_t i = 0; i < k; i++) {
        s[d++] = p[i];
        while (d >= 4) {
            double inner = fabs(s[d - 3] - s[d - 2]);
            if (inner > fabs(s[d - 4] - s[d - 3]) || inner > fabs(s[d - 2] - s[d - 1])) break;
            add_cycle(c, &n, s[d - 3], s[d - 2], 1.0);
            s[d - 3] = s[d - 1];
            d -= 2;
        }
    }
    for (size_t i = 0; i + 1 < d; i++) add_cycle(c, &n, s[i], s[i + 1], 0.5);
    free(s);
    return n;
}

/* Deterministic uniform numbers in [−1, 1) (xorshift64*). */
static double uniform(unsigned long long *state)
{
    *state ^= *state >> 12;
    *state ^= *state << 25;
    *state ^= *state >> 27;
    return (double)((*state * 2685821657736338717ULL) >> 11) / 4503599627370496.0 - 1.0;
}

static void test_random_history_against_four_point(void **state)
{
    (void)state;
    const size_t n = 100000;
    double *x = malloc(n * sizeof *x), *p = malloc(n * sizeof *p);
    ttbi_cycle *a = malloc(n * sizeof *a), *b = malloc(n * sizeof *b);
    assert_true(x && p && a && b);
    unsigned long long seed = 0x9e3779b97f4a7c15ULL;
    for (size_t i = 0; i < n; i++) x[i] = 100.0 * uniform(&seed);
    size_t na = count_of(x, n, 0, a, n);
    size_t nb = four_point(p, extrema(x, n, p), b);
    assert_true(na > n / 4); /* a random history turns at about 2/3 of its points */
    assert_int_equal(na, nb);
    qsort(a, na, sizeof *a, cycle_order);
    qsort(b, nb, sizeof *b, cycle_order);
    for (size_t i = 0; i < na; i++) {
        assert_true(a[i].range == b[i].range);
        assert_true(a[i].mean == b[i].mean);
        assert_true(a[i].count == b[i].count);
    }
    free(x), free(p), free(a), free(b);
}

/* ---- a periodic history ---------------------------------------------------------------------- */

/* The example as one period, cut at −2 (x[8] = −2 runs on into x[0] = −2): started at 5,
 *   5 −1 3 −4 4 −2 1 −3 5: full 4 (−1, 3), full 3 (−2, 1), full 7 (4, −3), full 9 (5, −4). */
static void test_closed_example(void **state)
{
    (void)state;
    ttbi_cycle c[ASTM_N];
    size_t n = count_of(astm_x, ASTM_N, 1, c, ASTM_N);
    static const ttbi_cycle expected[] = {{4, 1, 1}, {3, -0.5, 1}, {7, 0.5, 1}, {9, 0.5, 1}};
    assert_int_equal(n, 4);
    for (size_t i = 0; i < n; i++) {
        assert_true(c[i].range == expected[i].range);
        assert_true(c[i].mean == expected[i].mean);
        assert_true(c[i].count == expected[i].count);
    }
}

/* Every cut of a random period (with a plateau across one cut) gives the same cycles, all full. */
static void test_closed_independent_of_cut(void **state)
{
    (void)state;
    enum { P = 997 };
    double x[P], rotated[P];
    unsigned long long seed = 12345;
    for (size_t i = 0; i < P; i++) x[i] = uniform(&seed);
    x[P - 1] = x[0];
    ttbi_cycle ref[P], c[P];
    size_t n_ref = count_of(x, P, 1, ref, P);
    qsort(ref, n_ref, sizeof *ref, cycle_order);
    for (size_t cut = 1; cut < P; cut += 7) {
        for (size_t i = 0; i < P; i++) rotated[i] = x[(i + cut) % P];
        size_t n = count_of(rotated, P, 1, c, P);
        assert_int_equal(n, n_ref);
        qsort(c, n, sizeof *c, cycle_order);
        for (size_t i = 0; i < n; i++) {
            assert_true(c[i].range == ref[i].range && c[i].mean == ref[i].mean);
            assert_true(c[i].count == 1.0);
        }
    }
}

/* Σ count · range^m of the cycles. */
static double moment(const ttbi_cycle *c, size_t n, double m)
{
    double sum = 0.0;
    for (size_t i = 0; i < n; i++) sum += c[i].count * pow(c[i].range, m);
    return sum;
}

/* Repeating a period once more in an open count adds the period's closed cycles. */
static void test_closed_equals_one_more_period(void **state)
{
    (void)state;
    enum { P = 500 };
    double x[3 * P];
    unsigned long long seed = 777;
    for (size_t i = 0; i < P; i++) x[i] = x[i + P] = x[i + 2 * P] = uniform(&seed);
    ttbi_cycle closed[P], two[2 * P], three[3 * P];
    size_t n1 = count_of(x, P, 1, closed, P);
    size_t n2 = count_of(x, 2 * P, 0, two, 2 * P);
    size_t n3 = count_of(x, 3 * P, 0, three, 3 * P);
    assert_true(n1 > P / 4);
    for (double m = 0.0; m <= 5.0; m += 1.0) /* m = 0: the number of cycles */
        assert_close(moment(three, n3, m) - moment(two, n2, m), moment(closed, n1, m), 1e-12,
                     0.0);
}

/* ---- the histogram and bad input ------------------------------------------------------------- */

static void test_histogram(void **state)
{
    (void)state;
    ttbi_cycle c[ASTM_N];
    size_t n = count_of(astm_x, ASTM_N, 0, c, ASTM_N);
    ttbi_error err;
    double counts[15], off = -1.0;
    /* Ranges in bins of 2: 3 → 1, 4 → 2, 6 → 3, 8 and 9 → 4 (off a grid of 4 bins). */
    assert_int_equal(ttbi_rainflow_histogram(c, n, 2.0, 0.0, 0.0, 4, 1, counts, &off, &err),
                     TTBI_OK);
    static const double by_range[] = {0.0, 0.5, 1.5, 0.5};
    for (size_t i = 0; i < 4; i++) assert_true(counts[i] == by_range[i]);
    assert_true(off == 1.5);
    /* Means in bins of 1 from −1: −1 and −0.5 → 0, 0 and 0.5 → 1, 1 → 2. */
    assert_int_equal(ttbi_rainflow_histogram(c, n, 2.0, -1.0, 1.0, 5, 3, counts, NULL, &err),
                     TTBI_OK);
    static const double grid[5][3] = {{0, 0, 0}, {0.5, 0, 0}, {0.5, 0, 1}, {0, 0, 0.5},
                                      {0, 1.0, 0.5}};
    for (size_t i = 0; i < 5; i++)
        for (size_t j = 0; j < 3; j++) assert_true(counts[i * 3 + j] == grid[i][j]);
    assert_int_equal(ttbi_rainflow_histogram(c, n, 0.0, 0.0, 0.0, 4, 1, counts, NULL, &err),
                     TTBI_ERR_INPUT);
    assert_non_null(strstr(err.message, "range_width"));
    assert_int_equal(ttbi_rainflow_histogram(c, n, 1.0, 0.0, NAN, 4, 2, counts, NULL, &err),
                     TTBI_ERR_INPUT);
    assert_non_null(strstr(err.message, "mean_width"));
}

static void test_bad_input(void **state)
{
    (void)state;
    ttbi_error err;
    size_t n_cycles;
    ttbi_cycle c[3];
    double x[] = {0, 1, -1, NAN, 2};
    assert_int_equal(ttbi_rainflow(x, 5, 0, NULL, 0, &n_cycles, &err), TTBI_ERR_INPUT);
    assert_non_null(strstr(err.message, "x[3] is nan; expected a finite number"));
    x[3] = -INFINITY;
    assert_int_equal(ttbi_rainflow(x, 5, 1, NULL, 0, &n_cycles, &err), TTBI_ERR_INPUT);
    assert_non_null(strstr(err.message, "x[3] is -inf"));
    x[3] = NAN;
    assert_int_equal(ttbi_rainflow(x, 3, 0, c, 3, NULL, &err), TTBI_ERR_INPUT);
    assert_string_equal(err.message, "ttbi_rainflow: n_cycles is NULL");
    assert_int_equal(ttbi_rainflow(NULL, 3, 0, c, 3, &n_cycles, &err), TTBI_ERR_INPUT);
    assert_string_equal(err.message, "ttbi_rainflow: x is NULL");
    assert_int_equal(ttbi_rainflow(x, 3, 0, NULL, 3, &n_cycles, &err), TTBI_ERR_INPUT);
    assert_string_equal(err.message, "ttbi_rainflow: cycles is NULL");
    /* Too small an array: the first ones written, the number said. */
    assert_int_equal(ttbi_rainflow(astm_x, ASTM_N, 0, c, 3, &n_cycles, &err), TTBI_ERR_INPUT);
    assert_int_equal(n_cycles, 7);
    assert_true(c[2].range == 4.0 && c[2].count == 1.0);
    assert_non_null(strstr(err.message, "7 cycles"));
    /* No history, one point, a constant: no cycles. */
    assert_int_equal(count_of(NULL, 0, 0, NULL, 0), 0);
    assert_int_equal(count_of(x, 1, 1, NULL, 0), 0);
    double flat[] = {3, 3, 3};
    assert_int_equal(count_of(flat, 3, 1, NULL, 0), 0);
    assert_int_equal(count_of(flat, 3, 0, NULL, 0), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_astm_example),
        cmocka_unit_test(test_astm_example_with_plateaus),
        cmocka_unit_test(test_random_history_against_four_point),
        cmocka_unit_test(test_closed_example),
        cmocka_unit_test(test_closed_independent_of_cut),
        cmocka_unit_test(test_closed_equals_one_more_period),
        cmocka_unit_test(test_histogram),
        cmocka_unit_test(test_bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
