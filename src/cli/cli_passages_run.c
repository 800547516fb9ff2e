/*
 * cli_passages_run.c — the passages of `ttbi passages` fitted (README "Monitoring: the passage
 * runner"): a passage's axle, record and speed-profile files read into a ttbi_passage (the
 * profile as its arrays) and fitted by
 * ttbi_campaign_fit; the passages in the index's order, one after the other while each fit
 * starts from the one before (the reference period), then — with -j N — N fits at once on
 * threads, each fit's runs one at a time, on a copy of the campaign (recording changes the
 * handle, so no fit reads the one being recorded into), committed in the index's order as they
 * finish (a window of a few fits per thread ahead of the oldest unfinished one).  The results are those
 * of one passage after the other, byte for byte.
 */
#include <errno.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/csv_table.h"
#include "cli/cli_passages.h"
#include "cli/cli_passages_consist.h"

enum { MAX_AXLES = 2048, WINDOW_PER_THREAD = 4 };

typedef struct {
    double x_m[MAX_AXLES], load_N[MAX_AXLES];
    size_t n;
} axle_table;

static ttbi_status read_axles(const char *path, axle_table *a, ttbi_error *err)
{
    FILE *f = fopen(path, "r");
    if (f == NULL) {
        snprintf(err->message, sizeof err->message, "%.500s: cannot open the axles file: %s", path,
                 strerror(errno));
        return TTBI_ERR_IO;
    }
    csv_table t;
    ttbi_status st = csv_table_open(&t, f, path, err);
    if (st == TTBI_OK && (t.n_columns != 2 || strcmp(t.names[0], "x_m") ||
                          strcmp(t.names[1], "load_N"))) {
        snprintf(err->message, sizeof err->message, "%.500s:%ld:1: expected the header x_m,load_N",
                 path, t.line);
        st = TTBI_ERR_INPUT;
    }
    int got = 1;
    a->n = 0;
    while (st == TTBI_OK && (st = csv_table_next_row(&t, &got, err)) == TTBI_OK && got) {
        if (a->n == MAX_AXLES) {
            snprintf(err->message, sizeof err->message, "%.500s:%ld:1: more than %d axles", path,
                     t.line, MAX_AXLES);
            st = TTBI_ERR_INPUT;
            break;
        }
        a->x_m[a->n] = t.row[0];
        a->load_N[a->n++] = t.row[1];
    }
    if (st == TTBI_OK && a->n == 0) {
        snprintf(err->message, sizeof err->message, "%.500s: no axles", path);
        st = TTBI_ERR_INPUT;
    }
    csv_table_close(&t);
    fclose(f);
    return st;
}

/* A passage's speed profile: v against t (by_position 0) or against x, n rows. */
typedef struct {
    double *u, *v_m_s;
    size_t n, capacity;
    int by_position;
} speed_table;

static ttbi_status read_speed_rows(const char *path, csv_table *t, speed_table *s,
                                   ttbi_error *err)
{
    int got = 1;
    ttbi_status st;
    s->by_position = t->n_columns == 2 && !strcmp(t->names[0], "x_m");
    if (t->n_columns != 2 || (strcmp(t->names[0], "t_s") && !s->by_position) ||
        strcmp(t->names[1], "v_m_s")) {
        snprintf(err->message, sizeof err->message, "%.500s:%ld:1: expected the header t_s,v_m_s "
                 "or x_m,v_m_s", path, t->line);
        return TTBI_ERR_INPUT;
    }
    while ((st = csv_table_next_row(t, &got, err)) == TTBI_OK && got) {
        if (s->n == s->capacity) {
            size_t capacity = 2 * s->capacity + 16;
            double *u = realloc(s->u, capacity * sizeof *u);
            if (u != NULL) s->u = u;
            double *v = u != NULL ? realloc(s->v_m_s, capacity * sizeof *v) : NULL;
            if (v == NULL) {
                snprintf(err->message, sizeof err->message, "out of memory: the speed profile");
                return TTBI_ERR_NOMEM;
            }
            s->v_m_s = v;
            s->capacity = capacity;
        }
        s->u[s->n] = t->row[0];
        s->v_m_s[s->n++] = t->row[1];
    }
    if (st == TTBI_OK && s->n == 0) {
        snprintf(err->message, sizeof err->message, "%.500s: no speeds", path);
        st = TTBI_ERR_INPUT;
    }
    return st;
}

