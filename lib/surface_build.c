/* Surface build: validation, isolation by plain Catmull–Clark steps
 * (SPEC §1 "In a whole mesh"), and the per-patch data the evaluator reads:
 * regular patches keep their 4x4 B-spline grid; extraordinary patches keep
 * their level-1 and level-2 45-point nets (which serve 15/16 of their
 * area), their I points and a shared record of their vertex's 1-ring, from
 * which deeper levels get c = Proj G. All memory is the caller's. */
#include "surface.h"

#include <limits.h>
#include <string.h>

#define ALIGN8(x) (((x) + 7u) & ~(size_t)7u)

void *ccs__front(ccs_arena *a, size_t bytes)
{
    bytes = ALIGN8(bytes);
    if (a->failed || bytes > a->cap - a->front - a->back) { a->failed = 1; return NULL; }
    void *p = a->base + a->front;
    a->front += bytes;
    return p;
}

void *ccs__back(ccs_arena *a, size_t bytes)
{
    bytes = ALIGN8(bytes);
    if (a->failed || bytes > a->cap - a->front - a->back) { a->failed = 1; return NULL; }
    a->back += bytes;
    return a->base + a->cap - a->back;
}

/* Counts and flags read from the face sizes only. */
typedef struct counts { size_t V, F, H, P, maxface; int all_quads; } counts;

static ccs_status read_counts(const ccs_mesh *m, counts *c)
{
    if (!m || m->vertex_count < 0 || m->face_count < 0) return ccs_status_invalid_argument;
    if ((m->face_count && (!m->face_sizes || !m->face_vertices)) || (m->vertex_count && !m->positions))
        return ccs_status_invalid_argument;
    if (m->position_stride && m->position_stride < 3 * sizeof(double)) return ccs_status_invalid_argument;
    c->V = (size_t)m->vertex_count; c->F = (size_t)m->face_count;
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
    if (c->H > (size_t)INT_MAX / 17 || c->V > (size_t)INT_MAX / 4) return ccs_status_mesh_too_large;
    return ccs_status_ok;
}

static size_t table_total(int n) { return ALIGN8(sizeof(ccs_table)) + 8 * CCS_TABLE_DOUBLES(CCS_NET_SIZE(n)); }

/* Whether valence n of this scheme has a static table. */
static int has_static(const ccs_scheme *scheme, int n)
{
    return n <= CCS_MAX_STATIC_VALENCE && ccs_static_table(scheme, n) != NULL;
}

static size_t bound_bytes(const counts *c, const ccs_scheme *scheme)
{
    int L = c->all_quads ? 1 : 2;
    size_t V = c->V, F = c->F, H = c->H, sum = 0;
    sum += ccs__level0_bytes(V, F, H);
    for (int l = 0; l < L; ++l) {
        sum += ccs__refine_bytes(V, H / 2, F, H);
        V = V + H / 2 + F; F = H; H = 4 * H;
    }
    /* Largest possible valence: a vertex or a face centre. */
    size_t nmax = c->maxface > c->H ? c->maxface : c->H;
    if (nmax > CCS_VALENCE_HARD_CAP) nmax = CCS_VALENCE_HARD_CAP;
    if (nmax < 3) nmax = 3;
    /* Table scratch only for the largest valence without a static table. */
    size_t scratch_tab = 0;
    for (int n = (int)nmax; n >= 3; --n)
        if (n != 4 && !has_static(scheme, n)) { scratch_tab = 8 * ccs__table_scratch(n); break; }
    size_t gather = (8 * 6 + 4) * CCS_NET_SIZE(nmax) + 16;
    sum += (scratch_tab > gather ? scratch_tab : gather) + 8 * V /* ring offsets */ + 64;
    /* Persistent part. EV patches: at most the sum of valences of vertices
     * and face centres, 2 * H0. */
    size_t F_L = F, evp = 2 * c->H < F_L ? 2 * c->H : F_L;
    sum += ALIGN8(sizeof(ccs_surface)) + ALIGN8(sizeof(ccs_tref) * (CCS_VALENCE_HARD_CAP + 1));
    sum += 4 * (c->F + 1) + 9 * c->P + 4 + 6 * 8;
    sum += sizeof(ccs_patch) * F_L;
    sum += 8 * (48 * (F_L - evp) + (size_t)CCS_EV_DOUBLES * evp);
    sum += 8 * (6 * V + 3 * (2 * 2 * c->H + V)); /* ring records */
    /* Run-time tables: distinct valences n_i with sum n_i <= 2 H0. */
    size_t budget = 2 * c->H;
    for (int n = (int)nmax; n >= 3 && budget >= (size_t)n; --n) {
        if (n == 4 || has_static(scheme, n)) continue;
        sum += table_total(n);
        budget -= (size_t)n;
    }
    return sum + 1024;
}

