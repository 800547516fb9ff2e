/*
 * campaign.h — the passage campaign behind ttbi_campaign (internal; README "Monitoring: the
 * passage runner"): the spec's copies, the warm start, the reference period's fitted values and
 * one monitoring state per key (campaign_state.h).  campaign.c processes passages,
 * campaign_file.c saves and restores.
 */
#ifndef TTBI_CAMPAIGN_H
#define TTBI_CAMPAIGN_H

#include "fit/campaign_state.h"
#include "ttbi.h"

struct ttbi_campaign {
    char *case_path, *case_yaml;
    size_t case_yaml_len;
    char **overrides;
    size_t n_overrides;
    char *keys[TTBI_FIT_MAX_KEYS];
    double lo[TTBI_FIT_MAX_KEYS], hi[TTBI_FIT_MAX_KEYS];
    double cold[TTBI_FIT_MAX_KEYS];   /* the base case's values (or the middle of the bounds) */
    size_t n_keys, n_reference;
    temperature_law law;
    int cold_start, previous_start, jobs, max_iterations;
    size_t n_passages;
    double start[TTBI_FIT_MAX_KEYS];  /* the previous passage's fitted values */
    double *reference_T;              /* n_reference temperatures of the reference period */
    double *reference_y;              /* n_keys × n_reference fitted values, key by key */
    campaign_state state[TTBI_FIT_MAX_KEYS]; /* after the reference period */
};

/* The base case's text (len bytes; name for messages) with its train's axles replaced by the
 * passage's (when it has some), its consist by the passage's (when it has one) and its speed by
 * the passage's profile (when it has one), into *out (malloc'd, out_len bytes)
 * (campaign_train.c).  Errors: TTBI_ERR_INPUT (not YAML, no train mapping, a profile's arrays or
 * a consist not as ttbi_passage says, a consist without the base case's vehicle types or of a
 * type it has not), TTBI_ERR_NOMEM. */
ttbi_status campaign_train_yaml(const char *yaml, size_t len, const char *name,
                                const ttbi_passage *p, char **out, size_t *out_len,
                                ttbi_error *err);

/* The passage's fatigue damage: the case of yaml (len bytes; name for messages) with the
 * overrides run once, the largest damage of its fatigue probes into *damage; NaN (and no run)
 * when the case has no fatigue block (campaign_damage.c).  Errors: ttbi_case_load_buffer's,
 * ttbi_sim_create's and ttbi_sim_run's. */
ttbi_status campaign_passage_damage(const char *yaml, size_t len, const char *name,
                                    const char *const *overrides, size_t n_overrides,
                                    double *damage, ttbi_error *err);

/* Chart the state of every key from the complete reference period (campaign.c). */
ttbi_status campaign_start_charts(ttbi_campaign *c, ttbi_error *err);

#endif