/* The passage's speed: row r's number, or the profile of its speed file (relative to the
 * campaign file), read into s and given to p, its first speed into *speed_km_h.  The library
 * checks the profile as a case's train.speed_profile. */
static ttbi_status passage_speed(const campaign_file *c, const index_row *r, speed_table *s,
                                 ttbi_passage *p, double *speed_km_h, ttbi_error *err)
{
    char path[1600];
    p->speed_m_s = r->speed_km_h / 3.6;
    if (r->speed_file[0] == '\0') return TTBI_OK;
    passages_relative(c, r->speed_file, path, sizeof path);
    FILE *f = fopen(path, "r");
    if (f == NULL) {
        snprintf(err->message, sizeof err->message, "%.500s: cannot open the speed-profile "
                 "file: %s", path, strerror(errno));
        return TTBI_ERR_IO;
    }
    csv_table t;
    ttbi_status st = csv_table_open(&t, f, path, err);
    if (st == TTBI_OK) st = read_speed_rows(path, &t, s, err);
    csv_table_close(&t);
    fclose(f);
    if (st != TTBI_OK) return st;
    *speed_km_h = 3.6 * s->v_m_s[0];
    p->speed_m_s = 0.0;
    p->n_speed_points = s->n;
    p->speed_t_s = s->by_position ? NULL : s->u;
    p->speed_x_m = s->by_position ? s->u : NULL;
    p->speed_v_m_s = s->v_m_s;
    return TTBI_OK;
}

void passages_read_columns(campaign_file *c)
{
    c->n_columns = 0;
    for (size_t i = 0; i < c->n_rows; i++) {
        char path[1600];
        ttbi_record *record = NULL;
        ttbi_error err = {0};
        passages_relative(c, c->rows[i].record_file, path, sizeof path);
        if (ttbi_record_load(path, &record, &err) != TTBI_OK) continue;
        for (size_t j = 0; j < record->n_columns && j < TTBI_FIT_MAX_COLUMNS; j++)
            snprintf(c->columns[j], sizeof c->columns[j], "%s", record->columns[j]);
        c->n_columns = record->n_columns;
        ttbi_record_free(record);
        return;
    }
}

/* Whether record has the campaign's columns (passages.csv has one set of peak columns). */
static ttbi_status same_columns(const campaign_file *c, const ttbi_record *record,
                                ttbi_error *err)
{
    int same = record->n_columns == c->n_columns;
    for (size_t j = 0; same && j < c->n_columns; j++)
        same = !strcmp(record->columns[j], c->columns[j]);
    if (same) return TTBI_OK;
    char theirs[600] = "", ours[600] = "";
    for (size_t j = 0; j < record->n_columns; j++)
        snprintf(theirs + strlen(theirs), sizeof theirs - strlen(theirs), "%s%s", j ? ", " : "",
                 record->columns[j]);
    for (size_t j = 0; j < c->n_columns; j++)
        snprintf(ours + strlen(ours), sizeof ours - strlen(ours), "%s%s", j ? ", " : "",
                 c->columns[j]);
    snprintf(err->message, sizeof err->message, "%.300s: the columns %.300s; expected the "
             "campaign's (its first record's): %.300s", record->name ? record->name : "record",
             theirs, ours);
    return TTBI_ERR_INPUT;
}

