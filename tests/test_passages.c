/*
 * test_passages.c — the passage runner of the library (README "Monitoring: the passage
 * runner"): a synthetic campaign of 60 passages over a short beam crossed by a 4-axle train
 * (moving forces) — axle loads ±10 %, 60–90 km/h, −15…+35 °C acting on bridge.stiffness_factor
 * by a known bilinear law, 3 % noise on the record, a 5 % stiffness loss from passage 45 on.
 * The records are made by the library's own runs at the true stiffness; the campaign fits them
 * back through ttbi_campaign alone (the host keeps no file but the state file).
 */
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "assert_close.h"
#include "assert_ok.h"
#include "cli_run.h"
#include "fit/campaign_state.h"
#include "scratch_dir.h"
#include "text_file.h"
#include "ttbi.h"

enum { N_PASSAGES = 60, N_REFERENCE = 25, LOSS_FROM = 45, N_AXLES = 4, N_COLUMNS = 2,
       SAVE_AFTER = 30, SAVE_IN_REFERENCE = 10 };

static const char beam_yaml[] =
    "name: monitored-beam\n"
    "bridge:\n"
    "  girder: {E_Pa: 2.87e9, density_kg_m3: 2303}\n"
    "  spans_m: [20.0]\n"
    "  sections: [{x_m: 0, area_m2: 1.0, inertia_m4: 2.9}]\n"
    "  element_length_m: 1.0\n"
    "  supports: [{x_m: 0, fix: [u, v]}, {x_m: 20, fix: [v]}]\n"
    "  damping: {kind: rayleigh, ratio: 0.02}\n"
    "train:\n"
    "  axles: [{x_m: 0, load_N: 1.5e5}, {x_m: 2.5, load_N: 1.5e5}, {x_m: 15.0, load_N: 1.5e5},\n"
    "          {x_m: 17.5, load_N: 1.5e5}]\n"
    "  speed_km_h: 75\n"
    "  start_x_m: 0.0\n"
    "solver: {dt_s: 2.0e-3, past_bridge_m: 0.0}\n"
    "outputs:\n"
    "  probes:\n"
    "    - {name: mid_disp, kind: bridge, x_m: 10.0, quantity: displacement}\n"
    "    - {name: quarter_disp, kind: bridge, x_m: 5.0, quantity: displacement}\n";

static const double axle_x_m[N_AXLES] = {0.0, 2.5, 15.0, 17.5};
static const char *const columns[N_COLUMNS] = {"mid_disp_m", "quarter_disp_m"};

/* The true law: stiffer in the cold, and stiffer still below 0 °C (frozen ballast). */
static double true_stiffness(double T_C, int passage)
{
    double s = 1.0 - 0.002 * (T_C - 10.0) - 0.006 * fmin(T_C, 0.0);
    return passage >= LOSS_FROM ? 0.95 * s : s;
}

typedef struct {
    double temperature_C, speed_m_s, load_N[N_AXLES], stiffness;
    size_t n_samples;
    double *t_s, *values;
    ttbi_record record;
} passage_data;

static passage_data passages[N_PASSAGES];

typedef struct {
    passage_data *p;
    size_t capacity;
} collector;

static int keep(void *user, double t_s, const double *values, size_t n_values)
{
    collector *c = user;
    passage_data *p = c->p;
    if (p->n_samples == c->capacity || n_values < N_COLUMNS) return 1;
    p->t_s[p->n_samples] = t_s;
    for (size_t k = 0; k < N_COLUMNS; k++) p->values[p->n_samples * N_COLUMNS + k] = values[k];
    p->n_samples++;
    return 0;
}

/* Passage i's record: a run at its true stiffness, axles and speed, plus 3 % noise (σ = 3 % of
 * each column's peak). */
static void make_record(passage_data *p, gsl_rng *rng)
{
    char texts[2 + 2 * N_AXLES][96];
    const char *ov[2 + 2 * N_AXLES];
    size_t n = 0;
    snprintf(texts[n], sizeof texts[n], "bridge.stiffness_factor=%.17g", p->stiffness);
    ov[n] = texts[n], n++;
    snprintf(texts[n], sizeof texts[n], "train.speed_m_s=%.17g", p->speed_m_s);
    ov[n] = texts[n], n++;
    for (size_t a = 0; a < N_AXLES; a++) {
        snprintf(texts[n], sizeof texts[n], "train.axles.%zu.load_N=%.17g", a, p->load_N[a]);
        ov[n] = texts[n], n++;
    }
    ttbi_error err;
    ttbi_case *c = NULL;
    ttbi_sim *sim = NULL;
    assert_ok(ttbi_case_load_buffer(beam_yaml, sizeof beam_yaml - 1, "beam", ov, n, &c, &err), &err);
    assert_ok(ttbi_sim_create(c, &sim, &err), &err);
    ttbi_stats st = {.size = sizeof st};
    assert_ok(ttbi_sim_stats(sim, &st, &err), &err);
    collector col = {.p = p, .capacity = (size_t)st.n_steps_planned + 2};
    p->t_s = malloc(col.capacity * sizeof *p->t_s);
    p->values = malloc(col.capacity * N_COLUMNS * sizeof *p->values);
    assert_non_null(p->t_s);
    assert_non_null(p->values);
    assert_ok(ttbi_sim_set_observer(sim, keep, &col, &err), &err);
    assert_ok(ttbi_sim_run(sim, NULL, NULL, 0, NULL, NULL, &err), &err);
    double peak[N_COLUMNS] = {0};
    for (size_t j = 0; j < p->n_samples; j++)
        for (size_t k = 0; k < N_COLUMNS; k++)
            peak[k] = fmax(peak[k], fabs(p->values[j * N_COLUMNS + k]));
    for (size_t j = 0; j < p->n_samples; j++)
        for (size_t k = 0; k < N_COLUMNS; k++)
            p->values[j * N_COLUMNS + k] += gsl_ran_gaussian(rng, 0.03 * peak[k]);
    p->record = (ttbi_record){.name = "synthetic", .n_columns = N_COLUMNS,
                              .n_samples = p->n_samples, .columns = columns, .t_s = p->t_s,
                              .values = p->values};
    ttbi_sim_free(sim);
    ttbi_case_free(c);
}

