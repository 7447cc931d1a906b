/* Brute-force oracle for open meshes (see bf_boundary.h). Written from the
 * rules stated there (OpenSubdiv Catmark boundary rules, docs/scheme.md §1,
 * docs/tuned.md through bruteforce.c's bf_tuned_* closed forms), not from lib/.
 *
 * Connectivity of a refined mesh follows bruteforce.c's scheme (child face
 * of parent half-edge h has index h and half-edges 4h..4h+3):
 *   child h = [vertex point of origin(h), edge point of h, face point,
 *              edge point of prev(h)]
 *   twin(4h+0) = 4 next(twin h) + 3     twin(4h+1) = 4 next(h) + 2
 *   twin(4h+2) = 4 prev(h) + 1          twin(4h+3) = 4 twin(prev h) + 0
 * where a missing twin (BB_OPEN, BB_CUT) is inherited by the children on
 * that side. Vertex types (interior / boundary / unknown) are recomputed
 * from the fans after every step and every crop. */
#include "bf_boundary.h"

#include <ctype.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI_D 3.14159265358979323846
#define CROP_RINGS 4

int bb_debug_flags = 0;

static int nxt(const bb_mesh *m, int h)
{
    int f = m->hface[h];
    return h + 1 < m->fofs[f + 1] ? h + 1 : m->fofs[f];
}

static int prv(const bb_mesh *m, int h)
{
    int f = m->hface[h];
    return h > m->fofs[f] ? h - 1 : m->fofs[f + 1] - 1;
}

static int fsize(const bb_mesh *m, int f) { return m->fofs[f + 1] - m->fofs[f]; }

static void set_err(char *err, size_t errlen, const char *msg, int a, int b)
{
    if (err && errlen) snprintf(err, errlen, msg, a, b);
}

void bb_rule_cc(bb_rule *r)
{
    memset(r, 0, sizeof *r);
    r->kind = BB_RULE_CC;
}

/* delta*(n), computed once per valence on demand (bf_default_delta is a
 * grid search; not thread-safe, like the rest of the oracle) */
static double default_delta_cached(int n)
{
    static double tab[BF_MAX_VALENCE + 1];
    static unsigned char have[BF_MAX_VALENCE + 1];
    if (!have[n]) {
        tab[n] = bf_default_delta(n);
        have[n] = 1;
    }
    return tab[n];
}

void bb_rule_paper(bb_rule *r, double delta)
{
    int n;
    memset(r, 0, sizeof *r);
    r->kind = BB_RULE_PAPER;
    for (n = 0; n <= BF_MAX_VALENCE; ++n)
        r->deltas[n] = n < 3 || n == 4 ? 1.0 : (delta < 0 ? default_delta_cached(n) : delta);
}

void bb_rule_tuned(bb_rule *r)
{
    memset(r, 0, sizeof *r);
    r->kind = BB_RULE_TUNED;
    bf_tuned_table(r->tuned);
}

void bb_mesh_free(bb_mesh *m)
{
    free(m->pos);
    free(m->fofs);
    free(m->hvert);
    free(m->htwin);
    free(m->hface);
    free(m->vhe);
    free(m->nfaces);
    free(m->vtype);
    free(m->vcorner);
    free(m->valid);
    free(m->fptex);
    free(m->fuv);
    free(m->fngon);
    free(m->ix);
    memset(m, 0, sizeof *m);
}

static size_t atl1(int n) { return (size_t)(n > 0 ? n : 1); }

static int alloc_mesh(bb_mesh *m, int nv, int nf, int nh)
{
    memset(m, 0, sizeof *m);
    m->nv = nv;
    m->nf = nf;
    m->nh = nh;
    m->pos = (double *)malloc(sizeof(double) * 3 * atl1(nv));
    m->fofs = (int *)malloc(sizeof(int) * (size_t)(nf + 1));
    m->hvert = (int *)malloc(sizeof(int) * atl1(nh));
    m->htwin = (int *)malloc(sizeof(int) * atl1(nh));
    m->hface = (int *)malloc(sizeof(int) * atl1(nh));
    m->vhe = (int *)malloc(sizeof(int) * atl1(nv));
    m->nfaces = (int *)calloc(atl1(nv), sizeof(int));
    m->vtype = (unsigned char *)calloc(atl1(nv), 1);
    m->vcorner = (unsigned char *)calloc(atl1(nv), 1);
    m->valid = (unsigned char *)calloc(atl1(nv), 1);
    m->fptex = (int *)malloc(sizeof(int) * atl1(nf));
    m->fuv = (int *)calloc(8 * atl1(nf), sizeof(int));
    m->fngon = (unsigned char *)calloc(atl1(nf), 1);
    if (!m->pos || !m->fofs || !m->hvert || !m->htwin || !m->hface || !m->vhe ||
        !m->nfaces || !m->vtype || !m->vcorner || !m->valid || !m->fptex || !m->fuv ||
        !m->fngon) {
        bb_mesh_free(m);
        return -1;
    }
    return 0;
}

int bb_mesh_copy(const bb_mesh *in, bb_mesh *out)
{
    if (alloc_mesh(out, in->nv, in->nf, in->nh)) return -1;
    memcpy(out->pos, in->pos, sizeof(double) * 3 * (size_t)in->nv);
    memcpy(out->fofs, in->fofs, sizeof(int) * (size_t)(in->nf + 1));
    memcpy(out->hvert, in->hvert, sizeof(int) * (size_t)in->nh);
    memcpy(out->htwin, in->htwin, sizeof(int) * (size_t)in->nh);
    memcpy(out->hface, in->hface, sizeof(int) * (size_t)in->nh);
    memcpy(out->vhe, in->vhe, sizeof(int) * (size_t)in->nv);
    memcpy(out->nfaces, in->nfaces, sizeof(int) * (size_t)in->nv);
    memcpy(out->vtype, in->vtype, (size_t)in->nv);
    memcpy(out->vcorner, in->vcorner, (size_t)in->nv);
    memcpy(out->valid, in->valid, (size_t)in->nv);
    memcpy(out->fptex, in->fptex, sizeof(int) * (size_t)in->nf);
    memcpy(out->fuv, in->fuv, sizeof(int) * 8 * (size_t)in->nf);
    memcpy(out->fngon, in->fngon, (size_t)in->nf);
    out->ptex_count = in->ptex_count;
    out->level = in->level;
    out->all_quads = in->all_quads;
    out->mode = in->mode;
    out->nix = in->nix;
    out->ix = (int *)malloc(sizeof(int) * 4 * atl1(in->nix));
    if (!out->ix) {
        bb_mesh_free(out);
        return -1;
    }
    memcpy(out->ix, in->ix, sizeof(int) * 4 * (size_t)in->nix);
    return 0;
}

/* Fans: vertex type, face count, first half-edge. Sets BB_BAD_NM_VERTEX in
 * *problems for a vertex whose faces form several fans with no cut near. */
