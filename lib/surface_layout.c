/* The static part of a surface over the level-L mesh: which kind each
 * patch is, the ptex arrays, the tables of the valences used, and the patch
 * records with the offsets of their data. Numbers that depend on the
 * positions are written afterwards, by the build (surface_build.c) or an
 * update (surface_update.c), into the data array whose size this gives. */
#include "surface.h"
#include "eval_kernels.h"
#include "fill_kernels.h"

#include <limits.h>
#include <string.h>

#define ALIGN8(x) (((x) + 7u) & ~(size_t)7u)

size_t ccs__table_total(int n) { return ALIGN8(sizeof(ccs_table)) + 8 * CCS_TABLE_DOUBLES(CCS_NET_SIZE(n)); }


/* Regular: interior valence 4, boundary of two faces, corner of one face;
 * EV: other interior smooth vertices (eigen patches of the scheme's rule);
 * fan: other boundary vertices, corners and darts (exact local
 * subdivision). */
int ccs__vertex_kind(const ccs_hemesh *m, int v)
{
    unsigned f = m->vflags[v];
    int n = m->valence[v];
    if (f & CCS_VF_CORNER) return (f & CCS_VF_BOUNDARY) && n == 1 ? VK_REGULAR : VK_FAN;
    if (f & CCS_VF_DART) return VK_FAN;
    if (f & CCS_VF_BOUNDARY) return n == 2 ? VK_REGULAR : VK_FAN;
    return n == 4 ? VK_REGULAR : VK_EV;
}

static int interior_regular(const ccs_hemesh *m, int v) { return !m->vflags[v] && m->valence[v] == 4; }

/* A regular quad with no corner on the boundary: its 3x3 corner blocks
 * are complete, so its grid is 16 of the level's points (no phantoms). */
int ccs__interior_quad(const ccs_hemesh *m, int g)
{
    for (int k = 0; k < 4; ++k)
        if (m->vflags[m->vert[4 * g + k]]) return 0;
    return 1;
}


/* Kind of the patch of quad g, with the corner q of its special vertex.
 * An EV needs a 1-ring of interior regular vertices (its 2n+8 net then
 * subdivides by the eigen-analysed matrix); a fan vertex needs each
 * sector's (1,1) interior regular and its edge neighbours regular, on the
 * boundary exactly when their edge is (the fan net then subdivides by the
 * plain rules, and the sub-cells are B-splines). */
int ccs__patch_kind(const ccs_hemesh *m, int g, int *corner)
{
    int q = -1, kind = VK_REGULAR;
    *corner = -1;
    for (int k = 0; k < 4; ++k) {
        int vk = ccs__vertex_kind(m, m->vert[4 * g + k]);
        if (vk == VK_REGULAR) continue;
        if (q >= 0) return PK_NOT_ISOLATED;
        q = k; kind = vk;
    }
    *corner = q;
    if (q < 0) return PK_REGULAR;
    int v = m->vert[4 * g + q], h = m->out_he[v], n = m->valence[v];
    for (int j = 0; j < n && h >= 0; ++j) {
        int e = ccs__dest(m, h), d = ccs__dest(m, ccs__next(m, h)), p = m->vert[ccs__prev(m, h)];
        if (!interior_regular(m, d)) return PK_NOT_ISOLATED;
        if (kind == VK_EV) {
            if (!interior_regular(m, e)) return PK_NOT_ISOLATED;
        } else {
            int ends[2] = {e, p}, bnd[2] = {m->twin[h] < 0, m->twin[ccs__prev(m, h)] < 0};
            for (int x = 0; x < 2; ++x) {
                int y = ends[x];
                if (ccs__vertex_kind(m, y) != VK_REGULAR || (m->vflags[y] & CCS_VF_CORNER)) return PK_NOT_ISOLATED;
                if (!!(m->vflags[y] & CCS_VF_BOUNDARY) != bnd[x]) return PK_NOT_ISOLATED;
            }
        }
        h = m->twin[ccs__prev(m, h)];
    }
    return kind == VK_EV ? PK_EV : PK_FAN;
}

/* Isolation level (docs/scheme.md §1 "In a whole mesh"): 0 when the level-0 quads
 * already form patches; 2 when a non-quad has a corner that is special or
 * on the boundary (the centre and that corner share a level-1 face, or the
 * centre's level-1 ring touches the boundary); else 1 (after one step every
 * special vertex is surrounded by edge points and face centres). */
