/* Surface build: validation, isolation by plain Catmull–Clark steps
 * (docs/scheme.md §1 "In a whole mesh"), and the per-patch data the evaluator reads:
 * regular patches keep their 4x4 B-spline grid (with phantom points on a
 * boundary); extraordinary patches keep their level-1..3 45-point nets,
 * their I points and a shared record of their vertex's 1-ring, from which
 * deeper levels get c = Proj G; patches at boundary and corner vertices
 * share their vertex's fan record (fan_kernels.h). All memory is the
 * caller's. */
#include "surface.h"
#include "eval_kernels.h"
#include "fill_kernels.h"

#include <limits.h>
#include <stdint.h>
#include <string.h>

#define ALIGN8(x) (((x) + 7u) & ~(size_t)7u)

ccs_status ccs__read_counts(const ccs_mesh *m, int need_positions, ccs_counts *c)
{
    if (!m || m->vertex_count < 0 || m->face_count < 0) return ccs_status_invalid_argument;
    if ((m->face_count && (!m->face_sizes || !m->face_vertices)) || (need_positions && m->vertex_count && !m->positions))
        return ccs_status_invalid_argument;
    if (m->position_stride && m->position_stride < 3 * sizeof(double)) return ccs_status_invalid_argument;
    if ((m->boundary != ccs_boundary_edge_and_corner && m->boundary != ccs_boundary_edge_only) ||
        m->corner_count < 0 || (m->corner_count && !m->corner_vertices))
        return ccs_status_invalid_argument;
    if (m->crease_count < 0 || (m->crease_count && (!m->crease_vertices || !m->crease_sharpness)) ||
        m->sharp_vertex_count < 0 || (m->sharp_vertex_count && (!m->sharp_vertices || !m->vertex_sharpness)) ||
        (m->crease_method != ccs_crease_uniform && m->crease_method != ccs_crease_chaikin))
        return ccs_status_invalid_argument;
    c->V = (size_t)m->vertex_count; c->F = (size_t)m->face_count;
    c->C = (size_t)m->crease_count;
    c->sharp = m->crease_count > 0 || m->sharp_vertex_count > 0;
    c->semi_levels = ccs__semi_levels_of(m);
    c->X = (size_t)m->sharp_vertex_count; c->K = (size_t)m->corner_count;
    c->H = c->P = c->maxface = 0;
    c->all_quads = 1;
    for (int f = 0; f < m->face_count; ++f) {
        int n = m->face_sizes[f];
        if (n < 3 || n > CCS_MAX_FACE_SIZE) continue; /* reported by the build */
        c->H += (size_t)n;
        c->P += n == 4 ? 1u : (size_t)n;
        if ((size_t)n > c->maxface) c->maxface = (size_t)n;
        if (n != 4) c->all_quads = 0;
    }
    /* Two steps multiply half-edges by 16; indices are int. */
    if (c->H > (size_t)INT_MAX / 17 || c->V > (size_t)INT_MAX / 4 || c->C > (size_t)INT_MAX / 16 ||
        c->V + 2 * c->C > (size_t)INT_MAX / 4)
        return ccs_status_mesh_too_large;
    return ccs_status_ok;
}


/* Whether valence n of this scheme has a static table. */
static int has_static(const ccs_scheme *scheme, int n)
{
    return n <= CCS_MAX_STATIC_VALENCE && ccs_static_table(scheme, n) != NULL;
}

