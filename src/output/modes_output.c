/*
 * modes_output.c — ttbi_bridge_modes: the natural frequencies of the bridge alone
 * (assemble/modes.c solves the eigenproblem) and, on request, DIR/mode_shapes.csv: x_m along the
 * girder and the vertical displacement v of each mode at every girder node (M-normalised).
 */
#include <stdio.h>

#include "assemble/modes.h"
#include "base/api_struct.h"
#include "base/c_numeric.h"
#include "base/dir_lock.h"
#include "base/error.h"
#include "base/safe_file.h"

static void write_shapes(FILE *f, const bridge_mesh *b, const bridge_modes *m, size_t n)
{
    fprintf(f, "x_m");
    for (size_t k = 0; k < n; k++) fprintf(f, ",mode%zu_v", k + 1);
    fputc('\n', f);
    for (long node = 0; node < b->n_girder_nodes; node++) {
        fprintf(f, "%.6f", b->node_x_m[node]);
        long d = b->node_dof[node][1];
        for (size_t k = 0; k < n; k++)
            fprintf(f, ",%.9e", d >= 0 ? m->shapes[k * (size_t)m->n_dof + (size_t)d] : 0.0);
        fputc('\n', f);
    }
}

static ttbi_status write_shapes_file(const char *dir, const bridge_mesh *b, const bridge_modes *m,
                                     size_t n, ttbi_error *err)
{
    safe_file o;
    TRY(safe_file_open(&o, dir, "mode_shapes.csv", err));
    write_shapes(o.file, b, m, n);
    return safe_file_commit(&o, err);
}

/* The first n (at most) modes of the meshed bridge into the caller's arrays and, with dir, the
 * shapes file. */
static ttbi_status modes_of_mesh(const bridge_mesh *mesh, size_t n, double *freq_Hz,
                                 int *vertical, size_t *n_out, const char *dir, ttbi_error *err)
{
    bridge_modes m;
    TRY(bridge_modes_compute(mesh, dir != NULL, &m, err));
    size_t count = n < (size_t)m.n_modes ? n : (size_t)m.n_modes;
    for (size_t k = 0; k < count; k++) {
        freq_Hz[k] = m.freq_Hz[k];
        if (vertical) vertical[k] = m.vertical[k];
    }
    *n_out = count;
    ttbi_status status = dir != NULL ? write_shapes_file(dir, mesh, &m, count, err) : TTBI_OK;
    bridge_modes_free(&m);
    return status;
}

ttbi_status ttbi_bridge_modes(const ttbi_case *c, size_t n, double *freq_Hz, int *vertical,
                              size_t *n_out, const char *dir, ttbi_error *err)
{
    error_clear(err);
    TRY(api_require(n_out, "ttbi_bridge_modes", "n_out", err));
    *n_out = 0;
    TRY(api_require(c, "ttbi_bridge_modes", "c", err));
    if (n > 0) TRY(api_require(freq_Hz, "ttbi_bridge_modes", "freq_Hz", err));
    bridge_mesh mesh;
    TRY(bridge_mesh_build(&c->bridge, &mesh, err));
    dir_lock lock = {.fd = -1}; /* one writer per directory (base/dir_lock.h) */
    ttbi_status status = dir != NULL ? dir_lock_take(&lock, dir, err) : TTBI_OK;
    c_numeric_scope numbers = {.previous = (locale_t)0}; /* '.' decimals in any host locale */
    if (status == TTBI_OK) status = c_numeric_scope_enter(&numbers, err);
    if (status == TTBI_OK) status = modes_of_mesh(&mesh, n, freq_Hz, vertical, n_out, dir, err);
    c_numeric_scope_leave(&numbers);
    dir_lock_release(&lock);
    bridge_mesh_free(&mesh);
    return status;
}