static int classify(bb_mesh *m, unsigned *problems)
{
    int *cnt = (int *)calloc((size_t)m->nv + 1, sizeof(int));
    int *list = (int *)malloc(sizeof(int) * atl1(m->nh));
    int *fill, v, h, i;
    if (!cnt || !list) {
        free(cnt);
        free(list);
        return -1;
    }
    for (h = 0; h < m->nh; ++h) ++cnt[m->hvert[h] + 1];
    for (v = 0; v < m->nv; ++v) cnt[v + 1] += cnt[v];
    fill = (int *)malloc(sizeof(int) * atl1(m->nv));
    if (!fill) {
        free(cnt);
        free(list);
        return -1;
    }
    memcpy(fill, cnt, sizeof(int) * (size_t)m->nv);
    for (h = 0; h < m->nh; ++h) list[fill[m->hvert[h]]++] = h;
    free(fill);
    for (v = 0; v < m->nv; ++v) {
        int n = cnt[v + 1] - cnt[v], starts = 0, h0 = -1, c, cut = 0;
        m->nfaces[v] = n;
        m->vhe[v] = n ? list[cnt[v]] : -1;
        if (n == 0) {
            m->vtype[v] = BB_V_UNUSED;
            continue;
        }
        for (i = cnt[v]; i < cnt[v + 1]; ++i) {
            int hh = list[i];
            if (m->htwin[hh] < 0) {
                ++starts;
                h0 = hh;
            }
            if (m->htwin[hh] == BB_CUT || m->htwin[prv(m, hh)] == BB_CUT) cut = 1;
        }
        if (starts == 0) {
            h = list[cnt[v]];
            c = 0;
            do {
                int t = m->htwin[prv(m, h)];
                ++c;
                if (t < 0) break;
                h = t;
            } while (h != list[cnt[v]] && c <= n);
            if (c == n && h == list[cnt[v]])
                m->vtype[v] = BB_V_INTERIOR;
            else {
                m->vtype[v] = BB_V_UNKNOWN;
                if (problems && !cut) *problems |= BB_BAD_NM_VERTEX;
            }
        } else if (starts == 1) {
            h = h0;
            c = 1;
            while (m->htwin[prv(m, h)] >= 0 && c <= n) {
                h = m->htwin[prv(m, h)];
                ++c;
            }
            m->vhe[v] = h0;
            if (c != n) {
                m->vtype[v] = BB_V_UNKNOWN;
                if (problems && !cut) *problems |= BB_BAD_NM_VERTEX;
            } else if (m->htwin[h0] == BB_CUT || m->htwin[prv(m, h)] == BB_CUT)
                m->vtype[v] = BB_V_UNKNOWN;
            else
                m->vtype[v] = BB_V_BOUNDARY;
        } else {
            m->vtype[v] = BB_V_UNKNOWN;
            if (problems && !cut) *problems |= BB_BAD_NM_VERTEX;
        }
    }
    free(cnt);
    free(list);
    return 0;
}

/* Quads sorted by (ptex, vmin, umin) for bb_find_faces. */
static int cmp_key(const void *pa, const void *pb)
{
    const int *a = (const int *)pa, *b = (const int *)pb;
    int i;
    for (i = 0; i < 3; ++i)
        if (a[i] != b[i]) return a[i] < b[i] ? -1 : 1;
    return 0;
}

static int build_index(bb_mesh *m)
{
    int f, n = 0;
    free(m->ix);
    m->ix = (int *)malloc(sizeof(int) * 4 * atl1(m->nf));
    if (!m->ix) return -1;
    for (f = 0; f < m->nf; ++f) {
        const int *c = m->fuv + 8 * f;
        int umin = c[0], vmin = c[1], i;
        if (m->fngon[f] || fsize(m, f) != 4) continue;
        for (i = 1; i < 4; ++i) {
            if (c[2 * i] < umin) umin = c[2 * i];
            if (c[2 * i + 1] < vmin) vmin = c[2 * i + 1];
        }
        m->ix[4 * n] = m->fptex[f];
        m->ix[4 * n + 1] = vmin;
        m->ix[4 * n + 2] = umin;
        m->ix[4 * n + 3] = f;
        ++n;
    }
    m->nix = n;
    qsort(m->ix, (size_t)n, 4 * sizeof(int), cmp_key);
    return 0;
}

static int lookup(const bb_mesh *m, int p, int vmin, int umin)
{
    int lo = 0, hi = m->nix, key[3];
    key[0] = p;
    key[1] = vmin;
    key[2] = umin;
    while (lo < hi) {
        int mid = (lo + hi) / 2;
        if (cmp_key(m->ix + 4 * mid, key) < 0) lo = mid + 1; else hi = mid;
    }
    if (lo < m->nix && cmp_key(m->ix + 4 * lo, key) == 0) return m->ix[4 * lo + 3];
    return -1;
}

static int face_cell(const bb_mesh *m, int f)
{
    const int *c = m->fuv + 8 * f;
    return abs(c[2] - c[0]) + abs(c[3] - c[1]);
}

int bb_find_faces(const bb_mesh *m, int p, double u, double v, int *faces, int cap)
{
    int lo = 0, hi = m->nix, size, res, iu, iv, du, dv, n = 0;
    double U = u * BF_UV_ONE, V = v * BF_UV_ONE;
    while (lo < hi) {
        int mid = (lo + hi) / 2;
        if (m->ix[4 * mid] < p) lo = mid + 1; else hi = mid;
    }
    if (lo >= m->nix || m->ix[4 * lo] != p) return 0;
    size = face_cell(m, m->ix[4 * lo + 3]);
    if (size <= 0) return 0;
    res = BF_UV_ONE / size;
    iu = (int)floor(U / size);
    iv = (int)floor(V / size);
    for (dv = 0; dv >= -1; --dv)
        for (du = 0; du >= -1; --du) {
            int cu = iu + du, cv = iv + dv, f;
            if (cu >= res) continue;
            if (cv >= res) continue;
            if (cu < 0 || cv < 0) continue;
            /* only the cells whose closed square holds the point */
            if (U < (double)cu * size || U > (double)(cu + 1) * size) continue;
            if (V < (double)cv * size || V > (double)(cv + 1) * size) continue;
            f = lookup(m, p, cv * size, cu * size);
            if (f >= 0 && n < cap) faces[n++] = f;
        }
    return n;
}

static void unit_square(int *uv)
{
    uv[0] = 0;          uv[1] = 0;
    uv[2] = BF_UV_ONE;  uv[3] = 0;
    uv[4] = BF_UV_ONE;  uv[5] = BF_UV_ONE;
    uv[6] = 0;          uv[7] = BF_UV_ONE;
}

typedef struct edge_rec { int lo, hi, h; } edge_rec;

static int cmp_edge(const void *pa, const void *pb)
{
    const edge_rec *a = (const edge_rec *)pa, *b = (const edge_rec *)pb;
    if (a->lo != b->lo) return a->lo < b->lo ? -1 : 1;
    if (a->hi != b->hi) return a->hi < b->hi ? -1 : 1;
    return a->h < b->h ? -1 : (a->h > b->h);
}

