/*
 * system_ida.h — the coupled system as an ida_model (internal): K(t) and F(t) from the same
 * system_fill as Newmark, the wheel penetrations as root functions, the contact set and the
 * pattern windows as the discrete state (one implementation of the model, two
 * integrators).
 */
#ifndef TTBI_SYSTEM_IDA_H
#define TTBI_SYSTEM_IDA_H

#include "solve/ida_integrator.h"
#include "assemble/system.h"

typedef struct {
    coupled_system *s;
    long pattern_version_seen;
    ttbi_error *err;
    double *atol_scale;       /* n factors on atol: atol_rail/atol on the rail DOFs, 1 elsewhere */
} system_ida_context;

/* Fill model (its ctx points at context) for the system s; free with system_ida_free. */
ttbi_status system_ida_model(coupled_system *s, double atol_ratio_rail, system_ida_context *context,
                             ida_model *model, ttbi_error *err);
void system_ida_free(system_ida_context *context);

#endif
