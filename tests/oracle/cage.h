/* Test cage for the oracle tests: a closed quad mesh around an n-valent
 * "north pole" (vertex 0). Two n-sector disks (each sector a 2x2 quad grid)
 * are glued along their 4n-vertex boundaries with a twist of two boundary
 * steps. The pole's 1-ring (E_j, F_j) is regular; the seam carries 2n
 * valence-3 vertices (Gauss–Bonnet: a closed quad mesh cannot have two
 * valence-n vertices and all others regular unless n = 4g). They sit at
 * I2, I4, I6 of the patch nets, outside what the scheme reads as regular, so
 * no face holds two extraordinary vertices and none of their modifications
 * reaches the pole's patches (docs/scheme.md §4: the 2n+8 set is closed). Face 0 is
 * the patch (V, E1, F1, E2); net[] is its 2n+8 net in docs/scheme.md §2 order. */
#ifndef CCS_ORACLE_CAGE_H
#define CCS_ORACLE_CAGE_H

#include <math.h>
#include <stdlib.h>
#include "testutil.h"

#define CAGE_PI 3.14159265358979323846

typedef struct cage {
    int n, nv, nf;
    double *pos;
    int *sizes, *verts;
    int net[2 * 128 + 8];
} cage;

static int imod(int a, int n) { return ((a % n) + n) % n; }

/* North disk: pole 0, ring-1 points 1..2n, seam 2n+1..6n. Sector grid
 * (i,j), i along ray s, j along ray s+1; (0,j)_s = (j,0)_{s+1}. */
static int north_id(int n, int s, int i, int j)
{
    s = imod(s, n);
    if (i == 0 && j == 0) return 0;
    if (i == 0) return north_id(n, s + 1, j, 0);
    if (i == 1 && j <= 1) return 1 + 2 * s + j;
    if (i == 2) return 1 + 2 * n + imod(4 * s + j, 4 * n);
    return 1 + 2 * n + 4 * s + 3; /* (1,2) */
}

/* South disk: pole 6n+1, ring-1 6n+2.., seam shared with a twist of 2. */
static int south_id(int n, int s, int i, int j)
{
    int p;
    s = imod(s, n);
    if (i == 0 && j == 0) return 6 * n + 1;
    if (i == 0) return south_id(n, s + 1, j, 0);
    if (i == 1 && j <= 1) return 6 * n + 2 + 2 * s + j;
    p = i == 2 ? 4 * s + j : 4 * s + 3;
    return 1 + 2 * n + imod(p + 2, 4 * n);
}

static void build_cage(cage *c, int n, tu_rng *rng)
{
    int s, i, j, f = 0;
    c->n = n;
    c->nv = 8 * n + 2;
    c->nf = 8 * n;
    c->pos = (double *)calloc(3 * (size_t)c->nv, sizeof(double));
    c->sizes = (int *)malloc(sizeof(int) * (size_t)c->nf);
    c->verts = (int *)malloc(sizeof(int) * 4 * (size_t)c->nf);
    /* Geometry: a bi-cone, then a random perturbation. The values do not
     * matter for exactness (the scheme is linear); they keep the net of
     * unit-ish size with non-degenerate derivatives. */
    for (s = 0; s < n; ++s)
        for (i = 0; i <= 2; ++i)
            for (j = 0; j <= 2; ++j) {
                double a0 = 2 * CAGE_PI * s / n, a1 = 2 * CAGE_PI * (s + 1) / n;
                double x = i * cos(a0) + j * cos(a1);
                double y = i * sin(a0) + j * sin(a1);
                int r = i > j ? i : j;
                int vn = north_id(n, s, i, j);
                double *p = c->pos + 3 * vn;
                p[0] = x;
                p[1] = y;
                p[2] = r == 0 ? 1.2 : (r == 1 ? 0.75 : 0.0);
                if (r < 2) {
                    /* south disk, rotated by half a sector, mirrored in z */
                    double b0 = a0 + CAGE_PI / n, b1 = a1 + CAGE_PI / n;
                    double *q = c->pos + 3 * south_id(n, s, i, j);
                    q[0] = i * cos(b0) + j * cos(b1);
                    q[1] = -(i * sin(b0) + j * sin(b1));
                    q[2] = -p[2];
                }
            }
    for (i = 0; i < 3 * c->nv; ++i) c->pos[i] += tu_range(rng, -0.1, 0.1);
    /* Faces: north cells CCW (seen from +z), south cells reversed; face 0
     * is the tested patch (V, E1, F1, E2). */
    for (s = 0; s < n; ++s)
        for (i = 0; i < 2; ++i)
            for (j = 0; j < 2; ++j, ++f) {
                int *q = c->verts + 4 * f;
                c->sizes[f] = 4;
                q[0] = north_id(n, s, i, j);
                q[1] = north_id(n, s, i + 1, j);
                q[2] = north_id(n, s, i + 1, j + 1);
                q[3] = north_id(n, s, i, j + 1);
            }
    for (s = 0; s < n; ++s)
        for (i = 0; i < 2; ++i)
            for (j = 0; j < 2; ++j, ++f) {
                int *q = c->verts + 4 * f;
                c->sizes[f] = 4;
                q[0] = south_id(n, s, i, j);
                q[1] = south_id(n, s, i, j + 1);
                q[2] = south_id(n, s, i + 1, j + 1);
                q[3] = south_id(n, s, i + 1, j);
            }
    /* The 2n+8 net of the patch in docs/scheme.md §2 order. */
    c->net[0] = 0;
    for (j = 1; j <= n; ++j) {
        c->net[j] = north_id(n, j - 1, 1, 0);
        c->net[n + j] = north_id(n, j - 1, 1, 1);
    }
    c->net[2 * n + 1] = north_id(n, n - 1, 1, 2); /* I1 = (2,-1) */
    c->net[2 * n + 2] = north_id(n, 0, 2, 0);     /* I2 = (2,0) */
    c->net[2 * n + 3] = north_id(n, 0, 2, 1);     /* I3 = (2,1) */
    c->net[2 * n + 4] = north_id(n, 0, 2, 2);     /* I4 = (2,2) */
    c->net[2 * n + 5] = north_id(n, 0, 1, 2);     /* I5 = (1,2) */
    c->net[2 * n + 6] = north_id(n, 0, 0, 2);     /* I6 = (0,2) */
    c->net[2 * n + 7] = north_id(n, 1, 2, 1);     /* I7 = (-1,2) */
}

static void free_cage(cage *c)
{
    free(c->pos);
    free(c->sizes);
    free(c->verts);
}

#endif