static int uf_find(int *par, int x)
{
    while (par[x] != x) {
        par[x] = par[par[x]];
        x = par[x];
    }
    return x;
}

int bb_mesh_build(bb_mesh *m, int nv, const double *pos, int nf, const int *sizes,
                  const int *verts, int mode, int ncorners, const int *corners,
                  unsigned *problems, char *err, size_t errlen)
{
    int f, i, h, nh = 0, ptex = 0, v;
    unsigned bad = 0;
    edge_rec *er;
    int *par;
    if (problems) *problems = 0;
    if (err && errlen) err[0] = '\0';
    for (f = 0; f < nf; ++f) {
        if (sizes[f] < 3) {
            set_err(err, errlen, "face %d has %d vertices", f, sizes[f]);
            if (problems) *problems = BB_BAD_FACE_SIZE;
            return -1;
        }
        nh += sizes[f];
    }
    if (alloc_mesh(m, nv, nf, nh)) return -1;
    memcpy(m->pos, pos, sizeof(double) * 3 * (size_t)nv);
    m->mode = mode;
    m->all_quads = 1;
    h = 0;
    for (f = 0; f < nf; ++f) {
        int j;
        m->fofs[f] = h;
        for (i = 0; i < sizes[f]; ++i, ++h) {
            int vi = verts[h];
            if (vi < 0 || vi >= nv) {
                set_err(err, errlen, "face %d: vertex index %d out of range", f, vi);
                if (problems) *problems = BB_BAD_INDEX;
                bb_mesh_free(m);
                return -1;
            }
            for (j = 0; j < i; ++j)
                if (verts[m->fofs[f] + j] == vi) {
                    set_err(err, errlen, "face %d repeats vertex %d", f, vi);
                    if (problems) *problems = BB_BAD_REPEATED;
                    bb_mesh_free(m);
                    return -1;
                }
            m->hvert[h] = vi;
            m->hface[h] = f;
            m->htwin[h] = BB_OPEN;
        }
        m->fptex[f] = ptex;
        if (sizes[f] == 4) {
            unit_square(m->fuv + 8 * f);
            ptex += 1;
        } else {
            m->fngon[f] = 1;
            ptex += sizes[f];
            m->all_quads = 0;
        }
    }
    m->fofs[nf] = nh;
    m->ptex_count = ptex;
    m->level = 0;

    /* Edges: 1 half-edge = boundary, 2 opposite = interior, 2 in one
     * direction = orientation problem, 3+ = non-manifold edge. */
    er = (edge_rec *)malloc(sizeof(edge_rec) * atl1(nh));
    par = (int *)malloc(sizeof(int) * atl1(nh));
    if (!er || !par) {
        free(er);
        free(par);
        bb_mesh_free(m);
        return -1;
    }
    for (h = 0; h < nh; ++h) {
        int a = m->hvert[h], b = m->hvert[nxt(m, h)];
        er[h].lo = a < b ? a : b;
        er[h].hi = a < b ? b : a;
        er[h].h = h;
    }
    qsort(er, (size_t)nh, sizeof *er, cmp_edge);
    for (i = 0; i < nh;) {
        int j = i;
        while (j < nh && er[j].lo == er[i].lo && er[j].hi == er[i].hi) ++j;
        if (j - i > 2) {
            if (!(bad & (BB_BAD_NM_EDGE | BB_BAD_ORIENT)))
                set_err(err, errlen, "non-manifold edge %d-%d", er[i].lo, er[i].hi);
            bad |= BB_BAD_NM_EDGE;
        } else if (j - i == 2) {
            if (m->hvert[er[i].h] == m->hvert[er[i + 1].h]) {
                if (!(bad & (BB_BAD_NM_EDGE | BB_BAD_ORIENT)))
                    set_err(err, errlen, "inconsistent orientation at edge %d-%d", er[i].lo,
                            er[i].hi);
                bad |= BB_BAD_ORIENT;
            } else {
                m->htwin[er[i].h] = er[i + 1].h;
                m->htwin[er[i + 1].h] = er[i].h;
            }
        }
        i = j;
    }
    free(er);
    /* Fans by union-find over the corners (half-edges leaving a vertex):
     * corners joined through a properly paired edge are in one fan. */
    for (h = 0; h < nh; ++h) par[h] = h;
    for (h = 0; h < nh; ++h) {
        int t = m->htwin[h];
        if (t >= 0) {
            int a = uf_find(par, h), b = uf_find(par, nxt(m, t));
            if (a != b) par[a] = b;
        }
    }
    {
        int *root = (int *)malloc(sizeof(int) * atl1(nv));
        if (!root) {
            free(par);
            bb_mesh_free(m);
            return -1;
        }
        for (v = 0; v < nv; ++v) root[v] = -1;
        for (h = 0; h < nh; ++h) {
            int r = uf_find(par, h);
            v = m->hvert[h];
            if (root[v] < 0) root[v] = r;
            else if (root[v] != r) {
                if (!bad) set_err(err, errlen, "non-manifold vertex %d%.0d", v, 0);
                bad |= BB_BAD_NM_VERTEX;
            }
        }
        free(root);
    }
    free(par);
    if (bad) {
        if (problems) *problems = bad;
        bb_mesh_free(m);
        return -1;
    }
    if (classify(m, &bad)) {
        bb_mesh_free(m);
        return -1;
    }
    for (v = 0; v < nv; ++v)
        if (m->vtype[v] == BB_V_INTERIOR && m->nfaces[v] == 2) {
            if (!(bad & BB_BAD_VALENCE2)) set_err(err, errlen, "interior vertex %d of valence %d", v, 2);
            bad |= BB_BAD_VALENCE2;
        }
    for (i = 0; i < ncorners; ++i)
        if (corners[i] >= 0 && corners[i] < nv) m->vcorner[corners[i]] = 1;
    for (v = 0; v < nv; ++v) m->valid[v] = 1;
    if (problems) *problems = bad;
    if (bad & ~BB_BAD_VALENCE2) {
        bb_mesh_free(m);
        return -1;
    }
    if (build_index(m)) {
        bb_mesh_free(m);
        return -1;
    }
    return 0;
}

int bb_is_corner(const bb_mesh *m, int v)
{
    if (m->vcorner[v]) return 1;
    return m->mode == BB_EDGE_AND_CORNER && m->vtype[v] == BB_V_BOUNDARY && m->nfaces[v] == 1;
}

int bb_vertex_class(const bb_mesh *m, int v)
{
    int n = m->nfaces[v];
    switch (m->vtype[v]) {
    case BB_V_UNUSED: return BB_C_UNUSED;
    case BB_V_INTERIOR:
        if (m->vcorner[v]) return BB_C_INT_CORNER;
        return n == 4 ? BB_C_INT_REGULAR : BB_C_INT_EV;
    case BB_V_BOUNDARY:
        if (bb_is_corner(m, v)) return n == 1 ? BB_C_CORNER_REGULAR : BB_C_CORNER_EV;
        return n == 2 ? BB_C_BND_REGULAR : BB_C_BND_EV;
    default: return BB_C_UNKNOWN;
    }
}