ccs_status ccs_surface_memory_bound(const ccs_mesh *mesh, const ccs_scheme *scheme, size_t *out_bytes)
{
    counts c;
    ccs_status st;
    if (!out_bytes) return ccs_status_invalid_argument;
    if ((st = read_counts(mesh, &c)) != ccs_status_ok) return st;
    ccs_rule_params p;
    if ((st = ccs__rule_params(scheme, 5, &p)) != ccs_status_ok) return st;
    *out_bytes = bound_bytes(&c, scheme);
    return ccs_status_ok;
}

/* Exact bytes of the whole build (front and back of the arena) once the
 * level-0 mesh is known, mirroring the allocations below: level sizes
 * follow from the counts (every edge has two half-edges), and the
 * extraordinary vertices at the patch level are the level-0 ones plus, after
 * a step, the centres of non-quads, with valences unchanged. */
static size_t exact_bytes(const ccs_mesh *mesh, const ccs_hemesh *m0, int L, const ccs_scheme *scheme)
{
#define A8(x) ALIGN8((size_t)(x))
    size_t V = (size_t)m0->V, F = (size_t)m0->F, H = (size_t)m0->H;
    size_t P = 0, front = 0, back = 0;
    for (int f = 0; f < mesh->face_count; ++f) P += mesh->face_sizes[f] == 4 ? 1u : (size_t)mesh->face_sizes[f];
    front += A8(sizeof(ccs_surface)) + A8(sizeof(ccs_tref) * (CCS_VALENCE_HARD_CAP + 1)) + A8(4 * (F + 1));
    back += A8(24 * V) + A8(4 * (F + 1)) + 2 * A8(4 * H) + 2 * A8(4 * V) + A8(sizeof(ccs_ptexinfo) * F);
    size_t T = 16;
    while (T < 2 * H) T <<= 1;
    back += A8(4 * T);
    for (int l = 0; l < L; ++l) {
        size_t V1 = V + H / 2 + F, F1 = H, H1 = 4 * H;
        back += A8(4 * H) + A8(24 * V1) + A8(4 * H1) + A8(4 * (F1 + 1)) + 2 * A8(4 * H1) + 2 * A8(4 * V1)
              + A8(sizeof(ccs_ptexinfo) * F1);
        V = V1; F = F1; H = H1;
    }
    front += A8(4 * P) + A8(4 * (P + 1)) + A8(P) + A8(sizeof(ccs_patch) * F);
    back += A8(sizeof(size_t) * V);
    /* Extraordinary vertices at the patch level. */
    size_t evp = 0, ndata = 0, table_scratch = 0;
    int maxn = 4;
    char used[CCS_VALENCE_HARD_CAP + 1] = {0};
    for (int pass = 0; pass < 2; ++pass) {
        int count = pass == 0 ? m0->V : (L ? mesh->face_count : 0);
        for (int i = 0; i < count; ++i) {
            int n = pass == 0 ? m0->valence[i] : mesh->face_sizes[i];
            if (n == 4 || n == 0 || n < 3 || n > CCS_VALENCE_HARD_CAP) continue;
            evp += (size_t)n;
            ndata += CCS_RING_DOUBLES(n);
            if (n > maxn) maxn = n;
            if (!used[n]) {
                used[n] = 1;
                if (!ccs_static_table(scheme, n)) {
                    front += table_total(n);
                    size_t ts = A8(8 * ccs__table_scratch(n));
                    if (ts > table_scratch) table_scratch = ts;
                }
            }
        }
    }
    ndata += 48 * (F - evp) + (size_t)CCS_EV_DOUBLES * evp;
    front += A8(8 * ndata);
    size_t gather = A8(4 * CCS_NET_SIZE(maxn)) + A8(48 * CCS_NET_SIZE(maxn));
    return front + back + (table_scratch > gather ? table_scratch : gather);
#undef A8
}