static int setup(void **state)
{
    if (scratch_dir_create(state) != 0) return -1;
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 20261218);
    for (int i = 0; i < N_PASSAGES; i++) {
        passage_data *p = &passages[i];
        p->temperature_C = -15.0 + 50.0 * gsl_rng_uniform(rng);
        p->speed_m_s = (60.0 + 30.0 * gsl_rng_uniform(rng)) / 3.6;
        for (size_t a = 0; a < N_AXLES; a++)
            p->load_N[a] = 1.5e5 * (0.9 + 0.2 * gsl_rng_uniform(rng));
        p->stiffness = true_stiffness(p->temperature_C, i + 1);
        make_record(p, rng);
    }
    gsl_rng_free(rng);
    return 0;
}

static int teardown(void **state)
{
    for (int i = 0; i < N_PASSAGES; i++) {
        free(passages[i].t_s);
        free(passages[i].values);
    }
    return scratch_dir_remove(state);
}

static const ttbi_fit_key stiffness_key = {.key = "bridge.stiffness_factor", .lo = 0.5,
                                           .hi = 2.0};

static ttbi_campaign_spec spec_of(int cold_start)
{
    return (ttbi_campaign_spec){.size = sizeof(ttbi_campaign_spec), .case_path = "beam",
                                .case_yaml = beam_yaml, .case_yaml_len = sizeof beam_yaml - 1,
                                .keys = &stiffness_key, .n_keys = 1,
                                .n_reference = N_REFERENCE, .cold_start = cold_start, .jobs = 1};
}

static ttbi_passage passage_of(int i)
{
    const passage_data *p = &passages[i];
    return (ttbi_passage){.size = sizeof(ttbi_passage), .id = "synthetic", .time = i,
                          .temperature_C = p->temperature_C, .n_axles = N_AXLES,
                          .axle_x_m = axle_x_m, .axle_load_N = p->load_N,
                          .speed_m_s = p->speed_m_s, .record = &p->record};
}

static void add(ttbi_campaign *c, int i, ttbi_passage_result *r)
{
    ttbi_passage in = passage_of(i);
    *r = (ttbi_passage_result){.size = sizeof *r};
    ttbi_error err;
    assert_ok(ttbi_campaign_add_passage(c, &in, r, &err), &err);
}

static ttbi_passage_result warm[N_PASSAGES];

static void campaign_follows_the_stiffness_and_alarms_on_the_loss(void **state)
{
    (void)state;
    ttbi_error err;
    ttbi_campaign *c = NULL;
    ttbi_campaign_spec spec = spec_of(0);
    assert_ok(ttbi_campaign_create(&spec, &c, &err), &err);
    char path[512], early[512];
    snprintf(path, sizeof path, "%s/campaign.state", scratch_dir());
    snprintf(early, sizeof early, "%s/reference.state", scratch_dir());
    long runs = 0, runs_after_first = 0;
    double worst = 0.0;
    for (int i = 0; i < N_PASSAGES; i++) {
        add(c, i, &warm[i]);
        assert_int_equal(warm[i].index, i + 1);
        double rel = warm[i].fitted[0].value / passages[i].stiffness - 1.0;
        worst = fmax(worst, fabs(rel));
        assert_close(warm[i].fitted[0].value, passages[i].stiffness, 0.01, 0.0);
        runs += warm[i].runs;
        if (i > 0) runs_after_first += warm[i].runs;
        assert_int_equal(warm[i].charted, i + 1 > N_REFERENCE);
        if (i + 1 < LOSS_FROM) assert_int_equal(warm[i].first_alarm, 0);
        if (i + 1 == SAVE_AFTER) assert_ok(ttbi_campaign_save(c, path, &err), &err);
        if (i + 1 == SAVE_IN_REFERENCE) assert_ok(ttbi_campaign_save(c, early, &err), &err);
    }
    size_t first = 0;
    int now = 0;
    assert_ok(ttbi_campaign_alarm(c, &first, &now, &err), &err);
    print_message("warm start: %ld runs in all, %.2f per passage after the first; worst fitted "
                  "stiffness %.3f %% from its truth; first alarm at passage %zu (w %.3f, limit "
                  "%.3f, z %.1f)\n", runs, (double)runs_after_first / (N_PASSAGES - 1),
                  100 * worst, first, warm[first ? first - 1 : 0].ewma[0],
                  warm[first ? first - 1 : 0].limit[0], warm[first ? first - 1 : 0].z[0]);
    assert_true(first >= LOSS_FROM && first <= LOSS_FROM + 2);
    assert_int_equal(warm[N_PASSAGES - 1].first_alarm, first);
    assert_int_equal(now, 1);
    assert_int_equal(ttbi_campaign_passage_count(c), N_PASSAGES);
    /* the reference period's law is the truth's: 1.02 − 0.002 T − 0.006 min(T, 0) */
    ttbi_campaign_trend t = {.size = sizeof t};
    assert_ok(ttbi_campaign_trend_of(c, 0, &t, &err), &err);
    const double truth[3] = {1.02, -0.002, -0.006};
    print_message("law %s: a %.5f ± %.5f, b %.6f ± %.6f, c %.6f ± %.6f; sigma_ref %.5f; "
                  "limit %.3f\n", t.law, t.coefficient[0], t.standard_error[0],
                  t.coefficient[1], t.standard_error[1], t.coefficient[2], t.standard_error[2],
                  t.sigma_ref, t.limit);
    assert_string_equal(t.law, "bilinear");
    for (int k = 0; k < 3; k++)
        assert_close(t.coefficient[k], truth[k], 0.0, 4.0 * t.standard_error[k]);
    assert_int_equal(t.first_alarm, first);
    ttbi_campaign_free(c);

    /* restart: the state after passage 30, restored into a new handle, continues bit for bit */
    ttbi_campaign *r = NULL;
    assert_ok(ttbi_campaign_restore(path, &spec, &r, &err), &err);
    assert_int_equal(ttbi_campaign_passage_count(r), SAVE_AFTER);
    for (int i = SAVE_AFTER; i < N_PASSAGES; i++) {
        ttbi_passage_result again;
        add(r, i, &again);
        assert_memory_equal(&again, &warm[i], sizeof again);
    }
    assert_ok(ttbi_campaign_alarm(r, &first, &now, &err), &err);
    assert_int_equal(first, warm[N_PASSAGES - 1].first_alarm);
    ttbi_campaign_free(r);

    /* a state saved inside the reference period: the law fitted at its end is the same */
    assert_ok(ttbi_campaign_restore(early, &spec, &r, &err), &err);
    for (int i = SAVE_IN_REFERENCE; i < SAVE_AFTER; i++) {
        ttbi_passage_result again;
        add(r, i, &again);
        assert_memory_equal(&again, &warm[i], sizeof again);
    }
    ttbi_campaign_free(r);

    /* a state of another spec is refused at its line */
    ttbi_campaign_spec other = spec;
    other.n_reference = N_REFERENCE + 1;
    r = (ttbi_campaign *)&err;
    assert_int_equal(ttbi_campaign_restore(path, &other, &r, &err), TTBI_ERR_INPUT);
    assert_null(r);
    assert_int_equal(err.line, 4);
    assert_non_null(strstr(err.message, "reference period"));
    unlink(early); /* path: the next test starts from it */
}