int bb_class_regular(int cls)
{
    if ((bb_debug_flags & 1) && cls == BB_C_BND_EV) return 1;
    return cls == BB_C_INT_REGULAR || cls == BB_C_BND_REGULAR || cls == BB_C_CORNER_REGULAR;
}

const char *bb_class_name(int cls)
{
    static const char *names[] = {"unused", "unknown", "interior regular", "interior EV",
                                  "interior corner", "boundary regular", "boundary EV",
                                  "corner regular", "corner EV"};
    return cls >= 0 && cls <= BB_C_CORNER_EV ? names[cls] : "?";
}

void bb_boundary_neighbours(const bb_mesh *m, int v, int *a, int *b)
{
    int h = m->vhe[v], c = 0;
    *a = m->hvert[nxt(m, h)];
    while (m->htwin[prv(m, h)] >= 0 && c++ <= m->nfaces[v]) h = m->htwin[prv(m, h)];
    *b = m->hvert[prv(m, h)];
}

static void add3(double *a, const double *b)
{
    a[0] += b[0];
    a[1] += b[1];
    a[2] += b[2];
}

static void scale3(double *a, double s)
{
    a[0] *= s;
    a[1] *= s;
    a[2] *= s;
}

int bb_refine(const bb_mesh *in, bb_mesh *out, const bb_rule *rule, int modify)
{
    int h, f, v, ne = 0, nv2, k;
    int *heid;
    int paper_like = modify && rule && rule->kind != BB_RULE_CC;
    unsigned char *modified = NULL;
    double *ring = NULL;
    int ring_cap = 0;

    heid = (int *)malloc(sizeof(int) * atl1(in->nh));
    if (!heid) return -1;
    for (h = 0; h < in->nh; ++h) heid[h] = -1;
    for (h = 0; h < in->nh; ++h)
        if (heid[h] < 0) {
            heid[h] = ne;
            if (in->htwin[h] >= 0) heid[in->htwin[h]] = ne;
            ++ne;
        }
    nv2 = in->nv + ne + in->nf;
    if (alloc_mesh(out, nv2, in->nh, 4 * in->nh)) {
        free(heid);
        return -1;
    }
#define FP(f_) (out->pos + 3 * (in->nv + ne + (f_)))
#define FV(f_) (out->valid[in->nv + ne + (f_)])
#define EP(e_) (out->pos + 3 * (in->nv + (e_)))
#define EV(e_) (out->valid[in->nv + (e_)])
    /* face points */
    for (f = 0; f < in->nf; ++f) {
        double *fp = FP(f);
        int ok = 1;
        fp[0] = fp[1] = fp[2] = 0.0;
        for (h = in->fofs[f]; h < in->fofs[f + 1]; ++h) {
            add3(fp, in->pos + 3 * in->hvert[h]);
            ok &= in->valid[in->hvert[h]];
        }
        scale3(fp, 1.0 / fsize(in, f));
        FV(f) = (unsigned char)ok;
    }
    /* edge points */
    for (h = 0; h < in->nh; ++h) {
        int t = in->htwin[h], a = in->hvert[h], b = in->hvert[nxt(in, h)];
        double *ep;
        if (t >= 0 && t < h) continue;
        ep = EP(heid[h]);
        ep[0] = ep[1] = ep[2] = 0.0;
        add3(ep, in->pos + 3 * a);
        add3(ep, in->pos + 3 * b);
        if (t >= 0) {
            add3(ep, FP(in->hface[h]));
            add3(ep, FP(in->hface[t]));
            scale3(ep, 0.25);
            EV(heid[h]) = (unsigned char)(in->valid[a] && in->valid[b] && FV(in->hface[h]) &&
                                          FV(in->hface[t]));
        } else {
            scale3(ep, 0.5);
            EV(heid[h]) = (unsigned char)(t == BB_OPEN && in->valid[a] && in->valid[b]);
        }
    }
    /* vertex points */
    for (v = 0; v < in->nv; ++v) {
        double *vp = out->pos + 3 * v;
        const double *V = in->pos + 3 * v;
        memcpy(vp, V, 3 * sizeof(double));
        out->valid[v] = 0;
        if (in->vtype[v] == BB_V_INTERIOR) {
            if (in->vcorner[v]) {
                out->valid[v] = in->valid[v];
            } else {
                double se[3] = {0, 0, 0}, sf[3] = {0, 0, 0}, n = in->nfaces[v];
                int ok = in->valid[v];
                h = in->vhe[v];
                do {
                    int e = in->hvert[nxt(in, h)];
                    add3(se, in->pos + 3 * e);
                    add3(sf, FP(in->hface[h]));
                    ok &= in->valid[e] & FV(in->hface[h]);
                    h = in->htwin[prv(in, h)];
                } while (h != in->vhe[v]);
                for (k = 0; k < 3; ++k)
                    vp[k] = (n - 2.0) / n * V[k] + se[k] / (n * n) + sf[k] / (n * n);
                out->valid[v] = (unsigned char)ok;
            }
        } else if (in->vtype[v] == BB_V_BOUNDARY) {
            if (bb_is_corner(in, v)) {
                out->valid[v] = in->valid[v];
            } else {
                int a, b;
                bb_boundary_neighbours(in, v, &a, &b);
                for (k = 0; k < 3; ++k)
                    vp[k] = (in->pos[3 * a + k] + 6.0 * V[k] + in->pos[3 * b + k]) / 8.0;
                out->valid[v] = (unsigned char)(in->valid[v] && in->valid[a] && in->valid[b]);
            }
        }
    }
    /* The rule's modification at interior smooth EVs (docs/scheme.md §1 / docs/tuned.md),
     * from the unmodified new face points of this step. */
    if (paper_like) {
        modified = (unsigned char *)calloc(atl1(in->nf), 1);
        if (!modified) goto fail;
        for (v = 0; v < in->nv; ++v) {
            int n = in->nfaces[v], j, i, h0, okV;
            const double *V = in->pos + 3 * v;
            double *F, *Fb, *hk;
            unsigned char *Fok, *Fbok;
            if (in->vtype[v] != BB_V_INTERIOR || in->vcorner[v] || n == 4) continue;
            if (n > BF_MAX_VALENCE) goto fail;
            if (n > ring_cap) {
                free(ring);
                ring_cap = n;
                ring = (double *)malloc(sizeof(double) * 8 * (size_t)n);
                if (!ring) goto fail;
            }
            F = ring;
            Fb = ring + 3 * n;
            hk = ring + 6 * n;
            Fok = (unsigned char *)(ring + 7 * n);
            Fbok = Fok + n;  /* 8n doubles leave room for 2n bytes */
            h0 = in->vhe[v];
            h = h0;
            for (j = 0; j < n; ++j) {
                f = in->hface[h];
                if (fsize(in, f) != 4 || modified[f]) goto fail;
                modified[f] = 1;
                memcpy(F + 3 * j, FP(f), 3 * sizeof(double));
                Fok[j] = FV(f);
                h = in->htwin[prv(in, h)];
            }
            if (h != h0) goto fail;
            if (rule->kind == BB_RULE_TUNED) {
                const bf_tuned *t = &rule->tuned[n];
                for (i = 0; i < n; ++i) {
                    double a = 2.0 * PI_D * i / n;
                    hk[i] = 1.0 + 2.0 * t->kappa * cos(a);
                    if (n > 3) hk[i] += 2.0 * t->sigma * cos(2.0 * a);
                    hk[i] /= n;
                }
                for (j = 0; j < n; ++j) {
                    double acc[3] = {0, 0, 0};
                    int ok = 1;
                    for (i = 0; i < n; ++i) {
                        const double *Fi = F + 3 * ((j + i) % n);
                        for (k = 0; k < 3; ++k) acc[k] += hk[i] * Fi[k];
                        ok &= Fok[(j + i) % n];
                    }
                    memcpy(Fb + 3 * j, acc, sizeof acc);
                    Fbok[j] = (unsigned char)ok;
                }
                {
                    double se[3] = {0, 0, 0}, sd[3] = {0, 0, 0};
                    double *vp = out->pos + 3 * v;
                    int ok = in->valid[v];
                    h = h0;
                    for (j = 0; j < n; ++j) {
                        int e = nxt(in, h);
                        add3(se, in->pos + 3 * in->hvert[e]);
                        add3(sd, in->pos + 3 * in->hvert[nxt(in, e)]);
                        ok &= in->valid[in->hvert[e]] & in->valid[in->hvert[nxt(in, e)]];
                        h = in->htwin[prv(in, h)];
                    }
                    for (k = 0; k < 3; ++k)
                        vp[k] = t->alpha * V[k] + t->beta * se[k] / n + t->gamma * sd[k] / n;
                    out->valid[v] = (unsigned char)ok;
                }
            } else {
                double d = rule->deltas[n];
                for (j = 0; j < n; ++j) {
                    const double *Fm = F + 3 * ((j + n - 1) % n);
                    const double *Fp = F + 3 * ((j + 1) % n);
                    for (k = 0; k < 3; ++k)
                        Fb[3 * j + k] = (1.0 - d) * (Fm[k] + Fp[k]) / 2.0 + d * F[3 * j + k];
                    Fbok[j] = (unsigned char)(Fok[(j + n - 1) % n] && Fok[j] && Fok[(j + 1) % n]);
                }
            }
            okV = in->valid[v];
            h = h0;
            for (j = 0; j < n; ++j) {
                int e = in->hvert[nxt(in, h)], jm = (j + n - 1) % n;
                double *ep = EP(heid[h]);
                f = in->hface[h];
                memcpy(FP(f), Fb + 3 * j, 3 * sizeof(double));
                FV(f) = Fbok[j];
                for (k = 0; k < 3; ++k)
                    ep[k] = ((V[k] + in->pos[3 * e + k]) / 2.0 +
                             (Fb[3 * jm + k] + Fb[3 * j + k]) / 2.0) / 2.0;
                EV(heid[h]) = (unsigned char)(okV && in->valid[e] && Fbok[jm] && Fbok[j]);
                h = in->htwin[prv(in, h)];
            }
        }
        /* A vertex whose fan is unknown may be an EV whose modification
         * was not applied: nothing it would touch is trusted. */
        for (h = 0; h < in->nh; ++h)
            if (in->vtype[in->hvert[h]] == BB_V_UNKNOWN) {
                FV(in->hface[h]) = 0;
                EV(heid[h]) = 0;
                EV(heid[prv(in, h)]) = 0;
            }
        free(modified);
        modified = NULL;
    }
    free(ring);
    ring = NULL;
#undef FP
#undef FV
#undef EP
#undef EV

    /* connectivity and ptex coordinates of the children */
    for (h = 0; h < in->nh; ++h) {
        int nh_ = nxt(in, h), ph = prv(in, h), c = 4 * h;
        int pf = in->hface[h], kk = h - in->fofs[pf], t;
        out->fofs[h] = c;
        out->hvert[c + 0] = in->hvert[h];
        out->hvert[c + 1] = in->nv + heid[h];
        out->hvert[c + 2] = in->nv + ne + pf;
        out->hvert[c + 3] = in->nv + heid[ph];
        t = in->htwin[h];
        out->htwin[c + 0] = t >= 0 ? 4 * nxt(in, t) + 3 : t;
        out->htwin[c + 1] = 4 * nh_ + 2;
        out->htwin[c + 2] = 4 * ph + 1;
        t = in->htwin[ph];
        out->htwin[c + 3] = t >= 0 ? 4 * t + 0 : t;
        out->hface[c + 0] = out->hface[c + 1] = out->hface[c + 2] = out->hface[c + 3] = h;
        if (in->fngon[pf]) {
            out->fptex[h] = in->fptex[pf] + kk;
            unit_square(out->fuv + 8 * h);
        } else {
            const int *cu = in->fuv + 8 * pf;
            int *o = out->fuv + 8 * h, i;
            int k1 = (kk + 1) & 3, km = (kk + 3) & 3;
            if (fsize(in, pf) != 4) goto fail;
            out->fptex[h] = in->fptex[pf];
            for (i = 0; i < 2; ++i) {
                o[0 + i] = cu[2 * kk + i];
                o[2 + i] = (cu[2 * kk + i] + cu[2 * k1 + i]) / 2;
                o[4 + i] = (cu[0 + i] + cu[2 + i] + cu[4 + i] + cu[6 + i]) / 4;
                o[6 + i] = (cu[2 * km + i] + cu[2 * kk + i]) / 2;
            }
        }
    }
    out->fofs[in->nh] = 4 * in->nh;
    memcpy(out->vcorner, in->vcorner, (size_t)in->nv);
    out->level = in->level + 1;
    out->ptex_count = in->ptex_count;
    out->all_quads = 1;
    out->mode = in->mode;
    free(heid);
    if (classify(out, NULL) || build_index(out)) {
        bb_mesh_free(out);
        return -1;
    }
    return 0;

fail:
    free(heid);
    free(modified);
    free(ring);
    bb_mesh_free(out);
    return -1;
}

