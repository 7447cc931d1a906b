/* Layout of a built surface (private to surface_build.c / surface_eval.c).
 * Everything is addressed by byte offsets from the surface itself, so the
 * block may be moved with memcpy; static tables are referenced by pointer. */
#ifndef CCS_SURFACE_H
#define CCS_SURFACE_H

#include "ccs_internal.h"

#include <string.h>

typedef struct ccs_tref {
    const ccs_table *ptr;  /* static table, or NULL */
    size_t off;            /* run-time table at this offset, 0 = none */
} ccs_tref;

/* Patch records and patch data: patch_layout.h. */

/* Layout version (in-process only; bumped when the layout changes). */
#define CCS_SURFACE_VERSION 6

struct ccs_surface {
    unsigned magic, version;
    size_t bytes;
    unsigned long long topology_id; /* the topology an update made it from, 0: a build */
    int base_faces, ptex_count, patch_count, isolation;
    ccs_scheme scheme;
    size_t off_tables;     /* ccs_tref[CCS_VALENCE_HARD_CAP + 1] */
    size_t off_base_ptex;  /* int[base_faces + 1] */
    size_t off_ptex_base;  /* int[ptex_count] */
    size_t off_ptex_patch; /* int[ptex_count + 1] */
    size_t off_ptex_depth; /* unsigned char[ptex_count] */
    size_t off_patches;    /* ccs_patch[patch_count] */
    size_t off_grid;       /* int[16 * grid_count]: grid ids (patch_layout.h) */
    size_t grid_count;     /* patches read through grid ids */
    size_t level_vertices; /* positions at the start of the data array */
    size_t off_dart[CCS_FAN_CAP + 1]; /* per dart valence: its masks
                                          (ccsk_dart_masks), 0: none */
    size_t off_data;       /* double[]: 3 * level_vertices positions, then patch data */
    unsigned long long layout_id; /* hash of the ptex map and patch records' kinds
                                     (surface_layout.c): equal for a build and a
                                     topology's surfaces of one mesh */
};

/* Prefetch hints (no effect on results). A function of prefetches alone
 * is "const" to GCC's IPA (pure-const), and a call to it whose result is
 * unused is deleted with its prefetches (GCC 12 -O2 kept one of
 * sample_set.c's ten): prefetch helpers are CCS_PF_FN, always inlined. */
#if defined(__GNUC__) || defined(__clang__)
#  define CCS_PREFETCH(p) __builtin_prefetch((const void *)(p), 0, 3)
#  define CCS_PREFETCHW(p) __builtin_prefetch((const void *)(p), 1, 3)
#  define CCS_PF_FN static inline __attribute__((always_inline))
#else
#  define CCS_PREFETCH(p) ((void)(p))
#  define CCS_PREFETCHW(p) ((void)(p))
#  define CCS_PF_FN static inline
#endif

#define CCS_AT(s, off, type) ((type *)((char *)(s) + (off)))
#define CCS_CAT(s, off, type) ((const type *)((const char *)(s) + (off)))

/* Valence k's dart masks (ccsk_dart_masks) in a surface, NULL if none. */
static inline const double *ccs__surface_dart(const ccs_surface *s, int k)
{
    return k >= 0 && k <= CCS_FAN_CAP && s->off_dart[k] ? CCS_CAT(s, s->off_dart[k], double) : NULL;
}

static inline const ccs_table *ccs__surface_table(const ccs_surface *s, int n)
{
    const ccs_tref *r = CCS_CAT(s, s->off_tables, ccs_tref) + n;
    return r->ptr ? r->ptr : (r->off ? CCS_CAT(s, r->off, ccs_table) : NULL);
}

/* Counts and flags read from the face sizes only (surface_build.c);
 * positions must be given when need_positions is set. */
typedef struct ccs_counts { size_t V, F, H, P, maxface, C, X, K; int all_quads, sharp, semi_levels; } ccs_counts;
ccs_status ccs__read_counts(const ccs_mesh *m, int need_positions, ccs_counts *c);
/* What a semi-sharp region (mesh_region.c) may add to a bound from the
 * counts whose deepest part takes L steps (0 without semi-sharp values). */
