/*
 * case_traffic.c — the train as its axles and its speed (cases/README.md, "train"): the rules
 * that involve several keys (an axle list replaces vehicle_types and consist; the speed comes
 * from speed_m_s/speed_km_h, optionally with acceleration_m_s2, or from a profile table or
 * list), the x_m,load_N and t_s,v_m_s / x_m,v_m_s tables read with the one CSV reader (the
 * profile list's items with the same checks as the table's rows), and the knots of a
 * profile from t = 0 with the distance and time between them (src/MODEL.md, "Position of the
 * train"): exact for v piecewise linear in t (s grows as a quadratic) or in x (dt = dx / v, so
 * t grows as a logarithm).
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "base/csv_table.h"
#include "case/case_reader.h"

#define PROFILE_SPEED_MAX_M_S 200.0 /* the plausibility bound of speed_m_s */

enum { PROBLEM_LEN = 256 };

/* What is wrong with axle `index` at x_m after the previous one at prev_m, into text; 0 if
 * nothing. */
static int axle_problem(int index, double x_m, double prev_m, char text[PROBLEM_LEN])
{
    if (index == 0 && x_m != 0.0)
        snprintf(text, PROBLEM_LEN, "the first axle's x_m is %g m, not 0; expected 0 (x_m is "
                 "measured backward from the first axle)", x_m);
    else if (index > 0 && x_m == prev_m)
        snprintf(text, PROBLEM_LEN, "zero spacing: x_m = %g m is the previous axle's; expected "
                 "each axle behind the previous one (x_m strictly increasing)", x_m);
    else if (index > 0 && x_m < prev_m)
        snprintf(text, PROBLEM_LEN, "the axles are not sorted: x_m = %g m is less than the "
                 "previous axle's %g m; expected the front axle first, x_m strictly increasing",
                 x_m, prev_m);
    else return 0;
    return 1;
}

ttbi_status validate_axle(const map_read *m)
{
    const case_axle *a = m->dest;
    char path[PATH_LEN], problem[PROBLEM_LEN];
    if (!axle_problem(m->index, a->x_m, m->index > 0 ? a[-1].x_m : 0.0, problem)) return TTBI_OK;
    return fail(m->ld, value_of(m->ld, m->map, "x_m"), join(path, m->path, "x_m"), "%s",
                problem);
}

/* Whether the header is names[i],second ("x_m,load_N"); *which is that i. */
static int header_is(const csv_table *t, const char *const *names, const char *second, int *which)
{
    for (int i = 0; names[i] != NULL; i++)
        if (t->n_columns == 2 && strcmp(t->names[0], names[i]) == 0 &&
            strcmp(t->names[1], second) == 0) {
            *which = i;
            return 1;
        }
    return 0;
}

static ttbi_status table_header(const csv_table *t, const char *const *names, const char *second,
                                const char *expected, int *which, ttbi_error *err)
{
    if (t->n_columns == 0) {
        error_set(err, t->path, 1, 1, "empty table; expected the header %s", expected);
        return TTBI_ERR_INPUT;
    }
    if (header_is(t, names, second, which)) return TTBI_OK;
    error_set(err, t->path, t->line, 1, "expected the header %s", expected);
    return TTBI_ERR_INPUT;
}

/* ---- the axle table ----------------------------------------------------------------------- */

static ttbi_status axle_row(case_train *tr, const csv_table *t, ttbi_error *err)
{
    double x_m = t->row[0], load_N = t->row[1];
    int i = tr->n_axles;
    char problem[PROBLEM_LEN];
    if (i >= CASE_MAX_AXLES) {
        error_set(err, t->path, t->line, 1, "more than %d axles; expected at most %d",
                  CASE_MAX_AXLES, CASE_MAX_AXLES);
        return TTBI_ERR_INPUT;
    }
    if (axle_problem(i, x_m, i > 0 ? tr->axles[i - 1].x_m : 0.0, problem)) {
        error_set(err, t->path, t->line, t->row_column[0], "%s", problem);
        return TTBI_ERR_INPUT;
    }
    if (!(load_N > 0.0)) {
        error_set(err, t->path, t->line, t->row_column[1], "load_N %g is not a positive force; "
                  "expected a static axle load > 0 (N, downward)", load_N);
        return TTBI_ERR_INPUT;
    }
    if (load_N < CASE_AXLE_LOAD_MIN_N || load_N > CASE_AXLE_LOAD_MAX_N) {
        error_set(err, t->path, t->line, t->row_column[1], "load_N %g N is beyond any railway; "
                  "expected an axle load in [%g, %g] N (the plausibility bounds of "
                  "cases/README.md)", load_N, CASE_AXLE_LOAD_MIN_N, CASE_AXLE_LOAD_MAX_N);
        return TTBI_ERR_INPUT;
    }
    tr->axles[i] = (case_axle){.x_m = x_m, .load_N = load_N};
    tr->n_axles = i + 1;
    return TTBI_OK;
}