int bb_subdivide(const bb_mesh *in, const bb_rule *rule, int iso, int levels, bb_mesh *out)
{
    bb_mesh cur, nx;
    int l;
    if (bb_mesh_copy(in, &cur)) return -1;
    for (l = 0; l < iso; ++l) {
        if (bb_refine(&cur, &nx, NULL, 0)) {
            bb_mesh_free(&cur);
            return -1;
        }
        bb_mesh_free(&cur);
        cur = nx;
    }
    for (l = 1; l <= levels; ++l) {
        if (bb_refine(&cur, &nx, rule, l >= 2)) {
            bb_mesh_free(&cur);
            return -1;
        }
        bb_mesh_free(&cur);
        cur = nx;
    }
    *out = cur;
    return 0;
}

int bb_limit_point(const bb_mesh *m, int v, const bb_rule *rule, int steps, double out[3])
{
    int cls = bb_vertex_class(m, v), k;
    const double *V = m->pos + 3 * v;
    if (!m->valid[v]) return -1;
    switch (cls) {
    case BB_C_INT_CORNER:
    case BB_C_CORNER_REGULAR:
    case BB_C_CORNER_EV:
        memcpy(out, V, 3 * sizeof(double));
        return 0;
    case BB_C_BND_REGULAR:
    case BB_C_BND_EV: {
        int a, b;
        bb_boundary_neighbours(m, v, &a, &b);
        if (!m->valid[a] || !m->valid[b]) return -1;
        for (k = 0; k < 3; ++k) out[k] = (m->pos[3 * a + k] + 4.0 * V[k] + m->pos[3 * b + k]) / 6.0;
        return 0;
    }
    case BB_C_INT_REGULAR:
    case BB_C_INT_EV: {
        double se[3] = {0, 0, 0}, sf[3] = {0, 0, 0}, n = m->nfaces[v];
        int h = m->vhe[v];
        do {
            int e = nxt(m, h), d = nxt(m, e);
            if (fsize(m, m->hface[h]) != 4) return -1;
            if (!m->valid[m->hvert[e]] || !m->valid[m->hvert[d]]) return -1;
            add3(se, m->pos + 3 * m->hvert[e]);
            add3(sf, m->pos + 3 * m->hvert[d]);
            h = m->htwin[prv(m, h)];
        } while (h != m->vhe[v]);
        if (cls == BB_C_INT_EV && rule && rule->kind == BB_RULE_TUNED) {
            double M[3][3], l[3];
            if (steps < 1 || m->nfaces[v] > BF_MAX_VALENCE) return -1;
            bf_tuned_block(m->nfaces[v], &rule->tuned[m->nfaces[v]], M, NULL, NULL, l);
            for (k = 0; k < 3; ++k) out[k] = l[0] * V[k] + l[1] * se[k] / n + l[2] * sf[k] / n;
        } else {
            for (k = 0; k < 3; ++k) out[k] = (n * n * V[k] + 4.0 * se[k] + sf[k]) / (n * (n + 5.0));
        }
        return 0;
    }
    default:
        return -1;
    }
}