/* The same fits charted without temperature compensation (the constant law): the reference
 * scatter is the temperature's swing (σ_ref 5.8 % of the key), and the 5 % loss is lost in it
 * (this campaign's chart first leaves its limits at passage 51, six after the loss). */
static void without_compensation_the_loss_is_missed(void **state)
{
    (void)state;
    double T[N_PASSAGES], y[N_PASSAGES];
    for (int i = 0; i < N_PASSAGES; i++) {
        T[i] = passages[i].temperature_C;
        y[i] = warm[i].fitted[0].value;
    }
    campaign_state s;
    ttbi_error err;
    assert_ok(campaign_state_start(&s, T, y, N_REFERENCE, TEMPERATURE_LAW_CONSTANT,
                               ALARM_CHART_LAMBDA, ALARM_CHART_ARL0_PASSAGES, &err), &err);
    passage_trend t = {0};
    for (int i = N_REFERENCE; i < N_PASSAGES; i++)
        assert_ok(campaign_state_add(&s, T[i], y[i], &t, &err), &err);
    print_message("without compensation: sigma_ref %.4f; first alarm %zu\n",
                  s.regression.sigma_ref, t.first_alarm);
    /* no false alarm before the loss, but none within 3 passages of it either: a miss */
    assert_true(t.first_alarm == 0 || t.first_alarm > LOSS_FROM + 2);
}

/* Passages 31–60 fitted four at a time on threads by ttbi_campaign_fit (the law's starts do not
 * depend on one another) from the state saved after passage 30, recorded in order: the same
 * results, bit for bit, as ttbi_campaign_add_passage of each in turn (warm[]).  During the
 * reference period a fit made ahead of its turn started from the wrong place: refused. */
typedef struct {
    const ttbi_campaign *c;
    int first, step;
    ttbi_passage_result *out;
    ttbi_status status;
} fit_thread;

static void *fit_every_step(void *user)
{
    fit_thread *t = user;
    ttbi_error err;
    for (int i = t->first; i < N_PASSAGES && t->status == TTBI_OK; i += t->step) {
        ttbi_passage p = passage_of(i);
        t->out[i] = (ttbi_passage_result){.size = sizeof t->out[i]};
        t->status = ttbi_campaign_fit(t->c, &p, 1, &t->out[i], &err);
    }
    return NULL;
}