static ttbi_status axle_rows(case_train *tr, csv_table *t, ttbi_error *err)
{
    static const char *const names[] = {"x_m", NULL};
    int which, got_row;
    TRY(table_header(t, names, "load_N", "\"x_m,load_N\"", &which, err));
    tr->n_axles = 0;
    for (;;) {
        TRY(csv_table_next_row(t, &got_row, err));
        if (!got_row) break;
        TRY(axle_row(tr, t, err));
    }
    if (tr->n_axles > 0) return TTBI_OK;
    error_set(err, t->path, t->line, 1, "no axles; expected at least one row x_m,load_N");
    return TTBI_ERR_INPUT;
}

/* ---- the speed profile table -------------------------------------------------------------- */

/* What is wrong with the next knot of tr (given: its t_s, or its x_m, from which u = x_m −
 * start_x_m; speed v) of a table's row or a list's item (noun), into text, with the field at
 * fault in *column (0 the coordinate, 1 v_m_s); 0 if nothing.  u strictly increasing, t_s ≥ 0,
 * v within its bounds (> 0 for a profile in x, whose time is ∫ dx / v; ≥ 0 in t, the run's
 * checks refuse a stop). */
static int speed_problem(const case_train *tr, int by_position, double given, double v,
                         const char *noun, int *column, char text[PROBLEM_LEN])
{
    int n = tr->n_speed_points;
    double u = by_position ? given - tr->start_x_m : given;
    const char *col = by_position ? "x_m" : "t_s";
    double prev = n > 0 ? (by_position ? tr->speed_points[n - 1].s_m : tr->speed_points[n - 1].t_s)
                        : -HUGE_VAL;
    *column = 0;
    if (!(u > prev)) {
        snprintf(text, PROBLEM_LEN, "%s %.17g is not greater than the previous %s's; expected %s "
                 "strictly increasing", col, given, noun, col);
        return 1;
    }
    if (!by_position && u < 0.0) {
        snprintf(text, PROBLEM_LEN, "t_s %g is negative; expected t_s >= 0 (the run starts at "
                 "t = 0)", u);
        return 1;
    }
    *column = 1;
    if (by_position ? !(v > 0.0) : !(v >= 0.0))
        snprintf(text, PROBLEM_LEN, "v_m_s %g: a train that %s is not modelled; expected v_m_s "
                 "%s 0", v, by_position ? "stops" : "reverses", by_position ? ">" : ">=");
    else if (v > PROFILE_SPEED_MAX_M_S)
        snprintf(text, PROBLEM_LEN, "v_m_s %g m/s is beyond any railway; expected a speed in "
                 "[0, %g] m/s (the plausibility bounds of cases/README.md)", v,
                 PROFILE_SPEED_MAX_M_S);
    else return 0;
    return 1;
}

/* The next knot of tr, speed_problem having found nothing wrong with it. */
static void speed_store(case_train *tr, int by_position, double given, double v)
{
    int n = tr->n_speed_points;
    tr->speed_points[n] = by_position
                              ? (case_speed_point){.s_m = given - tr->start_x_m, .v_m_s = v}
                              : (case_speed_point){.t_s = given, .v_m_s = v};
    tr->n_speed_points = n + 1;
}

static ttbi_status speed_row(case_train *tr, const csv_table *t, int by_position, ttbi_error *err)
{
    char problem[PROBLEM_LEN];
    int column;
    if (tr->n_speed_points >= CASE_MAX_SPEED_POINTS - 1) {
        error_set(err, t->path, t->line, 1, "more than %d rows; expected at most %d",
                  CASE_MAX_SPEED_POINTS - 1, CASE_MAX_SPEED_POINTS - 1);
        return TTBI_ERR_INPUT;
    }
    if (speed_problem(tr, by_position, t->row[0], t->row[1], "row", &column, problem)) {
        error_set(err, t->path, t->line, t->row_column[column], "%s", problem);
        return TTBI_ERR_INPUT;
    }
    speed_store(tr, by_position, t->row[0], t->row[1]);
    return TTBI_OK;
}

static ttbi_status speed_rows(case_train *tr, csv_table *t, ttbi_error *err)
{
    static const char *const names[] = {"t_s", "x_m", NULL};
    int which, got_row;
    TRY(table_header(t, names, "v_m_s", "\"t_s,v_m_s\" or \"x_m,v_m_s\"", &which, err));
    tr->speed_kind = which == 0 ? SPEED_BY_TIME : SPEED_BY_POSITION;
    tr->n_speed_points = 0;
    for (;;) {
        TRY(csv_table_next_row(t, &got_row, err));
        if (!got_row) break;
        TRY(speed_row(tr, t, which == 1, err));
    }
    if (tr->n_speed_points >= 2) return TTBI_OK;
    error_set(err, t->path, t->line, 1, "%d row%s; expected at least 2 rows", tr->n_speed_points,
              tr->n_speed_points == 1 ? "" : "s");
    return TTBI_ERR_INPUT;
}