/* 4x4 block of face f with phantoms. blk positions: (a,b) = grid point
 * (a-1, b-1) in the face frame (w0 = (1,1), w1 = (2,1), w3 = (1,2)). */
static int gather_block(const bb_mesh *m, int f, int paper_like, double P[4][4][3])
{
    static const int wpos[4][2] = {{1, 1}, {2, 1}, {2, 2}, {1, 2}};
    static const int xpos[4][2] = {{1, 0}, {3, 1}, {2, 3}, {0, 2}};
    static const int ypos[4][2] = {{2, 0}, {3, 2}, {1, 3}, {0, 1}};
    static const int dpos[4][2] = {{0, 0}, {3, 0}, {3, 3}, {0, 3}};
    int blk[4][4], i, a, b, k, prow[4] = {0, 0, 0, 0}, pcol[4] = {0, 0, 0, 0};
    if (m->fngon[f] || fsize(m, f) != 4) return 0;
    for (a = 0; a < 4; ++a)
        for (b = 0; b < 4; ++b) blk[a][b] = -1;
    for (i = 0; i < 4; ++i)
        if (!bb_class_regular(bb_vertex_class(m, m->hvert[m->fofs[f] + i]))) return 0;
    for (i = 0; i < 4; ++i) {
        int hi = m->fofs[f] + i, t = m->htwin[hi];
        blk[wpos[i][0]][wpos[i][1]] = m->hvert[hi];
        if (t == BB_CUT) return 0;
        if (t == BB_OPEN) {
            /* side i on the boundary: its outer row/column is phantom */
            if (i == 0) prow[0] = 1;
            if (i == 1) pcol[3] = 1;
            if (i == 2) prow[3] = 1;
            if (i == 3) pcol[0] = 1;
            continue;
        }
        {
            int n1 = nxt(m, t), n2 = nxt(m, n1), q = m->htwin[n1];
            if (fsize(m, m->hface[t]) != 4) return 0;
            blk[xpos[i][0]][xpos[i][1]] = m->hvert[n2];
            blk[ypos[i][0]][ypos[i][1]] = m->hvert[nxt(m, n2)];
            if (q == BB_CUT) return 0;
            if (q >= 0) {
                if (fsize(m, m->hface[q]) != 4) return 0;
                blk[dpos[i][0]][dpos[i][1]] = m->hvert[prv(m, q)];
            }
        }
    }
    /* the missing points must be exactly the phantom rows and columns */
    for (a = 0; a < 4; ++a)
        for (b = 0; b < 4; ++b) {
            int ph = pcol[a] || prow[b];
            if (ph != (blk[a][b] < 0)) return 0;
            if (blk[a][b] >= 0) {
                int v = blk[a][b];
                if (!m->valid[v]) return 0;
                if (paper_like) {
                    int cls = bb_vertex_class(m, v);
                    if (cls == BB_C_INT_EV || cls == BB_C_UNKNOWN) return 0;
                }
                memcpy(P[a][b], m->pos + 3 * v, 3 * sizeof(double));
            }
        }
    {
        double w2 = (bb_debug_flags & 2) ? 1.0 : 2.0, w1 = w2 - 1.0;
        for (a = 0; a < 4; ++a) {
            if (pcol[a]) continue;
            for (k = 0; k < 3; ++k) {
                if (prow[0]) P[a][0][k] = w2 * P[a][1][k] - w1 * P[a][2][k];
                if (prow[3]) P[a][3][k] = w2 * P[a][2][k] - w1 * P[a][1][k];
            }
        }
        for (b = 0; b < 4; ++b)
            for (k = 0; k < 3; ++k) {
                if (pcol[0]) P[0][b][k] = w2 * P[1][b][k] - w1 * P[2][b][k];
                if (pcol[3]) P[3][b][k] = w2 * P[2][b][k] - w1 * P[1][b][k];
            }
    }
    return 1;
}

int bb_face_exact(const bb_mesh *m, int f, int paper_like)
{
    double P[4][4][3];
    return gather_block(m, f, paper_like, P);
}

static void basis(double t, double N[4], double D[4], double D2[4])
{
    double s = 1.0 - t;
    N[0] = s * s * s / 6.0;
    N[1] = (3.0 * t * t * t - 6.0 * t * t + 4.0) / 6.0;
    N[2] = (-3.0 * t * t * t + 3.0 * t * t + 3.0 * t + 1.0) / 6.0;
    N[3] = t * t * t / 6.0;
    D[0] = -s * s / 2.0;
    D[1] = (3.0 * t * t - 4.0 * t) / 2.0;
    D[2] = (-3.0 * t * t + 2.0 * t + 1.0) / 2.0;
    D[3] = t * t / 2.0;
    D2[0] = s;
    D2[1] = 3.0 * t - 2.0;
    D2[2] = -3.0 * t + 1.0;
    D2[3] = t;
}

