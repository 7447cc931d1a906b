/* Brute-force oracle for OPEN meshes (boundaries and corners), written from
 * the boundary rules of OpenSubdiv's Catmark scheme (Sdc) as stated in
 * issue 3, docs/scheme.md §1 and bruteforce.h's conventions, without looking at
 * lib/. It is a separate refiner from bruteforce.c (which handles closed
 * meshes only): it shares nothing with it but the tuned-rule parameters
 * and the default delta (bf_tuned_params, bf_default_delta), which
 * bruteforce.c derives from docs/scheme.md / docs/tuned.md in closed form.
 *
 * Rules (one Catmull–Clark step, level k-1 -> k):
 *   face point      centroid;
 *   edge point      interior edge (A + B + F1 + F2)/4 with the new face
 *                   points; boundary edge (one face) (A + B)/2;
 *   vertex point    interior smooth: the usual rule; boundary smooth:
 *                   (E_prev + 6 V + E_next)/8 with its two boundary-edge
 *                   neighbours; corner: V. A corner is a vertex tagged
 *                   infinitely sharp (interior or boundary; its edges stay
 *                   smooth) or, in edge_and_corner mode, a boundary vertex
 *                   with one face.
 *   paper / tuned   the modification of docs/scheme.md §1 / docs/tuned.md at INTERIOR,
 *                   non-corner vertices of valence != 4 only, on the steps
 *                   that the caller marks (those producing level >= 2 of
 *                   the isolated net).
 *
 * Exact evaluation: a quad whose 4 corners are regular (interior valence 4
 * not a corner; boundary smooth with exactly 2 faces; corner with exactly 1
 * face) is the uniform bicubic B-spline of its 4x4 block, the points
 * across its boundary sides extrapolated as phantoms 2 B - I (twice at a
 * corner: 4 C - 2 B1 - 2 B2 + D). With the paper or tuned rule the block
 * must also hold no interior extraordinary vertex. Why this is the limit:
 * the odd reflection p(-i) = 2 p(0) - p(i) of a net about a grid line
 * commutes with bicubic refinement, and on a reflected net the bicubic
 * stencils are exactly the boundary rules above (edge: midpoint; vertex:
 * (1, 6, 1)/8; corner: V); test_bf_boundary_selfcheck verifies it
 * numerically (refining further does not change the values; the boundary
 * is the cubic B-spline of the boundary polygon; limit-point formulas).
 *
 * Points elsewhere (near boundary extraordinary vertices, interior
 * corners, interior EVs) are reached by local refinement: the mesh is
 * cropped to a few rings of faces around the sample and refined again, with
 * a validity flag per point so that nothing computed from a cropped
 * neighbourhood is ever used (bb_eval). At an irregular vertex itself the
 * limit point is the closed form: (n^2 V + 4 sum E + sum F)/(n(n+5))
 * (interior smooth; docs/tuned.md's l.(V, avg E, avg F) for the tuned rule),
 * (E_prev + 4 V + E_next)/6 (boundary smooth), V (corner). */
#ifndef CCS_ORACLE_BF_BOUNDARY_H
#define CCS_ORACLE_BF_BOUNDARY_H

#include "bruteforce.h"

