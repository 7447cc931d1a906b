/* Semi-sharp creases (issue 18): ccs_surface_build / ccs_surface_evaluate
 * against the brute-force crease oracle bf_crease.c (Sdc's rules as stated
 * in docs/creases.md, written apart from lib/; checked against OpenSubdiv
 * by test_osd_bf_crease). Needs no OpenSubdiv.
 *
 * Cases (built here, small): disks of n quad sectors (n = 4 is a grid)
 * with semi-sharp lines and single edges (s = 0.5, 1, 2.5, 5), segments
 * ending inside, Chaikin-varied values (2.25, 3.75) and 3 to 5 semi-sharp
 * edges of different sharpness at a vertex, vertex sharpness 1.5 at
 * valence 4 and 5 and on semi-sharp and infinitely sharp crease lines, a
 * semi-sharp edge ending on an infinitely sharp line from one side (the
 * library cuts the mesh along s >= 10), semi-sharp edges continuing an
 * infinitely sharp crease at its dart end, semi-sharp edges and vertices on
 * and at the boundary (a tag on a boundary edge, a semi-sharp one-face
 * corner), semi-sharp spokes and rings at valence-3 and valence-5 vertices,
 * triangles and pentagons next to semi-sharp edges, and non-dyadic values
 * (3+ at a vertex, also on both sides of an infinitely sharp line through
 * it) under several vertex and face numberings: their float sums round
 * differently in another order, and Sdc's order is that of the vertex's
 * edges (float_sums_v5 against its shuffles: 2.8e-10 of the diagonal,
 * float_sums_inf_line under Chaikin 5.2e-10, in the oracle itself). Each
 * under both crease methods and both boundary modes.
 *
 * Per configuration the oracle refines L = ceil(max semi-sharp s) + 2
 * levels (at least 2): none is semi-sharp there, so bc_limit gives the
 * exact limit of every level-L vertex. Each vertex is located at a
 * (ptex face, u, v) of the control mesh by following bc_refine's child
 * numbering (a child face keeps its parent's ptex face and takes the
 * dyadic quarter at its corner), through every face around it (both sides
 * of ptex edges), and the library must give |P - limit| <= 1e-12 of the
 * bounding-box diagonal. Dart vertices are left out of that comparison:
 * bc_limit gives them Sdc's smooth limit mask, ccsmooth the limit of the
 * dart's own rules (docs/creases.md); they are counted.
 * Also, per configuration:
 *   (b) along every edge between two ptex faces (33 points), both sides
 *       within 1e-12 of the diagonal; and the patches on every side of a
 *       level-(L-2) grid line of a ptex face (the library's patch edges
 *       once it has refined ceil(s) steps, and coarser): each vertex on
 *       one (but the vertex points of input vertices and of non-quads'
 *       face points) is also evaluated 2^-44 away diagonally in each
 *       direction (inside the ptex face), which must still be within 1e-12
 *       of the oracle's limit there (the offset moves P by about 1e-14);
 *   (a) a topology and ccs_surface_update (with the same, then moved
 *       positions, in place) equal ccs_surface_build of those positions
 *       bit for bit (P, Su, Sv);
 * and for the cases marked `neg`:
 *   (c) every semi-sharp value raised by 0.25 must move the library more
 *       than 1e-6 of the diagonal away from the oracle (the test can fail).
 * Arguments: a substring of the case names to run only those; --no-semi
 * (a check of this test itself on what the library evaluated before
 * semi-sharp creases) makes every semi-sharp value 0 (s < 2.5) or 10. */
#include "ccsmooth.h"
#include "testutil.h"
#include "bf_crease.h"

#include <string.h>
#include <time.h>

#define TOL 1e-12
#define NEG_MIN 1e-6
#define MAXV 400
#define MAXF 200
#define MAXI 900
#define MAXC 96
#define MAXS 16

typedef struct tcase {
    char name[48];
    int n, k;                 /* disk: n sectors of k x k quads */
    int nv, nf, ni;
    double pos[3 * MAXV];
    int sizes[MAXF], verts[MAXI];
    int nc, cv[2 * MAXC];     /* crease edges and sharpness */
    float cs[MAXC];
    int ns, sv[MAXS];         /* sharp vertices */
    float vs[MAXS];
    int neg;                  /* run the negative control */
} tcase;

static double vdist(const double *a, const double *b)
{
    double x = a[0] - b[0], y = a[1] - b[1], z = a[2] - b[2];
    return sqrt(x * x + y * y + z * z);
}

/* ---- cases --------------------------------------------------------------- */

/* Vertex (a, b) of sector q: the centre, spoke q (b = 0), spoke q + 1
 * (a = 0), or the sector's inside. */
static int dv(const tcase *c, int q, int a, int b)
{
    int n = c->n, k = c->k;
    q = ((q % n) + n) % n;
    if (a == 0 && b == 0) return 0;
    if (b == 0) return 1 + q * k + (a - 1);
    if (a == 0) return 1 + ((q + 1) % n) * k + (b - 1);
    return 1 + n * k + q * k * k + (a - 1) * k + (b - 1);
}

static double bump(double x, double y) { return 0.3 * sin(0.9 * x + 0.2) * cos(0.7 * y - 0.1) + 0.05 * x * y; }

static tcase *make_disk(tcase *c, int n, int k, const char *name)
{
    const double pi = 3.14159265358979323846;
    int q, a, b;
    memset(c, 0, sizeof *c);
    snprintf(c->name, sizeof c->name, "%s", name);
    c->n = n;
    c->k = k;
    c->nv = 1 + n * k + n * k * k;
    for (q = 0; q < n; ++q)
        for (a = 0; a <= k; ++a)
            for (b = 0; b <= k; ++b) {
                double a0 = 2 * pi * q / n, a1 = 2 * pi * (q + 1) / n, *p = c->pos + 3 * dv(c, q, a, b);
                p[0] = a * cos(a0) + b * cos(a1);
                p[1] = a * sin(a0) + b * sin(a1);
                p[2] = bump(p[0], p[1]);
            }
    for (q = 0; q < n; ++q)
        for (a = 0; a < k; ++a)
            for (b = 0; b < k; ++b) {
                int *f = c->verts + c->ni;
                f[0] = dv(c, q, a, b);
                f[1] = dv(c, q, a + 1, b);
                f[2] = dv(c, q, a + 1, b + 1);
                f[3] = dv(c, q, a, b + 1);
                c->sizes[c->nf++] = 4;
                c->ni += 4;
            }
    return c;
}

