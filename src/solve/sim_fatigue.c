/*
 * sim_fatigue.c — the public getters of a run's fatigue results (ttbi.h, "fatigue"): the
 * stress probes of the case's fatigue block as output/fatigue_run.c counted them.
 */
#include "base/api_struct.h"
#include "base/error.h"
#include "solve/sim_private.h"

size_t ttbi_sim_fatigue_count(const ttbi_sim *sim)
{
    if (sim == NULL) return 0;
    return sim->fatigue.finished ? (size_t)sim->fatigue.n_tracks : 0;
}

ttbi_status ttbi_sim_fatigue_result(const ttbi_sim *sim, size_t i, ttbi_fatigue_result *out,
                                    ttbi_error *err)
{
    TRY(API_ITEM_CHECK(ttbi_fatigue_result, sim, i, ttbi_sim_fatigue_count(sim), out,
                       "ttbi_sim_fatigue_result", "fatigue probes", err));
    const fatigue_track *t = &sim->fatigue.tracks[i];
    ttbi_fatigue_result r = {.size = sizeof r, .probe = sim->probes[t->probe].spec->name,
                             .n_cycles = t->n_cycles, .full_cycles = t->full_cycles,
                             .half_cycles = t->half_cycles, .max_range_Pa = t->max_range_Pa,
                             .damage = t->damage, .curve = sim->fatigue.curve};
    api_struct_copy_out(out, &r, out->size);
    return TTBI_OK;
}
