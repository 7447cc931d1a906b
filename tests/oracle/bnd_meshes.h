/* Small synthetic open meshes for the boundary tests (header-only, like
 * cage.h): k-sector grids around a boundary vertex (k = 1..6 faces at it)
 * or around an interior extraordinary vertex (a disk whose 1-ring may touch
 * the boundary), grids with holes, an L shape, a quad strip, a single quad,
 * a cube without its top, a grid with non-quads on its boundary. All are
 * perturbed with a seeded generator so that no symmetry hides an error. */
#ifndef CCS_ORACLE_BND_MESHES_H
#define CCS_ORACLE_BND_MESHES_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "testutil.h"

typedef struct bm_mesh {
    char name[64];
    int nv, nf;
    double *pos;
    int *sizes, *verts;
    int ncorners;
    int corners[16];
} bm_mesh;

static void bm_free(bm_mesh *m)
{
    free(m->pos);
    free(m->sizes);
    free(m->verts);
    memset(m, 0, sizeof *m);
}

static void bm_alloc(bm_mesh *m, int nv, int nf, int nidx)
{
    m->nv = nv;
    m->nf = 0;
    m->pos = (double *)calloc((size_t)(3 * nv), sizeof(double));
    m->sizes = (int *)malloc(sizeof(int) * (size_t)nf);
    m->verts = (int *)malloc(sizeof(int) * (size_t)nidx);
    m->ncorners = 0;
}

static int bm_idx_count(const bm_mesh *m)
{
    int f, n = 0;
    for (f = 0; f < m->nf; ++f) n += m->sizes[f];
    return n;
}

static void bm_face(bm_mesh *m, int n, const int *v)
{
    int o = bm_idx_count(m), i;
    for (i = 0; i < n; ++i) m->verts[o + i] = v[i];
    m->sizes[m->nf++] = n;
}

static void bm_quad(bm_mesh *m, int a, int b, int c, int d)
{
    int v[4];
    v[0] = a;
    v[1] = b;
    v[2] = c;
    v[3] = d;
    bm_face(m, 4, v);
}

/* height field and jitter */
static void bm_place(bm_mesh *m, int i, double x, double y, tu_rng *r)
{
    x += tu_range(r, -0.04, 0.04);
    y += tu_range(r, -0.04, 0.04);
    m->pos[3 * i] = x;
    m->pos[3 * i + 1] = y;
    m->pos[3 * i + 2] = 0.35 * sin(1.3 * x + 0.4) * cos(0.9 * y - 0.2) + 0.1 * x * y +
                        tu_range(r, -0.05, 0.05);
}

/* k sectors of g x g quads around vertex 0. Open: the sectors span
 * `span` radians and vertex 0 is a boundary vertex with k faces; closed
 * (span ignored): vertex 0 is interior of valence k. */
static void bm_sector_grid(bm_mesh *m, const char *name, int k, int g, int closed,
                           double span, tu_rng *r)
{
    int rays = closed ? k : k + 1, i, a, b;
    int nv = 1 + rays * g + k * g * g;
    double th = closed ? 2 * 3.14159265358979323846 / k : span / k;
    /* index of grid point (a,b) of sector i */
#define BM_RAY(ray, a_) (1 + ((ray) % rays) * g + (a_)-1)
#define BM_Q(i_, a_, b_) (1 + rays * g + ((i_) * g + (a_)-1) * g + (b_)-1)
    bm_alloc(m, nv, k * g * g, 4 * k * g * g);
    snprintf(m->name, sizeof m->name, "%s", name);
    bm_place(m, 0, 0, 0, r);
    for (i = 0; i < rays; ++i)
        for (a = 1; a <= g; ++a)
            bm_place(m, BM_RAY(i, a), a * cos(i * th), a * sin(i * th), r);
    for (i = 0; i < k; ++i)
        for (a = 1; a <= g; ++a)
            for (b = 1; b <= g; ++b) {
                double x = a * cos(i * th) + b * cos((i + 1) * th);
                double y = a * sin(i * th) + b * sin((i + 1) * th);
                bm_place(m, BM_Q(i, a, b), x, y, r);
            }
    for (i = 0; i < k; ++i) {
        int ip = closed ? (i + 1) % k : i + 1;
        for (a = 0; a < g; ++a)
            for (b = 0; b < g; ++b) {
                int id[2][2], da, db;
                for (da = 0; da < 2; ++da)
                    for (db = 0; db < 2; ++db) {
                        int aa = a + da, bb = b + db;
                        id[da][db] = aa == 0 && bb == 0 ? 0
                                     : bb == 0          ? BM_RAY(i, aa)
                                     : aa == 0          ? BM_RAY(ip, bb)
                                                        : BM_Q(i, aa, bb);
                    }
                bm_quad(m, id[0][0], id[1][0], id[1][1], id[0][1]);
            }
    }
#undef BM_RAY
#undef BM_Q
}

/* nx x ny grid of quads; cells with skip(i,j) left out (holes, L shapes);
 * unused vertices stay in the vertex list (they are ignored). */
static void bm_grid(bm_mesh *m, const char *name, int nx, int ny, int (*skip)(int, int),
                    tu_rng *r)
{
    int i, j;
    bm_alloc(m, (nx + 1) * (ny + 1), nx * ny, 4 * nx * ny);
    snprintf(m->name, sizeof m->name, "%s", name);
    for (j = 0; j <= ny; ++j)
        for (i = 0; i <= nx; ++i) bm_place(m, j * (nx + 1) + i, 0.8 * i, 0.8 * j, r);
    for (j = 0; j < ny; ++j)
        for (i = 0; i < nx; ++i) {
            int a = j * (nx + 1) + i;
            if (skip && skip(i, j)) continue;
            bm_quad(m, a, a + 1, a + nx + 2, a + nx + 1);
        }
}

