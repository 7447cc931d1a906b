/* Internal declarations shared by the core's files. Not installed. */
#ifndef CCS_INTERNAL_H
#define CCS_INTERNAL_H

#include "ccsmooth.h"
#include "ccs_config.h"
#include "patch_layout.h"

#include <stdarg.h>
#include <stddef.h>

#define CCS_HIDDEN


#define CCS_TABLE_MAGIC 0x43435354u   /* "CCST" */
/* Static tables of a real=float build ("CCSt"): float data, never handed
 * out through the public (double) table API. */
#define CCS_TABLE_MAGIC_FLOAT 0x43435374u

/* The working precision of the static tables and the patch-level
 * evaluator (Meson option real; ccs_config.h). The mesh level and
 * run-time tables are double in every build. */
#if CCS_REAL_FLOAT
typedef float ccs_real;
#  define CCS_STATIC_MAGIC CCS_TABLE_MAGIC_FLOAT
#else
typedef double ccs_real;
#  define CCS_STATIC_MAGIC CCS_TABLE_MAGIC
#endif
#define CCS_SURFACE_MAGIC 0x43435346u /* "CCSF" */

/* ---- rules (rules.c) ---------------------------------------------------- */

/* Resolved parameters of a local rule at one valence. */
typedef struct ccs_rule_params {
    int rule;      /* ccs_rule */
    int n;
    double delta;  /* paper: resolved blend weight */
    ccs_tuned_params tuned;  /* tuned: closed-form parameters */
} ccs_rule_params;

#define CCS_RULE_COUNT 3

/* delta*(n) by its search (docs/scheme.md §8). The public ccs_default_delta()
 * (static_lookup.c) answers the baked paper table's delta where there is
 * one, so that the default and the static tables agree even when this
 * machine's double arithmetic differs from the build machine's that ran
 * the generator (x87 against SSE2 in a -m32 cross build moves the search's
 * result by ~1e-14); the generator's own ccs_default_delta() is this. */
double ccs__default_delta_search(int valence);

/* Resolves a public scheme at valence n (NULL = default); checks it. */
ccs_status ccs__rule_params(const ccs_scheme *scheme, int n, ccs_rule_params *out);

/* The rule's new extraordinary-vertex point from level k-1 sums; modify is
 * set on steps producing level >= 2 (plain steps use the standard rule). */
double ccs__rule_vertex(const ccs_rule_params *p, int modify, double V, double sum_e, double sum_f);

/* The rule's modification of the new 1-ring, applied on steps producing
 * level >= 2: f[n] holds the standard new face points and is replaced by the
 * modified ones; e[n] receives the modified edge points, from the old
 * vertex and old edge neighbours (v_old, e_old[n]). Index j is sector/ray j.
 * Returns 0 when the rule leaves the ring as standard Catmull–Clark. */
int ccs__rule_ring(const ccs_rule_params *p, double v_old, const double *e_old,
                   double *f, double *e, double *tmp);

/* ---- local sector nets (sector_net.c) ----------------------------------- */

/* Builds, by refining unit vectors on a sector-grid model of the
 * neighbourhood, the local maps of docs/scheme.md §4: A (plain step) and Abar
 * (modified step) on the 2n+8 net (K x K, row-major, y = A x), and the
 * two-step maps to the 45 grid points of level m+1: W1 (plain then modified)
 * and Psi (modified twice), each 45 x K. scratch: ccs__local_maps_scratch(n)
 * doubles. Returns 0, or -1 if a map reached outside the closed net. */
int ccs__local_maps(const ccs_rule_params *p, double *A, double *Abar,
                    double *W1, double *Psi, double *scratch);
size_t ccs__local_maps_scratch(int n);

/* Index (0..44) of level m+1 grid point (i,j), i,j in [-1,5], or -1. */
int ccs__net45_index(int i, int j);
/* The 16 net45 indices of cell (cu,cv), max(cu,cv) >= 2, row-major in v. */
extern const signed char ccs__cell_points[4][4][16];

/* ---- small dense linear algebra (linalg.c) ------------------------------ */

/* Inverts the n x n row-major matrix a into inv; work: 2*n*n doubles.
 * Returns 0, or -1 when singular. */