unsigned long long ccs__region_bound(const ccs_counts *c, int L);

/* ---- the static part of a surface (surface_layout.c) -------------------- */

/* Kinds of vertices at the patch level and of patches. */
enum { VK_REGULAR, VK_EV, VK_FAN };
enum { PK_REGULAR, PK_EV, PK_FAN, PK_NOT_ISOLATED };

/* Regular: interior valence 4, boundary of two faces, corner of one face;
 * EV: other interior smooth vertices; fan: other boundary vertices and
 * corners. */
int ccs__vertex_kind(const ccs_hemesh *m, int v);
/* Whether quad g has no corner on the boundary (a regular one is then
 * read through grid ids). */
int ccs__interior_quad(const ccs_hemesh *m, int g);
/* Kind of the patch of quad g, with the corner q of its special vertex. */
int ccs__patch_kind(const ccs_hemesh *m, int g, int *corner);
/* Plain steps before every quad forms a patch (0..2). */
int ccs__isolation_level(const ccs_hemesh *m0);
/* Steps before patches: the isolation level, or more while semi-sharp
 * values decay (docs/creases.md). */
int ccs__level_count(const ccs_hemesh *m0);
/* Whether L steps keep the indices in int (named error if not). */
ccs_status ccs__check_level_count(const ccs_hemesh *m0, int L, ccs_error *err);
/* The steps the mesh's largest semi-sharp value takes to decay, read from
 * its arrays alone (for the memory bounds). */
int ccs__semi_levels_of(const ccs_mesh *mesh);
/* Bytes of a run-time table of valence n inside a surface. */
size_t ccs__table_total(int n);
/* Index of the patch record of level-L face g. */
int ccs__patch_of(const ccs_surface *s, const ccs_hemesh *m, int g);

typedef struct ccs_layout {
    size_t ndata;         /* doubles of the data array (positions included) */
    int maxn, maxk;       /* largest EV valence (>= 4) and fan size (0: none) */
    unsigned char *info;  /* per level-L face (0: dropped): kind | first << 2 | corner << 3,
                             first: it writes its vertex's ring or fan
                             record; a regular one: PK_REGULAR | grid << 2,
                             grid: read through grid ids (nothing to fill) */
    size_t table_bytes;   /* run-time tables sized but not laid out (dry) */
} ccs_layout;

/* The surface header, its table references and base-ptex array, first at
 * the front of the arena (zeroed). */
ccs_status ccs__surface_begin(const ccs_mesh *mesh, ccs_arena *a, ccs_surface **s, int **base_ptex);
/* ccs_status_invalid_valence naming an interior vertex of valence 1 or 2. */
ccs_status ccs__check_valences(const ccs_hemesh *m0, ccs_error *err);
/* The parts of valence n's table the kernels read (ccsk_tablev, zero for
 * n = 4 and fans, n <= 0); surface_eval.c. */
struct ccsk_tablev;
void ccs__surface_tablev(const ccs_surface *s, int n, struct ccsk_tablev *tv);

/* Sample i of a batch given as doubles (sd) or floats (sf, when sd is
 * NULL). */
static inline ccs_sample ccs__sample_at(const ccs_sample *sd, const ccs_samplef *sf, size_t i)
{
    ccs_sample q;
    if (sd) return sd[i];
    q.face = sf[i].face; q.u = (double)sf[i].u; q.v = (double)sf[i].v;
    return q;
}

/* Every sample's face in range and (u,v) in [0,1]^2; else the first bad
 * one's status, with err->sample its index (surface_eval.c). */
ccs_status ccs__check_samples(const ccs_surface *s, const ccs_sample *sd, const ccs_samplef *sf, size_t count,
                              ccs_error *err);

/* Where a batch's results go: the double arrays (d) or the float strided
 * ones (f); one of them is set. */
