/*
 * ccsmooth — exact evaluation of Catmull–Clark subdivision surfaces with
 * smoother extraordinary points (the modified scheme of "Catmull-Clark
 * Subdivision Surfaces with Smoother Extra-ordinary Points", corrected by
 * docs/scheme.md), in dependency-free C99.
 *
 * Entry points, in call order:
 *
 *   Patch level (fixed memory, no mesh):
 *     ccs_patch_evaluate()      P and derivatives of one patch from its
 *                               2n+8 control points (docs/scheme.md §2 order)
 *     ccs_patch_normal()        unit normal, also at the extraordinary vertex
 *     ccs_patch_evaluatef(), ccs_patch_normalf()  the same in float
 *     ccs_patch_evaluate_table()  the same with a run-time table
 *
 *   Tables for schemes without a static table (any delta, any valence up to
 *   CCS_VALENCE_HARD_CAP):
 *     ccs_table_bytes()  ->  ccs_table_compute()
 *
 *   Mesh level (caller-owned memory, no allocation inside):
 *     ccs_surface_build()         one call for a static mesh
 *     ccs_topology_scratch_bytes() -> ccs_topology_measure() ->
 *     ccs_topology_build() -> ccs_surface_update() per frame (deforming
 *                                 meshes; exact sizes, one topology)
 *     ccs_surface_evaluate()      batch of (face, u, v) samples
 *     ccs_surface_evaluate_grid() a ptex face on a uniform grid
 *     ccs_surface_bytes(), ccs_surface_ptex_face_count(), ...
 *
 * Conventions (docs/scheme.md §2):
 *   - ptex addressing: a quad is one face; an n-gon (n != 4) is n
 *     consecutive sub-faces, sub-face k being the quad at its k-th corner.
 *   - In a quad, (0,0) is its first vertex, u runs along its first edge
 *     (vertex 0 -> vertex 1) and v along its last edge (vertex 0 -> vertex
 *     n-1), as in OpenSubdiv. In sub-face k of an n-gon, (0,0) is corner k,
 *     u runs towards the midpoint of edge (k, k+1), v towards the midpoint of
 *     edge (k-1, k); (1,1) is the face centre.
 *   - Faces are counter-clockwise seen from the side the normal Su x Sv
 *     points to.
 *   - Neighbouring ptex faces agree along their shared edge: the same
 *     limit curve, parametrised linearly from each side (a quad's full edge
 *     against an n-gon sub-face's half edge: u' = 2u).
 *
 * Build configurations (Meson options, docs/embedding.md):
 *   real=double (default): static tables and the patch level in double;
 *     the float twins take and return float and compute in double.
 *   real=float: static tables in float and ccs_patch_evaluatef() /
 *     ccs_patch_normalf() computing in float (no double operation: for
 *     cores with a single-precision FPU); ccs_patch_evaluate() /
 *     ccs_patch_normal() keep their double signature but round the input
 *     to float and compute in float. Run-time tables
 *     (ccs_table_compute, ccs_patch_evaluate_table,
 *     ccs_patch_curvature_table) and the whole mesh level stay double;
 *     ccs_static_table() returns NULL (its tables are double), so the mesh
 *     level computes run-time tables for every valence, and
 *     ccs_patch_curvature() answers ccs_status_no_static_table for n != 4.
 *   static_rules, max_valence: which rules' tables are baked in, for
 *     valences 3..max_valence; ccs_has_static_table() tells. Elsewhere the
 *     patch level answers ccs_status_no_static_table.
 *   ccs_real_bytes() reports the build's precision (8 or 4).
 *
 * Thread safety: every function is reentrant. A built surface and the
 * static tables are read-only during evaluation, so any number of threads may
 * evaluate one surface at once.
 */
#ifndef CCSMOOTH_H
#define CCSMOOTH_H

#include <stddef.h>

#define CCSMOOTH_VERSION_MAJOR 0
#define CCSMOOTH_VERSION_MINOR 1
#define CCSMOOTH_VERSION_PATCH 0
/* Numeric version: 0xMMmmpp. */
#define CCSMOOTH_VERSION 0x000100

#ifndef CCS_API
#  if defined(_WIN32) && defined(CCS_BUILDING_DLL)
#    define CCS_API __declspec(dllexport)
#  elif defined(__GNUC__)
#    define CCS_API __attribute__((visibility("default")))
#  else
#    define CCS_API
#  endif
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* Largest valence that any table can be computed for. Above it every entry
 * point answers ccs_status_valence_too_high. The static tables cover
 * 3..ccs_max_static_valence() (the Meson option max_valence). */
#define CCS_VALENCE_HARD_CAP 128