int ccs__isolation_level(const ccs_hemesh *m)
{
    int all_quads = 1;
    for (int f = 0; f < m->F; ++f) {
        int s = m->face_start[f], n = m->face_start[f + 1] - s;
        if (n == 4) continue;
        all_quads = 0;
        for (int k = 0; k < n; ++k)
            if (!interior_regular(m, m->vert[s + k])) return 2;
    }
    if (!all_quads) return 1;
    for (int g = 0; g < m->F; ++g) {
        int q;
        if (ccs__patch_kind(m, g, &q) == PK_NOT_ISOLATED) return 1;
    }
    return 0;
}

int ccs__level_count(const ccs_hemesh *m0)
{
    int L = ccs__isolation_level(m0);
    return m0->semi_levels > L ? m0->semi_levels : L;
}

ccs_status ccs__check_level_count(const ccs_hemesh *m0, int L, ccs_error *err)
{
    /* The semi-sharp masks hold a vertex's fan on the stack, and its
     * values those of all its copies (mesh_sharp.c); the layout would
     * refuse such a valence anyway, after the steps. */
    for (int v = 0; v < m0->V && m0->hsharp; ++v) {
        int n = m0->valence[v];
        for (int u = m0->mate && v < m0->mate_count ? m0->mate[v] : -1; u >= 0 && u != v && n <= CCS_VALENCE_HARD_CAP;
             u = m0->mate[u])
            n += m0->valence[u];
        if (n > CCS_VALENCE_HARD_CAP) {
            int iv = v < m0->V - m0->dups ? v : m0->dup_src[v - (m0->V - m0->dups)];
            ccs__set_error(err, ccs_status_valence_too_high, -1, iv, -1, -1,
                           "vertex %d has valence %d, above the limit %d", iv, n, CCS_VALENCE_HARD_CAP);
            return ccs_status_valence_too_high;
        }
    }
    /* Half-edges grow 4x a step and vertices stay below them. */
    if (L > 2 && ((unsigned long long)m0->H << (2 * L)) > (unsigned long long)INT_MAX / 2) {
        ccs__set_error(err, ccs_status_mesh_too_large, -1, -1, -1, -1,
                       "semi-sharp values need %d refinement steps, too many for this mesh's %d half-edges", L, m0->H);
        return ccs_status_mesh_too_large;
    }
    return ccs_status_ok;
}

int ccs__semi_levels_of(const ccs_mesh *mesh)
{
    float top = 0.0f;
    for (int i = 0; i < mesh->crease_count; ++i) {
        double s = mesh->crease_sharpness[i];
        if (s > 0 && s < CCS_SHARPNESS_INFINITE && (float)s < 10.0f && (float)s > top) top = (float)s;
    }
    for (int i = 0; i < mesh->sharp_vertex_count; ++i) {
        double s = mesh->vertex_sharpness[i];
        if (s > 0 && s < CCS_SHARPNESS_INFINITE && (float)s < 10.0f && (float)s > top) top = (float)s;
    }
    int L = 0;
    while (L < CCS_MAX_LEVELS && (float)L < top) ++L;
    return L;
}

int ccs__patch_of(const ccs_surface *s, const ccs_hemesh *m, int g)
{
    ccs_ptexinfo pi = m->pinfo[g];
    int d = CCS_CAT(s, s->off_ptex_depth, unsigned char)[pi.ptex];
    return CCS_CAT(s, s->off_ptex_patch, int)[pi.ptex] + ((int)pi.cj << d) + pi.ci;
}

ccs_status ccs__surface_begin(const ccs_mesh *mesh, ccs_arena *a, ccs_surface **out_s, int **out_base_ptex)
{
    ccs_surface *s = ccs__front(a, sizeof(ccs_surface));
    ccs_tref *tabs = ccs__front(a, sizeof(ccs_tref) * (CCS_VALENCE_HARD_CAP + 1));
    int *base_ptex = ccs__front(a, sizeof(int) * ((size_t)mesh->face_count + 1));
    if (a->failed) return ccs_status_workspace_too_small;
    memset(s, 0, sizeof *s);
    memset(tabs, 0, sizeof(ccs_tref) * (CCS_VALENCE_HARD_CAP + 1));
    s->off_tables = (size_t)((char *)tabs - (char *)s);
    s->off_base_ptex = (size_t)((char *)base_ptex - (char *)s);
    *out_s = s;
    *out_base_ptex = base_ptex;
    return ccs_status_ok;
}