typedef struct ccs__sink { const ccs_outputs *d; const ccs_outputsf *f; size_t stride; } ccs__sink;

/* A sink for `d` or `f`; 0 and invalid_argument in err for a bad stride
 * or a misaligned float pointer (surface_eval.c). */
int ccs__sink_init(ccs__sink *k, const ccs_outputs *d, const ccs_outputsf *f, ccs_error *err);

/* The CCS_WANT_* an evaluation needs for the sink's outputs. */
static inline int ccs__sink_want(const ccs__sink *k)
{
    int p, d2, n;
    if (k->d) { p = k->d->P || k->d->N; d2 = k->d->Suu || k->d->Suv || k->d->Svv; n = !!k->d->N; }
    else { p = k->f->P || k->f->N; d2 = k->f->Suu || k->f->Suv || k->f->Svv; n = !!k->f->N; }
    return (p ? CCS_WANT_P : 0) | CCS_WANT_D1 | (d2 ? CCS_WANT_D2 : 0) | (n ? CCS_WANT_N : 0);
}

static inline void ccs__put3f(float *p, size_t stride, size_t i, const double *v)
{
    if (!p) return;
    p = (float *)(void *)((char *)p + i * stride);
    p[0] = (float)v[0]; p[1] = (float)v[1]; p[2] = (float)v[2];
}

/* Sample i's results: o[18] (P, Su, Sv, Suu, Suv, Svv), the normal, the
 * flags. */
static inline void ccs__sink_put(const ccs__sink *k, size_t i, const double *o, const double *nrm, unsigned fl)
{
    if (k->d) {
        const ccs_outputs *out = k->d;
        if (out->P) memcpy(out->P + 3 * i, o, sizeof(double) * 3);
        if (out->Su) memcpy(out->Su + 3 * i, o + 3, sizeof(double) * 3);
        if (out->Sv) memcpy(out->Sv + 3 * i, o + 6, sizeof(double) * 3);
        if (out->Suu) memcpy(out->Suu + 3 * i, o + 9, sizeof(double) * 3);
        if (out->Suv) memcpy(out->Suv + 3 * i, o + 12, sizeof(double) * 3);
        if (out->Svv) memcpy(out->Svv + 3 * i, o + 15, sizeof(double) * 3);
        if (out->N) memcpy(out->N + 3 * i, nrm, sizeof(double) * 3);
        if (out->flags) out->flags[i] = (unsigned char)fl;
    } else {
        const ccs_outputsf *out = k->f;
        ccs__put3f(out->P, k->stride, i, o);
        ccs__put3f(out->Su, k->stride, i, o + 3);
        ccs__put3f(out->Sv, k->stride, i, o + 6);
        ccs__put3f(out->Suu, k->stride, i, o + 9);
        ccs__put3f(out->Suv, k->stride, i, o + 12);
        ccs__put3f(out->Svv, k->stride, i, o + 15);
        ccs__put3f(out->N, k->stride, i, nrm);
        if (out->flags) out->flags[i] = (unsigned char)fl;
    }
}

/* Lays out the surface s (its header, tables and base-ptex array already at
 * the front of the arena) over the level-L mesh m: ptex arrays, patch
 * records, run-time tables, grid ids (front), info (back), and the
 * header's counts and scheme; off_data and bytes are the caller's. The data
 * array comes next, at the front, from the caller. dry_tables: run-time
 * tables are only sized (lo->table_bytes), their references left
 * unusable. use_grids: interior regular patches are read through grid ids
 * into the level's positions, which then start the data array (a
 * topology's surfaces: nothing to write for them per frame); else they
 * keep their 48 reals (a build's: one contiguous read per sample). */
ccs_status ccs__surface_layout(const ccs_mesh *mesh, const ccs_scheme *scheme, const ccs_hemesh *m, int L,
                               const int *base_ptex, int dry_tables, int use_grids, ccs_arena *a, ccs_surface *s,
                               ccs_layout *lo, ccs_error *err);

#endif
