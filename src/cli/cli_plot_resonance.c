/*
 * cli_plot_resonance.c — the resonance chart of a speed sweep (README "Studies", "Speed sweeps
 * and resonance"): a study of one axis whose key is the train's speed (train.speed_km_h or
 * train.speed_m_s).
 *
 *   `ttbi sweep` writes DIR/resonance.csv, the resonance speeds v_i = f1 d / i (i = 1, 2, …, down
 *   to the axis's lowest speed) of the train's dominant spacing d (the length of the vehicle type
 *   that makes up most of the train, ttbi_case_dominant_vehicle; for a train given as its axles,
 *   the largest peak of its signature, ttbi_case_axle_spacing) over the bridge's first vertical
 *   mode f1 (ttbi_bridge_modes on the study's first point): columns i, the speed in the key's
 *   unit (speed_km_h or speed_m_s), in_axis (1 when v_i lies within the axis), f1_Hz, spacing_m,
 *   vehicle_type, vehicles (for an axle train "axle signature" and the number of axles).
 *   `ttbi plot DIR` then draws fig_study_resonance.png (plots/study_resonance.gp): each probe's
 *   peak (absolute maximum; with seeds their mean, 5–95 % band and extremes, from
 *   sweep_stats.csv) against the speed, the v_i as labelled vertical lines, and the limit of a
 *   check where a probe has one (the deck acceleration limit on the bridge's accelerations, the
 *   car-body limit on the car bodies', from the first point's summary.yaml), and prints each
 *   probe's governing speed (the speed of its largest peak).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "base/safe_file.h"
#include "cli/cli.h"
#include "cli/cli_sweep.h"

enum { MAX_MODES = 16, MAX_RESONANCES = 50, MAX_PROBES = 64, LINE_CHARS = 16384, WORDS = 4096 };

static const struct {
    const char *key, *column, *unit;
    double m_s_per_unit;
} speed_keys[] = {
    {"train.speed_km_h=", "speed_km_h", "km/h", 1.0 / 3.6},
    {"train.speed_m_s=", "speed_m_s", "m/s", 1.0},
};

/* The speed key of the study's only axis (an index into speed_keys), or -1: point 0 overrides a
 * speed key with the axis's own value. */
static int speed_axis(const ttbi_study *s)
{
    if (ttbi_study_axis_count(s) != 1 || ttbi_study_point_count(s) == 0) return -1;
    const char *texts[TTBI_MAX_OVERRIDES];
    size_t n = 0;
    if (ttbi_study_point_overrides(s, 0, texts, TTBI_MAX_OVERRIDES, &n, NULL) != TTBI_OK)
        return -1;
    const char *label = ttbi_study_point_label(s, 0, 0);
    for (size_t k = 0; k < sizeof speed_keys / sizeof *speed_keys; k++)
        for (size_t i = 0; i < n; i++) {
            size_t len = strlen(speed_keys[k].key);
            if (!strncmp(texts[i], speed_keys[k].key, len) && label != NULL &&
                !strcmp(texts[i] + len, label))
                return (int)k;
        }
    return -1;
}

/* The first vertical natural frequency of the bridge of point 0; 0 when there is none. */
static double first_vertical_Hz(const ttbi_case *c)
{
    double f_Hz[MAX_MODES];
    int vertical[MAX_MODES];
    size_t n = 0;
    if (ttbi_bridge_modes(c, MAX_MODES, f_Hz, vertical, &n, NULL, NULL) != TTBI_OK) return 0.0;
    for (size_t i = 0; i < n; i++)
        if (vertical[i]) return f_Hz[i];
    return 0.0;
}