/* train.speed_profile (read after the train's numbers, so start_x_m is known): each item a
 * mapping of f's keys, all in t_s or all in x_m, with the checks of a table's row; at least 2. */
ttbi_status read_speed_profile(const map_read *m, const field_spec *f)
{
    const loader *ld = m->ld;
    case_train *tr = m->dest;
    char path[PATH_LEN], item_p[PATH_LEN], key_p[PATH_LEN], problem[PROBLEM_LEN];
    int list = value_of(ld, m->map, f->key), n, column;
    if (list == 0) return TTBI_OK;
    join(path, m->path, f->key);
    TRY(expect_list(ld, list, path, 1, f->max_items, &n));
    tr->n_speed_points = 0;
    for (int i = 0; i < n; i++) {
        int item = yaml_tree_item(&ld->tree, list, i);
        case_speed_point p = {0};
        item_path(item_p, path, i);
        TRY(read_map(ld, item, item_p, f->sub, &p, i, m->top));
        int by_position = value_of(ld, item, "x_m") != 0;
        const char *coordinate = by_position ? "x_m" : "t_s";
        if (i == 0) tr->speed_kind = by_position ? SPEED_BY_POSITION : SPEED_BY_TIME;
        if (by_position != (tr->speed_kind == SPEED_BY_POSITION))
            return fail(ld, value_of(ld, item, coordinate), join(key_p, item_p, coordinate),
                        "%s here but %s in item 0; expected every item in t_s or every item "
                        "in x_m", coordinate, by_position ? "t_s" : "x_m");
        if (speed_problem(tr, by_position, by_position ? p.s_m : p.t_s, p.v_m_s, "item", &column,
                          problem)) {
            const char *key = column == 0 ? coordinate : "v_m_s";
            return fail(ld, value_of(ld, item, key), join(key_p, item_p, key), "%s", problem);
        }
        speed_store(tr, by_position, by_position ? p.s_m : p.t_s, p.v_m_s);
    }
    if (n >= 2) return TTBI_OK;
    return fail(ld, list, path, "1 item; expected at least 2 items");
}

/* ∫ dx / v over dx_m with v linear from v0 to v1 in x: dx ln(v1/v0) / (v1 − v0). */
static double time_over_m(double dx_m, double v0, double v1)
{
    double r = (v1 - v0) / v0;
    return fabs(r) < 1e-6 ? dx_m / v0 * (1.0 - r / 2.0 + r * r / 3.0) : dx_m * log1p(r) / (v1 - v0);
}

/* The coordinate a table gives: s (x − start_x_m) or t. */
static double knot_u(const case_speed_point *p, int by_position)
{
    return by_position ? p->s_m : p->t_s;
}

/* The knots from the start (u = 0; the table's first speed held before its first row), then
 * the other coordinate of each: s by the trapezoid (exact for v linear in t) or t by
 * time_over_m (exact for v linear in x). */
static void speed_knots(case_train *tr)
{
    case_speed_point *p = tr->speed_points;
    int by_position = tr->speed_kind == SPEED_BY_POSITION, n = tr->n_speed_points, j = 0;
    if (n < 1) return; /* speed_rows reads at least 2 rows */
    while (j < n && knot_u(&p[j], by_position) <= 0.0) j++; /* the first row after the start */
    double v0 = p[j == n ? n - 1 : 0].v_m_s;
    if (j > 0 && j < n) {
        double u0 = knot_u(&p[j - 1], by_position), u1 = knot_u(&p[j], by_position);
        v0 = p[j - 1].v_m_s + (p[j].v_m_s - p[j - 1].v_m_s) * (0.0 - u0) / (u1 - u0);
    }
    memmove(p + 1, p + j, (size_t)(n - j) * sizeof *p);
    p[0] = (case_speed_point){.t_s = 0.0, .s_m = 0.0, .v_m_s = v0};
    tr->n_speed_points = n = n - j + 1;
    for (int k = 1; k < n; k++) {
        if (by_position)
            p[k].t_s = p[k - 1].t_s + time_over_m(p[k].s_m - p[k - 1].s_m, p[k - 1].v_m_s,
                                                   p[k].v_m_s);
        else
            p[k].s_m = p[k - 1].s_m + 0.5 * (p[k - 1].v_m_s + p[k].v_m_s) * (p[k].t_s - p[k - 1].t_s);
    }
    tr->speed_m_s = v0;
}

/* ---- the rules ---------------------------------------------------------------------------- */

