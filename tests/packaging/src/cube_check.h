/* Shared by the packaging consumers (tests/packaging): builds the surface
 * of a cube through the installed public API only and checks it, so that
 * a package that compiles and links but is broken still fails. */
#ifndef CCS_PACKAGING_CUBE_CHECK_H
#define CCS_PACKAGING_CUBE_CHECK_H

#include <ccsmooth.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PKG_TOL 1e-9

static int pkg_fail(const char *what, int sample)
{
    fprintf(stderr, "cube check failed: %s (sample %d)\n", what, sample);
    return 1;
}

/* Cube [-1,1]^3, faces counter-clockwise seen from outside; every vertex
 * has valence 3 (extraordinary). Returns 0 when the limit surface is sane:
 * at each face centre P is finite, strictly inside the box, on the face's
 * axis, and N is a unit vector pointing outwards along that axis; at a
 * corner (ptex face 0, (0,0)) the corner flag is set and P, N lie on the
 * cube's diagonal, as the symmetry demands. `who` labels the output. */
static int cube_check(const char *who)
{
    static const double pos[8 * 3] = {
        -1, -1, 1,   1, -1, 1,   -1, 1, 1,   1, 1, 1,
        -1, 1, -1,   1, 1, -1,   -1, -1, -1, 1, -1, -1};
    static const int sizes[6] = {4, 4, 4, 4, 4, 4};
    static const int verts[24] = {0, 1, 3, 2,  2, 3, 5, 4,  4, 5, 7, 6,
                                  6, 7, 1, 0,  1, 7, 5, 3,  6, 0, 2, 4};
    enum { NS = 7 };
    ccs_mesh mesh;
    ccs_sample samples[NS];
    double P[3 * NS], N[3 * NS];
    unsigned char flags[NS];
    ccs_outputs out;
    ccs_surface *surf = NULL;
    ccs_error err;
    size_t bytes = 0;
    void *mem;
    ccs_status st;
    int i, k, rc = 0;

    memset(&mesh, 0, sizeof mesh);
    mesh.vertex_count = 8;
    mesh.positions = pos;
    mesh.face_count = 6;
    mesh.face_sizes = sizes;
    mesh.face_vertices = verts;

    st = ccs_surface_memory_bound(&mesh, NULL, &bytes);
    if (st != ccs_status_ok) return pkg_fail(ccs_status_string(st), -1);
    mem = malloc(bytes); /* malloc's alignment is enough (8 bytes) */
    if (!mem) return pkg_fail("out of memory", -1);
    st = ccs_surface_build(&mesh, NULL, mem, bytes, &surf, &err);
    if (st != ccs_status_ok) {
        fprintf(stderr, "ccs_surface_build: %s: %s\n", ccs_status_string(st), err.message);
        free(mem);
        return 1;
    }
    if (ccs_surface_ptex_face_count(surf) != 6) { free(mem); return pkg_fail("ptex face count != 6", -1); }

    for (i = 0; i < 6; ++i) { samples[i].face = i; samples[i].u = 0.5; samples[i].v = 0.5; }
    samples[6].face = 0; samples[6].u = 0; samples[6].v = 0;
    memset(&out, 0, sizeof out);
    out.P = P; out.N = N; out.flags = flags;
    st = ccs_surface_evaluate(surf, samples, NS, &out, &err);
    if (!CCS_SUCCEEDED(st)) {
        fprintf(stderr, "ccs_surface_evaluate: %s: %s\n", ccs_status_string(st), err.message);
        free(mem);
        return 1;
    }

    for (i = 0; i < NS && rc == 0; ++i) {
        const double *p = P + 3 * i, *n = N + 3 * i;
        double plen = sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
        double nlen = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        for (k = 0; k < 3; ++k)
            if (!isfinite(p[k]) || !isfinite(n[k])) return free(mem), pkg_fail("non-finite result", i);
        for (k = 0; k < 3; ++k)
            if (!(fabs(p[k]) < 1.0)) rc = pkg_fail("P outside the cube's box", i);
        if (fabs(nlen - 1.0) > PKG_TOL) rc = pkg_fail("|N| != 1", i);
        if (!(plen > 0.5) || (p[0] * n[0] + p[1] * n[1] + p[2] * n[2]) / plen < 1.0 - PKG_TOL)
            rc = pkg_fail("N is not the outward direction of P", i);
        if (i < 6) {
            int axis = 0, nonzero = 0;
            for (k = 0; k < 3; ++k)
                if (fabs(p[k]) > PKG_TOL) { axis = k; ++nonzero; }
            if (nonzero != 1 || fabs(p[axis]) > 1.0 - 0.05)
                rc = pkg_fail("face centre not on its axis, inside the face", i);
            if (flags[i] & CCS_FLAG_CORNER) rc = pkg_fail("corner flag at a face centre", i);
        } else {
            if (!(flags[i] & CCS_FLAG_CORNER)) rc = pkg_fail("no corner flag at a vertex", i);
            if (fabs(fabs(p[0]) - fabs(p[1])) > PKG_TOL || fabs(fabs(p[0]) - fabs(p[2])) > PKG_TOL)
                rc = pkg_fail("vertex limit point off the diagonal", i);
        }
    }
    if (rc == 0)
        printf("%s: cube face 0 centre P = (%.6f, %.6f, %.6f), N = (%.6f, %.6f, %.6f); corner P = (%.6f, %.6f, %.6f)\n",
               who, P[0], P[1], P[2], N[0], N[1], N[2], P[18], P[19], P[20]);
    free(mem);
    return rc;
}

#endif