int sweep_resonance_write(const ttbi_study *s, const char *dir)
{
    int k = speed_axis(s);
    if (k < 0) return EXIT_OK; /* not a speed sweep: no resonance chart */
    double v_min = INFINITY, v_max = -INFINITY;
    for (size_t g = 0; g < ttbi_study_point_count(s); g++) {
        double v = strtod(ttbi_study_point_label(s, g, 0), NULL);
        v_min = fmin(v_min, v);
        v_max = fmax(v_max, v);
    }
    ttbi_case *c = NULL;
    ttbi_error err;
    const char *type = NULL;
    size_t n_vehicles = 0;
    double d_m = 0.0, f1_Hz = 0.0;
    if (ttbi_study_point_case(s, 0, &c, &err) != TTBI_OK) { /* the sweep ran it: unlikely */
        cli_print_error(&err);
        return EXIT_RUN_FAILED;
    }
    /* a train or bridge without the numbers is a sweep without a chart, not a failed sweep;
     * a train without vehicles (given as its axles) has d from its signature */
    int from_signature = 0;
    if (ttbi_case_dominant_vehicle(c, &type, &n_vehicles, &d_m, &err) != TTBI_OK) {
        if (ttbi_case_axle_spacing(c, &d_m, &n_vehicles, &err) != TTBI_OK) {
            printf("no resonance speeds: %s\n", err.message);
            ttbi_case_free(c);
            return EXIT_OK;
        }
        type = "axle signature";
        from_signature = 1;
    }
    f1_Hz = first_vertical_Hz(c);
    if (f1_Hz <= 0.0 || d_m <= 0.0) {
        printf("no resonance speeds: %s\n", f1_Hz <= 0.0 ? "no vertical mode of the bridge"
                                                         : "the train's dominant spacing is 0");
        ttbi_case_free(c);
        return EXIT_OK;
    }
    safe_file out;
    if (safe_file_open(&out, dir, "resonance.csv", &err) != TTBI_OK) {
        cli_print_error(&err);
        ttbi_case_free(c);
        return EXIT_RUN_FAILED;
    }
    double v1 = f1_Hz * d_m / speed_keys[k].m_s_per_unit; /* in the key's unit */
    fprintf(out.file, "i,%s,in_axis,f1_Hz,spacing_m,vehicle_type,vehicles\n",
            speed_keys[k].column);
    if (from_signature)
        printf("resonance speeds v_i = f1 d / i, f1 = %.4g Hz (first vertical mode), d = %.4g m "
               "(the train's signature, %zu axles):", f1_Hz, d_m, n_vehicles);
    else
        printf("resonance speeds v_i = f1 d / i, f1 = %.4g Hz (first vertical mode), d = %.4g m "
               "(%s, %zu vehicles):", f1_Hz, d_m, type, n_vehicles);
    for (int i = 1; i <= MAX_RESONANCES && (i == 1 || v1 / i >= v_min); i++) {
        int in_axis = v1 / i >= v_min && v1 / i <= v_max;
        fprintf(out.file, "%d,%.6g,%d,%.6g,%.6g,%s,%zu\n", i, v1 / i, in_axis, f1_Hz, d_m, type,
                n_vehicles);
        printf(" v%d = %.4g %s%s", i, v1 / i, speed_keys[k].unit, in_axis ? "" : " (off the axis)");
    }
    printf("\n");
    ttbi_case_free(c);
    if (safe_file_commit(&out, &err) != TTBI_OK) {
        cli_print_error(&err);
        return EXIT_RUN_FAILED;
    }
    printf("wrote %s/resonance.csv\n", dir);
    return EXIT_OK;
}

/* ---- the chart ----------------------------------------------------------------------------- */

static void append(char *list, size_t size, const char *fmt, const char *word, double x)
{
    size_t used = strlen(list);
    if (used) snprintf(list + used, size - used, " ");
    used = strlen(list);
    if (word != NULL) snprintf(list + used, size - used, fmt, word);
    else snprintf(list + used, size - used, fmt, x);
}

typedef struct {
    char column[64], unit[16];  /* the speed column of resonance.csv and its unit */
    double f1_Hz, d_m;
    char type[96];
    char speeds[1024], indices[256]; /* the v_i within the axis, and their i */
} resonances;