int bb_eval_face(const bb_mesh *m, int face, int paper_like, double s, double t, double out[18],
                 double *pu, double *pv)
{
    double P[4][4][3], Ns[4], Ds[4], D2s[4], Nt[4], Dt[4], D2t[4], S[6][3];
    const int *c = m->fuv + 8 * face;
    const double sc = 1.0 / (double)BF_UV_ONE;
    double au, av, bu, bv, det, su, sv, tu, tv;
    int a, b, k;
    if (!gather_block(m, face, paper_like, P)) return 0;
    basis(s, Ns, Ds, D2s);
    basis(t, Nt, Dt, D2t);
    memset(S, 0, sizeof S);
    for (a = 0; a < 4; ++a)
        for (b = 0; b < 4; ++b) {
            double w[6];
            w[0] = Ns[a] * Nt[b];
            w[1] = Ds[a] * Nt[b];
            w[2] = Ns[a] * Dt[b];
            w[3] = D2s[a] * Nt[b];
            w[4] = Ds[a] * Dt[b];
            w[5] = Ns[a] * D2t[b];
            for (k = 0; k < 6; ++k) {
                S[k][0] += w[k] * P[a][b][0];
                S[k][1] += w[k] * P[a][b][1];
                S[k][2] += w[k] * P[a][b][2];
            }
        }
    /* (u,v) = c0 + s (c1 - c0) + t (c3 - c0): chain rule with J^-1 */
    au = (c[2] - c[0]) * sc;
    av = (c[3] - c[1]) * sc;
    bu = (c[6] - c[0]) * sc;
    bv = (c[7] - c[1]) * sc;
    det = au * bv - av * bu;
    su = bv / det;
    sv = -bu / det;
    tu = -av / det;
    tv = au / det;
    for (k = 0; k < 3; ++k) {
        out[0 + k] = S[0][k];
        out[3 + k] = S[1][k] * su + S[2][k] * tu;
        out[6 + k] = S[1][k] * sv + S[2][k] * tv;
        out[9 + k] = S[3][k] * su * su + 2.0 * S[4][k] * su * tu + S[5][k] * tu * tu;
        out[12 + k] = S[3][k] * su * sv + S[4][k] * (su * tv + tu * sv) + S[5][k] * tu * tv;
        out[15 + k] = S[3][k] * sv * sv + 2.0 * S[4][k] * sv * tv + S[5][k] * tv * tv;
    }
    if (pu) *pu = c[0] * sc + s * au + t * bu;
    if (pv) *pv = c[1] * sc + s * av + t * bv;
    return 1;
}

int bb_crop(const bb_mesh *in, const int *seeds, int nseeds, int rings, bb_mesh *out)
{
    int *cnt, *adj, *dist, *queue, *vmap, *hmap, *fmap;
    int h, v, f, i, head = 0, tail = 0, nv2 = 0, nf2 = 0, nh2 = 0;
    cnt = (int *)calloc((size_t)in->nv + 1, sizeof(int));
    adj = (int *)malloc(sizeof(int) * 2 * atl1(in->nh));
    dist = (int *)malloc(sizeof(int) * atl1(in->nv));
    queue = (int *)malloc(sizeof(int) * atl1(in->nv));
    vmap = (int *)malloc(sizeof(int) * atl1(in->nv));
    hmap = (int *)malloc(sizeof(int) * atl1(in->nh));
    fmap = (int *)malloc(sizeof(int) * atl1(in->nf));
    if (!cnt || !adj || !dist || !queue || !vmap || !hmap || !fmap) goto fail;
    /* vertex adjacency (both directions of every half-edge) */
    for (h = 0; h < in->nh; ++h) {
        ++cnt[in->hvert[h] + 1];
        ++cnt[in->hvert[nxt(in, h)] + 1];
    }
    for (v = 0; v < in->nv; ++v) cnt[v + 1] += cnt[v];
    for (v = 0; v < in->nv; ++v) queue[v] = cnt[v];
    for (h = 0; h < in->nh; ++h) {
        int a = in->hvert[h], b = in->hvert[nxt(in, h)];
        adj[queue[a]++] = b;
        adj[queue[b]++] = a;
    }
    for (v = 0; v < in->nv; ++v) dist[v] = INT_MAX;
    for (i = 0; i < nseeds; ++i)
        for (h = in->fofs[seeds[i]]; h < in->fofs[seeds[i] + 1]; ++h)
            if (dist[in->hvert[h]] != 0) {
                dist[in->hvert[h]] = 0;
                queue[tail++] = in->hvert[h];
            }
    while (head < tail) {
        int x = queue[head++], j;
        if (dist[x] >= rings) continue;
        for (j = cnt[x]; j < cnt[x + 1]; ++j)
            if (dist[adj[j]] == INT_MAX) {
                dist[adj[j]] = dist[x] + 1;
                queue[tail++] = adj[j];
            }
    }
    for (v = 0; v < in->nv; ++v) vmap[v] = -1;
    for (f = 0; f < in->nf; ++f) {
        int keep = 0;
        fmap[f] = -1;
        for (h = in->fofs[f]; h < in->fofs[f + 1]; ++h)
            if (dist[in->hvert[h]] <= rings) keep = 1;
        if (!keep) continue;
        fmap[f] = nf2++;
        for (h = in->fofs[f]; h < in->fofs[f + 1]; ++h) {
            hmap[h] = nh2++;
            if (vmap[in->hvert[h]] < 0) vmap[in->hvert[h]] = nv2++;
        }
    }
    if (alloc_mesh(out, nv2, nf2, nh2)) goto fail;
    for (v = 0; v < in->nv; ++v)
        if (vmap[v] >= 0) {
            memcpy(out->pos + 3 * vmap[v], in->pos + 3 * v, 3 * sizeof(double));
            out->valid[vmap[v]] = in->valid[v];
            out->vcorner[vmap[v]] = in->vcorner[v];
        }
    out->all_quads = 1;
    for (f = 0; f < in->nf; ++f) {
        int g = fmap[f];
        if (g < 0) continue;
        out->fofs[g] = hmap[in->fofs[f]];
        out->fptex[g] = in->fptex[f];
        memcpy(out->fuv + 8 * g, in->fuv + 8 * f, 8 * sizeof(int));
        out->fngon[g] = in->fngon[f];
        if (fsize(in, f) != 4) out->all_quads = 0;
        for (h = in->fofs[f]; h < in->fofs[f + 1]; ++h) {
            int t = in->htwin[h], nh_ = hmap[h];
            out->hvert[nh_] = vmap[in->hvert[h]];
            out->hface[nh_] = g;
            out->htwin[nh_] = t >= 0 ? (fmap[in->hface[t]] >= 0 ? hmap[t] : BB_CUT) : t;
        }
    }
    out->fofs[nf2] = nh2;
    out->ptex_count = in->ptex_count;
    out->level = in->level;
    out->mode = in->mode;
    free(cnt);
    free(adj);
    free(dist);
    free(queue);
    free(vmap);
    free(hmap);
    free(fmap);
    if (classify(out, NULL) || build_index(out)) {
        bb_mesh_free(out);
        return -1;
    }
    return 0;
fail:
    free(cnt);
    free(adj);
    free(dist);
    free(queue);
    free(vmap);
    free(hmap);
    free(fmap);
    return -1;
}