/* Status codes. Values are stable and never renumbered. */
typedef enum ccs_status {
    ccs_status_ok = 0,
    /* Success at (u,v) = (0,0) of an extraordinary patch: P is the limit
     * point, every derivative is 0 (they tend to 0 or infinity, docs/scheme.md §9);
     * ccs_patch_normal() / the N output give the limit normal. */
    ccs_status_ok_corner = 1,
    ccs_status_invalid_argument = 2,  /* NULL pointer, count < 0, ... */
    ccs_status_invalid_scheme = 3,    /* unknown rule or delta outside [0,1] */
    ccs_status_valence_too_high = 4,  /* above CCS_VALENCE_HARD_CAP */
    ccs_status_invalid_valence = 5,   /* valence < 3 */
    ccs_status_no_static_table = 6,   /* scheme/valence needs a run-time table */
    ccs_status_table_failed = 7,      /* eigen residual check failed */
    ccs_status_workspace_too_small = 8,
    ccs_status_uv_out_of_range = 9,   /* u or v outside [0,1], or NaN */
    ccs_status_face_out_of_range = 10,
    ccs_status_index_out_of_range = 11,  /* face vertex index outside [0,V) */
    ccs_status_face_too_small = 12,   /* face with fewer than 3 vertices */
    ccs_status_face_too_large = 13,   /* more than CCS_MAX_FACE_SIZE vertices */
    ccs_status_repeated_vertex = 14,  /* a face uses one vertex twice */
    ccs_status_non_manifold_edge = 15,  /* edge used by more than two faces */
    ccs_status_inconsistent_orientation = 16, /* edge used twice in one direction */
    ccs_status_non_manifold_vertex = 17,  /* faces at a vertex form >1 fan */
    ccs_status_boundary_not_supported = 18,  /* no longer returned (open
                                                meshes are supported) */
    ccs_status_non_finite_coordinate = 19,  /* NaN or Inf in a position */
    ccs_status_mesh_too_large = 20,   /* counts overflow the index types */
    ccs_status_invalid_crease = 21,   /* a crease that is not an edge of the
                                         mesh, a repeated edge or vertex, a
                                         negative or non-finite sharpness */
    ccs_status_semi_sharp_not_supported = 22, /* no longer returned: semi-
                                         sharp values are evaluated (the
                                         code stays for compatibility) */
    ccs_status_count_                 /* number of codes, not a status */
} ccs_status;

/* Largest face size accepted by ccs_surface_build(). */
#define CCS_MAX_FACE_SIZE CCS_VALENCE_HARD_CAP

/* Whether a status means success (ok or ok_corner). */
#define CCS_SUCCEEDED(s) ((s) == ccs_status_ok || (s) == ccs_status_ok_corner)

/* Name of a status code, e.g. "non_manifold_edge"; "unknown" otherwise. */
CCS_API const char *ccs_status_string(ccs_status status);

/* Subdivision rules. Values are stable. */
typedef enum ccs_rule {
    ccs_rule_catmull_clark = 0,  /* plain Catmull–Clark; delta ignored */
    ccs_rule_paper = 1,          /* the paper's face-point blend, delta in [0,1] */
    ccs_rule_tuned = 2           /* bounded curvature at every valence (docs/tuned.md);
                                    delta ignored */
} ccs_rule;

/* delta value that selects the per-valence default delta*(n) of docs/scheme.md §8. */
#define CCS_DELTA_DEFAULT (-1.0)

/* A scheme. All-zero is plain Catmull–Clark. Pass NULL wherever a scheme is
 * taken for the library default: the paper's rule at delta*(n). */
typedef struct ccs_scheme {
    ccs_rule rule;
    double delta;  /* in [0,1], or CCS_DELTA_DEFAULT; 1 = plain CC */
} ccs_scheme;

/* The default delta*(n) of docs/scheme.md §8 for valence n (3 <= n <= hard cap):
 * the delta in [0,1] bringing mu/lambda1^2 closest to 1 while lambda1 stays
 * strictly subdominant. Returns -1 for an invalid valence; 1 for n = 4.
 * Where the paper's static table of n is baked in, its delta (the same
 * search, run at build time): a lookup, equal to the table's delta even
 * where this machine's double arithmetic differs from the build
 * machine's. */
CCS_API double ccs_default_delta(int valence);

/* Parameters of the tuned rule at valence n (docs/tuned.md): vertex rule
 * V' = alpha V + beta avg(E) + gamma avg(F); face filter with Fourier
 * response 1, kappa (omega = +-1), sigma (omega = +-2), 0 otherwise;
 * lambda1 the subdominant eigenvalue (cup and saddle are lambda1^2). */
typedef struct ccs_tuned_params {
    double lambda1, kappa, sigma, alpha, beta, gamma;
} ccs_tuned_params;