ccs_status ccs__check_valences(const ccs_hemesh *m0, ccs_error *err)
{
    for (int v = 0; v < m0->V; ++v)
        if (!m0->vflags[v] && m0->valence[v] > 0 && m0->valence[v] < 3) {
            ccs__set_error(err, ccs_status_invalid_valence, -1, v, -1, -1,
                           "vertex %d has valence %d: valences below 3 are not supported", v, m0->valence[v]);
            return ccs_status_invalid_valence;
        }
    return ccs_status_ok;
}

/* FNV-1a over what a prepared sample set (sample_set.c) depends on: counts, ptex depths and first patches,
 * and each record's n, rotation, fan bit, fan flags and sector (not its data
 * offsets, nor the grid flag: a build and a topology's surfaces lay the same
 * patches out differently and share sets). */
static unsigned long long layout_id(const ccs_surface *s)
{
    unsigned long long h = 1469598103934665603ull;
#define FP_MIX(x) (h = (h ^ (unsigned long long)(unsigned)(x)) * 1099511628211ull)
    FP_MIX(s->ptex_count);
    FP_MIX(s->patch_count);
    const unsigned char *depth = CCS_CAT(s, s->off_ptex_depth, unsigned char);
    const int *first = CCS_CAT(s, s->off_ptex_patch, int);
    for (int f = 0; f < s->ptex_count; ++f) {
        FP_MIX(depth[f]);
        FP_MIX(first[f]);
    }
    const ccs_patch *pt = CCS_CAT(s, s->off_patches, ccs_patch);
    for (int p = 0; p < s->patch_count; ++p) {
        int w = pt[p].word;
        if (CCS_REC_REGULAR(w)) w &= ~(7 << 11);
        FP_MIX(w);
    }
#undef FP_MIX
    return h;
}