/* In 64 bits: on a 32-bit target the figure may exceed size_t. */
static unsigned long long bound_bytes(const ccs_counts *c, const ccs_scheme *scheme)
{
    int L = c->all_quads ? 1 : 2, S = c->semi_levels;
    if (S > L) L = S;
    unsigned long long V = c->V, F = c->F, H = c->H, sum = 0;
    sum += ccs__level0_bytes(V, F, H, c->C, c->sharp);
    V += 2 * c->C;  /* the copies made at creases */
    for (int l = 0; l < L; ++l) {
        /* At most H edges (all of them on the boundary). */
        sum += ccs__refine_bytes(V, H, F, H, l < S);
        V = V + H + F; F = H; H = 4 * H;
    }
    /* Largest possible valence: a vertex or a face centre. */
    size_t nmax = c->maxface > c->H ? c->maxface : c->H;
    if (nmax > CCS_VALENCE_HARD_CAP) nmax = CCS_VALENCE_HARD_CAP;
    if (nmax < 3) nmax = 3;
    /* Table scratch only for the largest valence without a static table. */
    unsigned long long scratch_tab = 0;
    for (int n = (int)nmax; n >= 3; --n)
        if (n != 4 && !has_static(scheme, n)) { scratch_tab = 8ull * ccs__table_scratch(n); break; }
    unsigned long long gather = (8 * 6 + 4) * (unsigned long long)CCS_NET_SIZE(nmax) + 16;
    sum += (scratch_tab > gather ? scratch_tab : gather) + 8 * V /* ring offsets */ + 64;
    /* Persistent part. EV patches: at most the sum of valences of vertices
     * and face centres, 2 * H0. */
    unsigned long long H0 = c->H, F_L = F, evp = 2 * H0 < F_L ? 2 * H0 : F_L;
    sum += ALIGN8(sizeof(ccs_surface)) + ALIGN8(sizeof(ccs_tref) * (CCS_VALENCE_HARD_CAP + 1));
    sum += 4 * ((unsigned long long)c->F + 1) + 9 * (unsigned long long)c->P + 4 + 6 * 8;
    sum += sizeof(ccs_patch) * F_L;
    sum += 8 * (48 * (F_L - evp) + (unsigned long long)CCS_EV_DOUBLES(nmax) * evp);
    sum += 8 * (6 * V + 3 * (2 * 2 * H0 + V)); /* ring records */
    sum += 8 * (CCSK_FAN_DOUBLES(0) * (unsigned long long)c->V + (CCSK_FAN_DOUBLES(1) - CCSK_FAN_DOUBLES(0)) * H0); /* fans */
    if (c->C) /* dart masks of every valence, and their scratch */
        sum += 8ull * 3 * (CCS_FAN_CAP + 1) * (CCS_FAN_CAP + 1) + 8ull * ccsk_dart_masks_work(CCS_FAN_CAP);
    /* Run-time tables: distinct valences n_i with sum n_i <= 2 H0. */
    unsigned long long budget = 2 * H0;
    for (int n = (int)nmax; n >= 3 && budget >= (unsigned long long)n; --n) {
        if (n == 4 || has_static(scheme, n)) continue;
        sum += ccs__table_total(n);
        budget -= (unsigned long long)n;
    }
    return sum + ccs__region_bound(c, L) + 1024;
}

ccs_status ccs_surface_memory_bound(const ccs_mesh *mesh, const ccs_scheme *scheme, size_t *out_bytes)
{
    ccs_counts c;
    ccs_status st;
    if (!out_bytes) return ccs_status_invalid_argument;
    if ((st = ccs__read_counts(mesh, 1, &c)) != ccs_status_ok) return st;
    ccs_rule_params p;
    if ((st = ccs__rule_params(scheme, 5, &p)) != ccs_status_ok) return st;
    unsigned long long b = bound_bytes(&c, scheme);
    if (b > (unsigned long long)SIZE_MAX) return ccs_status_mesh_too_large;
    *out_bytes = (size_t)b;
    return ccs_status_ok;
}

/* Boundary half-edges of a mesh. */
static size_t boundary_half_edges(const ccs_hemesh *m)
{
    size_t b = 0;
    for (int h = 0; h < m->H; ++h) b += m->twin[h] < 0;
    return b;
}


/* What the layout will lay out over one part's patches (faces of part
 * `part` of a region, every face without): counted from level 0, as the
 * patch level's special vertices are the level-0 ones and, after a step,
 * the centres of non-quads, with valences unchanged. */
typedef struct tally {
    unsigned long long tables, darts, F, evp, evd, fanp, ndata, table_scratch;
    int maxn, maxk;
    char used[CCS_VALENCE_HARD_CAP + 1], dused[CCS_FAN_CAP + 1];
} tally;

#define A8(x) (((unsigned long long)(x) + 7u) & ~7ull)

static void tally_table(tally *t, const ccs_scheme *scheme, int n)
{
    if (n > t->maxn) t->maxn = n;
    if (t->used[n]) return;
    t->used[n] = 1;
    if (!ccs_static_table(scheme, n)) {
        t->tables += ccs__table_total(n);
        unsigned long long ts = A8(8ull * ccs__table_scratch(n));
        if (ts > t->table_scratch) t->table_scratch = ts;
    }
}