static int read_resonances(const char *dir, resonances *r)
{
    char path[1200], line[1024], *f[8];
    snprintf(path, sizeof path, "%s/resonance.csv", dir);
    FILE *in = fopen(path, "r");
    if (in == NULL) return -1;
    memset(r, 0, sizeof *r);
    int ok = fgets(line, sizeof line, in) != NULL && cli_csv_split(line, f, 8) == 7;
    if (ok) {
        snprintf(r->column, sizeof r->column, "%s", f[1]);
        snprintf(r->unit, sizeof r->unit, "%s", strcmp(f[1], "speed_m_s") ? "km/h" : "m/s");
    }
    while (ok && fgets(line, sizeof line, in) != NULL) {
        if (cli_csv_split(line, f, 8) != 7) continue;
        r->f1_Hz = strtod(f[3], NULL);
        r->d_m = strtod(f[4], NULL);
        snprintf(r->type, sizeof r->type, "%s", f[5]);
        if (atoi(f[2]) != 1) continue;
        append(r->speeds, sizeof r->speeds, "%s", f[1], 0.0);
        append(r->indices, sizeof r->indices, "%s", f[0], 0.0);
    }
    fclose(in);
    return ok ? 0 : -1;
}

/* The limit of the check named `check` in the first point's summary.yaml; NAN without one. */
static double check_limit(const char *dir, const char *check)
{
    char path[1200], line[512], want[128];
    FILE *f = NULL;
    for (int width = 4; width <= 9 && f == NULL; width++) { /* points/NNNN: cli_sweep.h */
        snprintf(path, sizeof path, "%s/points/%0*d/summary.yaml", dir, width, 0);
        f = fopen(path, "r");
    }
    if (f == NULL) return NAN;
    snprintf(want, sizeof want, "  %s:", check);
    double limit = NAN;
    int in_checks = 0, in_check = 0;
    while (fgets(line, sizeof line, f) != NULL && isnan(limit)) {
        if (line[0] != ' ') in_checks = !strncmp(line, "checks:", 7);
        else if (in_checks && line[2] != ' ') in_check = !strncmp(line, want, strlen(want));
        else if (in_check) sscanf(line, " limit: %lf", &limit);
    }
    fclose(f);
    return limit;
}

/* The check whose limit applies to a probe: the bridge's accelerations are judged by the deck
 * acceleration limit, the car bodies' by the car-body limit (by the probe's name and unit). */
static const char *check_of_probe(const char *name, const char *suffix)
{
    if (strcmp(suffix, "m_s2") != 0) return NULL;
    if (!strncmp(name, "bridge", 6) || !strncmp(name, "deck", 4)) return "deck_acceleration";
    if (!strncmp(name, "carbody", 7) || !strncmp(name, "car_body", 8))
        return "car_body_acceleration";
    return NULL;
}

/* The probes of the table (from sweep.csv's "NAME_abs_max_SUFFIX" columns), their limits, and
 * each probe's governing speed printed (the speed of the largest abs_max, or of the largest mean
 * over the seeds). */
