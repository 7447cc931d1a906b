/* The region a semi-sharp mesh refines deeply (docs/creases.md, "Cost").
 *
 * A semi-sharp value s needs ceil(s) steps, but only near it: B is the set
 * of faces with a corner on a semi-sharp edge or at a semi-sharp vertex,
 * under `paper` and `tuned` closed over all faces of every smooth interior
 * extraordinary vertex it touches (those rules begin at the patch level, so
 * one vertex's patches must come from one depth). S is B with its vertex
 * ring, as a mesh of its own: its limit surface over B is the whole mesh's,
 * since no rule that B's limit reads lies on S's outer boundary. So the
 * mesh is refined to its isolation level without its semi-sharp values
 * (which change nothing off B), S to the semi-sharp depth, and the layout
 * takes B's patches from S and the others from the mesh (ccs__mesh_union).
 * tests/unit/test_semi_region.c checks the rule through the public API.
 *
 * S keeps the mesh's face order and numbers its vertices in the mesh's
 * vertex order; a vertex where S's faces form several fans (only on S's
 * outer boundary) becomes one vertex per fan. */
#include "surface.h"
#include "fan_kernels.h"

#include <string.h>

#define A8(x) (((unsigned long long)(x) + 7u) & ~7ull)

unsigned long long ccs__region_bytes(unsigned long long V, unsigned long long F, unsigned long long H,
                                     unsigned long long C, unsigned long long X, unsigned long long K,
                                     unsigned long long P, int positions)
{
    /* touched, vb, inB, S, ptexB; par, rid, vid, deg */
    unsigned long long b = 2 * A8(V) + 2 * A8(F) + A8(P) + 3 * A8(4 * H) + A8(4 * V);
    /* S: face sizes, face vertices, fsrc, ptex_first, creases, sharp vertices, corners, vsrc, positions */
    b += 2 * A8(4 * F) + A8(4 * H) + A8(4 * (F + 1)) + A8(8 * C) + A8(8 * C) + A8(4 * X) + A8(8 * X) + A8(4 * K)
       + A8(4 * H) + (positions ? A8(24 * H) : 0);
    /* S's level 0: at most H vertices, C creases */
    return b + ccs__level0_bytes(H, F, H, C, 1);
}

unsigned long long ccs__region_bound(const ccs_counts *c, int L)
{
    if (!c->semi_levels) return 0;
    /* The region's S and its level 0; the mesh's isolation steps (at most
     * 2) besides S's L (S has at most H + 2C vertices); their union, and
     * the layout's per-vertex and per-face scratch over it; a second ring
     * or fan record for a vertex with patches in both parts. */
    unsigned long long V = c->V + 2 * c->C, F = c->F, H = c->H, sum = 0;
    sum += ccs__region_bytes(c->V, c->F, c->H, c->C, c->X, c->K, c->P, 1);
    unsigned long long VA = V, FA = F, HA = H, VS = H + 2 * c->C, FS = F, HS = H;
    for (int l = 0; l < 2; ++l) {
        sum += ccs__refine_bytes(VA, HA, FA, HA, 0);
        VA = VA + HA + FA; FA = HA; HA = 4 * HA;
    }
    for (int l = 0; l < L; ++l) {
        sum += ccs__refine_bytes(VS, HS, FS, HS, 1);
        VS = VS + HS + FS; FS = HS; HS = 4 * HS;
    }
    sum += 8 * (6 * V + 3 * (2 * 2 * H + V)) + 8 * (CCSK_FAN_DOUBLES(0) * V + (CCSK_FAN_DOUBLES(1) - CCSK_FAN_DOUBLES(0)) * H);
    return sum + ccs__union_bytes(VA + VS, FA + FS, HA + HS, 1) + 8 * (VA + VS) + (FA + FS) + 64;
}

static int find_root(int *par, int x)
{
    while (par[x] != x) x = par[x] = par[par[x]];
    return x;
}

/* Input vertex of a level-0 vertex. */
static int input_of(const ccs_hemesh *m, int v)
{
    int V = m->V - m->dups;
    return v < V ? v : m->dup_src[v - V];
}