static void tally_part(const ccs_mesh *mesh, const ccs_hemesh *m0, const unsigned char *inB, int part, int L,
                       const ccs_scheme *scheme, tally *t)
{
    unsigned long long F = 0, evp = 0, fanp = 0;
    for (int f = 0; f < mesh->face_count; ++f) {
        if (inB && inB[f] != part) continue;
        int n = mesh->face_sizes[f];
        if (n != 4 && !L) continue;  /* cannot be: a non-quad takes a step */
        F += n == 4 ? 1ull << (2 * L) : (unsigned long long)n << (2 * (L - 1));
        if (n == 4 || n > CCS_VALENCE_HARD_CAP) continue;
        evp += (unsigned)n;  /* the centre */
        t->evd += (unsigned long long)n * CCS_EV_DOUBLES(n);
        t->ndata += CCS_RING_DOUBLES(n);
        tally_table(t, scheme, n);
    }
    for (int v = 0; v < m0->V; ++v) {
        int n = m0->valence[v], kind = n ? ccs__vertex_kind(m0, v) : VK_REGULAR, k = n;
        if (kind == VK_REGULAR) continue;
        if (inB) {
            k = 0;
            for (int j = 0, h = m0->out_he[v]; j < n && h >= 0; ++j, h = m0->twin[ccs__prev(m0, h)])
                k += inB[m0->face_of[h]] == part;
        }
        if (!k) continue;
        if (kind == VK_FAN) {
            fanp += (unsigned)k;
            t->ndata += CCSK_FAN_DOUBLES(n);
            if (n > t->maxk) t->maxk = n;
            if (ccs__smooth_dart(m0->vflags[v]) && n <= CCS_FAN_CAP && !t->dused[n]) {
                /* The valence's dart masks, and their scratch. */
                t->dused[n] = 1;
                t->darts += A8(8ull * 3 * (2 * (unsigned)n + 1));
                unsigned long long ds = A8(8ull * ccsk_dart_masks_work(n));
                if (ds > t->table_scratch) t->table_scratch = ds;
            }
            continue;
        }
        if (n < 3 || n > CCS_VALENCE_HARD_CAP) continue;
        evp += (unsigned)k;
        t->evd += (unsigned long long)k * CCS_EV_DOUBLES(n);
        t->ndata += CCS_RING_DOUBLES(n);
        tally_table(t, scheme, n);
    }
    t->F += F;
    t->evp += evp;
    t->fanp += fanp;
}

/* Counts of a mesh after L steps, the bytes of the steps and (edges) of
 * each stored level's edge ids. */
static unsigned long long chain_bytes(const ccs_hemesh *m0, int L, unsigned long long *V, unsigned long long *F,
                                      unsigned long long *H, unsigned long long *edges)
{
    unsigned long long v = (unsigned long long)m0->V, f = (unsigned long long)m0->F, h = (unsigned long long)m0->H;
    unsigned long long b = boundary_half_edges(m0), sum = 0;
    for (int l = 0; l < L; ++l) {
        unsigned long long E = (h + b) / 2;
        sum += ccs__refine_bytes(v, E, f, h, l < m0->semi_levels && m0->hsharp);
        *edges += A8(4 * h);
        v = v + E + f; f = h; h = 4 * h; b = 2 * b;
    }
    *V = v; *F = f; *H = h;
    return sum;
}

unsigned long long ccs__parts_rest_bytes(const ccs_mesh *mesh, const ccs_parts *p, const ccs_scheme *scheme,
                                         int topology)
{
    unsigned long long V, F, H, edges = 0, back = chain_bytes(&p->lv[0], p->L, &V, &F, &H, &edges);
    tally t;
    memset(&t, 0, sizeof t);
    t.maxn = 4;
    if (p->region) {
        unsigned long long VS, FS, HS;
        back += chain_bytes(&p->sv[0], p->LB, &VS, &FS, &HS, &edges);
        V += VS; F += FS; H += HS;
        back += ccs__union_bytes(V, F, H, !topology);
        tally_part(mesh, &p->lv[0], p->rg.inB, 0, p->L, scheme, &t);
        tally_part(mesh, &p->lv[0], p->rg.inB, 1, p->LB, scheme, &t);
    } else {
        tally_part(mesh, &p->lv[0], NULL, 0, p->L, scheme, &t);
    }
    unsigned long long P = 0;
    for (int f = 0; f < mesh->face_count; ++f) P += mesh->face_sizes[f] == 4 ? 1u : (unsigned long long)mesh->face_sizes[f];
    unsigned long long front = A8(4 * P) + A8(4 * (P + 1)) + A8(P) + A8(sizeof(ccs_patch) * t.F) + t.darts;
    back += A8(sizeof(size_t) * V);
    if (topology)  /* run-time tables only sized; grid ids for every regular patch at most */
        return front + A8(64 * (t.F - t.evp - t.fanp)) + back + A8(F) + edges + t.table_scratch;
    front += t.tables + A8(8 * (t.ndata + 48 * (t.F - t.evp - t.fanp) + t.evd));
    int maxn = t.maxn, maxk = t.maxk;
    unsigned long long gather = A8(4 * CCS_NET_SIZE(maxn)) + A8(48 * CCS_NET_SIZE(maxn)) + (maxk ? A8(8ull * ccs__fan_work(maxk)) + A8(4ull * CCSK_FAN_NET(maxk)) : 0);
    gather += A8(F);  /* the layout's per-face info, taken after the table scratch is free */
    return front + back + (t.table_scratch > gather ? t.table_scratch : gather);
}
#undef A8