ccs_status ccs__surface_layout(const ccs_mesh *mesh, const ccs_scheme *scheme, const ccs_hemesh *m, int L,
                               const int *base_ptex, int dry_tables, int use_grids, ccs_arena *a, ccs_surface *s,
                               ccs_layout *lo, ccs_error *err)
{
    ccs_status st;
    lo->table_bytes = 0;
    ccs_tref *tabs = CCS_AT(s, s->off_tables, ccs_tref);
    int P = base_ptex[mesh->face_count], kept = m->F;
    for (int g = 0; g < m->F && m->drop; ++g) kept -= m->drop[g];
    int *ptex_base = ccs__front(a, sizeof(int) * (size_t)P);
    int *ptex_patch = ccs__front(a, sizeof(int) * ((size_t)P + 1));
    unsigned char *ptex_depth = ccs__front(a, (size_t)P);
    ccs_patch *patches = ccs__front(a, sizeof(ccs_patch) * (size_t)kept);
    size_t *ring_of = ccs__back(a, sizeof(size_t) * (size_t)m->V);
    if (a->failed) return ccs_status_workspace_too_small;
    for (int f = 0, p = 0; f < mesh->face_count; ++f) {
        int n = mesh->face_sizes[f];
        for (int k = 0; k < (n == 4 ? 1 : n); ++k, ++p) {
            ptex_base[p] = f;
            ptex_depth[p] = (unsigned char)(n == 4 ? L : L - 1);
        }
    }
    /* A region's union: each ptex face at the depth of the part its
     * patches come from. */
    for (int g = 0; g < m->F && m->drop; ++g)
        if (!m->drop[g]) ptex_depth[m->pinfo[g].ptex] = m->pinfo[g].depth;
    ptex_patch[0] = 0;
    for (int p = 0; p < P; ++p) ptex_patch[p + 1] = ptex_patch[p] + (1 << (2 * ptex_depth[p]));
    if (ptex_patch[P] != kept) return ccs_status_invalid_argument; /* cannot happen */

    /* Sizes of the data array (the level's positions first); valences
     * and their tables. */
    size_t npos = use_grids ? 3 * (size_t)m->V : 0, ndata = npos, grids = 0;
    int maxn = 4, maxk = 0;
    const size_t unseen = (size_t)-1, counted = (size_t)-2;
    for (int v = 0; v < m->V; ++v) ring_of[v] = unseen;
    for (int g = 0; g < m->F; ++g) {
        if (m->drop && m->drop[g]) continue;
        int q, kind = ccs__patch_kind(m, g, &q);
        if (kind == PK_REGULAR) {
            if (use_grids && ccs__interior_quad(m, g)) ++grids;
            else ndata += 48;
            continue;
        }
        int ev = q >= 0 ? m->vert[4 * g + q] : -1;
        for (int k = 0; k < 4 && ev < 0; ++k)
            if (ccs__vertex_kind(m, m->vert[4 * g + k]) != VK_REGULAR) ev = m->vert[4 * g + k];
        int n = m->valence[ev], ev0 = ev < mesh->vertex_count ? ev : -1;
        if (kind != PK_FAN && !(m->vflags[ev]) && n < 3) {
            ccs__set_error(err, ccs_status_invalid_valence, -1, ev0, -1, -1,
                           "vertex %d has valence %d: valences below 3 are not supported", ev, n);
            return ccs_status_invalid_valence;
        }
        if (kind == PK_NOT_ISOLATED) {
            /* The isolation level guarantees patches; reaching this is a bug. */
            ccs__set_error(err, ccs_status_invalid_argument, -1, ev0, -1, -1,
                           "internal error: vertex %d is not isolated after %d steps", ev, L);
            return ccs_status_invalid_argument;
        }
        if (kind == PK_FAN) {
            if (ring_of[ev] == unseen) { ring_of[ev] = counted; ndata += CCSK_FAN_DOUBLES(n); }
            if (n > maxk) maxk = n;
            if ((ccs__fan_flags(m, ev) & (CCSK_FAN_DART | CCSK_FAN_CORNER)) == CCSK_FAN_DART && !s->off_dart[n]) {
                /* The valence's dart masks, with the template (an update
                 * copies them). */
                double *dm = ccs__front(a, sizeof(double) * 3 * (size_t)(2 * n + 1));
                size_t mark = a->back;
                double *scr = dry_tables ? NULL : ccs__back(a, sizeof(double) * ccsk_dart_masks_work(n));
                if (a->failed) return ccs_status_workspace_too_small;
                if (!dry_tables) ccsk_dart_masks(n, dm, scr);
                a->back = mark;
                s->off_dart[n] = (size_t)((char *)dm - (char *)s);
            }
            continue;
        }
        if (n > CCS_VALENCE_HARD_CAP) {
            ccs__set_error(err, ccs_status_valence_too_high, -1, ev0, -1, -1,
                           "a vertex or face of valence %d exceeds the limit %d", n, CCS_VALENCE_HARD_CAP);
            return ccs_status_valence_too_high;
        }
        ndata += CCS_EV_DOUBLES(n);
        if (n > maxn) maxn = n;
        if (ring_of[ev] == unseen) { ring_of[ev] = counted; ndata += CCS_RING_DOUBLES(n); }
        if (!tabs[n].ptr && !tabs[n].off) {
            const ccs_table *t = ccs_static_table(scheme, n);
            if (t) { tabs[n].ptr = t; continue; }
            ccs_rule_params rp;
            if ((st = ccs__rule_params(scheme, n, &rp)) != ccs_status_ok) return st;
            if (dry_tables) {  /* sized, not computed (a topology's measure) */
                lo->table_bytes += ccs__table_total(n);
                tabs[n].off = 1;
                continue;
            }
            ccs_table *rt = ccs__front(a, ccs__table_total(n));
            size_t mark = a->back;
            double *scr = ccs__back(a, 8 * ccs__table_scratch(n));
            if (a->failed) return ccs_status_workspace_too_small;
            double *data = (double *)((char *)rt + ALIGN8(sizeof(ccs_table)));
            if ((st = ccs__table_fill(&rp, rt, data, scr, CCS_TABLE_TOL_RUNTIME, NULL)) != ccs_status_ok) {
                ccs__set_error(err, st, -1, -1, -1, -1, "table for valence %d failed its residual check", n);
                return st;
            }
            a->back = mark;
            rt->data = NULL;
            rt->data_offset = ALIGN8(sizeof(ccs_table));
            rt->size = ccs__table_total(n);
            tabs[n].off = (size_t)((char *)rt - (char *)s);
        }
    }
    s->off_ptex_base = (size_t)((char *)ptex_base - (char *)s);
    s->off_ptex_patch = (size_t)((char *)ptex_patch - (char *)s);
    s->off_ptex_depth = (size_t)((char *)ptex_depth - (char *)s);
    s->off_patches = (size_t)((char *)patches - (char *)s);
    int *grid = ccs__front(a, sizeof(int) * 16 * grids);
    unsigned char *info = ccs__back(a, (size_t)m->F);
    if (a->failed) return ccs_status_workspace_too_small;
    s->off_grid = (size_t)((char *)grid - (char *)s);
    s->grid_count = grids;
    s->level_vertices = use_grids ? (size_t)m->V : 0;

    /* Records in face order; a vertex's ring or fan record sits before the
     * data of the first of its patches. */
    size_t at = npos, gi = 0;
    if (ndata > (size_t)CCS_REC_MAX_DATA || 16 * grids > (size_t)CCS_REC_MAX_DATA) {
        ccs__set_error(err, ccs_status_mesh_too_large, -1, -1, -1, -1,
                       "the surface needs %zu reals of data; records address at most %d", ndata, CCS_REC_MAX_DATA);
        return ccs_status_mesh_too_large;
    }
    for (int g = 0; g < m->F; ++g) {
        if (m->drop && m->drop[g]) { info[g] = 0; continue; }
        ccs_patch *pt = patches + ccs__patch_of(s, m, g);
        ccs_ptexinfo pi = m->pinfo[g];
        int q, kind = ccs__patch_kind(m, g, &q), first = 0;
        if (kind == PK_REGULAR) {
            /* The grid from the cell's (0,0) corner, ptex-oriented. */
            int blk[4][3][3], is_grid = use_grids && ccs__interior_quad(m, g);
            ccs__regular_blocks(m, 4 * g + ((4 - pi.r) & 3), blk);
            if (is_grid) {
                if (!ccs__regular_grid_ids(blk, grid + gi)) return ccs_status_invalid_argument; /* cannot happen */
                pt->word = CCS_REC_WORD(4, 0, CCS_REC_GRID, 0, 0);
                pt->data = 0; pt->ring = (int)gi; pt->coef = 0;
                gi += 16;
            } else {
                pt->word = CCS_REC_WORD(4, 0, 0, 0, 0);
                pt->data = (int)at; pt->ring = 0; pt->coef = 0;
                at += 48;
            }
            info[g] = (unsigned char)(PK_REGULAR | is_grid << 2);
            continue;
        }
        int h0 = 4 * g + q, ev = m->vert[h0], n = m->valence[ev];
        /* The sector is the patch's position in its vertex's fan or ring,
         * counted from out_he (the boundary half-edge of an open fan). */
        int h = m->out_he[ev], sec = 0;
        while (h != h0 && sec < n) { h = m->twin[ccs__prev(m, h)]; ++sec; }
        if ((first = ring_of[ev] == counted)) {
            ring_of[ev] = at;
            at += kind == PK_FAN ? CCSK_FAN_DOUBLES(n) : CCS_RING_DOUBLES(n);
        }
        pt->ring = (int)ring_of[ev];
        if (kind == PK_FAN) {
            pt->word = CCS_REC_WORD(n, (q + pi.r) & 3, ccs__fan_flags(m, ev), 1, sec);
            pt->data = pt->ring;
            pt->coef = 0;
        } else {
            pt->word = CCS_REC_WORD(n, (q + pi.r) & 3, 0, 0, sec);
            pt->data = (int)at;
            pt->coef = (int)(at + CCS_EV_COEF);
            at += CCS_EV_DOUBLES(n);
        }
        info[g] = (unsigned char)(kind | first << 2 | q << 3);
    }
    if (at != ndata || gi != 16 * grids) return ccs_status_invalid_argument; /* cannot happen */
    s->magic = CCS_SURFACE_MAGIC;
    s->version = CCS_SURFACE_VERSION;
    s->base_faces = mesh->face_count;
    s->ptex_count = P;
    s->patch_count = kept;
    s->isolation = L;
    if (scheme) s->scheme = *scheme;
    else { s->scheme.rule = ccs_rule_paper; s->scheme.delta = CCS_DELTA_DEFAULT; }
    s->layout_id = layout_id(s);  /* once here: a set's evaluate compares it (O(1)) */
    lo->ndata = ndata;
    lo->maxn = maxn;
    lo->maxk = maxk;
    lo->info = info;
    return ccs_status_ok;
}