static void crease(tcase *c, int a, int b, float s)
{
    c->cv[2 * c->nc] = a;
    c->cv[2 * c->nc + 1] = b;
    c->cs[c->nc++] = s;
}

/* spoke q from ring a0 to ring a1 */
static void spoke(tcase *c, int q, int a0, int a1, float s)
{
    int a;
    for (a = a0; a < a1; ++a) crease(c, dv(c, q, a, 0), dv(c, q, a + 1, 0), s);
}

static void vsharp(tcase *c, int v, float s)
{
    c->sv[c->ns] = v;
    c->vs[c->ns++] = s;
}

/* Face f (a quad) split into two triangles along its diagonal 0-2. */
static void split_quad(tcase *c, int f)
{
    int sizes[MAXF], verts[MAXI], nf = 0, ni = 0, g, o = 0, j;
    for (g = 0; g < c->nf; o += c->sizes[g], ++g) {
        const int *v = c->verts + o;
        if (g == f) {
            int t[6] = {v[0], v[1], v[2], v[0], v[2], v[3]};
            memcpy(verts + ni, t, sizeof t);
            ni += 6;
            sizes[nf++] = 3;
            sizes[nf++] = 3;
        } else {
            for (j = 0; j < c->sizes[g]; ++j) verts[ni++] = v[j];
            sizes[nf++] = c->sizes[g];
        }
    }
    memcpy(c->sizes, sizes, sizeof(int) * (size_t)nf);
    memcpy(c->verts, verts, sizeof(int) * (size_t)ni);
    c->nf = nf;
    c->ni = ni;
}

/* Faces fa and fb removed, faces (n0 corners: v0) and (n1: v1) added. */
static void replace_two(tcase *c, int fa, int fb, int n0, const int *v0, int n1, const int *v1)
{
    int sizes[MAXF], verts[MAXI], nf = 0, ni = 0, g, o = 0, j;
    for (g = 0; g < c->nf; o += c->sizes[g], ++g) {
        if (g == fa || g == fb) continue;
        for (j = 0; j < c->sizes[g]; ++j) verts[ni++] = c->verts[o + j];
        sizes[nf++] = c->sizes[g];
    }
    memcpy(verts + ni, v0, sizeof(int) * (size_t)n0);
    ni += n0;
    sizes[nf++] = n0;
    memcpy(verts + ni, v1, sizeof(int) * (size_t)n1);
    ni += n1;
    sizes[nf++] = n1;
    memcpy(c->sizes, sizes, sizeof(int) * (size_t)nf);
    memcpy(c->verts, verts, sizeof(int) * (size_t)ni);
    c->nf = nf;
    c->ni = ni;
}

/* The case renumbered: vertices (reversed when seed is 0, else a
 * deterministic shuffle), and for seed > 0 also the face order and each
 * face's first corner. Sums of 3+ non-dyadic sharpness values at a vertex
 * (Chaikin's mean, the fractional weight) round differently in another
 * order, and Sdc sums in its own order of a vertex's edges
 * (docs/creases.md), which these numberings move around. */
static void renumber(tcase *d, const tcase *c, const char *name, unsigned seed)
{
    int perm[MAXV], forder[MAXF], start[MAXF + 1], v, f, j, x;
    unsigned st = seed;
    *d = *c;
    snprintf(d->name, sizeof d->name, "%s", name);
    for (v = 0; v < c->nv; ++v) perm[v] = seed ? v : c->nv - 1 - v;
    for (v = c->nv - 1; v > 0 && seed; --v) {
        int r, t;
        st = st * 1103515245u + 12345u;
        r = (int)((st >> 8) % (unsigned)(v + 1));
        t = perm[v];
        perm[v] = perm[r];
        perm[r] = t;
    }
    for (v = 0; v < c->nv; ++v)
        for (x = 0; x < 3; ++x) d->pos[3 * perm[v] + x] = c->pos[3 * v + x];
    start[0] = 0;
    for (f = 0; f < c->nf; ++f) {
        start[f + 1] = start[f] + c->sizes[f];
        forder[f] = f;
    }
    for (f = c->nf - 1; f > 0 && seed; --f) {
        int r, t;
        st = st * 1103515245u + 12345u;
        r = (int)((st >> 8) % (unsigned)(f + 1));
        t = forder[f];
        forder[f] = forder[r];
        forder[r] = t;
    }
    d->ni = 0;
    for (j = 0; j < c->nf; ++j) {
        int g = forder[j], n = c->sizes[g], rot = 0, k;
        if (seed) {
            st = st * 1103515245u + 12345u;
            rot = (int)((st >> 8) % (unsigned)n);
        }
        d->sizes[j] = n;
        for (k = 0; k < n; ++k) d->verts[d->ni++] = perm[c->verts[start[g] + (k + rot) % n]];
    }
    for (j = 0; j < 2 * c->nc; ++j) d->cv[j] = perm[c->cv[j]];
    for (j = 0; j < c->ns; ++j) d->sv[j] = perm[c->sv[j]];
}

static tcase g_cases[48];