/* Fills the tuned rule's parameters for valence n (3 <= n <= hard cap,
 * n != 4). */
CCS_API ccs_status ccs_tuned_parameters(int valence, ccs_tuned_params *out);

/* Static table range: 3..ccs_max_static_valence() (Meson option). */
CCS_API int ccs_max_static_valence(void);

/* Whether this build carries the static table of (scheme, valence) (Meson
 * options static_rules, max_valence), in either precision: 1 when
 * ccs_patch_evaluate[f]() can evaluate it, 0 otherwise (and for n = 4,
 * which needs no table). NULL scheme = library default. */
CCS_API int ccs_has_static_table(const ccs_scheme *scheme, int valence);

/* Bytes of the patch level's working precision and of the static tables'
 * numbers: 8 (Meson option real=double) or 4 (real=float). */
CCS_API int ccs_real_bytes(void);

/* ------------------------------------------------------------------------ */
/* Per-valence tables (docs/scheme.md §4, §7).                                         */

/* A table: the eigen-structure of one (rule, delta, valence). Opaque; the
 * static ones live in read-only memory, run-time ones in caller memory. */
typedef struct ccs_table ccs_table;

/* Static table for (scheme, valence), or NULL when there is none (then
 * compute one with ccs_table_compute). NULL scheme = library default.
 * Always NULL in a real=float build, whose static tables are float and
 * serve ccs_patch_evaluatef() only. */
CCS_API const ccs_table *ccs_static_table(const ccs_scheme *scheme, int valence);

/* Bytes ccs_table_compute() needs for valence n (table plus its scratch),
 * 0 for an invalid valence and for 4 (regular patches need no table). The table itself fills the first
 * ccs_table_size(t) bytes; the rest is scratch, free after the call. */
CCS_API size_t ccs_table_bytes(int valence);

/* Computes the table of (scheme, valence) into memory (8-byte aligned,
 * `bytes` >= ccs_table_bytes(valence)) and checks the eigen residuals
 * (|A X - X L|, |X^-1 X - I| <= 1e-10), answering ccs_status_table_failed
 * when they fail. The table does not point outside `memory`, so it may be
 * moved with memcpy. */
CCS_API ccs_status ccs_table_compute(const ccs_scheme *scheme, int valence,
                                     void *memory, size_t bytes,
                                     const ccs_table **out_table);

/* Bytes a table occupies (its prefix of the memory it was computed into). */
CCS_API size_t ccs_table_size(const ccs_table *table);

/* Valence and the scheme a table was made for (delta resolved; the paper's
 * rule at delta = 1 is plain Catmull–Clark and reports that rule). */
CCS_API int ccs_table_valence(const ccs_table *table);
CCS_API ccs_scheme ccs_table_scheme(const ccs_table *table);

/* ------------------------------------------------------------------------ */
/* Patch level.                                                             */

/* Evaluates one patch at (u,v) in [0,1]^2.
 *
 * ctrl: 3*(2n+8) doubles (xyz), in the order of docs/scheme.md §2:
 *   [V, E_1..E_n, F_1..F_n, I_1..I_7]. For n = 4 these 16 points are the
 *   regular 4x4 grid (F_3 at (-1,-1)) and the patch is the plain bicubic
 *   B-spline, for every rule.
 * out: 18 doubles: P, Su, Sv, Suu, Suv, Svv (xyz each).
 * Returns ccs_status_ok, or ccs_status_ok_corner at (0,0) of an
 * extraordinary patch (P = limit point, derivatives 0). Errors leave `out`
 * untouched. NULL scheme = library default (paper at delta*(n)). Needs a
 * static table (ccs_status_no_static_table otherwise; see
 * ccs_patch_evaluate_table). In a real=float build it computes in float
 * (see the top of this header). No allocation; stack sized by the Meson
 * option max_valence: 4.7 KB on x86-64 at the default 32, 1.5 KB on a
 * Cortex-M4F at 8 (docs/embedding.md). */
CCS_API ccs_status ccs_patch_evaluate(const ccs_scheme *scheme, int valence,
                                      const double *ctrl, double u, double v,
                                      double *out);

/* ccs_patch_evaluate() in float: ctrl 3*(2n+8) floats, out 18 floats.
 * Computes in float with float tables in a real=float build (P within
 * 1e-7 of the net's size, derivatives within 2e-5 relative,
 * docs/embedding.md); in double, rounding the result, in a real=double build.
 * No allocation, and no double arithmetic in a real=float build; stack
 * 1.1 KB on a Cortex-M4F at max_valence 8. */
CCS_API ccs_status ccs_patch_evaluatef(const ccs_scheme *scheme, int valence,
                                       const float *ctrl, float u, float v,
                                       float *out);