static int ptex_level_of(const bb_mesh *m, int f)
{
    int size = face_cell(m, f), L = 0;
    while (L < BF_UV_BITS && (BF_UV_ONE >> L) > size) ++L;
    return L;
}

/* (s,t) of ptex (u,v) in face f */
static void local_st(const bb_mesh *m, int f, double u, double v, double *s, double *t)
{
    const int *c = m->fuv + 8 * f;
    const double sc = 1.0 / (double)BF_UV_ONE;
    double au = (c[2] - c[0]) * sc, av = (c[3] - c[1]) * sc;
    double bu = (c[6] - c[0]) * sc, bv = (c[7] - c[1]) * sc;
    double det = au * bv - av * bu, x = u - c[0] * sc, y = v - c[1] * sc;
    *s = (bv * x - bu * y) / det;
    *t = (-av * x + au * y) / det;
    if (*s < 0) *s = 0;
    if (*s > 1) *s = 1;
    if (*t < 0) *t = 0;
    if (*t > 1) *t = 1;
}

int bb_eval(const bb_mesh *m, const bb_rule *rule, int steps, int p, double u, double v,
            int max_levels, bb_result *res)
{
    bb_mesh cur, tmp, nx;
    const bb_mesh *c = m;
    int owned = 0, lev, paper_like = rule && rule->kind != BB_RULE_CC;
    memset(res, 0, sizeof *res);
    if (!m->all_quads) return 0;
    for (lev = 0;; ++lev) {
        int faces[4], nfc, i, vtx = -1;
        nfc = bb_find_faces(c, p, u, v, faces, 4);
        if (nfc == 0) break;
        for (i = 0; i < nfc; ++i) {
            double s, t;
            local_st(c, faces[i], u, v, &s, &t);
            if (bb_eval_face(c, faces[i], paper_like, s, t, res->out, NULL, NULL)) {
                res->levels = lev;
                res->ptex_level = ptex_level_of(c, faces[i]);
                if (owned) bb_mesh_free(&cur);
                return 1;
            }
        }
        /* exactly at a vertex of the face? */
        {
            const int *cu = c->fuv + 8 * faces[0];
            double U = u * BF_UV_ONE, V = v * BF_UV_ONE;
            for (i = 0; i < 4; ++i)
                if ((double)cu[2 * i] == U && (double)cu[2 * i + 1] == V)
                    vtx = c->hvert[c->fofs[faces[0]] + i];
        }
        if (vtx >= 0) {
            int cls = bb_vertex_class(c, vtx);
            if (!bb_class_regular(cls) && cls != BB_C_UNKNOWN &&
                bb_limit_point(c, vtx, rule, steps, res->out) == 0) {
                memset(res->out + 3, 0, 15 * sizeof(double));
                res->at_vertex = 1;
                res->vclass = cls;
                res->levels = lev;
                if (owned) bb_mesh_free(&cur);
                return 1;
            }
        }
        if (lev >= max_levels) break;
        if (bb_crop(c, faces, nfc, CROP_RINGS, &tmp)) break;
        if (bb_refine(&tmp, &nx, rule, paper_like && steps + 1 >= 2)) {
            bb_mesh_free(&tmp);
            break;
        }
        bb_mesh_free(&tmp);
        ++steps;
        if (owned) bb_mesh_free(&cur);
        cur = nx;
        c = &cur;
        owned = 1;
    }
    if (owned) bb_mesh_free(&cur);
    return 0;
}

int bb_vertex_corners(const bb_mesh *m, int v, int *ptex, double *uv, double *uv_next,
                      double *uv_prev, int cap)
{
    int h, count = 0, i, steps = 0;
    const double sc = 1.0 / (double)BF_UV_ONE;
    if (m->vhe[v] < 0) return 0;
    if (m->vtype[v] != BB_V_INTERIOR && m->vtype[v] != BB_V_BOUNDARY) return 0;
    h = m->vhe[v];
    for (;;) {
        int f = m->hface[h], k = h - m->fofs[f];
        if (!m->fngon[f] && fsize(m, f) == 4 && count < cap) {
            const int *c = m->fuv + 8 * f;
            ptex[count] = m->fptex[f];
            for (i = 0; i < 2; ++i) {
                uv[2 * count + i] = c[2 * k + i] * sc;
                uv_next[2 * count + i] = c[2 * ((k + 1) & 3) + i] * sc;
                uv_prev[2 * count + i] = c[2 * ((k + 3) & 3) + i] * sc;
            }
            ++count;
        }
        if (++steps >= m->nfaces[v] || m->htwin[prv(m, h)] < 0) break;
        h = m->htwin[prv(m, h)];
    }
    return count;
}

int bb_obj_tags(const char *path, int *ncorners, int **corners, unsigned *flags)
{
    FILE *fp = fopen(path, "r");
    char line[8192];
    int n = 0, cap = 0;
    *ncorners = 0;
    *corners = NULL;
    *flags = 0;
    if (!fp) return -1;
    while (fgets(line, sizeof line, fp)) {
        char name[64];
        int ni = 0, nfl = 0, ns = 0, pos = 0, i;
        const char *p = line;
        while (*p == ' ' || *p == '\t') ++p;
        if (p[0] != 't' || (p[1] != ' ' && p[1] != '\t')) continue;
        if (sscanf(p + 2, "%63s %d/%d/%d%n", name, &ni, &nfl, &ns, &pos) < 4) continue;
        p += 2 + pos;
        if (!strcmp(name, "corner")) {
            for (i = 0; i < ni; ++i) {
                char *end;
                long x = strtol(p, &end, 10);
                if (end == p) break;
                p = end;
                if (n == cap) {
                    int nc = cap ? 2 * cap : 16;
                    int *q = (int *)realloc(*corners, sizeof(int) * (size_t)nc);
                    if (!q) {
                        fclose(fp);
                        return -1;
                    }
                    *corners = q;
                    cap = nc;
                }
                (*corners)[n++] = (int)x;
            }
        } else if (!strcmp(name, "crease")) {
            *flags |= BB_TAG_CREASE;
        } else if (!strcmp(name, "hole")) {
            *flags |= BB_TAG_HOLE;
        } else if (!strcmp(name, "vertexedit") || !strcmp(name, "edgeedit") ||
                   !strcmp(name, "faceedit")) {
            *flags |= BB_TAG_HEDIT;
        } else if (strcmp(name, "interpolateboundary") &&
                   strcmp(name, "facevaryinginterpolateboundary")) {
            *flags |= BB_TAG_OTHER;
        }
    }
    fclose(fp);
    *ncorners = n;
    return 0;
}