static int make_cases(void)
{
    static const float semis[4] = {0.5f, 1.0f, 2.5f, 5.0f};
    int n = 0, q, j;
    char nm[48];
    tcase *c;
    for (q = 0; q < 4; ++q) {
        /* s = 5 needs L = 7: a smaller disk keeps it quick */
        int k = q == 3 ? 2 : 3;
        snprintf(nm, sizeof nm, "line_s%g", semis[q]);
        c = make_disk(&g_cases[n++], 4, k, nm);   /* boundary to boundary */
        spoke(c, 0, 0, k, semis[q]);
        spoke(c, 2, 0, k, semis[q]);
        c->neg = q == 0 || q == 2;
        snprintf(nm, sizeof nm, "edge_s%g", semis[q]);
        c = make_disk(&g_cases[n++], 4, k, nm);   /* one inner edge */
        spoke(c, 1, k - 2, k - 1, semis[q]);
        c->neg = q == 3;
    }
    c = make_disk(&g_cases[n++], 4, 3, "segment_s2.5");   /* ends inside */
    spoke(c, 0, 0, 2, 2.5f);
    spoke(c, 2, 0, 1, 2.5f);
    c = make_disk(&g_cases[n++], 4, 3, "vertex_v4_s1.5");
    vsharp(c, 0, 1.5f);
    c->neg = 1;
    c = make_disk(&g_cases[n++], 5, 3, "vertex_v5_s1.5");
    vsharp(c, 0, 1.5f);
    vsharp(c, dv(c, 2, 1, 1), 2.25f);
    c = make_disk(&g_cases[n++], 4, 3, "vertex_on_semi_line");
    spoke(c, 0, 0, 3, 2.5f);
    spoke(c, 2, 0, 3, 2.5f);
    vsharp(c, 0, 1.5f);
    c = make_disk(&g_cases[n++], 5, 3, "vertex_on_inf_line");
    spoke(c, 0, 0, 3, 10.0f);
    spoke(c, 2, 0, 3, 10.0f);
    vsharp(c, 0, 1.5f);
    vsharp(c, dv(c, 0, 2, 0), 1.5f);
    c->neg = 1;
    /* a semi-sharp edge reaching an infinitely sharp line from one side:
     * the line's vertex is a corner while it lasts, then a crease again */
    c = make_disk(&g_cases[n++], 4, 3, "semi_to_inf_line");
    spoke(c, 0, 0, 3, 10.0f);
    spoke(c, 2, 0, 3, 12.0f);
    spoke(c, 1, 0, 2, 2.5f);
    crease(c, dv(c, 0, 2, 0), dv(c, 0, 2, 1), 0.5f);
    c->neg = 1;
    /* an infinitely sharp crease ending at a dart, continued by semi-sharp
     * edges: straight on, and at a right angle */
    c = make_disk(&g_cases[n++], 4, 3, "dart_then_semi_straight");
    spoke(c, 0, 0, 3, 10.0f);
    spoke(c, 2, 0, 2, 2.5f);
    c->neg = 1;
    c = make_disk(&g_cases[n++], 4, 3, "dart_then_semi_turn");
    spoke(c, 0, 0, 3, 10.0f);
    spoke(c, 1, 0, 1, 1.0f);
    c = make_disk(&g_cases[n++], 5, 3, "dart_at_v5_then_semi");
    spoke(c, 0, 0, 3, 10.0f);
    spoke(c, 2, 0, 2, 2.5f);
    /* the boundary: a semi-sharp edge into a boundary vertex, a tag on a
     * boundary edge (infinite whatever it says), semi-sharp vertices on the
     * boundary (2 faces) and at a one-face corner (semi-sharp in edge-only
     * mode, infinite in edge-and-corner) */
    c = make_disk(&g_cases[n++], 4, 3, "boundary_semi");
    spoke(c, 1, 1, 3, 2.5f);
    crease(c, dv(c, 0, 3, 1), dv(c, 0, 3, 2), 0.5f);
    vsharp(c, dv(c, 2, 3, 0), 1.5f);
    vsharp(c, dv(c, 3, 3, 3), 0.75f);
    crease(c, dv(c, 2, 3, 2), dv(c, 2, 2, 2), 1.0f);
    c->neg = 1;
    /* extraordinary vertices */
    c = make_disk(&g_cases[n++], 3, 3, "v3_spoke_s2.5");
    spoke(c, 1, 0, 3, 2.5f);
    c = make_disk(&g_cases[n++], 5, 2, "v5_line_s2.25_3.75");
    spoke(c, 1, 0, 2, 2.25f);
    spoke(c, 4, 0, 2, 3.75f);
    c->neg = 1;
    c = make_disk(&g_cases[n++], 3, 3, "v3_all_spokes");
    spoke(c, 0, 0, 2, 0.5f);
    spoke(c, 1, 0, 2, 2.25f);
    spoke(c, 2, 0, 1, 1.0f);
    c = make_disk(&g_cases[n++], 5, 3, "v5_ring_s1.5");
    for (q = 0; q < 5; ++q) {
        crease(c, dv(c, q, 1, 0), dv(c, q, 1, 1), 1.5f);
        crease(c, dv(c, q, 1, 1), dv(c, q, 0, 1), 1.5f);
    }
    /* non-quads next to semi-sharp edges */
    c = make_disk(&g_cases[n++], 4, 3, "triangles");
    spoke(c, 0, 0, 3, 2.5f);
    spoke(c, 2, 0, 3, 2.5f);
    split_quad(c, 0);                                /* at the centre, on spoke 0 */
    c = make_disk(&g_cases[n++], 4, 3, "triangle_diagonal");
    split_quad(c, 4);                                /* sector 0, (1,1) */
    crease(c, dv(c, 0, 1, 1), dv(c, 0, 2, 2), 1.5f);
    spoke(c, 1, 0, 3, 0.5f);
    c->neg = 1;
    /* sector 0's quads (1,0) and (1,1) as a pentagon on spoke 0 and a
     * triangle, a semi-sharp edge between them */
    c = make_disk(&g_cases[n++], 4, 3, "pentagon_triangle");
    {
        int pent[5] = {dv(c, 0, 1, 0), dv(c, 0, 2, 0), dv(c, 0, 2, 1), dv(c, 0, 2, 2), dv(c, 0, 1, 2)};
        int tri[3] = {dv(c, 0, 1, 0), dv(c, 0, 1, 2), dv(c, 0, 1, 1)};
        replace_two(c, 3, 4, 5, pent, 3, tri);
        spoke(c, 0, 0, 3, 2.5f);
        crease(c, pent[0], pent[4], 1.0f);
    }
    /* Chaikin: different values meeting at a vertex, varying along a line */
    c = make_disk(&g_cases[n++], 4, 3, "chaikin_four_at_v4");
    {
        static const float s4[4] = {0.5f, 2.25f, 3.75f, 1.0f};
        for (q = 0; q < 4; ++q) spoke(c, q, 0, 1 + (q & 1), s4[q]);
    }
    c->neg = 1;
    c = make_disk(&g_cases[n++], 4, 3, "chaikin_varying_line");
    crease(c, dv(c, 0, 0, 0), dv(c, 0, 1, 0), 3.75f);
    crease(c, dv(c, 0, 1, 0), dv(c, 0, 2, 0), 2.25f);
    crease(c, dv(c, 0, 2, 0), dv(c, 0, 3, 0), 0.5f);
    spoke(c, 2, 0, 3, 2.25f);
    c = make_disk(&g_cases[n++], 5, 2, "chaikin_five_at_v5");
    {
        static const float s5[5] = {1.0f, 2.25f, 3.75f, 0.5f, 2.5f};
        for (q = 0; q < 5; ++q) spoke(c, q, 0, 1 + (q & 1), s5[q]);
    }
    c = make_disk(&g_cases[n++], 4, 3, "chaikin_three_and_vertex");
    for (j = 0; j < 3; ++j) spoke(c, j, 0, 2, j == 0 ? 0.5f : j == 1 ? 3.75f : 2.25f);
    vsharp(c, 0, 1.5f);
    /* float sums in Sdc's order: non-dyadic values, 3+ at a vertex, under
     * several numberings; also split by an infinitely sharp line (the
     * library's two copies of the vertex must sum like Sdc's one) */
    c = make_disk(&g_cases[n++], 5, 2, "float_sums_v5");
    spoke(c, 0, 0, 2, 0.3f);
    spoke(c, 1, 0, 2, 2.2f);
    spoke(c, 2, 0, 1, 0.7f);
    spoke(c, 3, 0, 2, 0.6f);
    spoke(c, 4, 0, 1, 1.1f);
    renumber(&g_cases[n], c, "float_sums_v5_rev", 0);
    ++n;
    renumber(&g_cases[n], c, "float_sums_v5_shuf1", 1);
    ++n;
    renumber(&g_cases[n], c, "float_sums_v5_shuf2", 2);
    ++n;
    c = make_disk(&g_cases[n++], 6, 2, "float_blend_v6");  /* 4 decaying values and the vertex's */
    spoke(c, 0, 0, 1, 0.3f);
    spoke(c, 1, 0, 1, 0.7f);
    spoke(c, 2, 0, 1, 0.6f);
    spoke(c, 4, 0, 1, 0.9f);
    vsharp(c, 0, 0.35f);
    renumber(&g_cases[n], c, "float_blend_v6_shuf3", 3);
    ++n;
    c = make_disk(&g_cases[n++], 6, 2, "float_sums_inf_line");
    spoke(c, 0, 0, 2, 10.0f);
    spoke(c, 3, 0, 2, 10.0f);
    spoke(c, 1, 0, 2, 0.3f);   /* float sums of these 4 differ by rotation */
    spoke(c, 2, 0, 1, 2.2f);
    spoke(c, 4, 0, 2, 1.1f);
    spoke(c, 5, 0, 1, 1.3f);
    renumber(&g_cases[n], c, "float_sums_inf_line_rev", 0);
    ++n;
    renumber(&g_cases[n], c, "float_sums_inf_line_shuf4", 4);
    ++n;
    renumber(&g_cases[n], c, "float_sums_inf_line_shuf5", 5);
    ++n;
    /* a dart's semi-sharp edges that Sdc's order (from the lowest face)
     * lists against the fan's: the renumberings move that face */
    c = make_disk(&g_cases[n++], 4, 2, "dart_two_semi_v4");
    spoke(c, 0, 0, 2, 10.0f);
    spoke(c, 1, 0, 2, 2.0f);
    spoke(c, 3, 0, 1, 0.5f);
    renumber(&g_cases[n], c, "dart_two_semi_v4_shuf6", 6);
    ++n;
    renumber(&g_cases[n], c, "dart_two_semi_v4_shuf7", 7);
    ++n;
    /* a corner that three infinitely sharp edges cut into three: Chaikin
     * averages the semi-sharp edges of all its fans */
    c = make_disk(&g_cases[n++], 6, 2, "corner3_semi_v6");
    spoke(c, 0, 0, 2, 10.0f);
    spoke(c, 2, 0, 2, 10.0f);
    spoke(c, 4, 0, 2, 10.0f);
    spoke(c, 1, 0, 2, 2.5f);
    spoke(c, 3, 0, 1, 0.5f);
    spoke(c, 5, 0, 2, 1.25f);
    renumber(&g_cases[n], c, "corner3_semi_v6_shuf8", 8);
    ++n;
    return n;
}