typedef ttbi_status (*table_rows)(case_train *tr, csv_table *t, ttbi_error *err);

/* The table of key (its path already read into file), read row by row. */
static ttbi_status read_table(const map_read *m, const char *key, const char *file,
                              table_rows rows)
{
    char path[PATH_LEN], reason[256];
    FILE *fp = fopen(file, "r");
    if (fp == NULL) {
        if (strerror_r(errno, reason, sizeof reason) != 0) snprintf(reason, sizeof reason, "?");
        return fail(m->ld, value_of(m->ld, m->map, key), join(path, m->path, key),
                    "cannot open '%s': %s; expected a readable CSV table", file, reason);
    }
    csv_table t;
    ttbi_status status = csv_table_open(&t, fp, file, m->ld->err);
    if (status == TTBI_OK) status = rows(m->dest, &t, m->ld->err);
    csv_table_close(&t);
    fclose(fp);
    return status;
}

static int given(const map_read *m, const char *key)
{
    return value_of(m->ld, m->map, key) != 0;
}

/* Key refused beside the other one given. */
static ttbi_status refuse_with(const map_read *m, const char *key, const char *other,
                               const char *why)
{
    char path[PATH_LEN];
    return fail(m->ld, value_of(m->ld, m->map, key), join(path, m->path, key), "not allowed "
                "with '%s': %s", other, why);
}

/* vehicle_types and consist, or axles, or axles_file (read here). */
static ttbi_status train_source(const map_read *m)
{
    case_train *tr = m->dest;
    int axles = given(m, "axles") || given(m, "axles_file");
    const char *axle_key = given(m, "axles") ? "axles" : "axles_file";
    const char *const vehicle_keys[] = {"vehicle_types", "consist"};
    char path[PATH_LEN];
    for (int i = 0; i < 2; i++) {
        if (axles && given(m, vehicle_keys[i]))
            return refuse_with(m, vehicle_keys[i], axle_key, "an axle list replaces "
                               "vehicle_types and consist; expected one of the two trains");
        if (!axles && !given(m, vehicle_keys[i]))
            return fail(m->ld, m->map, m->path, "missing required key '%s' (%s), or 'axles' or "
                        "'axles_file' (the train as its axles)", vehicle_keys[i],
                        i == 0 ? "vehicle types" : "consist {type, count}, front first");
    }
    if (given(m, "axles") && tr->n_axles == 0)
        return fail(m->ld, value_of(m->ld, m->map, "axles"), join(path, m->path, "axles"),
                    "empty list; expected at least one axle {x_m, load_N}");
    if (given(m, "axles_file")) return read_table(m, "axles_file", tr->axles_file, axle_rows);
    return TTBI_OK;
}

/* speed_m_s/speed_km_h with acceleration_m_s2 or not, or speed_profile_file (read here), or
 * speed_profile (its items read already by read_speed_profile). */
static ttbi_status train_speed(const map_read *m)
{
    case_train *tr = m->dest;
    const char *speed_key = given(m, "speed_m_s") ? "speed_m_s" : "speed_km_h";
    const char *key = given(m, "speed_profile_file") ? "speed_profile_file"
                      : given(m, "speed_profile") ? "speed_profile" : "acceleration_m_s2";
    int node = value_of(m->ld, m->map, key);
    if (strcmp(key, "speed_profile") != 0) {
        tr->speed_kind = SPEED_CONSTANT;
        tr->n_speed_points = 0;
    }
    if (node == 0) return TTBI_OK;
    tr->speed_line = yaml_tree_line(&m->ld->tree, node);
    tr->speed_column = yaml_tree_column(&m->ld->tree, node);
    const char *origin = yaml_tree_origin(&m->ld->tree, node);
    tr->speed_origin[0] = '\0';
    if (origin != NULL)
        snprintf(tr->speed_origin, sizeof tr->speed_origin, YAML_OVERRIDE_ORIGIN " %s", origin);
    if (strcmp(key, "acceleration_m_s2") == 0) {
        if (tr->acceleration_m_s2 != 0.0) tr->speed_kind = SPEED_ACCELERATION;
        return TTBI_OK;
    }
    if (given(m, speed_key))
        return refuse_with(m, speed_key, key, "the profile gives the speed; expected one or the other");
    if (given(m, "acceleration_m_s2"))
        return refuse_with(m, "acceleration_m_s2", key, "the profile gives the speed; expected one or the other");
    if (strcmp(key, "speed_profile_file") == 0)
        TRY(read_table(m, key, tr->speed_profile_file, speed_rows));
    speed_knots(tr);
    return TTBI_OK;
}

ttbi_status validate_train_traffic(const map_read *m)
{
    const case_train *tr = m->dest;
    TRY(train_source(m));
    if (tr->n_axles == 0) TRY(validate_train(m));
    return train_speed(m);
}