int ccs__invert(int n, const double *a, double *inv, double *work);
/* Null space of the n x n matrix m (destroyed) of expected dimension d:
 * writes d column vectors (length n, unit max-norm) into ns[d][n].
 * Returns 0, or -1 when the rank is not n - d. */
int ccs__null_space(int n, double *m, int d, double *ns, double tol);
/* Solves the n x n system m x = b allowing a singular but consistent m
 * (free variables 0). m and b are destroyed. Returns 0 or -1. */
int ccs__solve_consistent(int n, double *m, double *b, double *x, double tol);
/* c = a * b for row-major a (r x k) and b (k x c). */
void ccs__matmul(int r, int k, int c, const double *a, const double *b, double *out);

/* ---- eigen-structure (eigen.c) ------------------------------------------ */

/* Eigen-decomposition of Abar (K x K) from its closed-form Fourier blocks
 * and the fixed I block: lambda[K], X[K x K] (row-major, columns are
 * eigenvectors). Column 0 is the all-ones lambda = 1 vector, columns 1,2
 * the subdominant omega = +-1 pair. scratch: ccs__eigen_scratch(n) doubles.
 * Returns 0 or -1. */
int ccs__eigen(int n, const double *Abar, double *lambda, double *X, double *scratch);
size_t ccs__eigen_scratch(int n);

/* ---- tables (table_compute.c, static_lookup.c) -------------------------- */

struct ccs_table {
    unsigned magic;
    int valence;
    int K;
    int rule;
    double delta;          /* resolved */
    double lambda_max;     /* max |lambda_j| over j >= 1 */
    double lambda1;        /* subdominant eigenvalue (columns 1, 2) */
    int c1_spectrum;       /* lambda1 strictly above every other j >= 3 */
    int reserved;
    size_t size;           /* bytes of the table including its data */
    const void *data;      /* static tables: the data (ccs_real); run-time: NULL */
    size_t data_offset;    /* run-time tables: data at (char*)table + offset */
};

/* Data layout (doubles, or ccs_real in static tables):
 * lambda[K] | proj[K*K] | phi45[45*K] | w1[45*K]. */
#define CCS_TABLE_DOUBLES(K) ((size_t)(K) * (K) + 91u * (size_t)(K))

/* The data of a double table: run-time, or static in a real=double build
 * (the only kinds the double paths and the mesh level ever see). */
static inline const double *ccs__table_data(const ccs_table *t) {
    return t->data ? (const double *)t->data : (const double *)((const char *)t + t->data_offset);
}

/* Computes the table data of (params) into data (CCS_TABLE_DOUBLES(K)) with
 * scratch of ccs__table_scratch(n) doubles; fills the header fields except
 * size/data/data_offset. Returns ccs_status_ok or ccs_status_table_failed;
 * residuals (if non-NULL) receive |Abar X - X L|max and |Xinv X - I|max. */
ccs_status ccs__table_fill(const ccs_rule_params *p, ccs_table *t, double *data,
                           double *scratch, double tol, double residuals[2]);
/* Residual limits: the build-time generator's, and run-time tables' (which
 * may sit closer to an eigenvalue coincidence, where X is worse
 * conditioned; exact coincidences are defective and always fail). */
#define CCS_TABLE_TOL_STATIC 1e-12
#define CCS_TABLE_TOL_RUNTIME 1e-10
size_t ccs__table_scratch(int n);

/* Static table of (rule, n) in ccs_real (CCS_STATIC_MAGIC), or NULL where
 * the build has none (rule not in static_rules, n outside
 * 3..max_valence, n = 4). */
const ccs_table *ccs__static_lookup(int rule, int n);
/* Static table of (scheme, n) in ccs_real, resolving the scheme as
 * ccs_static_table() does; NULL where absent. */
const ccs_table *ccs__static_find(const ccs_scheme *scheme, int n);
/* The status ccs__rule_params() would give (scheme, n), without computing
 * anything in floating point. */
ccs_status ccs__scheme_check(const ccs_scheme *scheme, int n);

/* ---- evaluation kernels (patch_eval.c) ---------------------------------- */


/* Bicubic B-spline of 16 xyz points (row-major in v: k = 4*b + a) at (s,t):
 * out[18] = P, Ss, St, Sss, Sst, Stt (unscaled). */