/* Isolation level: 0 when all quads with at most one EV each; 1 when one
 * step suffices (a level-1 face holds corner v_k and the centre of a face
 * of size N; both extraordinary only if N != 4 and valence(v_k) != 4). */
static int isolation_level(const ccs_hemesh *m)
{
    int L = 0;
    for (int f = 0; f < m->F; ++f) {
        int s = m->face_start[f], n = m->face_start[f + 1] - s, ev = 0;
        for (int k = 0; k < n; ++k) ev += m->valence[m->vert[s + k]] != 4;
        if (n != 4 && ev) return 2;
        if (n != 4 || ev > 1) L = 1;
    }
    return L;
}

/* The 2n+8 vertices of the patch whose EV is the origin of h0 (SPEC §2
 * order); valence 4 gives the regular 4x4 grid. */
static void gather_net(const ccs_hemesh *m, int h0, int n, int *ids)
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

/* SPEC §2 order of a valence-4 net -> 4x4 grid index (row-major in v). */
static const unsigned char regular_grid[16] = {5, 6, 9, 4, 1, 10, 8, 0, 2, 3, 7, 11, 15, 14, 13, 12};

static ccs_status build(const ccs_mesh *mesh, const ccs_scheme *scheme, ccs_arena *a,
                        ccs_surface **out, ccs_error *err)
{
    ccs_status st;
    ccs_surface *s = ccs__front(a, sizeof(ccs_surface));
    ccs_tref *tabs = ccs__front(a, sizeof(ccs_tref) * (CCS_VALENCE_HARD_CAP + 1));
    int *base_ptex = ccs__front(a, sizeof(int) * ((size_t)mesh->face_count + 1));
    if (a->failed) return ccs_status_workspace_too_small;
    memset(s, 0, sizeof *s);
    memset(tabs, 0, sizeof(ccs_tref) * (CCS_VALENCE_HARD_CAP + 1));
    s->off_tables = (size_t)((char *)tabs - (char *)s);
    s->off_base_ptex = (size_t)((char *)base_ptex - (char *)s);

    ccs_hemesh lv[3];
    if ((st = ccs__mesh_level0(mesh, a, &lv[0], base_ptex, err)) != ccs_status_ok) return st;
    int L = isolation_level(&lv[0]);
    size_t need = exact_bytes(mesh, &lv[0], L, scheme);
    if (need > a->cap) {
        ccs__set_error(err, ccs_status_workspace_too_small, -1, -1, -1, -1,
                       "workspace of %zu bytes is too small: this mesh needs %zu", a->cap, need);
        if (err) err->bytes_needed = need;
        return ccs_status_workspace_too_small;
    }
    for (int l = 0; l < L; ++l)
        if ((st = ccs__refine(&lv[l], base_ptex, a, &lv[l + 1])) != ccs_status_ok) return st;
    const ccs_hemesh *m = &lv[L];

    int P = base_ptex[mesh->face_count];
    int *ptex_base = ccs__front(a, sizeof(int) * (size_t)P);
    int *ptex_patch = ccs__front(a, sizeof(int) * ((size_t)P + 1));
    unsigned char *ptex_depth = ccs__front(a, (size_t)P);
    ccs_patch *patches = ccs__front(a, sizeof(ccs_patch) * (size_t)m->F);
    size_t *ring_of = ccs__back(a, sizeof(size_t) * (size_t)m->V);
    if (a->failed) return ccs_status_workspace_too_small;
    for (int f = 0, p = 0; f < mesh->face_count; ++f) {
        int n = mesh->face_sizes[f];
        for (int k = 0; k < (n == 4 ? 1 : n); ++k, ++p) {
            ptex_base[p] = f;
            ptex_depth[p] = (unsigned char)(n == 4 ? L : L - 1);
        }
    }
    ptex_patch[0] = 0;
    for (int p = 0; p < P; ++p) ptex_patch[p + 1] = ptex_patch[p] + (1 << (2 * ptex_depth[p]));
    if (ptex_patch[P] != m->F) return ccs_status_invalid_argument; /* cannot happen */

    /* Sizes of the data array; valences and their tables. */
    size_t ndata = 0;
    int maxn = 4;
    const size_t unseen = (size_t)-1, counted = (size_t)-2;
    for (int v = 0; v < m->V; ++v) ring_of[v] = unseen;
    for (int g = 0; g < m->F; ++g) {
        int ev = -1;
        for (int q = 0; q < 4; ++q)
            if (m->valence[m->vert[4 * g + q]] != 4) ev = m->vert[4 * g + q];
        if (ev < 0) { ndata += 48; continue; }
        int n = m->valence[ev];
        if (n < 3) {
            ccs__set_error(err, ccs_status_invalid_valence, -1, ev < mesh->vertex_count ? ev : -1, -1, -1,
                           "vertex %d has valence %d: valences below 3 are not supported", ev, n);
            return ccs_status_invalid_valence;
        }
        if (n > CCS_VALENCE_HARD_CAP) {
            ccs__set_error(err, ccs_status_valence_too_high, -1, ev < mesh->vertex_count ? ev : -1, -1, -1,
                           "a vertex or face of valence %d exceeds the limit %d", n, CCS_VALENCE_HARD_CAP);
            return ccs_status_valence_too_high;
        }
        ndata += CCS_EV_DOUBLES;
        if (n > maxn) maxn = n;
        if (ring_of[ev] == unseen) { ring_of[ev] = counted; ndata += CCS_RING_DOUBLES(n); }
        if (!tabs[n].ptr && !tabs[n].off) {
            const ccs_table *t = ccs_static_table(scheme, n);
            if (t) { tabs[n].ptr = t; continue; }
            ccs_rule_params rp;
            if ((st = ccs__rule_params(scheme, n, &rp)) != ccs_status_ok) return st;
            ccs_table *rt = ccs__front(a, table_total(n));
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
            rt->size = table_total(n);
            tabs[n].off = (size_t)((char *)rt - (char *)s);
        }
    }
    double *data = ccs__front(a, sizeof(double) * ndata);
    int *ids = ccs__back(a, sizeof(int) * CCS_NET_SIZE(maxn));
    double *G = ccs__back(a, sizeof(double) * 6 * CCS_NET_SIZE(maxn));
    if (a->failed) return ccs_status_workspace_too_small;
    double *C = G + 3 * CCS_NET_SIZE(maxn);

    size_t at = 0;
    for (int g = 0; g < m->F; ++g) {
        ccs_ptexinfo pi = m->pinfo[g];
        int d = ptex_depth[pi.ptex];
        ccs_patch *pt = patches + ptex_patch[pi.ptex] + ((int)pi.cj << d) + pi.ci;
        int q = -1;
        for (int k = 0; k < 4; ++k)
            if (m->valence[m->vert[4 * g + k]] != 4) q = k;
        pt->data = at;
        pt->pad = 0;
        if (q < 0) {
            /* Regular: the grid from the cell's (0,0) corner, ptex-oriented. */
            gather_net(m, 4 * g + ((4 - pi.r) & 3), 4, ids);
            for (int k = 0; k < 16; ++k)
                memcpy(data + at + 3 * regular_grid[k], m->pos + 3 * (size_t)ids[k], sizeof(double) * 3);
            pt->valence = 4; pt->rot = 0; pt->sector = 0; pt->ring = 0;
            at += 48;
            continue;
        }
        int h0 = 4 * g + q, ev = m->vert[h0], n = m->valence[ev], K = CCS_NET_SIZE(n);
        const ccs_table *t = ccs__surface_table(s, n);
        gather_net(m, h0, n, ids);
        for (int k = 0; k < K; ++k) memcpy(G + 3 * k, m->pos + 3 * (size_t)ids[k], sizeof(double) * 3);
        pt->valence = n;
        pt->rot = (q + pi.r) & 3;
        /* The vertex's ring record starts at the first patch seen; the
         * sector is this patch's position around it. */
        if (ring_of[ev] == counted) {
            ring_of[ev] = at;
            double *r = data + at;
            ccs__coefficients(t, G, C);
            ccs__ev_corner(C, r, r + 3);
            memcpy(r + 6, G, sizeof(double) * 3 * (2 * (size_t)n + 1));
            pt->ring = at;
            pt->sector = 0;
            at += CCS_RING_DOUBLES(n);
            /* Remember h0 of sector 0 in the out_he slot (no longer needed). */
            ((ccs_hemesh *)m)->out_he[ev] = h0;
        } else {
            pt->ring = ring_of[ev];
            int h = m->out_he[ev], sec = 0;
            while (h != h0 && sec < n) { h = m->twin[ccs__prev(m, h)]; ++sec; }
            pt->sector = sec;
        }
        pt->data = at;
        double *e = data + at;
        const double *td = ccs__table_data(t);
        const double *phi45 = td + K + (size_t)K * K, *w1 = phi45 + 45u * K;
        ccs__coefficients(t, G, C);
        const double *lambda = td;
        for (int r = 0; r < CCS_NET45; ++r)
            for (int x = 0; x < 3; ++x) {
                /* net(m) = Phi45 Lambda^(m-2) c for m = 2, 3; W1 G for m = 1. */
                double s1 = 0.0, s2 = 0.0, s3 = 0.0;
                for (int j = 0; j < K; ++j) {
                    s1 += w1[(size_t)r * K + j] * G[3 * j + x];
                    s2 += phi45[(size_t)r * K + j] * C[3 * j + x];
                    s3 += phi45[(size_t)r * K + j] * lambda[j] * C[3 * j + x];
                }
                e[CCS_EV_NET1 + 3 * r + x] = s1;
                e[CCS_EV_NET2 + 3 * r + x] = s2;
                e[CCS_EV_NET3 + 3 * r + x] = s3;
            }
        memcpy(e + CCS_EV_I, G + 3 * (2 * n + 1), sizeof(double) * 21);
        at += CCS_EV_DOUBLES;
    }
    (void)at;
    s->magic = CCS_SURFACE_MAGIC;
    s->version = 1;
    s->base_faces = mesh->face_count;
    s->ptex_count = P;
    s->patch_count = m->F;
    s->isolation = L;
    if (scheme) s->scheme = *scheme;
    else { s->scheme.rule = ccs_rule_paper; s->scheme.delta = CCS_DELTA_DEFAULT; }
    s->off_ptex_base = (size_t)((char *)ptex_base - (char *)s);
    s->off_ptex_patch = (size_t)((char *)ptex_patch - (char *)s);
    s->off_ptex_depth = (size_t)((char *)ptex_depth - (char *)s);
    s->off_patches = (size_t)((char *)patches - (char *)s);
    s->off_data = (size_t)((char *)data - (char *)s);
    s->bytes = a->front;
    *out = s;
    return ccs_status_ok;
}