/* The half-edge of input edge (a, b), from a copy of a, or -1. */
static int half_edge(const ccs_hemesh *m, const int *fv, int a, int b)
{
    int u = a;
    do {
        int h = m->out_he[u];
        for (int j = 0; j < m->valence[u] && h >= 0; ++j, h = m->twin[ccs__prev(m, h)])
            if (fv[ccs__next(m, h)] == b) return h;
        u = m->mate && u < m->mate_count ? m->mate[u] : -1;
    } while (u >= 0 && u != a);
    return -1;
}

int ccs__region_make(const ccs_mesh *mesh, const ccs_hemesh *m0, const int *base_ptex, int closure, ccs_arena *a,
                     ccs_region *r)
{
    int V = mesh->vertex_count, F = mesh->face_count, H = m0->H, P = base_ptex[F];
    const int *fv = mesh->face_vertices;
    const int *tw = m0->twin0 ? m0->twin0 : m0->twin;
    memset(r, 0, sizeof *r);
    unsigned char *touched = ccs__back(a, (size_t)V), *vb = ccs__back(a, (size_t)V);
    unsigned char *inB = r->inB = ccs__back(a, (size_t)F), *S = ccs__back(a, (size_t)F);
    r->ptexB = ccs__back(a, (size_t)P);
    int *par = ccs__back(a, sizeof(int) * (size_t)H), *rid = ccs__back(a, sizeof(int) * (size_t)H);
    int *deg = ccs__back(a, sizeof(int) * (size_t)H), *vid = ccs__back(a, sizeof(int) * (size_t)V);
    if (a->failed) return -1;

    /* B: faces with a touched corner, closed over smooth interior EVs. */
    memset(touched, 0, (size_t)V);
    for (int h = 0; h < H; ++h)
        if (m0->hsharp[h] > 0.0f) touched[fv[h]] = touched[fv[ccs__next(m0, h)]] = 1;
    for (int v = 0; v < m0->V; ++v)
        if (m0->vsharp[v] > 0.0f) touched[input_of(m0, v)] = 1;
    int nB = 0;
    for (int f = 0; f < F; ++f) {
        inB[f] = 0;
        for (int h = m0->face_start[f]; h < m0->face_start[f + 1]; ++h) inB[f] |= touched[fv[h]];
    }
    for (int changed = closure; changed;) {
        changed = 0;
        for (int v = 0; v < V; ++v) {
            int n = m0->valence[v];
            if (m0->vflags[v] || n == 4 || n == 0) continue;
            int any = 0, all = 1, h0 = m0->out_he[v], h = h0;
            do { any |= inB[m0->face_of[h]]; all &= inB[m0->face_of[h]]; h = m0->twin[ccs__prev(m0, h)]; } while (h != h0);
            if (!any || all) continue;
            do { inB[m0->face_of[h]] = 1; h = m0->twin[ccs__prev(m0, h)]; } while (h != h0);
            changed = 1;
        }
    }
    for (int f = 0; f < F; ++f) nB += inB[f];
    if (nB == F) return 0;  /* all of it: the whole mesh is the region */

    /* S: B and its vertex ring. */
    memset(vb, 0, (size_t)V);
    for (int f = 0; f < F; ++f)
        if (inB[f])
            for (int h = m0->face_start[f]; h < m0->face_start[f + 1]; ++h) vb[fv[h]] = 1;
    int FS = 0;
    for (int f = 0; f < F; ++f) {
        S[f] = inB[f];
        for (int h = m0->face_start[f]; h < m0->face_start[f + 1] && !S[f]; ++h) S[f] = vb[fv[h]];
        FS += S[f];
    }
    for (int f = 0; f < F; ++f)
        for (int p = base_ptex[f]; p < base_ptex[f + 1]; ++p) r->ptexB[p] = inB[f];

    /* S's vertices: its corners joined across S's edges (also those the
     * creases cut: S cuts them again), numbered in the mesh's order. */
    for (int h = 0; h < H; ++h) par[h] = h, rid[h] = -1;
    for (int h = 0; h < H; ++h) {
        int t = tw[h];
        if (!S[m0->face_of[h]] || t < 0 || !S[m0->face_of[t]]) continue;
        int x = find_root(par, h), y = find_root(par, ccs__next(m0, t));
        par[x] = y;
    }
    int nv = 0;
    for (int v = 0; v < V; ++v) {
        vid[v] = -1;
        int u = v;
        do {
            int h = m0->out_he[u];
            for (int j = 0; j < m0->valence[u] && h >= 0; ++j, h = m0->twin[ccs__prev(m0, h)]) {
                if (!S[m0->face_of[h]]) continue;
                int x = find_root(par, h);
                if (rid[x] < 0) { rid[x] = nv; deg[nv++] = 0; }
                deg[rid[x]]++;
                vid[v] = vid[v] == -1 || vid[v] == rid[x] ? rid[x] : -2;
            }
            u = m0->mate && u < m0->mate_count ? m0->mate[u] : -1;
        } while (u >= 0 && u != v);
    }
    /* A vertex of S's outer boundary with more faces than a fan may have
     * would fail S's build: refine the whole mesh instead. */
    for (int h = 0; h < H; ++h)
        if (S[m0->face_of[h]] && !vb[fv[h]] && deg[rid[find_root(par, h)]] > CCS_FAN_CAP) return 0;

    ccs_mesh *sm = &r->mesh;
    int *sizes = ccs__back(a, sizeof(int) * (size_t)F), *sfv = ccs__back(a, sizeof(int) * (size_t)H);
    r->fsrc = ccs__back(a, sizeof(int) * (size_t)F);
    r->ptex_first = ccs__back(a, sizeof(int) * ((size_t)F + 1));
    int *cv = ccs__back(a, sizeof(int) * 2 * (size_t)mesh->crease_count);
    double *cs = ccs__back(a, sizeof(double) * (size_t)mesh->crease_count);
    int *sv = ccs__back(a, sizeof(int) * (size_t)mesh->sharp_vertex_count);
    double *vs = ccs__back(a, sizeof(double) * (size_t)mesh->sharp_vertex_count);
    int *cn = ccs__back(a, sizeof(int) * (size_t)mesh->corner_count);
    r->vsrc = ccs__back(a, sizeof(int) * (size_t)H);
    double *pos = mesh->positions ? ccs__back(a, sizeof(double) * 3 * (size_t)H) : NULL;
    if (a->failed) return -1;
    for (int f = 0, g = 0, q = 0; f < F; ++f) {
        if (!S[f]) continue;
        sizes[g] = m0->face_start[f + 1] - m0->face_start[f];
        r->fsrc[g++] = f;
        for (int h = m0->face_start[f]; h < m0->face_start[f + 1]; ++h) {
            int id = rid[find_root(par, h)];
            sfv[q++] = id;
            r->vsrc[id] = fv[h];
        }
    }
    size_t stride = mesh->position_stride ? mesh->position_stride : 3 * sizeof(double);
    for (int i = 0; i < nv && pos; ++i)
        memcpy(pos + 3 * (size_t)i, (const char *)mesh->positions + stride * (size_t)r->vsrc[i], sizeof(double) * 3);
    /* Tags on S's edges and vertices (a split vertex is on S's outer
     * boundary, where none matters). */
    int nc = 0, nx = 0, nk = 0;
    for (int i = 0; i < mesh->crease_count; ++i) {
        int x = mesh->crease_vertices[2 * i], y = mesh->crease_vertices[2 * i + 1];
        int h = half_edge(m0, fv, x, y);
        if (h < 0) h = half_edge(m0, fv, y, x);
        if (h >= 0 && !S[m0->face_of[h]]) h = tw[h] >= 0 && S[m0->face_of[tw[h]]] ? tw[h] : -1;
        if (h < 0) continue;
        cv[2 * nc] = rid[find_root(par, h)];
        cv[2 * nc + 1] = rid[find_root(par, ccs__next(m0, h))];
        cs[nc++] = mesh->crease_sharpness[i];
    }
    for (int i = 0; i < mesh->sharp_vertex_count; ++i) {
        int v = mesh->sharp_vertices[i];
        if (vid[v] >= 0) { sv[nx] = vid[v]; vs[nx++] = mesh->vertex_sharpness[i]; }
    }
    for (int i = 0; i < mesh->corner_count; ++i)
        if (vid[mesh->corner_vertices[i]] >= 0) cn[nk++] = vid[mesh->corner_vertices[i]];
    memset(sm, 0, sizeof *sm);
    sm->vertex_count = nv;
    sm->positions = pos;
    sm->face_count = FS;
    sm->face_sizes = sizes;
    sm->face_vertices = sfv;
    sm->boundary = mesh->boundary;
    sm->corner_count = nk; sm->corner_vertices = cn;
    sm->crease_count = nc; sm->crease_vertices = cv; sm->crease_sharpness = cs;
    sm->sharp_vertex_count = nx; sm->sharp_vertices = sv; sm->vertex_sharpness = vs;
    sm->crease_method = mesh->crease_method;
    return 1;
}