void ccs__bspline16(const double *pts, double s, double t, int want, double *out);

/* Level m >= 1 and cell of (u,v) != (0,0) in an EV patch (docs/scheme.md §3). */
int ccs__locate(double u, double v, int *cu, int *cv, double *s, double *t);

/* Evaluates an EV patch at level m >= 2 from its coefficient points
 * c[K][3] (c is overwritten). out: 18 doubles in patch (u,v) scaling;
 * nrm: unit normal direction (unnormalised allowed) or NULL. */
void ccs__ev_deep(const ccs_table *t, double *c, int m, int cu, int cv,
                  double s, double tt, int want, double *out, double *nrm);

/* Evaluates a subpatch cell of a given 45-point net (level m = 1 or 2 or a
 * cached level): scale = 2^(m+1). */
void ccs__ev_net45(const double *net45, int m, int cu, int cv, double s,
                   double t, int want, double *out, double *nrm);

/* Limit point, and unit limit normal at the EV, from coefficient points c. */
void ccs__ev_corner(const double *c, double *P, double *nrm);

/* c = proj * G for a control net given by a fetch callback-free gather:
 * ctrl[K][3] contiguous. */
void ccs__coefficients(const ccs_table *t, const double *ctrl, double *c);

void ccs__normalize3(double *v);
void ccs__cross3(const double *a, const double *b, double *c);

/* K and H from o = P, Su, Sv, Suu, Suv, Svv (xyz each), with the sign of
 * ccsmooth.h: H > 0 where the surface bends away from the normal Su x Sv
 * (a sphere with outward normals has H = +1/r). */
void ccs__fundamental_forms(const double *o, double *K, double *H);


/* ---- arena over caller memory (arena.c) ---------------------------------- */

/* Persistent data grows from the front, scratch from the back; with fbase
 * set the front is a region of its own (fbase, fcap). */
typedef struct ccs_arena {
    char *base;
    size_t cap, front, back; /* back: bytes used at the end */
    int failed;
    char *fbase;
    size_t fcap;
} ccs_arena;

void *ccs__front(ccs_arena *a, size_t bytes);
void *ccs__back(ccs_arena *a, size_t bytes);

/* ---- half-edge meshes (mesh_topology.c, mesh_refine.c) ------------------- */

/* Where a face sits in its ptex face: depth d (the face covers a 2^-d
 * square), cell (ci, cj), and the cell corner r of its first loop vertex. */
typedef struct ccs_ptexinfo {
    int ptex;          /* -1: a level-0 non-quad (not a ptex face itself) */
    unsigned char depth, r;
    unsigned short ci, cj;
} ccs_ptexinfo;

typedef struct ccs_hemesh {
    int V, F, H;
    double *pos;         /* 3V */
    const int *vert;     /* H: origin vertex of each half-edge */
    int *face_start;     /* F+1 */
    int *face_of;        /* H */
    int *twin;           /* H */
    int *valence;        /* V: outgoing half-edges (0: unused vertex) */
    int *out_he;         /* V: one outgoing half-edge, -1 when unused; at a
                            boundary vertex the one on the boundary (the
                            start of its fan) */
    unsigned char *vflags; /* V: CCS_VF_* */
    ccs_ptexinfo *pinfo; /* F */
    int dups;            /* level 0 cut at creases: vertices V - dups .. V-1 */
    const int *dup_src;  /* repeat the positions of these input vertices */
    /* Semi-sharp values still to decay (mesh_sharp.c), NULL when none:
     * per half-edge (0 on smooth and boundary edges) and per vertex. */
    float *hsharp, *vsharp;
    const int *mate;     /* mate_count: the next copy of a vertex that
                            creases cut apart (a cycle over the input vertex
                            and its copies), else -1 (level-0 numbers, which
                            vertex points keep) */
    int mate_count, chaikin;
    int semi_levels;     /* steps until every semi-sharp value is 0 */
    const int *twin0;    /* level 0 cut at creases: the twins before the cut
                            (NULL: twin is uncut) */
    const unsigned char *drop; /* per face: makes no patch (a region's union,
                                  mesh_region.c); NULL: every face does */
} ccs_hemesh;