static ccs_status build(const ccs_mesh *mesh, const ccs_scheme *scheme, ccs_arena *a,
                        ccs_surface **out, ccs_error *err)
{
    ccs_status st;
    ccs_surface *s;
    int *base_ptex;
    if ((st = ccs__surface_begin(mesh, a, &s, &base_ptex)) != ccs_status_ok) return st;
    ccs_parts p;
    if ((st = ccs__parts_begin(mesh, scheme, base_ptex, a, &p, err)) != ccs_status_ok) return st;
    unsigned long long need64 = (unsigned long long)a->front + a->back + ccs__parts_rest_bytes(mesh, &p, scheme, 0);
    if (need64 > (unsigned long long)SIZE_MAX) {
        ccs__set_error(err, ccs_status_mesh_too_large, -1, -1, -1, -1,
                       "this mesh needs more bytes than size_t can hold");
        return ccs_status_mesh_too_large;
    }
    size_t need = (size_t)need64;
    if (need > a->cap) {
        ccs__set_error(err, ccs_status_workspace_too_small, -1, -1, -1, -1,
                       "workspace of %zu bytes is too small: this mesh needs %zu", a->cap, need);
        if (err) err->bytes_needed = need;
        return ccs_status_workspace_too_small;
    }
    const ccs_hemesh *m;
    int L;
    if ((st = ccs__parts_refine(&p, base_ptex, a, &m, &L)) != ccs_status_ok) return st;

    ccs_layout lo;
    if ((st = ccs__surface_layout(mesh, scheme, m, L, base_ptex, 0, 0, a, s, &lo, err)) != ccs_status_ok) return st;
    double *data = ccs__front(a, sizeof(double) * lo.ndata);
    /* Gather scratch: 2n+8 ids and two nets; a fan's ids and work. */
    int maxn = lo.maxn, maxk = lo.maxk;
    int *ids = ccs__back(a, sizeof(int) * CCS_NET_SIZE(maxn));
    double *G = ccs__back(a, sizeof(double) * 6 * CCS_NET_SIZE(maxn));
    double *fanwork = maxk ? ccs__back(a, sizeof(double) * ccs__fan_work(maxk)) : NULL;
    int *fanids = maxk ? ccs__back(a, sizeof(int) * CCSK_FAN_NET(maxk)) : NULL;
    if (a->failed) return ccs_status_workspace_too_small;
    double *C = G + 3 * CCS_NET_SIZE(maxn);
    const ccs_patch *patches = CCS_CAT(s, s->off_patches, ccs_patch);

    for (int g = 0; g < m->F; ++g) {
        if (m->drop && m->drop[g]) continue;
        const ccs_patch *pt = patches + ccs__patch_of(s, m, g);
        int kind = lo.info[g] & 3, first = lo.info[g] >> 2 & 1, q = lo.info[g] >> 3;
        if (kind == PK_REGULAR) {
            /* Regular: the grid from the cell's (0,0) corner, ptex-oriented. */
            int blk[4][3][3];
            ccs__regular_blocks(m, 4 * g + ((4 - m->pinfo[g].r) & 3), blk);
            ccs__fill_regular(m->pos, blk, data + pt->data);
            continue;
        }
        int h0 = 4 * g + q, ev = m->vert[h0], n = m->valence[ev];
        if (kind == PK_FAN) {
            if (first) {
                ccs__fan_ids(m, ev, fanids);
                ccs__fill_fan(m->pos, fanids, n, ccs__fan_flags(m, ev), ccs__surface_dart(s, n), data + pt->ring,
                              fanwork);
            }
            continue;
        }
        /* EV: its data, and the ring record (limit point and normal from
         * the first patch's c) with the vertex's first patch. */
        int K = CCS_NET_SIZE(n);
        ccs__gather_net(m, h0, n, ids);
        for (int k = 0; k < K; ++k) memcpy(G + 3 * k, m->pos + 3 * (size_t)ids[k], sizeof(double) * 3);
        ccs__fill_ev(ccs__surface_table(s, n), n, G, C, data + pt->data);
        if (first) {
            ccs__gather_net(m, m->out_he[ev], n, ids);
            ccs__fill_ring(m->pos, ids, n, C, data + pt->ring);
        }
    }
    s->off_data = (size_t)((char *)data - (char *)s);
    s->bytes = a->front;
    *out = s;
    return ccs_status_ok;
}