static void fits_at_once_are_recorded_as_in_turn(void **state)
{
    (void)state;
    enum { N_THREADS = 4 };
    char path[512];
    snprintf(path, sizeof path, "%s/campaign.state", scratch_dir());
    ttbi_error err;
    ttbi_campaign *c = NULL;
    ttbi_campaign_spec spec = spec_of(0);
    assert_ok(ttbi_campaign_restore(path, &spec, &c, &err), &err);
    assert_int_equal(ttbi_campaign_fits_independent(c), 1);
    static ttbi_passage_result at_once[N_PASSAGES];
    fit_thread t[N_THREADS];
    pthread_t threads[N_THREADS];
    for (int k = 0; k < N_THREADS; k++) {
        t[k] = (fit_thread){.c = c, .first = SAVE_AFTER + k, .step = N_THREADS, .out = at_once};
        assert_int_equal(pthread_create(&threads[k], NULL, fit_every_step, &t[k]), 0);
    }
    for (int k = 0; k < N_THREADS; k++) {
        pthread_join(threads[k], NULL);
        assert_int_equal(t[k].status, TTBI_OK);
    }
    for (int i = SAVE_AFTER; i < N_PASSAGES; i++) {
        ttbi_passage p = passage_of(i);
        assert_int_equal(at_once[i].charted, 0);
        assert_ok(ttbi_campaign_record(c, &p, &at_once[i], &err), &err);
        assert_memory_equal(&at_once[i], &warm[i], sizeof at_once[i]);
    }
    ttbi_campaign_free(c);

    /* in the reference period the second passage starts from the first's fit */
    assert_ok(ttbi_campaign_create(&spec, &c, &err), &err);
    assert_int_equal(ttbi_campaign_fits_independent(c), 0);
    ttbi_passage first = passage_of(0), second = passage_of(1);
    ttbi_passage_result r1 = {.size = sizeof r1}, r2 = {.size = sizeof r2};
    assert_ok(ttbi_campaign_fit(c, &first, 0, &r1, &err), &err);
    assert_ok(ttbi_campaign_fit(c, &second, 0, &r2, &err), &err);
    assert_ok(ttbi_campaign_record(c, &first, &r1, &err), &err);
    assert_memory_equal(&r1, &warm[0], sizeof r1);
    assert_int_equal(ttbi_campaign_record(c, &second, &r2, &err), TTBI_ERR_INPUT);
    assert_non_null(strstr(err.message, "passage 2 (synthetic): its fit started"));
    assert_int_equal(ttbi_campaign_passage_count(c), 1);
    ttbi_campaign_free(c);
}

/* Passages 31–60 from the state saved after passage 30, started three ways: cold (the case's
 * 1.0), from the previous passage's fitted value, and from the law's ŷ(T) (the campaign's
 * default, warm[]).  All three fit the same values to the fit's precision; the runs of each are
 * reported, and the law's start takes fewer in all than the cold one. */
static void three_starts_fit_the_same_values(void **state)
{
    (void)state;
    char path[512];
    snprintf(path, sizeof path, "%s/campaign.state", scratch_dir());
    long runs[3] = {0, 0, 0}; /* cold, previous, law */
    for (int mode = 0; mode < 2; mode++) {
        ttbi_error err;
        ttbi_campaign *c = NULL;
        ttbi_campaign_spec spec = spec_of(mode == 0);
        spec.previous_start = mode == 1;
        assert_ok(ttbi_campaign_restore(path, &spec, &c, &err), &err);
        for (int i = SAVE_AFTER; i < N_PASSAGES; i++) {
            ttbi_passage_result r;
            add(c, i, &r);
            runs[mode] += r.runs;
            assert_close(r.fitted[0].value, warm[i].fitted[0].value, 1e-4, 0.0);
        }
        ttbi_campaign_free(c);
    }
    for (int i = SAVE_AFTER; i < N_PASSAGES; i++) runs[2] += warm[i].runs;
    print_message("runs over passages 31-60: cold start %ld (%.2f per passage), previous "
                  "passage's values %ld (%.2f), the law's prediction %ld (%.2f)\n", runs[0],
                  (double)runs[0] / 30.0, runs[1], (double)runs[1] / 30.0, runs[2],
                  (double)runs[2] / 30.0);
    assert_true(runs[2] < runs[0]);
    unlink(path);
}

/* A stress probe's history, kept by the observer (the fatigue case's third probe). */
typedef struct {
    double *x;
    size_t n, capacity;
} stress_history;

static int keep_stress(void *user, double t_s, const double *values, size_t n_values)
{
    (void)t_s;
    stress_history *h = user;
    if (h->n == h->capacity || n_values < 3) return 1;
    h->x[h->n++] = values[2];
    return 0;
}

/* With a fatigue block in the base case, a passage's damage at its fitted stiffness: the same as
 * the rainflow count of the stress history of a run at that stiffness and Miner's sum on the
 * block's EN 1993-1-9 curve, worked out here; NaN without a fatigue block. */