void passages_fit(const campaign_file *c, const ttbi_campaign *campaign, const index_row *r,
                  int jobs, passage_fit *out)
{
    char path[1600];
    ttbi_error err = {0};
    axle_table *axles = calloc(1, sizeof *axles);
    ttbi_record *record = NULL;
    speed_table speeds = {0};
    memset(out, 0, sizeof *out);
    out->result.size = sizeof out->result;
    out->speed_km_h = r->speed_km_h;
    ttbi_status st = axles == NULL ? TTBI_ERR_NOMEM : TTBI_OK;
    if (axles == NULL) snprintf(err.message, sizeof err.message, "out of memory: the axles");
    if (st == TTBI_OK && r->axles_file[0] != '\0') {
        passages_relative(c, r->axles_file, path, sizeof path);
        st = read_axles(path, axles, &err);
    }
    if (st == TTBI_OK) {
        passages_relative(c, r->record_file, path, sizeof path);
        st = ttbi_record_load(path, &record, &err);
        if (st == TTBI_OK) st = same_columns(c, record, &err);
    }
    if (st == TTBI_OK) {
        ttbi_passage p = {.size = sizeof p, .id = r->id, .time = r->time,
                          .temperature_C = r->temperature_C, .n_axles = axles->n,
                          .axle_x_m = axles->x_m, .axle_load_N = axles->load_N,
                          .record = record};
        passages_consist_of(r, &p);
        st = passage_speed(c, r, &speeds, &p, &out->speed_km_h, &err);
        if (st == TTBI_OK) st = ttbi_campaign_fit(campaign, &p, jobs, &out->result, &err);
    }
    ttbi_record_free(record);
    free(axles);
    free(speeds.u);
    free(speeds.v_m_s);
    out->status = st;
    if (st != TTBI_OK) ttbi_error_format(&err, out->message, sizeof out->message);
}

/* ---- fits at once on threads --------------------------------------------------------------- */

typedef struct {
    const campaign_file *c;
    const ttbi_campaign *campaign;
    const size_t *todo;
    size_t n_todo, window;
    size_t next;            /* the next position of todo to fit */
    size_t committed;       /* positions before this one are committed */
    int stop;               /* the outputs failed: fit nothing more */
    passage_fit *slots;     /* position p in slots[p % window] */
    int *done;
    pthread_mutex_t lock;
    pthread_cond_t changed;
} fit_pool;

static void *fit_worker(void *user)
{
    fit_pool *pool = user;
    pthread_mutex_lock(&pool->lock);
    for (;;) {
        while (!pool->stop && pool->next < pool->n_todo &&
               pool->next >= pool->committed + pool->window)
            pthread_cond_wait(&pool->changed, &pool->lock);
        if (pool->stop || pool->next >= pool->n_todo) break;
        size_t position = pool->next++;
        pthread_mutex_unlock(&pool->lock);
        passage_fit *slot = &pool->slots[position % pool->window];
        passages_fit(pool->c, pool->campaign, &pool->c->rows[pool->todo[position]], 1, slot);
        pthread_mutex_lock(&pool->lock);
        pool->done[position % pool->window] = 1;
        pthread_cond_broadcast(&pool->changed);
    }
    pthread_mutex_unlock(&pool->lock);
    return NULL;
}

/* The main thread: each position's fit, once it is there, committed in order. */
static int commit_in_order(fit_pool *pool, passages_output *o)
{
    int code = EXIT_OK;
    for (size_t position = 0; position < pool->n_todo && code == EXIT_OK; position++) {
        size_t slot = position % pool->window;
        pthread_mutex_lock(&pool->lock);
        while (!pool->done[slot]) pthread_cond_wait(&pool->changed, &pool->lock);
        pthread_mutex_unlock(&pool->lock);
        code = passages_commit(pool->c, o, &pool->c->rows[pool->todo[position]],
                               &pool->slots[slot]);
        pthread_mutex_lock(&pool->lock);
        pool->done[slot] = 0;
        pool->committed = position + 1;
        pool->stop |= code != EXIT_OK;
        pthread_cond_broadcast(&pool->changed);
        pthread_mutex_unlock(&pool->lock);
    }
    return code;
}