ccs_status ccs_surface_build(const ccs_mesh *mesh, const ccs_scheme *scheme, void *memory,
                             size_t bytes, ccs_surface **out_surface, ccs_error *err)
{
    counts c;
    ccs_status st;
    ccs_rule_params rp;
    if (err) { ccs__set_error(err, ccs_status_ok, -1, -1, -1, -1, "ok"); err->bytes_needed = 0; }
    if (!out_surface || (bytes && !memory) || ((size_t)memory & 7u)) {
        ccs__set_error(err, ccs_status_invalid_argument, -1, -1, -1, -1, "NULL or misaligned argument");
        return ccs_status_invalid_argument;
    }
    if ((st = read_counts(mesh, &c)) != ccs_status_ok ||
        (st = ccs__rule_params(scheme, 5, &rp)) != ccs_status_ok) {
        ccs__set_error(err, st, -1, -1, -1, -1, "%s", st == ccs_status_invalid_scheme ? "invalid scheme (rule or delta)" :
                       st == ccs_status_mesh_too_large ? "mesh too large for 32-bit indices" : "invalid mesh description");
        return st;
    }
    /* Scratch is taken from the end: keep it 8-byte aligned. */
    ccs_arena a = {(char *)memory, memory ? bytes & ~(size_t)7u : 0, 0, 0, 0};
    st = build(mesh, scheme, &a, out_surface, err);
    if (st == ccs_status_workspace_too_small && !(err && err->bytes_needed)) {
        ccs__set_error(err, st, -1, -1, -1, -1, "workspace of %zu bytes is too small (ccs_surface_memory_bound gives %zu)",
                       bytes, bound_bytes(&c, scheme));
        if (err) err->bytes_needed = bound_bytes(&c, scheme);
    }
    return st;
}

size_t ccs_surface_analysis_bytes(const ccs_mesh *mesh)
{
    counts c;
    if (read_counts(mesh, &c) != ccs_status_ok) return 0;
    return ALIGN8(sizeof(ccs_surface)) + ALIGN8(sizeof(ccs_tref) * (CCS_VALENCE_HARD_CAP + 1))
         + ALIGN8(4 * (c.F + 1)) + ccs__level0_bytes(c.V, c.F, c.H);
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
