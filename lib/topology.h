/* Layout of a topology (private to topology_build.c / surface_update.c).
 * Like a surface it is addressed by byte offsets from itself, so it may be
 * moved with memcpy. It holds:
 *   - the template: the first static_bytes of every surface made from it
 *     (header, table references, run-time tables, ptex arrays, patch
 *     records), copied into a surface block once;
 *   - the input vertices whose positions the copies at creases repeat;
 *   - the connectivity of the levels before the last, for the isolation
 *     steps of the positions (ccs__refine_positions);
 *   - which level-L positions each stored number is made of, as jobs:
 *     boundary regular, EV and fan pieces (interior regular patches read
 *     the level's positions, the start of the data array, through the
 *     template's grid ids, and need none). */
#ifndef CCS_TOPOLOGY_H
#define CCS_TOPOLOGY_H

#include "surface.h"

#include <string.h>

#define CCS_TOPOLOGY_MAGIC 0x43435450u /* "CCTP" */
#define CCS_TOPOLOGY_VERSION 5

/* Connectivity of one level (arrays as in ccs_hemesh, offsets in bytes). */
typedef struct ccs_tlevel {
    int V, F, H, E;
    size_t vert, face_start, face_of, twin, valence, out_he, vflags, edge_of;
    size_t hsharp, vsharp;  /* semi-sharp values still to decay; 0: none */
} ccs_tlevel;

/* Job kinds: a boundary regular patch (36 ids: its corner blocks, phantoms
 * where -1), an EV patch (2n+8 net ids, then with CCS_JOB_RING its
 * vertex's 2n+1 ring ids), a fan record (CCSK_FAN_NET(n) ids). */
enum { CCS_JOB_REGB = 1, CCS_JOB_EV = 2, CCS_JOB_FAN = 3 };
#define CCS_JOB_RING 1

typedef struct ccs_job {
    int kind, n, flags, pad;
    size_t ids;   /* first entry in the id array */
    size_t data;  /* doubles into the surface's data array */
    size_t ring;  /* EV with CCS_JOB_RING: its ring record */
} ccs_job;

struct ccs_topology {
    unsigned magic, version;
    size_t bytes;
    unsigned long long id;        /* stamps its surfaces (never 0) */
    int vertex_count, levels, ptex_count, pad;
    ccs_tlevel lv[CCS_MAX_LEVELS]; /* levels 0..levels-1 */
    size_t off_template, static_bytes;
    size_t surface_bytes;         /* the surface proper: ccs_surface_bytes() */
    size_t update_bytes;          /* plus the level positions after it */
    size_t off_pos[CCS_MAX_LEVELS + 1]; /* level l positions, from the surface start
                                     (the last level's: its data array) */
    size_t job_count, off_jobs, off_ids;     /* ccs_job[], int[] */
    /* Level-0 vertices vertex_count .. vertex_count + dup_count - 1 are
     * copies made where creases cut the mesh: the positions of these
     * input vertices (int[dup_count]). */
    int dup_count, pad2;
    size_t off_dups;
    /* Semi-sharp rules: the mates of level-0 vertices (mate_count ints at
     * off_mate) and the crease method. */
    int mate_count, chaikin;
    size_t off_mate;
    /* Per EV valence used: its table transposed (ccs__ev_transpose), so
     * that an update fills EV patches row-vectorised; 0: unused. */
    size_t off_tr[CCS_VALENCE_HARD_CAP + 1];
    /* A semi-sharp region (mesh_region.c), region_levels > 0: S's steps
     * (rlv, positions at off_rpos, mates as above); its level-0 vertices
     * repeat the input vertices at off_region_src (int[region_v0]); its
     * patch level follows the mesh's in the data array, region_at points
     * in (the mesh's patch-level count). */
    int region_levels, region_v0;
    int region_mate_count, pad3;
    size_t off_region_src, off_region_mate, region_at;
    ccs_tlevel rlv[CCS_MAX_LEVELS];
    size_t off_rpos[CCS_MAX_LEVELS + 1];
};

/* Level l of a topology's part (0: the mesh, 1: its region's S) as a
 * read-only half-edge view (the update's steps; the OpenCL device
 * update's refinement rows). */
static inline void ccs__topology_level(const ccs_topology *t, int part, int l, ccs_hemesh *m, const int **edge_of)
{
    const ccs_tlevel *tl = part ? &t->rlv[l] : &t->lv[l];
    int mates = part ? t->region_mate_count : t->mate_count;
    size_t off_mate = part ? t->off_region_mate : t->off_mate;
    memset(m, 0, sizeof *m);
    m->V = tl->V; m->F = tl->F; m->H = tl->H;
    m->vert = CCS_CAT(t, tl->vert, int);
    m->face_start = (int *)CCS_CAT(t, tl->face_start, int);
    m->face_of = (int *)CCS_CAT(t, tl->face_of, int);
    m->twin = (int *)CCS_CAT(t, tl->twin, int);
    m->valence = (int *)CCS_CAT(t, tl->valence, int);
    m->out_he = (int *)CCS_CAT(t, tl->out_he, int);
    m->vflags = (unsigned char *)CCS_CAT(t, tl->vflags, unsigned char);
    if (tl->hsharp) {
        m->hsharp = (float *)CCS_CAT(t, tl->hsharp, float);
        m->vsharp = (float *)CCS_CAT(t, tl->vsharp, float);
        m->mate = mates ? CCS_CAT(t, off_mate, int) : NULL;
        m->mate_count = mates;
        m->chaikin = t->chaikin;
    }
    *edge_of = CCS_CAT(t, tl->edge_of, int);
}

/* Level-0 positions p0 (3 doubles each) of the copies made at creases,
 * once the input's vertex_count positions are in place. */
static inline void ccs__topology_dups(const ccs_topology *t, double *p0)
{
    const int *src = CCS_CAT(t, t->off_dups, int);
    for (int d = 0; d < t->dup_count; ++d)
        memcpy(p0 + 3 * ((size_t)t->vertex_count + (size_t)d), p0 + 3 * (size_t)src[d], sizeof(double) * 3);
}

/* A part's steps, level l's stored values, and where its positions are. */
static inline int ccs__topology_steps(const ccs_topology *t, int part) { return part ? t->region_levels : t->levels; }
static inline const ccs_tlevel *ccs__topology_tlevel(const ccs_topology *t, int part, int l)
{
    return part ? &t->rlv[l] : &t->lv[l];
}
static inline size_t ccs__topology_pos(const ccs_topology *t, int part, int l)
{
    return part ? t->off_rpos[l] : t->off_pos[l];
}

/* S's level-0 positions from the mesh's level 0 p0 (the input first). */
static inline void ccs__topology_region0(const ccs_topology *t, const double *p0, double *r0)
{
    const int *src = CCS_CAT(t, t->off_region_src, int);
    for (int i = 0; i < t->region_v0; ++i) memcpy(r0 + 3 * (size_t)i, p0 + 3 * (size_t)src[i], sizeof(double) * 3);
}

#endif
