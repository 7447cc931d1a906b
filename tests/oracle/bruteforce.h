/* Brute-force oracle: whole-mesh Catmull–Clark refinement with the paper's
 * face-point blend, written from docs/scheme.md §1–§3 only (independent of lib/),
 * and with the tuned rule, written from docs/tuned.md only.
 *
 * What it does, and why it is a trustworthy reference:
 *   - refines a closed, consistently oriented polygon 2-manifold one level
 *     at a time with the textbook stencils (docs/scheme.md §1);
 *   - optionally applies the paper's modification (eq. 1 and the edge-point
 *     rule) at every extraordinary vertex, on the steps that produce
 *     level >= 2 counted from the isolated net (docs/scheme.md §1 "In a whole mesh");
 *   - evaluates the limit surface only where it is, by construction, a
 *     uniform bicubic B-spline of the refined net: on faces whose 4x4 block
 *     is a regular grid that no later modification can reach;
 *   - tracks, for every refined face, the ptex face of the INPUT mesh and
 *     the dyadic sub-square it covers (header convention of ccsmooth.h).
 *
 * Memory is malloc'd; nothing here is meant to be fast beyond "fast enough
 * for tests". */
#ifndef CCS_ORACLE_BRUTEFORCE_H
#define CCS_ORACLE_BRUTEFORCE_H

#include <stddef.h>

/* Largest valence the delta and tuned tables cover. */
#define BF_MAX_VALENCE 128

