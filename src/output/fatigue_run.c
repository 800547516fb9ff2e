/*
 * fatigue_run.c — rainflow counting and Miner damage of the stress probes a case's fatigue block
 * lists (cases/README.md "fatigue"; src/MODEL.md "Fatigue"), with the counting and the curve of
 * rainflow.c and sn_curve.c.
 *
 * While the run samples, each history is kept as its turning points only (a value continuing a
 * monotone run replaces the last point, a repeated value is dropped): the points rainflow_reduce
 * keeps, so memory grows with the reversals, not with the steps.
 */
#include "output/fatigue_run.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/error.h"
#include "base/safe_file.h"
#include "output/rainflow.h"
#include "output/sn_curve.h"

void fatigue_run_free(fatigue_run *f)
{
    for (int i = 0; i < f->n_tracks; i++) {
        free(f->tracks[i].tp);
        free(f->tracks[i].cycles);
    }
    f->n_tracks = 0;
}

void fatigue_run_reset(fatigue_run *f, const case_fatigue *spec)
{
    fatigue_run_free(f);
    memset(f, 0, sizeof *f);
    if (spec == NULL || !spec->present) return;
    f->spec = spec;
    f->curve = (ttbi_sn_curve){.delta_sigma_C_Pa = spec->detail_category_MPa * 1e6,
                               .m1 = spec->m1, .m2 = spec->m2, .N_D = spec->N_D,
                               .N_L = spec->N_L, .gamma_Ff = spec->gamma_Ff,
                               .gamma_Mf = spec->gamma_Mf};
    f->n_tracks = spec->n_probes;
    for (int i = 0; i < spec->n_probes; i++) f->tracks[i].probe = spec->probes[i];
}

static ttbi_status append(fatigue_track *t, double y, ttbi_error *err)
{
    if (t->n_tp >= 1 && y == t->tp[t->n_tp - 1]) return TTBI_OK;
    if (t->n_tp >= 2 && (t->tp[t->n_tp - 1] - t->tp[t->n_tp - 2]) * (y - t->tp[t->n_tp - 1]) > 0) {
        t->tp[t->n_tp - 1] = y; /* the monotone run goes on */
        return TTBI_OK;
    }
    if (t->n_tp == t->cap) {
        size_t cap = t->cap ? 2 * t->cap : 256;
        double *tp = realloc(t->tp, cap * sizeof *tp);
        if (tp == NULL) return error_nomem(err, "the turning points of a fatigue probe");
        t->tp = tp;
        t->cap = cap;
    }
    t->tp[t->n_tp++] = y;
    return TTBI_OK;
}

ttbi_status fatigue_run_sample(fatigue_run *f, const double *values, ttbi_error *err)
{
    for (int i = 0; i < f->n_tracks; i++)
        TRY(append(&f->tracks[i], values[f->tracks[i].probe], err));
    return TTBI_OK;
}

ttbi_status fatigue_run_finish(fatigue_run *f, ttbi_error *err)
{
    if (f->spec == NULL) return TTBI_OK;
    TRY(sn_curve_check(&f->curve, "fatigue", err));
    for (int i = 0; i < f->n_tracks; i++) {
        fatigue_track *t = &f->tracks[i];
        size_t k = rainflow_reduce(t->tp, t->n_tp);
        free(t->cycles);
        t->cycles = malloc((k > 1 ? k - 1 : 1) * sizeof *t->cycles);
        if (t->cycles == NULL) return error_nomem(err, "the cycles of a fatigue probe");
        t->n_cycles = rainflow_count(t->tp, k, 0, t->cycles, k > 1 ? k - 1 : 0);
        t->full_cycles = t->half_cycles = t->max_range_Pa = 0.0;
        for (size_t c = 0; c < t->n_cycles; c++) {
            if (t->cycles[c].count == 1.0) t->full_cycles += 1.0;
            else t->half_cycles += 1.0;
            t->max_range_Pa = fmax(t->max_range_Pa, t->cycles[c].range);
        }
        t->damage = sn_miner_damage(&f->curve, t->cycles, t->n_cycles);
    }
    f->finished = 1;
    return TTBI_OK;
}