ccs_status ccs__region_level0(ccs_region *r, const int *base_ptex, ccs_arena *a, ccs_hemesh *s0, ccs_error *err)
{
    ccs_error e2;
    ccs_status st = ccs__mesh_level0(&r->mesh, a, s0, r->ptex_first, &e2);
    if (st == ccs_status_workspace_too_small) return st;
    if (st != ccs_status_ok || (st = ccs__check_valences(s0, &e2)) != ccs_status_ok) {
        ccs__set_error(err, ccs_status_invalid_argument, -1, -1, -1, -1, "internal error: the semi-sharp region: %s",
                       e2.message);
        return ccs_status_invalid_argument;
    }
    /* The mesh's ptex numbers: its patches are the mesh's. */
    for (int g = 0; g < r->mesh.face_count; ++g) {
        r->ptex_first[g] = base_ptex[r->fsrc[g]];
        if (s0->pinfo[g].ptex >= 0) s0->pinfo[g].ptex = r->ptex_first[g];
    }
    r->ptex_first[r->mesh.face_count] = base_ptex[r->fsrc[r->mesh.face_count - 1] + 1];
    return ccs_status_ok;
}

unsigned long long ccs__union_bytes(unsigned long long V, unsigned long long F, unsigned long long H, int positions)
{
    return (positions ? A8(24 * V) : 0) + 3 * A8(4 * H) + A8(4 * (F + 1)) + 2 * A8(4 * V) + A8(V)
         + A8(sizeof(ccs_ptexinfo) * F) + A8(F);
}