/* ---- the library ---------------------------------------------------------- */

typedef struct libmesh {
    ccs_mesh m;
    double cs[MAXC], vs[MAXS];
} libmesh;

/* raise: added to every semi-sharp value (the negative control) */
static void lib_mesh(const tcase *c, int method, int mode, const double *pos, double raise, libmesh *lm)
{
    int i;
    memset(lm, 0, sizeof *lm);
    for (i = 0; i < c->nc; ++i) lm->cs[i] = c->cs[i] + (c->cs[i] > 0 && c->cs[i] < 10 ? raise : 0);
    for (i = 0; i < c->ns; ++i) lm->vs[i] = c->vs[i] + (c->vs[i] > 0 && c->vs[i] < 10 ? raise : 0);
    lm->m.vertex_count = c->nv;
    lm->m.positions = pos;
    lm->m.face_count = c->nf;
    lm->m.face_sizes = c->sizes;
    lm->m.face_vertices = c->verts;
    lm->m.boundary = mode == BC_EDGE_ONLY ? ccs_boundary_edge_only : ccs_boundary_edge_and_corner;
    lm->m.crease_count = c->nc;
    lm->m.crease_vertices = c->cv;
    lm->m.crease_sharpness = lm->cs;
    lm->m.sharp_vertex_count = c->ns;
    lm->m.sharp_vertices = c->sv;
    lm->m.vertex_sharpness = lm->vs;
    lm->m.crease_method = method == BC_CREASE_CHAIKIN ? ccs_crease_chaikin : ccs_crease_uniform;
}