ccs_status ccs_surface_build(const ccs_mesh *mesh, const ccs_scheme *scheme, void *memory,
                             size_t bytes, ccs_surface **out_surface, ccs_error *err)
{
    ccs_counts c;
    ccs_status st;
    ccs_rule_params rp;
    if (err) { ccs__set_error(err, ccs_status_ok, -1, -1, -1, -1, "ok"); err->bytes_needed = 0; }
    if (!out_surface || (bytes && !memory) || ((size_t)memory & 7u)) {
        ccs__set_error(err, ccs_status_invalid_argument, -1, -1, -1, -1, "NULL or misaligned argument");
        return ccs_status_invalid_argument;
    }
    if ((st = ccs__read_counts(mesh, 1, &c)) != ccs_status_ok ||
        (st = ccs__rule_params(scheme, 5, &rp)) != ccs_status_ok) {
        ccs__set_error(err, st, -1, -1, -1, -1, "%s", st == ccs_status_invalid_scheme ? "invalid scheme (rule or delta)" :
                       st == ccs_status_mesh_too_large ? "mesh too large for 32-bit indices" : "invalid mesh description");
        return st;
    }
    /* Scratch is taken from the end: keep it 8-byte aligned. */
    ccs_arena a = {(char *)memory, memory ? bytes & ~(size_t)7u : 0, 0, 0, 0, NULL, 0};
    st = build(mesh, scheme, &a, out_surface, err);
    if (st == ccs_status_workspace_too_small && !(err && err->bytes_needed)) {
        unsigned long long b = bound_bytes(&c, scheme);
        size_t bs = b > (unsigned long long)SIZE_MAX ? SIZE_MAX : (size_t)b;
        ccs__set_error(err, st, -1, -1, -1, -1, "workspace of %zu bytes is too small (ccs_surface_memory_bound gives %zu)",
                       bytes, bs);
        if (err) err->bytes_needed = bs;
    }
    return st;
}

size_t ccs_surface_analysis_bytes(const ccs_mesh *mesh)
{
    ccs_counts c;
    if (ccs__read_counts(mesh, 1, &c) != ccs_status_ok) return 0;
    unsigned long long b = ALIGN8(sizeof(ccs_surface)) + ALIGN8(sizeof(ccs_tref) * (CCS_VALENCE_HARD_CAP + 1))
                         + ALIGN8(4 * ((unsigned long long)c.F + 1)) + ccs__level0_bytes(c.V, c.F, c.H, c.C, c.sharp)
                         + (c.semi_levels ? ccs__region_bytes(c.V, c.F, c.H, c.C, c.X, c.K, c.P, 1) : 0);
    return b > (unsigned long long)SIZE_MAX ? 0 : (size_t)b;
}

size_t ccs_surface_bytes(const ccs_surface *s) { return s ? s->bytes : 0; }

ccs_surface *ccs_surface_at(void *memory)
{
    ccs_surface *s = (ccs_surface *)memory;
    return s && ((size_t)memory & 7u) == 0 && s->magic == CCS_SURFACE_MAGIC ? s : NULL;
}

int ccs_surface_ptex_face_count(const ccs_surface *s) { return s ? s->ptex_count : 0; }
int ccs_surface_isolation_level(const ccs_surface *s) { return s ? s->isolation : -1; }

int ccs_surface_ptex_base_face(const ccs_surface *s, int ptex)
{
    if (!s || ptex < 0 || ptex >= s->ptex_count) return -1;
    return CCS_CAT(s, s->off_ptex_base, int)[ptex];
}

int ccs_surface_ptex_first(const ccs_surface *s, int base_face)
{
    if (!s || base_face < 0 || base_face >= s->base_faces) return -1;
    return CCS_CAT(s, s->off_base_ptex, int)[base_face];
}