/* The nonzero bins of track t's range–mean histogram as rows of cycles.csv. */
static ttbi_status write_bins(FILE *out, const fatigue_track *t, const char *name,
                              double range_w, double mean_w, ttbi_error *err)
{
    if (t->n_cycles == 0) return TTBI_OK;
    double mean_lo = INFINITY, mean_hi = -INFINITY;
    for (size_t c = 0; c < t->n_cycles; c++) {
        mean_lo = fmin(mean_lo, t->cycles[c].mean);
        mean_hi = fmax(mean_hi, t->cycles[c].mean);
    }
    const double origin = floor(mean_lo / mean_w) * mean_w;
    const size_t n_range = (size_t)floor(t->max_range_Pa / range_w) + 1;
    const size_t n_mean = (size_t)floor((mean_hi - origin) / mean_w) + 1;
    double *counts = malloc(n_range * n_mean * sizeof *counts);
    if (counts == NULL) return error_nomem(err, "the histogram of a fatigue probe");
    rainflow_histogram(t->cycles, t->n_cycles, range_w, origin, mean_w, n_range, n_mean, counts);
    for (size_t i = 0; i < n_range; i++)
        for (size_t j = 0; j < n_mean; j++) {
            double n = counts[i * n_mean + j];
            if (n == 0.0) continue;
            fprintf(out, "%s,%.6g,%.6g,%.6g,%.6g,%.1f\n", name, (double)i * range_w / 1e6,
                    (double)(i + 1) * range_w / 1e6, (origin + (double)j * mean_w) / 1e6,
                    (origin + (double)(j + 1) * mean_w) / 1e6, n);
        }
    free(counts);
    return TTBI_OK;
}

ttbi_status fatigue_run_write_cycles(const fatigue_run *f, const probe *probes, const char *dir,
                                     ttbi_error *err)
{
    if (!f->finished) return TTBI_OK;
    safe_file o;
    TRY(safe_file_open(&o, dir, "cycles.csv", err));
    fprintf(o.file, "probe,range_lo_MPa,range_hi_MPa,mean_lo_MPa,mean_hi_MPa,count\n");
    const double range_w = f->spec->range_bin_MPa * 1e6, mean_w = f->spec->mean_bin_MPa * 1e6;
    for (int i = 0; i < f->n_tracks; i++) {
        ttbi_status st = write_bins(o.file, &f->tracks[i], probes[f->tracks[i].probe].spec->name,
                                    range_w, mean_w, err);
        if (st != TTBI_OK) {
            safe_file_discard(&o);
            return st;
        }
    }
    return safe_file_commit(&o, err);
}

void fatigue_run_write_yaml(FILE *out, const fatigue_run *f, const probe *probes)
{
    if (!f->finished) return;
    const ttbi_sn_curve *c = &f->curve;
    fprintf(out, "fatigue:\n");
    fprintf(out, "  curve: {detail_category_MPa: %.6g, m1: %.6g, m2: %.6g, N_C: %.6g, N_D: %.6g, "
                 "N_L: %.6g, gamma_Ff: %.6g, gamma_Mf: %.6g, delta_sigma_D_MPa: %.6g, "
                 "delta_sigma_L_MPa: %.6g, source: \"EN 1993-1-9 7.1, Fig. 7.1\"}\n",
            c->delta_sigma_C_Pa / 1e6, c->m1, c->m2, TTBI_SN_N_C, c->N_D, c->N_L, c->gamma_Ff,
            c->gamma_Mf, sn_curve_limit_D_Pa(c) / 1e6, sn_curve_cutoff_L_Pa(c) / 1e6);
    fprintf(out, "  probes:\n");
    for (int i = 0; i < f->n_tracks; i++) {
        const fatigue_track *t = &f->tracks[i];
        fprintf(out, "    - {probe: %s, cycles: %zu, full_cycles: %.0f, half_cycles: %.0f, "
                     "max_range_MPa: %.9g, damage: %.9e}\n",
                probes[t->probe].spec->name, t->n_cycles, t->full_cycles, t->half_cycles,
                t->max_range_Pa / 1e6, t->damage);
    }
}