static const ccs_scheme g_cc = {ccs_rule_catmull_clark, 1.0};

static ccs_surface *lib_build(const ccs_mesh *m, void **mem, ccs_status *st, ccs_error *err)
{
    size_t b = 0;
    ccs_surface *s = NULL;
    memset(err, 0, sizeof *err);
    *mem = NULL;
    *st = ccs_surface_memory_bound(m, &g_cc, &b);
    if (*st != ccs_status_ok) return NULL;
    *mem = malloc(b ? b : 8);
    *st = ccs_surface_build(m, &g_cc, *mem, b, &s, err);
    if (*st != ccs_status_ok) {
        free(*mem);
        *mem = NULL;
        return NULL;
    }
    return s;
}

/* P (and Su, Sv when d) at n samples; 0 when the call fails */
static int lib_eval(const ccs_surface *s, const ccs_sample *smp, size_t n, double *P, double *Su,
                    double *Sv)
{
    ccs_outputs o;
    ccs_error err;
    ccs_status st;
    memset(&o, 0, sizeof o);
    o.P = P;
    o.Su = Su;
    o.Sv = Sv;
    st = ccs_surface_evaluate(s, smp, n, &o, &err);
    if (!CCS_SUCCEEDED(st)) {
        CHECK_MSG(0, "evaluate: %s (sample %lld: %s)", ccs_status_string(st), err.sample, err.message);
        return 0;
    }
    return 1;
}

/* ---- the oracle's levels with their ptex coordinates ---------------------- */

typedef struct level {
    bc_mesh m;
    int *ptex;    /* per face */
    double *uv;   /* per face: (u, v) of its 4 corners (level >= 1) */
    int *origin;  /* per vertex: the level-0 vertex it is the vertex point
                     of (through every level), else -1 */
    unsigned char *irr; /* per vertex: the vertex point (through every level)
                     of a level-0 vertex or of a non-quad's face point */
} level;

static void level_free(level *l)
{
    bc_mesh_free(&l->m);
    free(l->ptex);
    free(l->uv);
    free(l->origin);
    free(l->irr);
}

/* Level l + 1's ptex coordinates from level l (bc_refine: the child at
 * corner k of face f is fofs[f] + k, corners (vertex k, edge k, face
 * point, edge k - 1)). At level 0 a quad is one ptex face with corners
 * (0,0) (1,0) (1,1) (0,1); an n-gon's child k is its sub-face k. */