/* As ccs_patch_evaluate() with an explicit table (static or computed);
 * the valence is the table's. */
CCS_API ccs_status ccs_patch_evaluate_table(const ccs_table *table,
                                            const double *ctrl, double u,
                                            double v, double *out);

/* Unit normal of the patch at (u,v), from Su x Sv normalised, and at (0,0)
 * of an extraordinary patch the limit normal from the subdominant
 * eigen-components (docs/scheme.md §9). Finite for every (u,v) in [0,1]^2
 * unless the control net is degenerate. The table is the static one of
 * (scheme, valence), as in ccs_patch_evaluate. */
CCS_API ccs_status ccs_patch_normal(const ccs_scheme *scheme, int valence,
                                    const double *ctrl, double u, double v,
                                    double *out_normal);

/* ccs_patch_normal() in float, as ccs_patch_evaluatef(). */
CCS_API ccs_status ccs_patch_normalf(const ccs_scheme *scheme, int valence,
                                     const float *ctrl, float u, float v,
                                     float *out_normal);

/* Gaussian (K) and mean (H) curvature of the patch at (u,v) != (0,0),
 * computed robustly near the extraordinary vertex: the eigen coefficients
 * are expressed in the frame of the subdominant pair, whose normal
 * components are set to exactly 0 (a perturbation of the order of the
 * rounding of the net), so curvature keeps its relative precision down to
 * the deepest levels (docs/tuned.md "Numerics").
 * Sign of H, everywhere in ccsmooth (library, CLI, glTF attributes):
 * H > 0 where the surface bends away from its normal Su x Sv, so a sphere
 * with outward normals has H = +1/r and K = 1/r^2. Static tables as ccs_patch_evaluate; see
 * ccs_patch_curvature_table for others. */
CCS_API ccs_status ccs_patch_curvature(const ccs_scheme *scheme, int valence,
                                       const double *ctrl, double u, double v,
                                       double *out_K, double *out_H);
CCS_API ccs_status ccs_patch_curvature_table(const ccs_table *table,
                                             const double *ctrl, double u,
                                             double v, double *out_K,
                                             double *out_H);

/* ------------------------------------------------------------------------ */
/* Mesh level.                                                              */

/* Boundary interpolation of open meshes, as OpenSubdiv's
 * Sdc::Options::VtxBoundaryInterpolation (EDGE_AND_CORNER, EDGE_ONLY).
 * Boundary edge point = midpoint, boundary vertex point =
 * (E_prev + 6 V + E_next) / 8, corner = V: the limit boundary is the cubic
 * B-spline of the boundary polygon. */
typedef enum ccs_boundary {
    ccs_boundary_edge_and_corner = 0,  /* default: a boundary vertex of one
                                          face is a corner (interpolated) */
    ccs_boundary_edge_only = 1         /* it is smooth like the others */
} ccs_boundary;

/* Creasing method for semi-sharp values, as OpenSubdiv's
 * Sdc::Options::CreasingMethod (CREASE_UNIFORM, CREASE_CHAIKIN). */
typedef enum ccs_crease_method {
    ccs_crease_uniform = 0,   /* default */
    ccs_crease_chaikin = 1
} ccs_crease_method;

/* Sharpness from which an edge or vertex is infinitely sharp (Sdc's
 * SHARPNESS_INFINITE). */
#define CCS_SHARPNESS_INFINITE 10.0

/* Largest number of faces around a boundary vertex or a corner vertex
 * (their patches are evaluated by exact local subdivision with a
 * fixed-size stack buffer). Above it the build answers
 * ccs_status_valence_too_high. */
#define CCS_FAN_CAP 32

/* A control mesh described by caller arrays (read during build only). */
typedef struct ccs_mesh {
    int vertex_count;
    const double *positions;   /* xyz of vertex i at positions + i*stride */
    size_t position_stride;    /* in bytes; 0 means 3*sizeof(double) */
    int face_count;
    const int *face_sizes;     /* face_count entries, each >= 3 */
    const int *face_vertices;  /* sum(face_sizes) 0-based indices, CCW */
    /* Fields added for open meshes; zero-initialised means the defaults. */
    int boundary;              /* ccs_boundary */
    int corner_count;          /* infinitely sharp vertices (OpenSubdiv's */
    const int *corner_vertices;/* vertex sharpness >= 10): V' = V */
    /* Fields added for creases (OpenSubdiv's edge and vertex sharpness,
     * docs/creases.md); zero-initialised means none. Sharpness 0 is
     * smooth, CCS_SHARPNESS_INFINITE or more infinitely sharp. An
     * infinitely sharp edge is a crease: the limit along it is the cubic
     * B-spline of the crease polygon, as on a boundary. Values in between
     * (semi-sharp, read as float like OpenSubdiv) decay by 1 a step: the
     * build refines the faces around them and their ring ceil(max s) steps
     * first, so their memory grows about 4x per step (a build's named
     * size and ccs_topology_measure count it exactly). */
    int crease_count;
    const int *crease_vertices;      /* 2 per crease: ends of a mesh edge */
    const double *crease_sharpness;  /* 1 per crease */
    int sharp_vertex_count;          /* vertex sharpness (a corner_vertices */
    const int *sharp_vertices;       /* entry is sharpness infinite) */
    const double *vertex_sharpness;  /* 1 per sharp vertex */
    int crease_method;               /* ccs_crease_method */
} ccs_mesh;