/* Vertex flags. twin[h] is -1 on a boundary half-edge. */
#define CCS_VF_BOUNDARY 1u
#define CCS_VF_CORNER 2u  /* V' = V: tagged, or a one-face boundary vertex
                             under ccs_boundary_edge_and_corner */
#define CCS_VF_DART 4u    /* one infinitely sharp edge, the fan opened at it:
                             the smooth vertex rule over all its edges */
#define CCS_VF_CUT 8u     /* on a cut infinitely sharp crease (level 0) */
/* A dart (not a corner): the smooth vertex rule. */
static inline int ccs__smooth_dart(unsigned f) { return (f & (CCS_VF_DART | CCS_VF_CORNER)) == CCS_VF_DART; }

static inline int ccs__next(const ccs_hemesh *m, int h)
{
    int f = m->face_of[h];
    return h + 1 == m->face_start[f + 1] ? m->face_start[f] : h + 1;
}
static inline int ccs__prev(const ccs_hemesh *m, int h)
{
    int f = m->face_of[h];
    return h == m->face_start[f] ? m->face_start[f + 1] - 1 : h - 1;
}
static inline int ccs__dest(const ccs_hemesh *m, int h) { return m->vert[ccs__next(m, h)]; }

/* Validates the input and builds its half-edge mesh in scratch (positions
 * checked and copied unless mesh->positions is NULL, then pos is NULL;
 * ptex info of quads set). Fills err on failure. */
ccs_status ccs__mesh_level0(const ccs_mesh *mesh, ccs_arena *a, ccs_hemesh *out,
                            int *ptex_first, ccs_error *err);
/* Bytes of scratch ccs__mesh_level0 takes for these counts (C creases;
 * sharp: any crease or sharp vertex). */
unsigned long long ccs__level0_bytes(unsigned long long V, unsigned long long F, unsigned long long H,
                                     unsigned long long C, int sharp);

/* Directed half-edges by their end vertices (mesh_topology.c). */
typedef struct ccs_edge_finder { const int *table; size_t mask; } ccs_edge_finder;
int ccs__find_half_edge(const ccs_hemesh *m, const ccs_edge_finder *ef, int a, int b);

/* Infinitely sharp creases and vertices of a level-0 mesh whose twins are
 * set (mesh_creases.c): validates the crease arrays, cuts the mesh along
 * its sharp edges and splits vertices into one per fan (arrays of m sized
 * for vertex_count + 2 crease_count vertices). Also with creases absent
 * and sharp vertices only. */
typedef struct ccs_crease_scratch {
    unsigned char *he_marks; /* H */
    unsigned char *v_sharp;  /* vertex_count */
    int *vert;               /* H: the split mesh's origins */
    int *dup_src;            /* 2 crease_count */
    float *hsharp, *vsharp;  /* H, vertex_count + 2 crease_count */
    int *mate;               /* vertex_count + 2 crease_count */
    int *twin0;              /* H */
} ccs_crease_scratch;
/* Once every corner is flagged: semi-sharp vertex values where they change
 * nothing (corners, vertices of no face) are dropped, and the steps
 * recounted (none left: no semi-sharp data). */
void ccs__semi_settle(ccs_hemesh *m);
ccs_status ccs__cut_creases(const ccs_mesh *mesh, ccs_hemesh *m, const ccs_edge_finder *ef, ccs_crease_scratch *cs,
                            ccs_error *err);

/* One plain Catmull–Clark step of a mesh (any polygons) into quads; the
 * positions too when in->pos is set (else out->pos is NULL).
 * ptex_first: first ptex face of each input face (for sub-faces of n-gons). */
ccs_status ccs__refine(const ccs_hemesh *in, const int *ptex_first, ccs_arena *a, ccs_hemesh *out);
/* The edge index of each half-edge (both of a pair share one); returns the
 * number of edges. */
int ccs__edge_ids(const ccs_hemesh *in, int *edge_of);
/* The positions of one step: Q (V + E + F points: vertex points, edge
 * points, face points) from P, with in's connectivity (pos unused). */
void ccs__refine_positions(const ccs_hemesh *in, const int *edge_of, int E, const double *P, double *Q);
/* Bytes of scratch ccs__refine takes for the refined counts (sharp: with
 * semi-sharp values to carry). */
