/* Which level-L vertices each patch reads: the ids of its control points,
 * walked from the half-edge mesh. The build gathers through them at once;
 * a topology (topology_build.c) stores them, so that an update does no
 * topology work. */
#include "surface.h"
#include "eval_kernels.h"

/* The 2n+8 vertices of the patch whose EV is the origin of h0 (docs/scheme.md §2
 * order). */
void ccs__gather_net(const ccs_hemesh *m, int h0, int n, int *ids)
{
    int h = h0;
    for (int j = 0; j < n; ++j) {
        ids[1 + j] = ccs__dest(m, h);
        ids[1 + n + j] = ccs__dest(m, ccs__next(m, h));
        h = m->twin[ccs__prev(m, h)];
    }
    ids[0] = m->vert[h0];
#define STEP(x) m->twin[ccs__prev(m, (x))]
    int a = STEP(m->twin[h0]);                     /* E1 -> Fn */
    ids[2 * n + 1] = ccs__dest(m, ccs__next(m, a)); /* I1 */
    a = STEP(a);                                   /* E1 -> I2 */
    ids[2 * n + 2] = ccs__dest(m, a);               /* I2 */
    ids[2 * n + 3] = ccs__dest(m, ccs__next(m, a)); /* I3 */
    int b = STEP(STEP(ccs__next(m, ccs__next(m, h0)))); /* F1 -> I3 */
    ids[2 * n + 4] = ccs__dest(m, ccs__next(m, b)); /* I4 */
    b = STEP(b);                                   /* F1 -> I5 */
    ids[2 * n + 5] = ccs__dest(m, b);               /* I5 */
    ids[2 * n + 6] = ccs__dest(m, ccs__next(m, b)); /* I6 */
    int c = STEP(STEP(ccs__prev(m, h0)));          /* E2 -> I6 */
    ids[2 * n + 7] = ccs__dest(m, ccs__next(m, c)); /* I7 */
#undef STEP
}

/* Vertices of the 3x3 block around the origin c of half-edge h (of a quad)
 * in h's frame, x along h and y along the reverse of prev(h): blk[y][x],
 * c at [1][1], -1 where a face is missing (boundary). */
void ccs__corner_block(const ccs_hemesh *m, int h, int blk[3][3])
{
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 3; ++x) blk[y][x] = -1;
    blk[1][1] = m->vert[h];
    blk[1][2] = ccs__dest(m, h);
    blk[2][2] = ccs__dest(m, ccs__next(m, h));
    blk[2][1] = m->vert[ccs__prev(m, h)];
    int t1 = m->twin[ccs__prev(m, h)];  /* c -> (1,2), face [0,1] x [1,2] */
    if (t1 >= 0) {
        blk[2][0] = ccs__dest(m, ccs__next(m, t1));
        blk[1][0] = ccs__dest(m, ccs__next(m, ccs__next(m, t1)));
        int t2 = m->twin[ccs__prev(m, t1)];  /* c -> (0,1), face [0,1]^2 */
        if (t2 >= 0) {
            blk[0][0] = ccs__dest(m, ccs__next(m, t2));
            blk[0][1] = ccs__dest(m, ccs__next(m, ccs__next(m, t2)));
        }
    }
    int t3 = m->twin[h];  /* (2,1) -> c, face [1,2] x [0,1] */
    if (t3 >= 0) {
        int u = ccs__next(m, t3);  /* c -> (1,0) */
        blk[0][1] = ccs__dest(m, u);
        blk[0][2] = ccs__dest(m, ccs__next(m, u));
        int w = m->twin[u];        /* (1,0) -> c, face [0,1]^2 */
        if (w >= 0) {
            blk[1][0] = ccs__dest(m, ccs__next(m, w));
            blk[0][0] = ccs__dest(m, ccs__next(m, ccs__next(m, w)));
        }
    }
}

/* The four corner blocks of a regular quad from half-edge h0, in the order
 * ccs__fill_regular reads them. */
void ccs__regular_blocks(const ccs_hemesh *m, int h0, int blk[4][3][3])
{
    int h = h0;
    for (int r = 0; r < 4; ++r, h = ccs__next(m, h)) ccs__corner_block(m, h, blk[r]);
}

int ccs__fan_flags(const ccs_hemesh *m, int v)
{
    return (m->vflags[v] & CCS_VF_BOUNDARY ? CCSK_FAN_OPEN : 0) | (m->vflags[v] & CCS_VF_CORNER ? CCSK_FAN_CORNER : 0) |
           (ccs__smooth_dart(m->vflags[v]) ? CCSK_FAN_DART : 0);
}

/* The fan net of vertex v from each sector's (1,1) block; where sectors
 * share a point the last one written stands, -1 where none is. */
void ccs__fan_ids(const ccs_hemesh *m, int v, int *ids)
{
    int k = m->valence[v], h = m->out_he[v];
    for (int q = 0; q < CCSK_FAN_NET(k); ++q) ids[q] = -1;
    for (int i = 0; i < k; ++i) {
        int blk[3][3];
        /* (1,1)'s half-edge towards (0,1): x = -a, y = -b about (1,1). */
        ccs__corner_block(m, ccs__next(m, ccs__next(m, h)), blk);
        for (int a = 0; a <= 2; ++a)
            for (int b = 0; b <= 2; ++b) {
                int id = blk[2 - b][2 - a];
                if (id >= 0) ids[ccsk_fan_index(k, i, a, b)] = id;
            }
        if (i + 1 < k) h = m->twin[ccs__prev(m, h)];
    }
}