#ifdef __cplusplus
extern "C" {
#endif

/* ptex coordinates are stored as integers in units of 2^-BF_UV_BITS, so the
 * dyadic corners of refined faces are exact. Enough for 20+ levels. */
#define BF_UV_BITS 24
#define BF_UV_ONE (1 << BF_UV_BITS)

typedef struct bf_mesh {
    int nv;          /* vertices */
    int nf;          /* faces */
    int nh;          /* half-edges (= face corners) */
    double *pos;     /* 3*nv */
    int *fofs;       /* nf+1: half-edges of face f are fofs[f]..fofs[f+1]-1 */
    int *hvert;      /* nh: origin vertex of half-edge h */
    int *htwin;      /* nh: opposite half-edge */
    int *hface;      /* nh: face of h */
    int *vhe;        /* nv: one half-edge leaving v, -1 for unused vertices */
    int *valence;    /* nv: number of edges at v (0 for unused vertices) */
    /* ptex tracking */
    int *fptex;      /* nf: ptex face (for an unsplit input n-gon: its first
                        ptex index) */
    int *fuv;        /* 8*nf: ptex (u,v) of the face's 4 corners, in units of
                        2^-BF_UV_BITS (unused for unsplit n-gons) */
    unsigned char *fngon;  /* nf: 1 for an input face that is not a quad */
    int level;       /* refinement steps applied since the input mesh */
    int ptex_count;  /* ptex faces of the input mesh */
    int all_quads;
    /* Lookup index for bf_eval, built on demand. */
    int *ix_ofs;     /* ptex_count+1 */
    int *ix_res;     /* ptex_count: grid resolution of ptex p */
    int *ix_face;    /* faces by (ptex, cell) */
} bf_mesh;

/* Builds a mesh from arrays (faces CCW). Returns 0, or -1 with a message in
 * err: boundary edge, non-manifold edge/vertex, inconsistent orientation,
 * repeated vertex, bad index. Vertices in no face are kept and ignored. */
int bf_mesh_build(bf_mesh *m, int nv, const double *pos, int nf,
                  const int *sizes, const int *verts, char *err,
                  size_t errlen);

void bf_mesh_free(bf_mesh *m);

/* One Catmull–Clark step in -> out (out must not alias in). When
 * `deltas` is non-NULL, the paper's modification is applied at every vertex
 * of valence != 4 with delta = deltas[valence]; the caller decides (by the
 * level being produced) whether to pass it. Returns 0, or -1 (out of memory,
 * overlapping 1-rings, non-quad face at an extraordinary vertex). */
int bf_refine(const bf_mesh *in, bf_mesh *out, const double *deltas);

/* The tuned rule of docs/tuned.md at valence n: vertex rule
 * V' = alpha V + beta avg(E) + gamma avg(F) (level k-1 points), face filter
 * with Fourier response 1, kappa (omega = +-1), sigma (omega = +-2), 0
 * otherwise; lambda1 the subdominant eigenvalue, cup = saddle = lambda1^2.
 * For n = 3, omega = 2 is omega = -1: the filter uses kappa only and sigma
 * is reported as kappa (the response at omega = +-2), as docs/tuned.md's table
 * does. */
typedef struct bf_tuned {
    double lambda1, kappa, sigma, alpha, beta, gamma;
} bf_tuned;

/* Parameters from docs/tuned.md's closed forms (n = 3: the cubic
 * 5 l^3 - l^2 - l + 1/4 = 0 solved in extended precision). Returns 0, or -1
 * for n < 3, n = 4 or n > BF_MAX_VALENCE. */
int bf_tuned_params(int n, bf_tuned *out);

/* Fills tab[3..BF_MAX_VALENCE] (tab[0..2], tab[4] zeroed): the argument of
 * the *_tuned functions. */
void bf_tuned_table(bf_tuned tab[BF_MAX_VALENCE + 1]);

/* The omega = 0 block [[alpha, beta, gamma], [3/8, 1/2, 1/8],
 * [1/4, 1/2, 1/4]] acting on (V, avg E, avg F), its other eigenvalues
 * (mu_minus, and the cup L = lambda1^2) and its left eigenvector for 1,
 * normalised to sum 1. */
void bf_tuned_block(int n, const bf_tuned *t, double M[3][3], double *cup,
                    double *mu_minus, double left[3]);

/* l . (V, avg E, avg F) of vertex v of m (quads around v): the tuned limit
 * point when m is the level-1 net or any later tuned level (docs/tuned.md: the
 * limit point is the left eigenvector applied to the level-1 net; the
 * quantity is invariant under the tuned steps). */
void bf_tuned_limit_point(const bf_mesh *m, int v, const bf_tuned *t,
                          double out[3]);

/* bf_refine with the tuned rule (tuned[valence]) instead of the paper's
 * modification, at the same vertices. */
int bf_refine_tuned(const bf_mesh *in, bf_mesh *out, const bf_tuned *tuned);

/* bf_subdivide with the tuned rule on the steps producing level >= 2. */
int bf_subdivide_tuned(const bf_mesh *in, const bf_tuned *tuned, int levels,
                       bf_mesh *out, int *iso);

/* Whether the mesh is a valid level 0 for patches: every face a quad with at
 * most one vertex of valence != 4. */
int bf_is_isolated(const bf_mesh *m);

/* Full pipeline of docs/scheme.md §1 "In a whole mesh": plain steps until isolated
 * (stored in *iso, 0..2), then `levels` more steps; with deltas != NULL the
 * steps that produce level >= 2 (counted from the isolated net) are
 * modified. `out` receives the result; `in` is not changed. */
int bf_subdivide(const bf_mesh *in, const double *deltas, int levels,
                 bf_mesh *out, int *iso);

/* Limit point of vertex v by the closed form (n^2 V + 4 sum E + sum F) /
 * (n (n+5)) (docs/scheme.md §1; exact for both rules). Needs quads around v. */
void bf_limit_point(const bf_mesh *m, int v, double out[3]);

/* Evaluates the limit surface at ptex (face, u, v), if some face of m
 * containing it is an exact B-spline patch: 4 regular vertices and, when
 * `paper` is set, a 16-point block free of extraordinary vertices (then no
 * later modification can reach the patch). out: P, Su, Sv, Suu, Suv, Svv
 * (18 doubles), derivatives with respect to the ptex (u,v). Returns 1 when
 * evaluated, 0 when (u,v) is not covered at this level. */
int bf_eval(bf_mesh *m, int paper, int ptex, double u, double v,
            double out[18]);

/* The same on a given face of m (local s,t in [0,1]); returns 0 when the
 * face is not an exact patch. Also gives the ptex (u,v) of (s,t). */
int bf_eval_face(const bf_mesh *m, int paper, int face, double s, double t,
                 double out[18], double *u, double *v);

/* For each face around vertex v: its ptex face and the ptex (u,v) of v's
 * corner in it. Returns the count (at most cap). */
int bf_vertex_corners(const bf_mesh *m, int v, int *ptex, double *uv,
                      int cap);

/* 1-ring of v in counter-clockwise order: E[j] the edge neighbours, F[j]
 * the diagonal of the quad (v, E_j, F_j, E_{j+1}) (-1 if not a quad).
 * Starts at the half-edge m->vhe[v]; returns the valence. */
int bf_vertex_ring(const bf_mesh *m, int v, int *E, int *F, int cap);

/* Edge-graph distance of every vertex to the nearest vertex of valence != 4
 * (INT_MAX/2 when there is none). Returns 0 or -1 (out of memory). */
int bf_ev_distance(const bf_mesh *m, int *dist);

/* Whether face f of m is an exact B-spline patch (see bf_eval). */
int bf_face_exact(const bf_mesh *m, int paper, int f);

/* delta*(n) of docs/scheme.md §8, computed independently from the closed-form
 * spectrum of docs/scheme.md §5: the delta in [0,1] bringing mu/lambda1^2 closest to 1
 * with lambda1 strictly subdominant. */
double bf_default_delta(int n);

/* mu/lambda1^2 at (n, delta) and whether lambda1 is strictly subdominant. */
double bf_growth_ratio(int n, double delta, int *c1);

/* Tiny OBJ reader (v and f records; v, v/vt, v//vn, v/vt/vn; negative
 * indices). Returns 0 or -1 with err. Arrays are malloc'd. */
int bf_obj_load(const char *path, int *nv, double **pos, int *nf,
                int **sizes, int **verts, char *err, size_t errlen);

#ifdef __cplusplus
}
#endif

#endif