static void a_passage_with_fatigue_has_its_damage(void **state)
{
    (void)state;
    static const char fatigue_block[] =
        "    - {name: mid_stress, kind: bridge, x_m: 10.0, quantity: stress, y_m: 1.0}\n"
        "fatigue: {probes: [mid_stress], detail_category_MPa: 0.5}\n";
    char yaml[sizeof beam_yaml + sizeof fatigue_block];
    snprintf(yaml, sizeof yaml, "%s%s", beam_yaml, fatigue_block);
    ttbi_error err;
    ttbi_campaign *c = NULL;
    ttbi_campaign_spec spec = spec_of(0);
    spec.case_yaml = yaml;
    spec.case_yaml_len = strlen(yaml);
    assert_ok(ttbi_campaign_create(&spec, &c, &err), &err);
    ttbi_passage in = {.size = sizeof in, .temperature_C = passages[0].temperature_C,
                       .record = &passages[0].record};
    ttbi_passage_result r = {.size = sizeof r};
    assert_ok(ttbi_campaign_add_passage(c, &in, &r, &err), &err);
    ttbi_campaign_free(c);

    char set[64];
    snprintf(set, sizeof set, "bridge.stiffness_factor=%.17g", r.fitted[0].value);
    const char *sets[] = {set};
    ttbi_case *cs = NULL;
    ttbi_sim *sim = NULL;
    assert_ok(ttbi_case_load_buffer(yaml, strlen(yaml), "fatigue", sets, 1, &cs, &err), &err);
    assert_ok(ttbi_sim_create(cs, &sim, &err), &err);
    ttbi_stats st = {.size = sizeof st};
    assert_ok(ttbi_sim_stats(sim, &st, &err), &err);
    stress_history h = {.capacity = (size_t)st.n_steps_planned + 2};
    h.x = malloc(h.capacity * sizeof *h.x);
    assert_non_null(h.x);
    assert_ok(ttbi_sim_set_observer(sim, keep_stress, &h, &err), &err);
    assert_ok(ttbi_sim_run(sim, NULL, NULL, 0, NULL, NULL, &err), &err);
    ttbi_sim_free(sim);
    ttbi_case_free(cs);
    size_t n_cycles = 0;
    assert_ok(ttbi_rainflow(h.x, h.n, 0, NULL, 0, &n_cycles, &err), &err);
    ttbi_cycle *cycles = malloc((n_cycles + 1) * sizeof *cycles);
    assert_non_null(cycles);
    assert_ok(ttbi_rainflow(h.x, h.n, 0, cycles, n_cycles, &n_cycles, &err), &err);
    ttbi_sn_curve curve;
    assert_ok(ttbi_sn_curve_en1993(0.5, 1.0, 1.0, &curve, &err), &err);
    double expected = 0.0;
    assert_ok(ttbi_miner_damage(&curve, cycles, n_cycles, &expected, &err), &err);
    free(cycles);
    free(h.x);
    print_message("damage of a passage at stiffness %.5f: %.6g (rainflow and Miner here: %.6g)\n",
                  r.fitted[0].value, r.damage, expected);
    assert_true(expected > 0.0);
    assert_close(r.damage, expected, 1e-9, 0.0);
    assert_true(isnan(warm[0].damage)); /* the base case without a fatigue block */
}

static void too_short_a_reference_period_is_refused(void **state)
{
    (void)state;
    ttbi_error err;
    ttbi_campaign *c = (ttbi_campaign *)&err;
    ttbi_campaign_spec spec = spec_of(0);
    spec.n_reference = 9;
    assert_int_equal(ttbi_campaign_create(&spec, &c, &err), TTBI_ERR_INPUT);
    assert_null(c);
    assert_non_null(strstr(err.message, "needs at least 10"));
    spec.n_reference = N_REFERENCE;
    spec.temperature_law = TTBI_TEMPERATURE_LAW_BILINEAR;
    spec.n_reference = 9;
    assert_int_equal(ttbi_campaign_create(&spec, &c, &err), TTBI_ERR_INPUT);
}

/* A passage whose train has other axles than the base case's (six, not four): its axles replace
 * the train; the record, made from a case written with those six axles at stiffness 0.9, is
 * fitted back. */
static void a_passage_with_another_train(void **state)
{
    (void)state;
    static const char six_axles[] =
        "train:\n"
        "  axles: [{x_m: 0, load_N: 2.0e5}, {x_m: 1.8, load_N: 2.0e5}, {x_m: 3.6, load_N: 2.0e5},\n"
        "          {x_m: 12.0, load_N: 1.2e5}, {x_m: 13.8, load_N: 1.2e5}, {x_m: 15.6, load_N: 1.2e5}]\n";
    char yaml[sizeof beam_yaml + sizeof six_axles];
    const char *train = strstr(beam_yaml, "train:\n"), *speed = strstr(beam_yaml, "  speed_km_h");
    snprintf(yaml, sizeof yaml, "%.*s%s%s", (int)(train - beam_yaml), beam_yaml, six_axles, speed);
    passage_data p = {.temperature_C = 10.0, .speed_m_s = 22.0, .stiffness = 0.9};
    const char *sets[] = {"bridge.stiffness_factor=0.9", "train.speed_m_s=22"};
    ttbi_error err;
    ttbi_case *cs = NULL;
    ttbi_sim *sim = NULL;
    assert_ok(ttbi_case_load_buffer(yaml, strlen(yaml), "six", sets, 2, &cs, &err), &err);
    assert_ok(ttbi_sim_create(cs, &sim, &err), &err);
    ttbi_stats st = {.size = sizeof st};
    assert_ok(ttbi_sim_stats(sim, &st, &err), &err);
    collector col = {.p = &p, .capacity = (size_t)st.n_steps_planned + 2};
    p.t_s = malloc(col.capacity * sizeof *p.t_s);
    p.values = malloc(col.capacity * N_COLUMNS * sizeof *p.values);
    assert_non_null(p.t_s);
    assert_non_null(p.values);
    assert_ok(ttbi_sim_set_observer(sim, keep, &col, &err), &err);
    assert_ok(ttbi_sim_run(sim, NULL, NULL, 0, NULL, NULL, &err), &err);
    ttbi_sim_free(sim);
    ttbi_case_free(cs);
    p.record = (ttbi_record){.n_columns = N_COLUMNS, .n_samples = p.n_samples,
                             .columns = columns, .t_s = p.t_s, .values = p.values};
    const double x_m[] = {0, 1.8, 3.6, 12.0, 13.8, 15.6}, load_N[] = {2e5, 2e5, 2e5, 1.2e5,
                                                                       1.2e5, 1.2e5};
    ttbi_campaign *c = NULL;
    ttbi_campaign_spec spec = spec_of(0);
    assert_ok(ttbi_campaign_create(&spec, &c, &err), &err);
    ttbi_passage in = {.size = sizeof in, .temperature_C = 10.0, .n_axles = 6, .axle_x_m = x_m,
                       .axle_load_N = load_N, .speed_m_s = 22.0, .record = &p.record};
    ttbi_passage_result r = {.size = sizeof r};
    assert_ok(ttbi_campaign_add_passage(c, &in, &r, &err), &err);
    assert_close(r.fitted[0].value, 0.9, 1e-4, 0.0); /* a noiseless record */
    assert_close(r.measured_peak[0], r.fitted_peak[0], 1e-4, 0.0);
    /* an axle list the case loader refuses (not sorted) is reported, the campaign unchanged */
    const double unsorted[] = {0, 3.6, 1.8, 12.0, 13.8, 15.6};
    in.axle_x_m = unsorted;
    assert_int_equal(ttbi_campaign_add_passage(c, &in, &r, &err), TTBI_ERR_INPUT);
    assert_non_null(strstr(err.message, "not sorted"));
    assert_int_equal(ttbi_campaign_passage_count(c), 1);
    ttbi_campaign_free(c);
    free(p.t_s);
    free(p.values);
}