/* Where and why a mesh was rejected. -1 in a field means "not applicable". */
typedef struct ccs_error {
    ccs_status status;
    int face;          /* input face (or ptex face for evaluation errors) */
    int vertex;        /* input vertex */
    int edge_v0, edge_v1;  /* an edge by its end vertices */
    long long sample;  /* index of the offending sample in a batch, or -1 */
    size_t bytes_needed;   /* for ccs_status_workspace_too_small */
    char message[160];     /* human-readable, names the element */
} ccs_error;

typedef struct ccs_surface ccs_surface;

/* Upper bound of the bytes ccs_surface_build() needs for this mesh and
 * scheme, computed from the counts and face sizes only (it does not look at
 * the topology). Fails with ccs_status_mesh_too_large when sizes overflow. */
CCS_API ccs_status ccs_surface_memory_bound(const ccs_mesh *mesh,
                                            const ccs_scheme *scheme,
                                            size_t *out_bytes);

/* Validates the mesh and builds the surface into `memory` (8-byte aligned);
 * the surface starts at `memory` itself (offset 0).
 * The mesh must be a consistently oriented 2-manifold, closed or with
 * boundaries (vertices in no face are allowed and ignored; the faces at a
 * vertex form one fan), with every used interior vertex of valence >= 3
 * (ccs_status_invalid_valence names a valence-2 one) and at most
 * CCS_FAN_CAP faces at a boundary or corner vertex. The scheme's rule
 * applies at interior extraordinary vertices; boundary and corner vertices
 * use the plain rules of mesh->boundary. Patches at boundary vertices of
 * other than two faces, at corners of more than one face and at interior
 * corners are evaluated by exact local subdivision (bicubic B-splines of
 * the sub-patches), regular boundary and corner patches as B-splines with
 * the extrapolated phantom points (2 B - I).
 * Too little memory gives ccs_status_workspace_too_small with
 * err->bytes_needed: the exact figure when `bytes` is at least
 * ccs_surface_analysis_bytes() (the topology could be read), else the
 * bound. Non-quads and neighbouring
 * extraordinary vertices are handled by up to two plain Catmull–Clark steps
 * (docs/scheme.md §1). Run-time tables needed by the scheme are computed into the same
 * memory. On success *out_surface points into `memory`; the surface uses
 * its first ccs_surface_bytes() bytes and contains no pointers into the
 * rest, so the caller may shrink the block (realloc) or memcpy the surface
 * elsewhere and use ccs_surface_at() there. On failure `err` (optional) says
 * which element and why. No allocation. */
CCS_API ccs_status ccs_surface_build(const ccs_mesh *mesh,
                                     const ccs_scheme *scheme, void *memory,
                                     size_t bytes, ccs_surface **out_surface,
                                     ccs_error *err);

/* Bytes with which ccs_surface_build() can read the topology and report
 * the exact size it needs (O(V + sum of face sizes), from the counts). */
CCS_API size_t ccs_surface_analysis_bytes(const ccs_mesh *mesh);

/* Bytes the built surface occupies. */
CCS_API size_t ccs_surface_bytes(const ccs_surface *surface);

/* The surface whose bytes were copied to `memory` (checks a magic tag;
 * NULL if the bytes are not a surface). */
CCS_API ccs_surface *ccs_surface_at(void *memory);

/* Number of ptex faces (valid face indices for evaluation). */
CCS_API int ccs_surface_ptex_face_count(const ccs_surface *surface);

/* Input face and sub-face (0 for quads) of a ptex face; -1 when out of
 * range. */
CCS_API int ccs_surface_ptex_base_face(const ccs_surface *surface, int ptex);
CCS_API int ccs_surface_ptex_first(const ccs_surface *surface, int base_face);

/* Steps the build applied before forming patches, in its deepest part:
 * plain Catmull–Clark isolation steps (0..2), or ceil(max s) steps under
 * the semi-sharp rules if more (at most 10), which only the faces around
 * the semi-sharp values and their ring take (docs/creases.md). */