/* The campaign the threads fit with: a copy of o's restored from its state saved now, so that
 * recording into o (which changes it) never runs beside a fit reading it; after the reference
 * period the copy's starts are o's, bit for bit.  NULL (said on stderr) if it cannot be made. */
static ttbi_campaign *fitting_copy(const campaign_file *c, passages_output *o)
{
    char base[1600];
    ttbi_campaign_spec spec = passages_spec(c, base, sizeof base);
    ttbi_campaign *copy = NULL;
    ttbi_error err = {0};
    if (ttbi_campaign_save(o->campaign, o->state_path, &err) != TTBI_OK ||
        ttbi_campaign_restore(o->state_path, &spec, &copy, &err) != TTBI_OK) {
        char msg[PASSAGES_MESSAGE_MAX];
        ttbi_error_format(&err, msg, sizeof msg);
        fprintf(stderr, "ttbi: %s\n", msg);
    }
    return copy;
}

static int run_on_threads(const campaign_file *c, passages_output *o, const size_t *todo,
                          size_t n_todo)
{
    ttbi_campaign *copy = fitting_copy(c, o);
    if (copy == NULL) return EXIT_RUN_FAILED;
    size_t n_threads = (size_t)c->jobs < n_todo ? (size_t)c->jobs : n_todo;
    fit_pool pool = {.c = c, .campaign = copy, .todo = todo, .n_todo = n_todo,
                     .window = WINDOW_PER_THREAD * n_threads};
    pool.slots = calloc(pool.window, sizeof *pool.slots);
    pool.done = calloc(pool.window, sizeof *pool.done);
    pthread_t *threads = calloc(n_threads, sizeof *threads);
    if (pool.slots == NULL || pool.done == NULL || threads == NULL) {
        fprintf(stderr, "ttbi: out of memory for %zu fits at once\n", n_threads);
        free(pool.slots), free(pool.done), free(threads);
        ttbi_campaign_free(copy);
        return EXIT_RUN_FAILED;
    }
    pthread_mutex_init(&pool.lock, NULL);
    pthread_cond_init(&pool.changed, NULL);
    size_t started = 0;
    while (started < n_threads && pthread_create(&threads[started], NULL, fit_worker, &pool) == 0)
        started++;
    int code = EXIT_RUN_FAILED;
    if (started == 0) fprintf(stderr, "ttbi: cannot start a thread: %s\n", strerror(errno));
    else code = commit_in_order(&pool, o);
    pthread_mutex_lock(&pool.lock);
    pool.stop = 1;
    pthread_cond_broadcast(&pool.changed);
    pthread_mutex_unlock(&pool.lock);
    for (size_t t = 0; t < started; t++) pthread_join(threads[t], NULL);
    pthread_cond_destroy(&pool.changed);
    pthread_mutex_destroy(&pool.lock);
    free(pool.slots), free(pool.done), free(threads);
    ttbi_campaign_free(copy);
    return code;
}

int passages_run_local(const campaign_file *c, passages_output *o, const size_t *todo,
                       size_t n_todo)
{
    int code = EXIT_OK;
    size_t i = 0;
    for (; i < n_todo && code == EXIT_OK; i++) {
        if (c->jobs > 1 && ttbi_campaign_fits_independent(o->campaign)) break;
        passage_fit *fit = malloc(sizeof *fit);
        if (fit == NULL) {
            fprintf(stderr, "ttbi: out of memory for a passage's fit\n");
            return EXIT_RUN_FAILED;
        }
        passages_fit(c, o->campaign, &c->rows[todo[i]], c->jobs, fit);
        code = passages_commit(c, o, &c->rows[todo[i]], fit);
        free(fit);
    }
    if (code == EXIT_OK && i < n_todo) code = run_on_threads(c, o, todo + i, n_todo - i);
    return code;
}