/* ---- the command: the shipped campaign, bad input, a failing passage ---------------------- */

static int run_command(const char *args)
{
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "%s passages %s 2>/dev/null", cli_binary(), args);
    int status = system(cmd);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}


static void the_shipped_campaign_by_the_command(void **state)
{
    (void)state;
    char args[1024], path[1024], header[4096], line[4096], truth[256];
    snprintf(args, sizeof args, "cases/monitoring/campaign.yaml -o %s/cli", scratch_dir());
    assert_int_equal(run_command(args), 0);
    snprintf(path, sizeof path, "%s/cli/passages.csv", scratch_dir());
    FILE *f = fopen(path, "r"), *t = fopen("cases/monitoring/truth.csv", "r");
    assert_non_null(f);
    assert_non_null(t);
    assert_non_null(fgets(header, sizeof header, f));
    assert_non_null(fgets(truth, sizeof truth, t));
    int n = 0;
    while (fgets(line, sizeof line, f) && fgets(truth, sizeof truth, t)) {
        n++;
        assert_close(csv_column_value(header, line, "bridge.stiffness_factor"),
                     strtod(strchr(truth, ',') + 1, NULL), 0.01, 0.0);
        assert_close(csv_column_value(header, line, "first_alarm"), n < LOSS_FROM ? 0 : LOSS_FROM, 0, 0);
        /* the record's one column: its peaks and their ratio, measured / predicted */
        double measured = csv_column_value(header, line, "measured_peak_mid_disp_m");
        assert_close(csv_column_value(header, line, "peak_ratio_mid_disp_m"),
                     measured / csv_column_value(header, line, "predicted_peak_mid_disp_m"), 1e-9, 0.0);
    }
    assert_int_equal(n, N_PASSAGES);
    fclose(f);
    fclose(t);
    snprintf(path, sizeof path, "%s/cli/trend.yaml", scratch_dir());
    f = fopen(path, "r");
    assert_non_null(f);
    int found = 0;
    while (fgets(line, sizeof line, f)) found |= !strcmp(line, "first_alarm_id: \"045\"\n");
    fclose(f);
    assert_true(found);
    /* -j 2: each fit's runs two at once, the same results byte for byte */
    snprintf(args, sizeof args, "cases/monitoring/campaign.yaml -o %s/cli-j2 -j 2", scratch_dir());
    assert_int_equal(run_command(args), 0);
    static char one[1 << 16], two[1 << 16];
    snprintf(path, sizeof path, "%s/cli/passages.csv", scratch_dir());
    assert_int_equal(cli_read_file(path, one, sizeof one), 0);
    snprintf(path, sizeof path, "%s/cli-j2/passages.csv", scratch_dir());
    assert_int_equal(cli_read_file(path, two, sizeof two), 0);
    assert_string_equal(one, two);
    snprintf(args, sizeof args, "cases/monitoring/campaign.yaml -o %s/cli-j0 -j 0", scratch_dir());
    assert_int_equal(run_command(args), 2);
}


/* The same campaign on three MPI ranks, and resumed: a campaign file of the shipped case whose
 * index first has 30 passages (the reference period and 5 more) run without --mpi, then all
 * 60 run on three ranks into the same directory (the first 30 skipped): passages.csv,
 * trend.yaml (but its first line, the campaign's name) and the state are byte for byte those of
 * one run of 1–60 passage after the other (the_shipped_campaign_by_the_command's cli/). */
static void assert_same_files(const char *a, const char *b, const char *name, int from_line)
{
    static char one[1 << 16], two[1 << 16];
    char path[1024];
    snprintf(path, sizeof path, "%s/%s/%s", scratch_dir(), a, name);
    assert_int_equal(cli_read_file(path, one, sizeof one), 0);
    snprintf(path, sizeof path, "%s/%s/%s", scratch_dir(), b, name);
    assert_int_equal(cli_read_file(path, two, sizeof two), 0);
    const char *x = one, *y = two;
    for (int line = 1; line < from_line; line++) {
        x = strchr(x, '\n') + 1;
        y = strchr(y, '\n') + 1;
    }
    assert_string_equal(x, y);
}