CCS_API int ccs_surface_isolation_level(const ccs_surface *surface);

/* Deforming meshes: topology once, positions every frame.
 *
 * A topology holds everything about a mesh that does not depend on the
 * positions: validation, isolation steps, ptex map, patch records, tables,
 * and which positions each stored number is made of. A surface is then
 * made (or remade in place) from new positions with no topology work and
 * no allocation; it evaluates to exactly the values a ccs_surface_build()
 * of the same mesh and positions gives, bit for bit.
 *
 *   size_t scratch = ccs_topology_scratch_bytes(&mesh);
 *   ccs_topology_measure(&mesh, scheme, s, scratch, &tbytes, &sbytes, &err);
 *   ccs_topology_build(&mesh, scheme, tmem, tbytes, s, scratch, &topo, &err);
 *   (scratch is free again)
 *   every frame: ccs_surface_update(topo, positions, 0, smem, sbytes, &surf, &err);
 *
 * Double-buffering: update one block while threads evaluate another. One
 * update may be shared by threads: ccs_surface_update_begin() once, then
 * ccs_surface_update_part() for parts 0..parts-1 from any threads, in any
 * order, concurrently; the surface is ready when every part has returned.
 * Topology and surfaces are relocatable (memcpy) and hold no pointers to
 * each other; a surface made by an update is usable with everything that
 * takes a ccs_surface. Bytes: docs/embedding.md. */
typedef struct ccs_topology ccs_topology;

/* Scratch bytes for ccs_topology_measure() and ccs_topology_build(), from
 * the counts and face sizes only (0 when the counts are invalid): a bound
 * that assumes a semi-sharp value's steps for the whole mesh. Tighter:
 * measure in ccs_surface_analysis_bytes() of scratch, which answers
 * ccs_status_workspace_too_small with what it takes in err->bytes_needed
 * (enough for the measure and the build). */
CCS_API size_t ccs_topology_scratch_bytes(const ccs_mesh *mesh);

/* Validates the mesh (positions are not read; mesh->positions may be
 * NULL) and gives the exact bytes of its topology and of every surface
 * made from it (the memory ccs_surface_update() needs: the surface itself,
 * ccs_surface_bytes(), plus the refined positions an update computes,
 * which follow it). Errors as ccs_surface_build(). */
CCS_API ccs_status ccs_topology_measure(const ccs_mesh *mesh, const ccs_scheme *scheme,
                                        void *scratch, size_t scratch_bytes,
                                        size_t *out_topology_bytes, size_t *out_surface_bytes,
                                        ccs_error *err);

/* Builds the topology into `memory` (8-byte aligned, at least the measured
 * bytes; the topology starts at `memory`). mesh->positions is not read (may
 * be NULL); scratch is free again on return. */
CCS_API ccs_status ccs_topology_build(const ccs_mesh *mesh, const ccs_scheme *scheme,
                                      void *memory, size_t bytes, void *scratch, size_t scratch_bytes,
                                      ccs_topology **out_topology, ccs_error *err);

/* The surface for these positions (vertex i at positions + i*stride
 * bytes; stride 0 = 3 doubles), made or remade in place in `memory`
 * (8-byte aligned, at least the measured surface bytes); *out_surface
 * points to `memory`. All positions are checked first: a NaN or infinity
 * answers ccs_status_non_finite_coordinate naming the vertex, and a
 * surface that `memory` held stays valid and unchanged. No topology work,
 * no allocation; stack: docs/embedding.md. */
CCS_API ccs_status ccs_surface_update(const ccs_topology *topology,
                                      const double *positions, size_t position_stride,
                                      void *memory, size_t bytes, ccs_surface **out_surface,
                                      ccs_error *err);
/* The same from float positions (stride 0 = 3 floats); the values are
 * those of a double update with the same numbers. */
CCS_API ccs_status ccs_surface_updatef(const ccs_topology *topology,
                                       const float *positions, size_t position_stride,
                                       void *memory, size_t bytes, ccs_surface **out_surface,
                                       ccs_error *err);

/* A shared update: begin checks the positions (as ccs_surface_update) and
 * does the part that cannot be split (the copy of the positions and the
 * isolation steps); then every part 0..parts-1 must be run once (any
 * threads, any order, concurrently) before the surface is used. begin's
 * failure leaves `memory` unchanged. */
CCS_API ccs_status ccs_surface_update_begin(const ccs_topology *topology,
                                            const double *positions, size_t position_stride,
                                            void *memory, size_t bytes, ccs_surface **out_surface,
                                            ccs_error *err);
CCS_API ccs_status ccs_surface_update_beginf(const ccs_topology *topology,
                                             const float *positions, size_t position_stride,
                                             void *memory, size_t bytes, ccs_surface **out_surface,
                                             ccs_error *err);