ccs_status ccs__mesh_union(const ccs_hemesh *A, const ccs_hemesh *S, const unsigned char *ptexB, ccs_arena *a,
                           ccs_hemesh *U)
{
    int V = A->V + S->V, F = A->F + S->F, H = A->H + S->H;
    memset(U, 0, sizeof *U);
    U->V = V; U->F = F; U->H = H;
    U->pos = A->pos ? ccs__back(a, sizeof(double) * 3 * (size_t)V) : NULL;
    int *vert = ccs__back(a, sizeof(int) * (size_t)H);
    U->face_start = ccs__back(a, sizeof(int) * ((size_t)F + 1));
    U->face_of = ccs__back(a, sizeof(int) * (size_t)H);
    U->twin = ccs__back(a, sizeof(int) * (size_t)H);
    U->valence = ccs__back(a, sizeof(int) * (size_t)V);
    U->out_he = ccs__back(a, sizeof(int) * (size_t)V);
    U->vflags = ccs__back(a, (size_t)V);
    U->pinfo = ccs__back(a, sizeof(ccs_ptexinfo) * (size_t)F);
    unsigned char *drop = ccs__back(a, (size_t)F);
    if (a->failed) return ccs_status_workspace_too_small;
    U->vert = vert;
    U->drop = drop;
    const ccs_hemesh *part[2] = {A, S};
    for (int k = 0, v0 = 0, f0 = 0, h0 = 0; k < 2; ++k) {
        const ccs_hemesh *m = part[k];
        if (U->pos) memcpy(U->pos + 3 * (size_t)v0, m->pos, sizeof(double) * 3 * (size_t)m->V);
        for (int h = 0; h < m->H; ++h) {
            vert[h0 + h] = m->vert[h] + v0;
            U->face_of[h0 + h] = m->face_of[h] + f0;
            U->twin[h0 + h] = m->twin[h] < 0 ? -1 : m->twin[h] + h0;
        }
        for (int f = 0; f < m->F; ++f) {
            U->face_start[f0 + f] = m->face_start[f] + h0;
            U->pinfo[f0 + f] = m->pinfo[f];
            /* The mesh's faces over B, S's elsewhere, make no patch. */
            drop[f0 + f] = (unsigned char)(ptexB[m->pinfo[f].ptex] != k);
        }
        for (int v = 0; v < m->V; ++v) {
            U->valence[v0 + v] = m->valence[v];
            U->out_he[v0 + v] = m->out_he[v] < 0 ? -1 : m->out_he[v] + h0;
            U->vflags[v0 + v] = m->vflags[v];
        }
        v0 += m->V; f0 += m->F; h0 += m->H;
    }
    U->face_start[F] = H;
    return ccs_status_ok;
}