static void mpi_ranks_and_a_resumed_campaign(void **state)
{
    (void)state;
    char cwd[512], path[1024], text[2048], args[2048], out[16384];
    assert_non_null(getcwd(cwd, sizeof cwd));
    snprintf(args, sizeof args, "passages cases/monitoring/campaign.yaml -o %s/mpi --mpi",
             scratch_dir());
    int rc = cli_run_mpi(3, args, out, sizeof out);
    if (rc != 0) fail_msg("mpirun exit %d:\n%s", rc, out);
    assert_non_null(strstr(out, "60 passages to fit, 3 MPI ranks"));
    assert_same_files("cli", "mpi", "passages.csv", 1);
    assert_same_files("cli", "mpi", "trend.yaml", 1);
    assert_same_files("cli", "mpi", "campaign.state", 1);

    /* the index with each passage's files named from here: the shipped one's first 31 lines
     * (header and 30 passages), then all of it */
    static char shipped[1 << 16], index[1 << 17];
    assert_int_equal(cli_read_file("cases/monitoring/passages.csv", shipped, sizeof shipped), 0);
    size_t len = 0, lines = 0, cut = 0;
    for (const char *at = shipped; *at != '\0'; at++) {
        if (*at == ',' && (!strncmp(at + 1, "axles/", 6) || !strncmp(at + 1, "records/", 8)))
            len += (size_t)snprintf(index + len, sizeof index - len, ",%s/cases/monitoring/", cwd);
        else index[len++] = *at;
        if (*at == '\n' && ++lines == 31) cut = len;
    }
    index[len] = '\0';
    assert_int_equal(lines, 61);
    char saved = index[cut];
    index[cut] = '\0';
    snprintf(path, sizeof path, "%s/resumed.csv", scratch_dir());
    write_text_file(path, index);
    snprintf(path, sizeof path, "%s/resumed.yaml", scratch_dir());
    snprintf(text, sizeof text, "case: %s/cases/monitoring/beam.yaml\nfit: [{key: "
             "bridge.stiffness_factor, lo: 0.5, hi: 2.0}]\nreference_passages: 25\n"
             "temperature_law: choose\npassages: resumed.csv\n", cwd);
    write_text_file(path, text);
    snprintf(args, sizeof args, "%s -o %s/resumed", path, scratch_dir());
    assert_int_equal(run_command(args), 0);
    index[cut] = saved;
    snprintf(path, sizeof path, "%s/resumed.csv", scratch_dir());
    write_text_file(path, index);
    snprintf(args, sizeof args, "passages %s/resumed.yaml -o %s/resumed --mpi", scratch_dir(),
             scratch_dir());
    rc = cli_run_mpi(3, args, out, sizeof out);
    if (rc != 0) fail_msg("mpirun exit %d:\n%s", rc, out);
    assert_non_null(strstr(out, "30 passages to fit, 3 MPI ranks"));
    assert_same_files("cli", "resumed", "passages.csv", 1);
    assert_same_files("cli", "resumed", "trend.yaml", 2);
    assert_same_files("cli", "resumed", "campaign.state", 1);

    /* passage 040's record missing: in turn, three fits at once and three ranks, that passage
     * fails alone (exit 1) and the files are the same three times */
    static char failing[1 << 17];
    char *row = strstr(index, "\n040,"), *end = strchr(row + 1, '\n'), *last = end;
    while (last[-1] != ',') last--;
    snprintf(failing, sizeof failing, "%.*smissing.csv%s", (int)(last - index), index, end);
    snprintf(path, sizeof path, "%s/failing.csv", scratch_dir());
    write_text_file(path, failing);
    snprintf(path, sizeof path, "%s/failing.yaml", scratch_dir());
    snprintf(text, sizeof text, "case: %s/cases/monitoring/beam.yaml\nfit: [{key: "
             "bridge.stiffness_factor, lo: 0.5, hi: 2.0}]\nreference_passages: 25\n"
             "passages: failing.csv\n", cwd);
    write_text_file(path, text);
    const char *const ways[] = {"failing-j1", "failing-j3 -j 3"};
    for (int w = 0; w < 2; w++) {
        snprintf(args, sizeof args, "%s -o %s/%s", path, scratch_dir(), ways[w]);
        assert_int_equal(run_command(args), 1);
    }
    snprintf(args, sizeof args, "passages %s -o %s/failing-mpi --mpi", path, scratch_dir());
    assert_int_equal(cli_run_mpi(3, args, out, sizeof out), 1);
    assert_non_null(strstr(out, "passage 040 failed"));
    static char rows[1 << 16];
    snprintf(path, sizeof path, "%s/failing-j1/passages.csv", scratch_dir());
    assert_int_equal(cli_read_file(path, rows, sizeof rows), 0);
    assert_non_null(strstr(rows, "\n040,156,"));
    assert_non_null(strstr(strstr(rows, "\n040,"), ",failed,"));
    /* the alarm at passage 045, the campaign's 44th recorded one: trend.yaml names 045 */
    snprintf(path, sizeof path, "%s/failing-j1/trend.yaml", scratch_dir());
    assert_int_equal(cli_read_file(path, rows, sizeof rows), 0);
    assert_non_null(strstr(rows, "\nfirst_alarm: 44\nfirst_alarm_id: \"045\"\n"));
    /* its figure, the failed passage a gap (passages.gp tells the reference period by KEY_law) */
    char err[4096], dir[1024];
    snprintf(dir, sizeof dir, "%s/failing-j1", scratch_dir());
    snprintf(args, sizeof args, "plot %s", dir);
    assert_int_equal(cli_run(args, err, sizeof err), 0);
    assert_true(cli_file_exists(dir, "fig_passages.png"));
    const char *const others[] = {"failing-j3", "failing-mpi"};
    for (int w = 0; w < 2; w++) {
        assert_same_files("failing-j1", others[w], "passages.csv", 1);
        assert_same_files("failing-j1", others[w], "campaign.state", 1);
        assert_same_files("failing-j1", others[w], "trend.yaml", 1);
    }
}