CCS_API void ccs_surface_update_part(const ccs_topology *topology, ccs_surface *surface,
                                     int part, int parts);

/* Bytes the topology occupies; the topology copied to `memory` (checks a
 * magic tag, NULL otherwise); the control vertices an update reads; the
 * ptex faces of its surfaces. */
CCS_API size_t ccs_topology_bytes(const ccs_topology *topology);
CCS_API ccs_topology *ccs_topology_at(void *memory);
CCS_API int ccs_topology_vertex_count(const ccs_topology *topology);
CCS_API int ccs_topology_ptex_face_count(const ccs_topology *topology);

/* One evaluation request. */
typedef struct ccs_sample {
    int face;   /* ptex face index */
    double u, v;
} ccs_sample;

/* Flags per sample (ccs_outputs.flags). */
#define CCS_FLAG_CORNER 1u  /* at an extraordinary vertex: derivatives 0 */

/* Output arrays of a batch; each NULL (skipped) or count*3 doubles (xyz per
 * sample), except flags (count bytes). */
typedef struct ccs_outputs {
    double *P, *Su, *Sv, *Suu, *Suv, *Svv;
    double *N;              /* unit normal, limit normal at EVs */
    unsigned char *flags;   /* CCS_FLAG_* */
} ccs_outputs;

/* Engine-friendly variants (ccs_surface_evaluatef, ccs_sample_set_evaluatef):
 * float (u,v) in, and float outputs written with a stride, so that P, N
 * and tangents can interleave in one vertex buffer. Each non-NULL pointer
 * (4-byte aligned) gets 3 floats per sample at ptr + i * stride bytes;
 * stride 0 means 12 (packed), else it is a multiple of 4, at least 12.
 * flags: count bytes, no stride. The values are the double evaluation's
 * rounded to float (the arithmetic stays double). */
typedef struct ccs_samplef {
    int face;   /* ptex face index */
    float u, v;
} ccs_samplef;

typedef struct ccs_outputsf {
    float *P, *Su, *Sv, *Suu, *Suv, *Svv;
    float *N;               /* unit normal, limit normal at EVs */
    size_t stride;          /* bytes from one sample's entry to the next */
    unsigned char *flags;   /* CCS_FLAG_* */
} ccs_outputsf;

/* Evaluates `count` samples. Derivatives are with respect to the ptex
 * face's (u,v). All samples are checked first: on an invalid one nothing is
 * written and err->sample names it. No allocation. Stack (gcc -O2,
 * x86-64): 1.7 KB, plus 48 (6k+3) bytes for a sample within 1/8 of a fan
 * vertex of k faces (9.4 KB at k = CCS_FAN_CAP); samples near an
 * extraordinary vertex need no more (its eigen coefficients are stored). */
CCS_API ccs_status ccs_surface_evaluate(const ccs_surface *surface,
                                        const ccs_sample *samples,
                                        size_t count, const ccs_outputs *out,
                                        ccs_error *err);

/* ccs_surface_evaluate() with float (u,v) and float strided outputs: each
 * value is ccs_surface_evaluate()'s at (double)u, (double)v, rounded to
 * float. A bad stride or a misaligned pointer is
 * ccs_status_invalid_argument. No allocation; stack as
 * ccs_surface_evaluate(). */
CCS_API ccs_status ccs_surface_evaluatef(const ccs_surface *surface,
                                         const ccs_samplef *samples,
                                         size_t count, const ccs_outputsf *out,
                                         ccs_error *err);

/* Evaluates ptex face `face` on the (res+1) x (res+1) grid u = i / res,
 * v = j / res (point j (res+1) + i; res a power of two, 1..4096) into
 * `out` (arrays of (res+1)^2 entries, as ccs_surface_evaluate's). Regular
 * patches share their basis rows across the grid (several times faster
 * than the batch call per point); the values equal ccs_surface_evaluate's
 * at the same (u,v) to rounding (bit-identical at extraordinary and fan
 * patches). No allocation. */
CCS_API ccs_status ccs_surface_evaluate_grid(const ccs_surface *surface,
                                             int face, int res,
                                             const ccs_outputs *out,
                                             ccs_error *err);

/* Prepared sample sets: samples evaluated again and again (every frame of
 * a deforming mesh, every pass of a fitting loop) are checked, located and
 * grouped once, patch by patch (and near an extraordinary vertex by level
 * and cell), so that each evaluation decodes a patch and fetches its table
 * once per group instead of once per sample.
 *
 *   size_t bytes = ccs_sample_set_bytes(surf, count);
 *   ccs_sample_set_build(surf, samples, count, mem, bytes, &set, &err);
 *   every frame: ccs_surface_update(topo, positions, 0, smem, sbytes, &surf, &err);
 *                ccs_sample_set_evaluate(surf, set, &out, &err);
 *
 * A set holds no positions and no pointers: it is valid for every surface
 * of the same patch layout (the same mesh topology, corners and boundary
 * mode: a ccs_surface_build() of other positions, any ccs_surface_update()
 * of the topology), whatever the positions, and may be read by any number
 * of threads at once. Bytes: docs/embedding.md. */
