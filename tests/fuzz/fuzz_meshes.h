/* Small closed meshes made in code (no files, so the fuzz targets and
 * their replay need nothing else): a cube (valence 3), a bipyramid with
 * poles of valence n (triangles: isolation steps; n = 40 is above the
 * default static tables, so run-time tables are built), a hexagonal prism
 * (n-gons) and a 4x4 torus (all regular). fz_bipyramid() and fz_drum()
 * (two n-gons joined by n quads) take n up to 130. */
#ifndef CCS_FUZZ_MESHES_H
#define CCS_FUZZ_MESHES_H

#include <math.h>
#include <stdlib.h>

#include "ccsmooth.h"

typedef struct fz_mesh {
    int nv, nf, ni;
    double pos[3 * 264];
    int sizes[264], idx[1100];
} fz_mesh;

static inline void fz_bipyramid(fz_mesh *m, int n)
{
    m->nv = n + 2; m->nf = 2 * n; m->ni = 6 * n;
    for (int i = 0; i < n; ++i) {
        double a = 6.283185307179586 * i / n;
        m->pos[3 * i] = cos(a); m->pos[3 * i + 1] = sin(a); m->pos[3 * i + 2] = 0.1 * (i % 3);
        int j = (i + 1) % n;
        m->sizes[2 * i] = m->sizes[2 * i + 1] = 3;
        m->idx[6 * i] = i; m->idx[6 * i + 1] = j; m->idx[6 * i + 2] = n;
        m->idx[6 * i + 3] = j; m->idx[6 * i + 4] = i; m->idx[6 * i + 5] = n + 1;
    }
    m->pos[3 * n] = 0; m->pos[3 * n + 1] = 0; m->pos[3 * n + 2] = 1.3;
    m->pos[3 * n + 3] = 0.1; m->pos[3 * n + 4] = 0; m->pos[3 * n + 5] = -1.1;
}

static inline void fz_drum(fz_mesh *m, int n)
{
    int k = 0;
    m->nv = 2 * n; m->nf = n + 2;
    for (int i = 0; i < n; ++i) {
        double a = 6.283185307179586 * i / n;
        m->pos[3 * i] = cos(a); m->pos[3 * i + 1] = sin(a); m->pos[3 * i + 2] = 0;
        m->pos[3 * (i + n)] = cos(a); m->pos[3 * (i + n) + 1] = sin(a); m->pos[3 * (i + n) + 2] = 1;
    }
    m->sizes[0] = n;
    for (int i = n - 1; i >= 0; --i) m->idx[k++] = i;
    m->sizes[1] = n;
    for (int i = 0; i < n; ++i) m->idx[k++] = n + i;
    for (int i = 0; i < n; ++i) {
        int j = (i + 1) % n;
        m->sizes[2 + i] = 4;
        m->idx[k++] = i; m->idx[k++] = j; m->idx[k++] = n + j; m->idx[k++] = n + i;
    }
    m->ni = k;
}

static inline void fz_make_mesh(fz_mesh *m, int which)
{
    switch (which) {
    case 0: {
        static const int f[24] = {0,3,2,1, 4,5,6,7, 0,1,5,4, 1,2,6,5, 2,3,7,6, 3,0,4,7};
        m->nv = 8; m->nf = 6; m->ni = 24;
        for (int i = 0; i < 8; ++i) {
            m->pos[3 * i] = (i & 1) ^ ((i >> 1) & 1) ? 1.0 : -1.0;
            m->pos[3 * i + 1] = (i & 2) ? 1.0 : -1.0;
            m->pos[3 * i + 2] = (i & 4) ? 1.0 : -0.8;
        }
        for (int i = 0; i < 6; ++i) m->sizes[i] = 4;
        for (int i = 0; i < 24; ++i) m->idx[i] = f[i];
        break;
    }
    case 1: fz_bipyramid(m, 5); break;
    case 2: fz_bipyramid(m, 40); break;
    case 3: fz_drum(m, 6); break;
    default: {
        int g = 4, k = 0;
        m->nv = g * g; m->nf = g * g;
        for (int i = 0; i < g; ++i)
            for (int j = 0; j < g; ++j) {
                double a = 6.283185307179586 * i / g, b = 6.283185307179586 * j / g;
                m->pos[3 * (i * g + j)] = (2 + cos(b)) * cos(a);
                m->pos[3 * (i * g + j) + 1] = (2 + cos(b)) * sin(a);
                m->pos[3 * (i * g + j) + 2] = sin(b);
            }
        for (int i = 0; i < g; ++i)
            for (int j = 0; j < g; ++j) {
                m->sizes[i * g + j] = 4;
                m->idx[k++] = i * g + j; m->idx[k++] = ((i + 1) % g) * g + j;
                m->idx[k++] = ((i + 1) % g) * g + (j + 1) % g; m->idx[k++] = i * g + (j + 1) % g;
            }
        m->ni = k;
        break;
    }
    }
}

#define FZ_MESH_KINDS 5

static inline ccs_mesh fz_ccs_mesh(const fz_mesh *m)
{
    ccs_mesh c = {0};
    c.vertex_count = m->nv; c.positions = m->pos; c.position_stride = 0;
    c.face_count = m->nf; c.face_sizes = m->sizes; c.face_vertices = m->idx;
    return c;
}

#endif