static int probes_and_governing(const char *dir, const char *table, int seeds,
                                const resonances *r, char *probes, char *limits, size_t size)
{
    char path[1200], line[LINE_CHARS], *f[512];
    snprintf(path, sizeof path, "%s/sweep.csv", dir);
    FILE *in = fopen(path, "r");
    if (in == NULL || fgets(line, sizeof line, in) == NULL) {
        if (in) fclose(in);
        return -1;
    }
    fclose(in);
    char names[MAX_PROBES][128], suffixes[MAX_PROBES][32];
    int n_probes = 0, n = cli_csv_split(line, f, 512);
    for (int i = 3; i < n && n_probes < MAX_PROBES; i++) {
        char *at = strstr(f[i], "_abs_max_");
        if (at == NULL) continue;
        snprintf(names[n_probes], sizeof names[0], "%.*s", (int)(at - f[i]), f[i]);
        snprintf(suffixes[n_probes], sizeof suffixes[0], "%s", at + 9);
        char word[256];
        snprintf(word, sizeof word, "%s:%s:%s", names[n_probes], suffixes[n_probes],
                 cli_column_unit(suffixes[n_probes]));
        append(probes, size, "%s", word, 0.0);
        const char *check = check_of_probe(names[n_probes], suffixes[n_probes]);
        double limit = check ? check_limit(dir, check) : NAN;
        if (isnan(limit)) append(limits, size, "%s", "-", 0.0);
        else append(limits, size, "%.9g", NULL, limit);
        n_probes++;
    }
    /* the governing speeds, from the table the chart draws */
    snprintf(path, sizeof path, "%s/%s", dir, table);
    in = fopen(path, "r");
    if (in == NULL || fgets(line, sizeof line, in) == NULL) {
        if (in) fclose(in);
        return -1;
    }
    int col[MAX_PROBES];
    n = cli_csv_split(line, f, 512);
    for (int p = 0; p < n_probes; p++) {
        char want[200];
        snprintf(want, sizeof want, seeds ? "%s_abs_max_mean_%s" : "%s_abs_max_%s", names[p],
                 suffixes[p]);
        col[p] = -1;
        for (int i = 0; i < n; i++)
            if (!strcmp(f[i], want)) col[p] = i;
    }
    double best[MAX_PROBES], at[MAX_PROBES];
    for (int p = 0; p < n_probes; p++) best[p] = at[p] = NAN;
    while (fgets(line, sizeof line, in) != NULL) {
        int nf = cli_csv_split(line, f, 512);
        if (nf < 2 || f[1][0] == '\0') continue;
        for (int p = 0; p < n_probes; p++) {
            if (col[p] < 0 || col[p] >= nf || f[col[p]][0] == '\0') continue;
            double y = strtod(f[col[p]], NULL);
            if (isnan(best[p]) || y > best[p]) {
                best[p] = y;
                at[p] = strtod(f[1], NULL);
            }
        }
    }
    fclose(in);
    printf("governing speeds (the speed of each probe's largest peak%s):\n",
           seeds ? ", mean over the seeds" : "");
    for (int p = 0; p < n_probes; p++)
        printf("  %-28s %8.4g %s  peak %.4e %s\n", names[p], at[p], r->unit, best[p],
               cli_column_unit(suffixes[p]));
    return n_probes > 0 ? 0 : -1;
}

int cli_plot_resonance(const char *dir, int *drawn)
{
    resonances r;
    if (read_resonances(dir, &r) != 0) return 0; /* not a speed sweep */
    char path[1200];
    snprintf(path, sizeof path, "%s/sweep_stats.csv", dir);
    int seeds = access(path, R_OK) == 0;
    const char *table = seeds ? "sweep_stats.csv" : "sweep.csv";
    char probes[WORDS] = "", limits[WORDS] = "";
    if (probes_and_governing(dir, table, seeds, &r, probes, limits, sizeof probes) != 0) {
        fprintf(stderr, "ttbi: %s/%s has no probe columns for the resonance chart\n", dir, table);
        return 1;
    }
    char vars[3 * WORDS];
    snprintf(vars, sizeof vars,
             "file='%s'; seeds=%d; probes='%s'; limits='%s'; vres='%s'; ires='%s'; xunit='%s'; "
             "f1=%.6g; spacing=%.6g; vtype='%s'",
             table, seeds, probes, limits, r.speeds, r.indices, r.unit, r.f1_Hz, r.d_m, r.type);
    int rc = cli_gnuplot(dir, "study_resonance", vars);
    if (rc == 0) {
        printf("wrote %s/fig_study_resonance.png\n", dir);
        (*drawn)++;
    }
    return rc;
}