static void bad_campaigns_and_a_failing_passage(void **state)
{
    (void)state;
    char cwd[512], path[1024], text[4096], args[2048];
    assert_non_null(getcwd(cwd, sizeof cwd));
    /* a reference period too short for the law: exit 2, nothing written */
    snprintf(path, sizeof path, "%s/short.yaml", scratch_dir());
    snprintf(text, sizeof text, "case: %s/cases/monitoring/beam.yaml\nfit: [{key: "
             "bridge.stiffness_factor}]\nreference_passages: 9\npassages: %s/cases/monitoring/"
             "passages.csv\n", cwd, cwd);
    write_text_file(path, text);
    snprintf(args, sizeof args, "%s -o %s/short", path, scratch_dir());
    assert_int_equal(run_command(args), 2);
    snprintf(path, sizeof path, "%s/short", scratch_dir());
    assert_int_equal(access(path, F_OK), -1);
    /* a malformed index row: exit 2 */
    snprintf(path, sizeof path, "%s/bad_index.csv", scratch_dir());
    write_text_file(path, "id,time,temperature_C,axles_file,speed_km_h,record_file\n1,0,warm,,,r.csv\n");
    snprintf(path, sizeof path, "%s/bad.yaml", scratch_dir());
    snprintf(text, sizeof text, "case: %s/cases/monitoring/beam.yaml\nfit: [{key: "
             "bridge.stiffness_factor}]\nreference_passages: 10\npassages: bad_index.csv\n", cwd);
    write_text_file(path, text);
    snprintf(args, sizeof args, "%s -o %s/bad", path, scratch_dir());
    assert_int_equal(run_command(args), 2);
    /* an id given twice: exit 2 at the line that repeats it (ids sorted, not compared in pairs) */
    snprintf(path, sizeof path, "%s/twice.csv", scratch_dir());
    write_text_file(path, "id,time,temperature_C,axles_file,speed_km_h,record_file\n"
                          "a,0,5,,,r.csv\nb,1,5,,,r.csv\nc,2,5,,,r.csv\nb,3,5,,,r.csv\n"
                          "a,4,5,,,r.csv\n");
    snprintf(path, sizeof path, "%s/twice.yaml", scratch_dir());
    snprintf(text, sizeof text, "case: %s/cases/monitoring/beam.yaml\nfit: [{key: "
             "bridge.stiffness_factor}]\nreference_passages: 10\npassages: twice.csv\n", cwd);
    write_text_file(path, text);
    char err[4096];
    snprintf(args, sizeof args, "passages %s -o %s/twice", path, scratch_dir());
    assert_int_equal(cli_run(args, err, sizeof err), 2);
    assert_non_null(strstr(err, "twice.csv:5:1: id b is given twice"));
    /* a passage whose record is missing: reported, the others go on, exit 1 */
    snprintf(path, sizeof path, "%s/some.csv", scratch_dir());
    snprintf(text, sizeof text, "id,time,temperature_C,axles_file,speed_km_h,record_file\n"
             "a,0,5,%s/cases/monitoring/axles/001.csv,85.48,%s/cases/monitoring/records/001.csv\n"
             "b,1,5,,,missing.csv\n"
             "c,2,9.52,%s/cases/monitoring/axles/002.csv,86.17,%s/cases/monitoring/records/002.csv\n"
             "d,3,5,,,other_columns.csv\n",
             cwd, cwd, cwd, cwd);
    write_text_file(path, text);
    /* a record of other columns than the first's: that passage fails (one set of peak columns) */
    snprintf(path, sizeof path, "%s/other_columns.csv", scratch_dir());
    write_text_file(path, "t_s,quarter_disp_m\n0,0\n0.01,1e-4\n0.02,2e-4\n");
    snprintf(path, sizeof path, "%s/some.yaml", scratch_dir());
    snprintf(text, sizeof text, "case: %s/cases/monitoring/beam.yaml\nfit: [{key: "
             "bridge.stiffness_factor, lo: 0.5, hi: 2}]\nreference_passages: 10\npassages: "
             "some.csv\n", cwd);
    write_text_file(path, text);
    snprintf(args, sizeof args, "%s -o %s/some", path, scratch_dir());
    assert_int_equal(run_command(args), 1);
    snprintf(path, sizeof path, "%s/some/passages.csv", scratch_dir());
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    int ok = 0, failed = 0;
    while (fgets(text, sizeof text, f)) {
        ok += strstr(text, ",ok,") != NULL;
        failed += (!strncmp(text, "b,", 2) || !strncmp(text, "d,", 2)) &&
                  strstr(text, ",failed,") != NULL;
    }
    fclose(f);
    assert_int_equal(ok, 2);
    assert_int_equal(failed, 2);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(campaign_follows_the_stiffness_and_alarms_on_the_loss),
        cmocka_unit_test(without_compensation_the_loss_is_missed),
        cmocka_unit_test(fits_at_once_are_recorded_as_in_turn),
        cmocka_unit_test(three_starts_fit_the_same_values),
        cmocka_unit_test(a_passage_with_fatigue_has_its_damage),
        cmocka_unit_test(too_short_a_reference_period_is_refused),
        cmocka_unit_test(a_passage_with_another_train),
        cmocka_unit_test(the_shipped_campaign_by_the_command),
        cmocka_unit_test(mpi_ranks_and_a_resumed_campaign),
        cmocka_unit_test(bad_campaigns_and_a_failing_passage),
    };
    return cmocka_run_group_tests_name("passages", tests, setup, teardown);
}