unsigned long long ccs__refine_bytes(unsigned long long V, unsigned long long E, unsigned long long F,
                                     unsigned long long H, int sharp);
/* The same positions with the semi-sharp rules of in (when in->hsharp):
 * child_h, child_v the next level's values (NULL: none left). */
void ccs__refine_positions_sharp(const ccs_hemesh *in, const float *child_h, const float *child_v,
                                 const int *edge_of, int E, const double *P, double *Q);

/* ---- the region of semi-sharp values (mesh_region.c) --------------------- */

/* S, the faces a semi-sharp mesh refines to the semi-sharp depth, as a
 * mesh of its own (arrays in scratch; positions when the mesh has them). */
typedef struct ccs_region {
    unsigned char *inB;    /* per face of the mesh: in B (its patches come from S) */
    unsigned char *ptexB;  /* the same per ptex face */
    ccs_mesh mesh;         /* S */
    int *fsrc;             /* per S face: the mesh's face */
    int *vsrc;             /* per S vertex: the mesh's input vertex */
    int *ptex_first;       /* per S face (+1): the mesh's first ptex face of it */
} ccs_region;
/* Scratch ccs__region_make and ccs__region_level0 take at most, for a mesh
 * of V vertices, F faces, H corners, C creases, X sharp vertices, K
 * corners and P ptex faces. */
unsigned long long ccs__region_bytes(unsigned long long V, unsigned long long F, unsigned long long H,
                                     unsigned long long C, unsigned long long X, unsigned long long K,
                                     unsigned long long P, int positions);
/* S of level 0 m0 (cut, with its semi-sharp values) of mesh: 1 and r
 * filled, 0 where the whole mesh is its own region (B is every face, or S
 * would not build), -1 when scratch ran out. closure: paper and tuned. */
int ccs__region_make(const ccs_mesh *mesh, const ccs_hemesh *m0, const int *base_ptex, int closure, ccs_arena *a,
                     ccs_region *r);
/* S's level 0, with the mesh's ptex numbers. */
ccs_status ccs__region_level0(ccs_region *r, const int *base_ptex, ccs_arena *a, ccs_hemesh *s0, ccs_error *err);
/* The disjoint union U of the mesh refined (A) and S refined: A's vertices
 * first; U->drop marks A's faces over B and S's elsewhere. */
ccs_status ccs__mesh_union(const ccs_hemesh *A, const ccs_hemesh *S, const unsigned char *ptexB, ccs_arena *a,
                           ccs_hemesh *U);
unsigned long long ccs__union_bytes(unsigned long long V, unsigned long long F, unsigned long long H, int positions);

/* ---- semi-sharp rules (mesh_sharp.c) ------------------------------------ */

/* Levels one step needs at most (every semi-sharp value decays by at
 * least 1 a step, and they are below 10). */
#define CCS_MAX_LEVELS 10
/* What a build or topology refines (mesh_region.c): the mesh, L steps;
 * with a region the mesh without its semi-sharp values to its isolation
 * level L, S to LB steps, and their union. */
typedef struct ccs_parts {
    ccs_hemesh lv[CCS_MAX_LEVELS + 1], sv[CCS_MAX_LEVELS + 1], u;
    int L, LB, region;
    ccs_region rg;
} ccs_parts;
/* Level 0, its checks, and the region's S where there is one. */
ccs_status ccs__parts_begin(const ccs_mesh *mesh, const ccs_scheme *scheme, int *base_ptex, ccs_arena *a,
                            ccs_parts *p, ccs_error *err);
/* The bytes the rest of a build takes once ccs__parts_begin is done,
 * exactly (surface_build.c); with `topology`, an upper bound of the rest
 * of a topology's scratch (its measure's and its build's). */
unsigned long long ccs__parts_rest_bytes(const ccs_mesh *mesh, const ccs_parts *p, const ccs_scheme *scheme,
                                         int topology);
/* The steps (and the union): *out the patch level, *depth its deepest
 * steps. */
ccs_status ccs__parts_refine(ccs_parts *p, const int *base_ptex, ccs_arena *a, const ccs_hemesh **out, int *depth);

/* The next level's values (4 in->H half-edges, out_V vertices) from in's;
 * returns whether any is positive. */