ccs_status ccs__parts_begin(const ccs_mesh *mesh, const ccs_scheme *scheme, int *base_ptex, ccs_arena *a,
                            ccs_parts *p, ccs_error *err)
{
    ccs_status st;
    ccs_hemesh *m0 = &p->lv[0];
    p->region = 0; p->LB = 0;
    if ((st = ccs__mesh_level0(mesh, a, m0, base_ptex, err)) != ccs_status_ok) return st;
    if ((st = ccs__check_valences(m0, err)) != ccs_status_ok) return st;
    p->L = ccs__level_count(m0);
    int iso = ccs__isolation_level(m0);
    /* The fans' valences, and the mesh's own steps (the region's are S's). */
    if ((st = ccs__check_level_count(m0, iso, err)) != ccs_status_ok) return st;
    if (m0->semi_levels <= iso) return ccs_status_ok;  /* the steps a mesh takes anyway */
    ccs_rule_params rp;
    if ((st = ccs__rule_params(scheme, 5, &rp)) != ccs_status_ok) return st;
    p->region = ccs__region_make(mesh, m0, base_ptex, rp.rule != ccs_rule_catmull_clark, a, &p->rg);
    if (p->region < 0) return ccs_status_workspace_too_small;
    if (!p->region) return ccs__check_level_count(m0, p->L, err);
    if ((st = ccs__region_level0(&p->rg, base_ptex, a, &p->sv[0], err)) != ccs_status_ok) return st;
    p->LB = ccs__level_count(&p->sv[0]);
    if ((st = ccs__check_level_count(&p->sv[0], p->LB, err)) != ccs_status_ok) return st;
    /* The mesh off B: no semi-sharp value reaches it. */
    p->L = iso;
    m0->hsharp = m0->vsharp = NULL;
    m0->mate = NULL; m0->mate_count = 0; m0->semi_levels = 0;
    return ccs_status_ok;
}

ccs_status ccs__parts_refine(ccs_parts *p, const int *base_ptex, ccs_arena *a, const ccs_hemesh **out, int *depth)
{
    ccs_status st;
    for (int l = 0; l < p->L; ++l)
        if ((st = ccs__refine(&p->lv[l], base_ptex, a, &p->lv[l + 1])) != ccs_status_ok) return st;
    *out = &p->lv[p->L];
    *depth = p->L;
    if (!p->region) return ccs_status_ok;
    for (int l = 0; l < p->LB; ++l)
        if ((st = ccs__refine(&p->sv[l], p->rg.ptex_first, a, &p->sv[l + 1])) != ccs_status_ok) return st;
    if ((st = ccs__mesh_union(&p->lv[p->L], &p->sv[p->LB], p->rg.ptexB, a, &p->u)) != ccs_status_ok) return st;
    *out = &p->u;
    *depth = p->LB;
    return ccs_status_ok;
}