static void child_coords(const level *p, const int *first, level *c)
{
    static const double cu[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    const bc_mesh *m = &p->m;
    int f, i, x, nv = c->m.nv;
    c->ptex = (int *)malloc(sizeof(int) * (size_t)c->m.nf);
    c->uv = (double *)malloc(sizeof(double) * 8 * (size_t)c->m.nf);
    c->origin = (int *)malloc(sizeof(int) * (size_t)nv);
    c->irr = (unsigned char *)calloc((size_t)nv, 1);
    for (i = 0; i < nv; ++i) c->origin[i] = -1;
    for (i = 0; i < m->nv; ++i) {
        c->origin[m->nf + m->ne + i] = p->origin[i];
        c->irr[m->nf + m->ne + i] = p->irr[i];
    }
    for (f = 0; f < m->nf && first; ++f) c->irr[f] = m->fofs[f + 1] - m->fofs[f] != 4;
    for (f = 0; f < m->nf; ++f) {
        int n = m->fofs[f + 1] - m->fofs[f], k;
        for (k = 0; k < n; ++k) {
            int ch = m->fofs[f] + k;
            double *o = c->uv + 8 * ch;
            if (first) {  /* level 0 */
                if (n == 4) {
                    int k1 = (k + 1) & 3, km = (k + 3) & 3;
                    c->ptex[ch] = first[f];
                    for (x = 0; x < 2; ++x) {
                        o[x] = cu[k][x];
                        o[2 + x] = 0.5 * (cu[k][x] + cu[k1][x]);
                        o[4 + x] = 0.5;
                        o[6 + x] = 0.5 * (cu[k][x] + cu[km][x]);
                    }
                } else {
                    c->ptex[ch] = first[f] + k;
                    memcpy(o, cu, sizeof cu);
                }
            } else {
                const double *pu = p->uv + 8 * f;
                int k1 = (k + 1) & 3, km = (k + 3) & 3;
                c->ptex[ch] = p->ptex[f];
                for (x = 0; x < 2; ++x) {
                    o[x] = pu[2 * k + x];
                    o[2 + x] = 0.5 * (pu[2 * k + x] + pu[2 * k1 + x]);
                    o[4 + x] = 0.25 * (pu[x] + pu[2 + x] + pu[4 + x] + pu[6 + x]);
                    o[6 + x] = 0.5 * (pu[2 * k + x] + pu[2 * km + x]);
                }
            }
        }
    }
}

/* ---- one configuration ----------------------------------------------------- */

static const char *rule_name(int r)
{
    return r == BC_RULE_SMOOTH ? "smooth" : r == BC_RULE_DART ? "dart" : r == BC_RULE_CREASE ? "crease" : "corner";
}

typedef struct pt {
    ccs_sample s;
    int v;  /* level-L vertex */
} pt;

static int g_configs = 0, g_failed = 0, g_negs = 0;
static long g_points = 0, g_seam_points = 0, g_side_points = 0, g_darts = 0;
static double g_worst = 0, g_worst_seam = 0, g_worst_side = 0, g_worst_neg_min = 1e300;
static char g_worst_where[200] = "";

static double diag_of(const tcase *c)
{
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    int i, x;
    for (i = 0; i < c->ni; ++i)
        for (x = 0; x < 3; ++x) {
            double t = c->pos[3 * c->verts[i] + x];
            lo[x] = t < lo[x] ? t : lo[x];
            hi[x] = t > hi[x] ? t : hi[x];
        }
    return vdist(lo, hi);
}

static void run_config(const tcase *c, int method, int mode)
{
    const char *mname = method == BC_CREASE_CHAIKIN ? "chaikin" : "uniform";
    const char *bname = mode == BC_EDGE_ONLY ? "edge-only" : "edge+corner";
    double size = diag_of(c), smax = 0, worst = 0, seam = 0, negw = -1, side = 0;
    int L, l, i, j, fails = 0, ndart = 0, nseam = 0, nside = 0, upd_ok = -1, first[MAXF], nptex = 0;
    int wi = -1;
    level *lv;
    libmesh lm;
    ccs_surface *surf;
    ccs_status st;
    ccs_error err;
    void *mem;
    pt *pts;
    ccs_sample *smp;
    double *lim, *P;
    int np = 0, cap;
    char emsg[160];
    unsigned probs = 0;
    clock_t t0 = clock();

    ++g_configs;
    for (i = 0; i < c->nc; ++i)
        if (c->cs[i] < 10 && c->cs[i] > smax) smax = c->cs[i];
    for (i = 0; i < c->ns; ++i)
        if (c->vs[i] < 10 && c->vs[i] > smax) smax = c->vs[i];
    L = (int)ceil(smax) + 2;
    if (L < 2) L = 2;

    lib_mesh(c, method, mode, c->pos, 0.0, &lm);
    surf = lib_build(&lm.m, &mem, &st, &err);
    if (!surf) {
        CHECK_MSG(0, "%s %s %s: build: %s (%s)", c->name, mname, bname, ccs_status_string(st), err.message);
        printf("%-26s %-7s %-11s build: %s  FAIL\n", c->name, mname, bname, ccs_status_string(st));
        ++g_failed;
        return;
    }
    for (i = 0; i < c->nf; ++i) {
        first[i] = nptex;
        nptex += c->sizes[i] == 4 ? 1 : c->sizes[i];
        CHECK_MSG(ccs_surface_ptex_first(surf, i) == first[i], "%s: face %d: ptex first %d, expected %d",
                  c->name, i, ccs_surface_ptex_first(surf, i), first[i]);
    }
    CHECK(ccs_surface_ptex_face_count(surf) == nptex);

    /* the oracle, L levels */
    lv = (level *)calloc((size_t)L + 1, sizeof(level));
    if (bc_mesh_build(&lv[0].m, c->nv, c->pos, c->nf, c->sizes, c->verts, c->nc, c->cv, c->cs, c->ns, c->sv,
                      c->vs, mode, method, &probs, emsg, sizeof emsg)) {
        CHECK_MSG(0, "%s: oracle rejects the mesh: %s", c->name, emsg);
        free(lv);
        free(mem);
        ++g_failed;
        return;
    }
    CHECK_MSG(probs == 0, "%s: oracle finds problems 0x%x (%s)", c->name, probs, emsg);
    lv[0].origin = (int *)malloc(sizeof(int) * (size_t)c->nv);
    lv[0].irr = (unsigned char *)malloc((size_t)c->nv);
    for (i = 0; i < c->nv; ++i) {
        lv[0].origin[i] = i;
        lv[0].irr[i] = 1;
    }
    for (l = 0; l < L; ++l) {
        if (bc_refine(&lv[l].m, &lv[l + 1].m)) {
            CHECK_MSG(0, "%s: oracle refinement failed", c->name);
            L = l;
            break;
        }
        child_coords(&lv[l], l == 0 ? first : NULL, &lv[l + 1]);
    }
    CHECK_MSG(!bc_has_semisharp(&lv[L].m), "%s: semi-sharp values left at level %d", c->name, L);
    lim = (double *)malloc(sizeof(double) * 3 * (size_t)lv[L].m.nv);
    CHECK(bc_limit(&lv[L].m, lim) == 0);

    /* every level-L vertex through each face around it, (ptex, u, v) once */
    {
        const bc_mesh *m = &lv[L].m;
        cap = 4 * m->nf;
        pts = (pt *)malloc(sizeof(pt) * (size_t)cap);
        for (i = 0; i < m->nv; ++i) {
            int i0 = np, r = bc_vertex_rule(m, i);
            if (m->vfofs[i + 1] == m->vfofs[i]) continue;
            if (r == BC_RULE_DART) { /* Sdc's dart limit is not ccsmooth's (header) */
                ++ndart;
                continue;
            }
            for (j = m->vfofs[i]; j < m->vfofs[i + 1]; ++j) {
                int f = m->vf[j], k, q, dup = 0;
                for (k = 0; k < 4 && m->fv[4 * f + k] != i; ++k) {}
                for (q = i0; q < np && !dup; ++q)
                    dup = pts[q].s.face == lv[L].ptex[f] && pts[q].s.u == lv[L].uv[8 * f + 2 * k] &&
                          pts[q].s.v == lv[L].uv[8 * f + 2 * k + 1];
                if (dup) continue;
                pts[np].s.face = lv[L].ptex[f];
                pts[np].s.u = lv[L].uv[8 * f + 2 * k];
                pts[np].s.v = lv[L].uv[8 * f + 2 * k + 1];
                pts[np].v = i;
                ++np;
            }
        }
    }
    smp = (ccs_sample *)malloc(sizeof(ccs_sample) * (size_t)np);
    P = (double *)malloc(sizeof(double) * 3 * (size_t)np);
    for (i = 0; i < np; ++i) smp[i] = pts[i].s;
    if (lib_eval(surf, smp, (size_t)np, P, NULL, NULL)) {
        for (i = 0; i < np; ++i) {
            double e = vdist(P + 3 * i, lim + 3 * pts[i].v) / size;
            if (e > worst) {
                worst = e;
                wi = i;
            }
            if (e > TOL && fails++ < 4) {
                int v = pts[i].v;
                fprintf(stderr, "  %s %s %s: level-%d vertex %d (%s, vertex point of input vertex %d) at "
                        "ptex %d (%.17g, %.17g) [input face %d]: P (%.15g %.15g %.15g) oracle (%.15g "
                        "%.15g %.15g), rel err %.2e\n", c->name, mname, bname, L, v,
                        rule_name(bc_vertex_rule(&lv[L].m, v)), lv[L].origin[v], smp[i].face, smp[i].u,
                        smp[i].v, ccs_surface_ptex_base_face(surf, smp[i].face), P[3 * i], P[3 * i + 1],
                        P[3 * i + 2], lim[3 * pts[i].v], lim[3 * pts[i].v + 1], lim[3 * pts[i].v + 2], e);
            }
        }
    } else {
        ++fails;
    }

    /* (b) the patches on each side of the level-(L-2) grid lines */
    {
        double g = ldexp(1.0, L - 2), e = ldexp(1.0, -44), *Pn;
        ccs_sample *ns = (ccs_sample *)malloc(sizeof(ccs_sample) * 4 * (size_t)np);
        int *nv = (int *)malloc(sizeof(int) * 4 * (size_t)np), nn = 0, q, bad = 0;
        for (i = 0; i < np; ++i) {
            double gu = smp[i].u * g, gv = smp[i].v * g;
            /* not at irregular points: there P moves like the offset to a
             * power below 1 (the subdominant eigenvalue) */
            if ((gu != floor(gu) && gv != floor(gv)) || lv[L].irr[pts[i].v]) continue;
            for (q = 0; q < 4; ++q) {
                double u = smp[i].u + (q & 1 ? e : -e), v = smp[i].v + (q & 2 ? e : -e);
                if (u < 0 || u > 1 || v < 0 || v > 1) continue;
                ns[nn].face = smp[i].face;
                ns[nn].u = u;
                ns[nn].v = v;
                nv[nn++] = pts[i].v;
            }
        }
        Pn = (double *)malloc(sizeof(double) * 3 * (size_t)(nn ? nn : 1));
        if (nn && lib_eval(surf, ns, (size_t)nn, Pn, NULL, NULL))
            for (i = 0; i < nn; ++i) {
                double d = vdist(Pn + 3 * i, lim + 3 * nv[i]) / size;
                if (d > side) side = d;
                if (d > TOL && bad++ < 4)
                    fprintf(stderr, "  %s %s %s: beside a patch edge: ptex %d (%.17g, %.17g): P (%.15g %.15g "
                            "%.15g), oracle at 2^-44 (%.15g %.15g %.15g), rel err %.2e\n", c->name, mname,
                            bname, ns[i].face, ns[i].u, ns[i].v, Pn[3 * i], Pn[3 * i + 1], Pn[3 * i + 2],
                            lim[3 * nv[i]], lim[3 * nv[i] + 1], lim[3 * nv[i] + 2], d);
            }
        nside = nn;
        free(ns);
        free(nv);
        free(Pn);
    }

    /* (b) both sides of every edge between two ptex faces (level 1) */
    {
        const bc_mesh *m = &lv[1].m;
        ccs_sample s2[66];
        double P2[198];
        int e, seam_bad = 0;
        for (e = 0; e < m->ne; ++e) {
            int f0 = m->ef[2 * e], f1 = m->ef[2 * e + 1], sd, q;
            double ua[2][2], ub[2][2];
            if (m->enf[e] != 2 || lv[1].ptex[f0] == lv[1].ptex[f1]) continue;
            for (sd = 0; sd < 2; ++sd) {
                int f = sd ? f1 : f0, k;
                for (k = 0; k < 4; ++k) {
                    if (m->fv[4 * f + k] == m->ev[2 * e]) memcpy(ua[sd], lv[1].uv + 8 * f + 2 * k, 16);
                    if (m->fv[4 * f + k] == m->ev[2 * e + 1]) memcpy(ub[sd], lv[1].uv + 8 * f + 2 * k, 16);
                }
                for (q = 0; q <= 32; ++q) {
                    double t = q / 32.0;
                    ccs_sample *s = s2 + 33 * sd + q;
                    s->face = lv[1].ptex[f];
                    s->u = ua[sd][0] + t * (ub[sd][0] - ua[sd][0]);
                    s->v = ua[sd][1] + t * (ub[sd][1] - ua[sd][1]);
                }
            }
            if (!lib_eval(surf, s2, 66, P2, NULL, NULL)) break;
            for (q = 0; q <= 32; ++q) {
                double d = vdist(P2 + 3 * q, P2 + 3 * (33 + q)) / size;
                if (d > seam) seam = d;
                if (d > TOL && seam_bad++ < 4)
                    fprintf(stderr, "  %s %s %s: ptex edge: ptex %d (%.9g,%.9g) vs ptex %d (%.9g,%.9g): "
                            "|dP| %.2e of the diagonal\n", c->name, mname, bname, s2[q].face, s2[q].u,
                            s2[q].v, s2[33 + q].face, s2[33 + q].u, s2[33 + q].v, d);
            }
            nseam += 33;
        }
    }

    /* (a) topology + update (same positions, then moved, in place) against
     * builds: bit for bit */
    {
        int nu = np < 30000 ? np : 30000, stride = np / (nu ? nu : 1), moved;
        double *pos2 = (double *)malloc(sizeof(double) * 3 * (size_t)c->nv);
        double *A = (double *)malloc(sizeof(double) * 9 * (size_t)nu), *B = (double *)malloc(sizeof(double) * 9 * (size_t)nu);
        ccs_sample *us = (ccs_sample *)malloc(sizeof(ccs_sample) * (size_t)(nu ? nu : 1));
        size_t sb = ccs_topology_scratch_bytes(&lm.m), tb = 0, ub = 0;
        void *scr = malloc(sb ? sb : 8), *tm = NULL, *um = NULL;
        ccs_topology *topo = NULL;
        ccs_surface *u = NULL;
        for (i = 0; i < nu; ++i) us[i] = smp[i * (stride ? stride : 1)];
        for (i = 0; i < 3 * c->nv; ++i) pos2[i] = c->pos[i] + 0.2 * sin(1.7 * i + 0.3);
        upd_ok = 1;
        st = ccs_topology_measure(&lm.m, &g_cc, scr, sb, &tb, &ub, &err);
        if (st == ccs_status_ok) {
            tm = malloc(tb);
            um = malloc(ub);
            st = ccs_topology_build(&lm.m, &g_cc, tm, tb, scr, sb, &topo, &err);
        }
        CHECK_MSG(st == ccs_status_ok, "%s %s %s: topology: %s (%s)", c->name, mname, bname, ccs_status_string(st),
                  err.message);
        if (st != ccs_status_ok) upd_ok = 0;
        for (moved = 0; moved < 2 && upd_ok; ++moved) {
            const double *pp = moved ? pos2 : c->pos;
            ccs_surface *b = surf;
            void *bm = NULL;
            st = ccs_surface_update(topo, pp, 0, um, ub, &u, &err);
            CHECK_MSG(st == ccs_status_ok, "%s: update: %s", c->name, err.message);
            if (st != ccs_status_ok) {
                upd_ok = 0;
                break;
            }
            if (moved) {
                libmesh l2;
                lib_mesh(c, method, mode, pos2, 0.0, &l2);
                b = lib_build(&l2.m, &bm, &st, &err);
                CHECK_MSG(b != NULL, "%s: build of moved positions: %s", c->name, err.message);
                if (!b) {
                    upd_ok = 0;
                    break;
                }
            }
            if (!lib_eval(b, us, (size_t)nu, A, A + 3 * nu, A + 6 * nu) ||
                !lib_eval(u, us, (size_t)nu, B, B + 3 * nu, B + 6 * nu) ||
                memcmp(A, B, sizeof(double) * 9 * (size_t)nu) != 0)
                upd_ok = 0;
            free(bm);
        }
        CHECK_MSG(upd_ok, "%s %s %s: update differs from build", c->name, mname, bname);
        free(pos2);
        free(A);
        free(B);
        free(us);
        free(scr);
        free(tm);
        free(um);
    }

    /* (c) the negative control: semi-sharp values + 0.25 */
    if (c->neg) {
        libmesh l2;
        void *m2;
        ccs_surface *s2;
        lib_mesh(c, method, mode, c->pos, 0.25, &l2);
        s2 = lib_build(&l2.m, &m2, &st, &err);
        CHECK_MSG(s2 != NULL, "%s: negative control build: %s", c->name, err.message);
        if (s2 && lib_eval(s2, smp, (size_t)np, P, NULL, NULL)) {
            negw = 0;
            for (i = 0; i < np; ++i) {
                double e = vdist(P + 3 * i, lim + 3 * pts[i].v) / size;
                if (e > negw) negw = e;
            }
            CHECK_MSG(negw > NEG_MIN, "%s %s %s: sharpness + 0.25 still within %.2e of the oracle", c->name,
                      mname, bname, negw);
            ++g_negs;
            if (negw < g_worst_neg_min) g_worst_neg_min = negw;
        }
        if (s2) free(m2);
    }

    CHECK_MSG(worst <= TOL, "%s %s %s: worst %.2e of the diagonal", c->name, mname, bname, worst);
    CHECK_MSG(seam <= TOL, "%s %s %s: ptex edges differ by %.2e of the diagonal", c->name, mname, bname, seam);
    CHECK_MSG(side <= TOL, "%s %s %s: beside patch edges %.2e of the diagonal", c->name, mname, bname, side);
    if (worst > TOL || seam > TOL || side > TOL || !upd_ok || (c->neg && !(negw > NEG_MIN))) ++g_failed;
    if (worst > g_worst) {
        g_worst = worst;
        snprintf(g_worst_where, sizeof g_worst_where, "%s %s %s, ptex %d (%g, %g)", c->name, mname, bname,
                 smp[wi].face, smp[wi].u, smp[wi].v);
    }
    if (seam > g_worst_seam) g_worst_seam = seam;
    if (side > g_worst_side) g_worst_side = side;
    g_side_points += nside;
    g_points += np;
    g_seam_points += nseam;
    g_darts += ndart;
    printf("%-26s %-7s %-11s L=%d  %7d points  P %.1e", c->name, mname, bname, L, np, worst);
    if (wi >= 0)
        printf(" (%s)", rule_name(bc_vertex_rule(&lv[L].m, pts[wi].v)));
    printf(" | beside patch edges %.1e | darts %d | ptex edges %.1e | update %s", side, ndart, seam,
           upd_ok ? "bitwise" : "DIFFERS");
    if (c->neg) printf(" | s+0.25: %.1e", negw);
    printf(" | %.2fs%s\n", (double)(clock() - t0) / CLOCKS_PER_SEC,
           worst > TOL || seam > TOL || side > TOL || !upd_ok ? "  FAIL" : "");
    for (l = 0; l <= L; ++l) level_free(&lv[l]);
    free(lv);
    free(lim);
    free(pts);
    free(smp);
    free(P);
    free(mem);
}

int main(int argc, char **argv)
{
    int n = make_cases(), i, j, method, mode, nosemi = 0;
    const char *only = NULL;
    clock_t t0 = clock();
    for (i = 1; i < argc; ++i) {
        if (!strcmp(argv[i], "--no-semi")) nosemi = 1;
        else only = argv[i];
    }
    for (i = 0; i < n && nosemi; ++i) {
        tcase *c = &g_cases[i];
        for (j = 0; j < c->nc; ++j) c->cs[j] = c->cs[j] >= 2.5f ? 10.0f : 0.0f;
        for (j = 0; j < c->ns; ++j) c->vs[j] = c->vs[j] >= 2.5f ? 10.0f : 0.0f;
        c->neg = 0;
    }
    for (i = 0; i < n; ++i) {
        if (only && !strstr(g_cases[i].name, only)) continue;
        for (method = 0; method < 2; ++method)
            for (mode = 0; mode < 2; ++mode) run_config(&g_cases[i], method, mode);
    }
    printf("test_crease_oracle: %d configurations (%d failed), %ld points, worst |P_lib - P_oracle| %.2e "
           "of the diagonal (%s); %ld dart vertices left out; beside patch edges: %ld points, worst %.2e; "
           "ptex edges: %ld points, worst %.2e; negative controls: %d, smallest disagreement %.2e; %.1f s\n",
           g_configs, g_failed, g_points, g_worst, g_worst_where[0] ? g_worst_where : "-", g_darts,
           g_side_points, g_worst_side, g_seam_points, g_worst_seam, g_negs, g_negs ? g_worst_neg_min : 0.0,
           (double)(clock() - t0) / CLOCKS_PER_SEC);
    return TEST_RESULT();
}