static int bm_skip_centre(int i, int j) { return i == 2 && j == 2; }
static int bm_skip_l(int i, int j) { return i >= 2 && j >= 2; }
static int bm_skip_two(int i, int j) { return (i == 1 && j == 1) || (i == 3 && j == 2); }

/* the unit cube without its top face: 4 boundary vertices with 2 faces
 * (3 edges), 4 interior valence-3 vertices whose 1-rings touch the
 * boundary */
static void bm_open_cube(bm_mesh *m, tu_rng *r)
{
    int i;
    static const double c[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                   {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    bm_alloc(m, 8, 5, 20);
    snprintf(m->name, sizeof m->name, "open cube");
    for (i = 0; i < 8; ++i) {
        m->pos[3 * i] = c[i][0] + tu_range(r, -0.05, 0.05);
        m->pos[3 * i + 1] = c[i][1] + tu_range(r, -0.05, 0.05);
        m->pos[3 * i + 2] = c[i][2] + tu_range(r, -0.05, 0.05);
    }
    bm_quad(m, 0, 3, 2, 1); /* bottom, normal -z */
    bm_quad(m, 0, 1, 5, 4);
    bm_quad(m, 1, 2, 6, 5);
    bm_quad(m, 2, 3, 7, 6);
    bm_quad(m, 3, 0, 4, 7);
}

/* 3x3 grid with a pentagon (an extra vertex on the bottom edge of cell
 * (1,0)), two triangles in cell (2,2) and a triangle fan corner */
static void bm_nonquad_boundary(bm_mesh *m, tu_rng *r)
{
    int i, j, v[5];
    bm_alloc(m, 17, 12, 48);
    snprintf(m->name, sizeof m->name, "non-quads at boundary");
    for (j = 0; j <= 3; ++j)
        for (i = 0; i <= 3; ++i) bm_place(m, j * 4 + i, 0.8 * i, 0.8 * j, r);
    bm_place(m, 16, 1.2, -0.15, r); /* on the bottom edge of cell (1,0) */
    for (j = 0; j < 3; ++j)
        for (i = 0; i < 3; ++i) {
            int a = j * 4 + i;
            if (i == 1 && j == 0) {
                v[0] = a;
                v[1] = 16;
                v[2] = a + 1;
                v[3] = a + 5;
                v[4] = a + 4;
                bm_face(m, 5, v);
            } else if (i == 2 && j == 2) {
                v[0] = a;
                v[1] = a + 1;
                v[2] = a + 5;
                bm_face(m, 3, v);
                v[0] = a;
                v[1] = a + 5;
                v[2] = a + 4;
                bm_face(m, 3, v);
            } else
                bm_quad(m, a, a + 1, a + 5, a + 4);
        }
}

/* The synthetic set. Returns the count (at most cap). */
static int bm_make_all(bm_mesh *out, int cap, uint64_t seed)
{
    int n = 0, k;
    tu_rng r;
    char name[64];
    r.s = seed;
    for (k = 1; k <= 6 && n < cap; ++k) {
        static const double span[7] = {0, 1.5708, 3.1416, 4.71, 5.3, 5.6, 5.8};
        snprintf(name, sizeof name, "fan k=%d", k);
        bm_sector_grid(&out[n++], name, k, 3, 0, span[k], &r);
    }
    if (n < cap) {
        bm_sector_grid(&out[n], "fan k=2 corner", 2, 2, 0, 3.1416, &r);
        out[n].corners[out[n].ncorners++] = 0;
        ++n;
    }
    if (n < cap) {
        bm_sector_grid(&out[n], "fan k=3 corner", 3, 2, 0, 4.71, &r);
        out[n].corners[out[n].ncorners++] = 0;
        ++n;
    }
    if (n < cap) {
        bm_sector_grid(&out[n], "fan k=5 g=1", 5, 1, 0, 5.3, &r);
        ++n;
    }
    for (k = 3; k <= 6 && n < cap; ++k) {
        if (k == 4) continue;
        snprintf(name, sizeof name, "disk n=%d g=2", k);
        bm_sector_grid(&out[n++], name, k, 2, 1, 0, &r);
    }
    if (n < cap) bm_sector_grid(&out[n++], "disk n=5 g=1", 5, 1, 1, 0, &r);
    if (n < cap) bm_sector_grid(&out[n++], "disk n=3 g=1", 3, 1, 1, 0, &r);
    if (n < cap) {
        bm_sector_grid(&out[n], "disk n=5 corner", 5, 2, 1, 0, &r);
        out[n].corners[out[n].ncorners++] = 0;
        ++n;
    }
    if (n < cap) {
        bm_grid(&out[n], "grid interior corner", 4, 4, NULL, &r);
        out[n].corners[out[n].ncorners++] = 2 * 5 + 2;
        out[n].corners[out[n].ncorners++] = 0 * 5 + 2; /* boundary, 2 faces */
        ++n;
    }
    if (n < cap) bm_grid(&out[n++], "grid with hole", 5, 5, bm_skip_centre, &r);
    if (n < cap) bm_grid(&out[n++], "grid with 2 holes", 5, 4, bm_skip_two, &r);
    if (n < cap) bm_grid(&out[n++], "L shape", 4, 4, bm_skip_l, &r);
    if (n < cap) bm_grid(&out[n++], "quad strip", 6, 1, NULL, &r);
    if (n < cap) bm_grid(&out[n++], "single quad", 1, 1, NULL, &r);
    if (n < cap) bm_open_cube(&out[n++], &r);
    if (n < cap) bm_nonquad_boundary(&out[n++], &r);
    return n;
}

#endif