int ccs__sharp_children(const ccs_hemesh *in, float *hsharp, float *vsharp, int out_V);
/* Vertex-point mask of v under the semi-sharp rules into w: w[0] on V,
 * w[1+j] on the far end of fan edge j (j = 0..n; n: an open fan's incoming
 * boundary edge, prev of its last face's), w[2+n+j] on the new face point
 * of fan face j, the fan counterclockwise from out_he. Returns n, or -1
 * where the plain rules apply. w: 2 CCS_VALENCE_HARD_CAP + 2 doubles;
 * ends (n + 1) and faces (n): the vertices and faces the weights are on. */
int ccs__sharp_vertex_mask(const ccs_hemesh *m, const float *child_h, const float *child_v, int v, double *w,
                           int *ends, int *faces);
/* Edge-point weight of half-edge h: P = w (A + B)/2 + (1 - w) smooth. */
double ccs__sharp_edge_weight(const ccs_hemesh *m, const float *child_h, int h);

/* ---- patch control points (patch_gather.c) and patch data (patch_fill.c) */

/* The 2n+8 vertices of the patch whose EV is the origin of h0 (docs/scheme.md
 * §2 order). */
void ccs__gather_net(const ccs_hemesh *m, int h0, int n, int *ids);
/* Vertices of the 3x3 block around the origin c of half-edge h (of a quad)
 * in h's frame, x along h and y along the reverse of prev(h): blk[y][x],
 * c at [1][1], -1 where a face is missing (boundary). */
void ccs__corner_block(const ccs_hemesh *m, int h, int blk[3][3]);
/* The four corner blocks of a regular quad from half-edge h0. */
void ccs__regular_blocks(const ccs_hemesh *m, int h0, int blk[4][3][3]);
/* Fan flags (CCSK_FAN_*) and net ids (CCSK_FAN_NET(k) entries, -1: none)
 * of a fan vertex v. */
int ccs__fan_flags(const ccs_hemesh *m, int v);
void ccs__fan_ids(const ccs_hemesh *m, int v, int *ids);

/* Regular grid (48 doubles) from the corner blocks, phantoms where missing. */
void ccs__fill_regular(const double *pos, int blk[4][3][3], double *grid);
/* The 16 grid ids of a regular quad without missing points (0 if one is). */
int ccs__regular_grid_ids(int blk[4][3][3], int ids[16]);
/* Fan record (CCSK_FAN_DOUBLES(k)); work: ccs__fan_work(k) doubles. */
void ccs__fill_fan(const double *pos, const int *ids, int k, int flags, const double *dart_m, double *rec,
                   double *work);
size_t ccs__fan_work(int k);
/* EV patch data (CCS_EV_DOUBLES(n)) from its gathered net G; C = Proj G. */
void ccs__fill_ev(const ccs_table *t, int n, const double *G, double *C, double *e);
/* The same, bit for bit, from the table transposed by ccs__ev_transpose:
 * W1 and Phi45 as K rows of CCS_EV_TR_ROWS each (45 padded with zeros),
 * Proj as K rows of CCS_EV_TR_KP(K), so that the per-frame update's loops
 * run along rows. */
#define CCS_EV_TR_ROWS 48
#define CCS_EV_TR_KP(K) (((K) + 7) & ~7)
size_t ccs__ev_transpose_doubles(int n);
void ccs__ev_transpose(const ccs_table *t, double *tr);
void ccs__fill_ev_t(const ccs_table *t, int n, const double *tr, const double *G, double *C, double *e);
/* Ring record (CCS_RING_DOUBLES(n)) from its 2n+1 ring ids and C. */
void ccs__fill_ring(const double *pos, const int *ring_ids, int n, const double *C, double *r);

void ccs__set_error(ccs_error *err, ccs_status st, int face, int vertex,
                    int v0, int v1, const char *fmt, ...);

/* ---- message formatting (format.c) -------------------------------------- */

/* vsnprintf for the conversions the core's messages use (%d %i %u %zu %lld
 * %s %c %g %%), so that the core needs no stdio. Always NUL-terminates
 * when size > 0; returns the length the full text would have. */
int ccs__vformat(char *buf, size_t size, const char *fmt, va_list ap);
int ccs__format(char *buf, size_t size, const char *fmt, ...);

#endif