#ifdef __cplusplus
extern "C" {
#endif

enum { BB_EDGE_AND_CORNER = 0, BB_EDGE_ONLY = 1 };
enum { BB_RULE_CC = 0, BB_RULE_PAPER = 1, BB_RULE_TUNED = 2 };

/* htwin of a half-edge without an opposite: on the mesh boundary, or whose
 * neighbour was cropped away (a cut: nothing near it is trusted). */
#define BB_OPEN (-1)
#define BB_CUT (-2)

/* Vertex types (from the fan of faces around the vertex). */
enum { BB_V_UNUSED = 0, BB_V_INTERIOR = 1, BB_V_BOUNDARY = 2, BB_V_UNKNOWN = 3 };

/* Vertex classes: what the evaluator has to do there. */
enum {
    BB_C_UNUSED = 0,
    BB_C_UNKNOWN,       /* fan touches a cut */
    BB_C_INT_REGULAR,   /* interior, 4 faces, not a corner */
    BB_C_INT_EV,        /* interior smooth, faces != 4 */
    BB_C_INT_CORNER,    /* interior, tagged corner */
    BB_C_BND_REGULAR,   /* boundary smooth, 2 faces */
    BB_C_BND_EV,        /* boundary smooth, 1 or 3+ faces */
    BB_C_CORNER_REGULAR,/* corner with 1 face */
    BB_C_CORNER_EV      /* boundary corner with 2+ faces */
};

/* Problems of an input mesh (bitmask, bb_mesh_build). */
#define BB_BAD_INDEX 1u
#define BB_BAD_FACE_SIZE 2u
#define BB_BAD_REPEATED 4u
#define BB_BAD_NM_EDGE 8u       /* edge with 3+ faces */
#define BB_BAD_ORIENT 16u       /* edge used twice in one direction */
#define BB_BAD_NM_VERTEX 32u    /* faces at a vertex form 2+ fans */
#define BB_BAD_VALENCE2 64u     /* interior vertex with 2 faces */

typedef struct bb_mesh {
    int nv, nf, nh;
    double *pos;            /* 3*nv */
    int *fofs;              /* nf+1 */
    int *hvert, *htwin, *hface;  /* nh each; htwin may be BB_OPEN/BB_CUT */
    int *vhe;               /* nv: first half-edge leaving v of its fan
                               (boundary: the one on the boundary) or -1 */
    int *nfaces;            /* nv: faces at v */
    unsigned char *vtype;   /* nv: BB_V_* */
    unsigned char *vcorner; /* nv: tagged infinitely sharp */
    unsigned char *valid;   /* nv: position computed from trusted data */
    int *fptex;             /* nf */
    int *fuv;               /* 8*nf, units of 2^-BF_UV_BITS */
    unsigned char *fngon;   /* nf */
    int ptex_count, level, all_quads;
    int mode;               /* BB_EDGE_AND_CORNER / BB_EDGE_ONLY */
    int *ix;                /* quads sorted by (ptex, vmin, umin) */
    int nix;
} bb_mesh;

typedef struct bb_rule {
    int kind;                              /* BB_RULE_* */
    double deltas[BF_MAX_VALENCE + 1];     /* paper: delta per valence */
    bf_tuned tuned[BF_MAX_VALENCE + 1];    /* tuned: parameters */
} bb_rule;

/* Rule set-up: delta < 0 selects bf_default_delta(n) per valence. */
void bb_rule_cc(bb_rule *r);
void bb_rule_paper(bb_rule *r, double delta);
void bb_rule_tuned(bb_rule *r);

/* Builds a mesh (faces CCW). Returns 0, or -1 with *problems (bitmask of
 * BB_BAD_*, every problem found) and a message naming one element. Vertices
 * in no face are ignored. Corner vertices are tagged infinitely sharp. */
int bb_mesh_build(bb_mesh *m, int nv, const double *pos, int nf,
                  const int *sizes, const int *verts, int mode,
                  int ncorners, const int *corners, unsigned *problems,
                  char *err, size_t errlen);
void bb_mesh_free(bb_mesh *m);
int bb_mesh_copy(const bb_mesh *in, bb_mesh *out);

/* One step. modify: apply the rule's modification at interior EVs (the
 * caller passes 1 for steps producing level >= 2 of the isolated net).
 * Returns 0 or -1 (memory, overlapping 1-rings, non-quad at an EV). */
int bb_refine(const bb_mesh *in, bb_mesh *out, const bb_rule *rule,
              int modify);

/* iso plain steps, then `levels` steps of which those with index >= 2 are
 * modified (docs/scheme.md §1 "In a whole mesh"). */
int bb_subdivide(const bb_mesh *in, const bb_rule *rule, int iso,
                 int levels, bb_mesh *out);

int bb_is_corner(const bb_mesh *m, int v);
int bb_vertex_class(const bb_mesh *m, int v);
int bb_class_regular(int cls);
const char *bb_class_name(int cls);

/* The two boundary neighbours of boundary vertex v (a: along the boundary
 * half-edge leaving v, b: the one arriving). */
void bb_boundary_neighbours(const bb_mesh *m, int v, int *a, int *b);

/* Limit point of vertex v by its closed form (see above). steps: the number
 * of steps since the isolated net that produced m (the tuned formula needs
 * >= 1). Returns 0, or -1 when it cannot be computed here (unknown fan,
 * invalid points, non-quads, tuned at steps 0). */
int bb_limit_point(const bb_mesh *m, int v, const bb_rule *rule, int steps,
                   double out[3]);

/* Whether face f is an exact B-spline patch (paper_like: the rule modifies,
 * so the block must be free of interior EVs). */
int bb_face_exact(const bb_mesh *m, int f, int paper_like);

/* B-spline evaluation of an exact face at local (s,t): P, Su, Sv, Suu, Suv,
 * Svv with respect to the ptex (u,v) (18 doubles); also the ptex (u,v). */
int bb_eval_face(const bb_mesh *m, int f, int paper_like, double s,
                 double t, double out[18], double *u, double *v);

/* Quads of m containing ptex point (p,u,v) (up to 4). */
int bb_find_faces(const bb_mesh *m, int p, double u, double v, int *faces,
                  int cap);

/* Faces of m that have a vertex within `rings` edges of a vertex of the
 * seed faces, as a mesh of their own (half-edges towards dropped faces
 * become cuts). */
int bb_crop(const bb_mesh *in, const int *seeds, int nseeds, int rings,
            bb_mesh *out);

typedef struct bb_result {
    double out[18];   /* P, Su, Sv, Suu, Suv, Svv (ptex derivatives) */
    int at_vertex;    /* 1: at an irregular vertex (limit point, zero
                         derivatives) */
    int vclass;       /* its class when at_vertex */
    int levels;       /* extra levels refined (local) */
    int ptex_level;   /* ptex level of the face used (for 2nd derivatives) */
} bb_result;

/* Limit surface at ptex (p,u,v): exact face of m, or local refinement
 * (crop + refine, at most max_levels steps), or the limit point at an
 * irregular vertex. steps: steps since the isolated net that produced m.
 * Returns 1 when evaluated, 0 otherwise. */
int bb_eval(const bb_mesh *m, const bb_rule *rule, int steps, int p,
            double u, double v, int max_levels, bb_result *res);

/* For each face around vertex v: its ptex face and the ptex (u,v) of v's
 * corner in it, plus the ptex (u,v) of the ends of the face's two edges at
 * v (so that a caller can place points in the corner's local frame).
 * Returns the count (at most cap). Needs quads. */
int bb_vertex_corners(const bb_mesh *m, int v, int *ptex, double *uv,
                      double *uv_next, double *uv_prev, int cap);

/* OpenSubdiv tags of an OBJ file (`t name a/b/c ints floats strings`):
 * corner vertices (every `corner` tag, whatever its sharpness) and flags
 * for the tags that change the surface in ways this oracle does not model. */
#define BB_TAG_CREASE 1u
#define BB_TAG_HOLE 2u
#define BB_TAG_HEDIT 4u   /* vertexedit / edgeedit / faceedit */
#define BB_TAG_OTHER 8u   /* creasemethod, smoothtriangles, ... */
int bb_obj_tags(const char *path, int *ncorners, int **corners,
                unsigned *flags);

/* Self-check knobs (test_bf_boundary_selfcheck only; 0 in every other
 * use): bit 0 takes boundary vertices of 1 or 3+ faces for regular, bit 1
 * extends boundary faces by constant phantoms (P = B) instead of 2 B - I.
 * Either must make the refinement-invariance check fail. */
extern int bb_debug_flags;

#ifdef __cplusplus
}
#endif

#endif
