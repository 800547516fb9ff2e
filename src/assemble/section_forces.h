/*
 * section_forces.h — axial force, shear force and bending moment of the girder at a section
 * (internal), from the element end forces and equilibrium along the element (src/MODEL.md
 * "Section forces").
 *
 * Signs: N > 0 in tension; M > 0 sagging (tension at the bottom fibre, y > 0 below the
 * centroid); V = dM/dx (for a simply supported beam under a downward load, V > 0 left of it).
 */
#ifndef TTBI_SECTION_FORCES_H
#define TTBI_SECTION_FORCES_H

#include "assemble/system.h"

typedef struct {
    double axial_N, shear_N, moment_N_m;
    double area_m2, inertia_m4; /* of the section, linear along the element as in its matrices */
} section_force;

/* Section forces of girder element e at x_local_m in [0, l] for the state (x, v, a): the forces
 * the element's left node exerts on it (K_e u + C_e v + M_e a minus the consistent loads on the
 * element) carried along the free body from that node to the section, with the distributed
 * inertia and damping, the ballast's pressure and the wheels on the element. */
void girder_section_in(const coupled_system *s, long e, double x_local_m, const double *x,
                       const double *v, const double *a, section_force *out);
/* The same at girder position x_m (the element bridge_girder_locate finds). */
void girder_section_at(const coupled_system *s, double x_m, const double *x, const double *v,
                       const double *a, section_force *out);

#endif