typedef struct ccs_sample_set ccs_sample_set;

/* Bytes ccs_sample_set_build() needs for `count` samples on surfaces of
 * this surface's layout: 32 per sample plus sizeof(size_t) per patch and
 * per bucket (one per patch, 65 per extraordinary patch) and a header (64
 * bytes on x86-64). 0 for an invalid surface, SIZE_MAX when the figure
 * overflows. */
CCS_API size_t ccs_sample_set_bytes(const ccs_surface *surface, size_t count);

/* Checks the samples (as ccs_surface_evaluate(): on an invalid one nothing
 * is built, *out_set is NULL and err->sample names it), locates and groups
 * them once into `memory` (8-byte aligned, at least ccs_sample_set_bytes();
 * less gives ccs_status_workspace_too_small with err->bytes_needed); the
 * set starts at `memory`. The samples are not read again. O(count +
 * patches), no allocation. */
CCS_API ccs_status ccs_sample_set_build(const ccs_surface *surface,
                                        const ccs_sample *samples, size_t count,
                                        void *memory, size_t bytes,
                                        ccs_sample_set **out_set,
                                        ccs_error *err);

/* Evaluates the set's samples on `surface` into `out` (as
 * ccs_surface_evaluate(): arrays of count entries, in the caller's sample
 * order). The values are ccs_surface_evaluate()'s on the same samples,
 * bit for bit. A surface of another patch layout than the set's (ptex and
 * patch counts and a hash of the patch records the surface holds, checked
 * in O(1)) answers ccs_status_invalid_argument and writes nothing. No
 * allocation. Stack (gcc -O2, x86-64): 5.3 KB (2.6 KB of it the kernel
 * that evaluates 8 samples of one patch together), plus 48 (6k+3) bytes
 * for a sample within 1/8 of a fan vertex of k faces. */
CCS_API ccs_status ccs_sample_set_evaluate(const ccs_surface *surface,
                                           const ccs_sample_set *set,
                                           const ccs_outputs *out,
                                           ccs_error *err);

/* ccs_sample_set_evaluate() into float strided outputs (ccs_outputsf):
 * the same values rounded to float, in the caller's order; one sample's
 * P, N and tangents can share cache lines in an interleaved buffer. */
CCS_API ccs_status ccs_sample_set_evaluatef(const ccs_surface *surface,
                                            const ccs_sample_set *set,
                                            const ccs_outputsf *out,
                                            ccs_error *err);

/* Grouped outputs: entry j of `out` is the sample at position j of the
 * set, whose caller index ccs_sample_set_order() gives (out_index: count
 * entries, a permutation of 0..count-1). Writing in the set's order
 * replaces the scatter back to the caller's order (random writes, the
 * set's main cost on random samples) by sequential ones, for callers that
 * can keep their data in that order (a renderer's own vertex buffer,
 * particles stored as the set holds them). Values: those of
 * ccs_sample_set_evaluate() at the same samples, bit for bit. */
CCS_API ccs_status ccs_sample_set_order(const ccs_sample_set *set, size_t *out_index, ccs_error *err);
CCS_API ccs_status ccs_sample_set_evaluate_grouped(const ccs_surface *surface,
                                                   const ccs_sample_set *set,
                                                   const ccs_outputs *out,
                                                   ccs_error *err);
CCS_API ccs_status ccs_sample_set_evaluate_groupedf(const ccs_surface *surface,
                                                    const ccs_sample_set *set,
                                                    const ccs_outputsf *out,
                                                    ccs_error *err);

/* Gaussian (K) and mean (H) curvature at `count` samples (either output
 * may be NULL), computed robustly near extraordinary vertices as
 * ccs_patch_curvature() does. At an extraordinary vertex itself (the
 * corner) curvature is generally discontinuous and is reported as NaN.
 * Sign of H as ccs_patch_curvature(): +1/r on a sphere with outward
 * normals. Samples are checked first as in ccs_surface_evaluate(). No allocation. */
CCS_API ccs_status ccs_surface_curvature(const ccs_surface *surface,
                                         const ccs_sample *samples,
                                         size_t count, double *out_K,
                                         double *out_H, ccs_error *err);

#ifdef __cplusplus
}
#endif

#endif /* CCSMOOTH_H */
