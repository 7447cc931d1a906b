/* Brute-force oracle for ccsmooth (see bruteforce.h).
 *
 * Based on: docs/scheme.md §1 (standard Catmull–Clark step; the paper's
 * modification, eq. 1 and the edge-point rule; "In a whole mesh"), §2 (the
 * B-spline basis), §5 and §8 (closed-form spectrum and the default delta);
 * docs/tuned.md ("Rules", "Parameters (closed form)", the limit point)
 * for the tuned rule. Written without looking at lib/: it is meant to
 * disagree with the library whenever the library is wrong.
 *
 * Refinement keeps a half-edge structure. Child face of parent half-edge h
 * (the quad at corner h of its face) gets index h, its half-edges 4h..4h+3,
 * so the connectivity of level k+1 follows from level k without hashing:
 *   child h = [vertex point of origin(h), edge point of h, face point,
 *              edge point of prev(h)]
 *   twin(4h+0) = 4 next(twin h) + 3     twin(4h+1) = 4 next(h) + 2
 *   twin(4h+2) = 4 prev(h) + 1          twin(4h+3) = 4 twin(prev h) + 0
 * and every refined mesh is checked for consistency anyway. */
#include "bruteforce.h"

#include <ctype.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI_D 3.14159265358979323846

static int next_he(const bf_mesh *m, int h)
{
    int f = m->hface[h];
    return h + 1 < m->fofs[f + 1] ? h + 1 : m->fofs[f];
}

static int prev_he(const bf_mesh *m, int h)
{
    int f = m->hface[h];
    return h > m->fofs[f] ? h - 1 : m->fofs[f + 1] - 1;
}

/* Next half-edge leaving the same vertex, counter-clockwise. */
static int rot_he(const bf_mesh *m, int h)
{
    return m->htwin[prev_he(m, h)];
}

static void set_err(char *err, size_t errlen, const char *msg, int a, int b)
{
    if (err && errlen)
        snprintf(err, errlen, msg, a, b);
}

void bf_mesh_free(bf_mesh *m)
{
    free(m->pos);
    free(m->fofs);
    free(m->hvert);
    free(m->htwin);
    free(m->hface);
    free(m->vhe);
    free(m->valence);
    free(m->fptex);
    free(m->fuv);
    free(m->fngon);
    free(m->ix_ofs);
    free(m->ix_res);
    free(m->ix_face);
    memset(m, 0, sizeof *m);
}

static int alloc_mesh(bf_mesh *m, int nv, int nf, int nh)
{
    memset(m, 0, sizeof *m);
    m->nv = nv;
    m->nf = nf;
    m->nh = nh;
    m->pos = (double *)malloc(sizeof(double) * 3 * (size_t)(nv > 0 ? nv : 1));
    m->fofs = (int *)malloc(sizeof(int) * (size_t)(nf + 1));
    m->hvert = (int *)malloc(sizeof(int) * (size_t)nh);
    m->htwin = (int *)malloc(sizeof(int) * (size_t)nh);
    m->hface = (int *)malloc(sizeof(int) * (size_t)nh);
    m->vhe = (int *)malloc(sizeof(int) * (size_t)(nv > 0 ? nv : 1));
    m->valence = (int *)malloc(sizeof(int) * (size_t)(nv > 0 ? nv : 1));
    m->fptex = (int *)malloc(sizeof(int) * (size_t)nf);
    m->fuv = (int *)malloc(sizeof(int) * 8 * (size_t)nf);
    m->fngon = (unsigned char *)calloc((size_t)nf, 1);
    if (!m->pos || !m->fofs || !m->hvert || !m->htwin || !m->hface ||
        !m->vhe || !m->valence || !m->fptex || !m->fuv || !m->fngon) {
        bf_mesh_free(m);
        return -1;
    }
    return 0;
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

/* Valences by walking each vertex fan; also detects non-manifold vertices
 * (the fan from vhe does not reach every half-edge leaving v). */
static int compute_valences(bf_mesh *m, char *err, size_t errlen)
{
    int v, h;
    int *outdeg = (int *)calloc((size_t)(m->nv > 0 ? m->nv : 1), sizeof(int));
    if (!outdeg) return -1;
    for (v = 0; v < m->nv; ++v) m->vhe[v] = -1;
    for (h = 0; h < m->nh; ++h) {
        v = m->hvert[h];
        if (m->vhe[v] < 0) m->vhe[v] = h;
        ++outdeg[v];
    }
    for (v = 0; v < m->nv; ++v) {
        int count = 0;
        m->valence[v] = 0;
        if (m->vhe[v] < 0) continue;
        h = m->vhe[v];
        do {
            ++count;
            h = rot_he(m, h);
        } while (h != m->vhe[v] && count <= outdeg[v]);
        if (count != outdeg[v]) {
            set_err(err, errlen, "non-manifold vertex %d%.0d", v, 0);
            free(outdeg);
            return -1;
        }
        m->valence[v] = count;
    }
    free(outdeg);
    return 0;
}

int bf_mesh_build(bf_mesh *m, int nv, const double *pos, int nf,
                  const int *sizes, const int *verts, char *err,
                  size_t errlen)
{
    int f, i, h, nh = 0, ptex = 0;
    edge_rec *er;
    for (f = 0; f < nf; ++f) {
        if (sizes[f] < 3) {
            set_err(err, errlen, "face %d has %d vertices", f, sizes[f]);
            return -1;
        }
        nh += sizes[f];
    }
    if (alloc_mesh(m, nv, nf, nh)) {
        set_err(err, errlen, "out of memory%.0d%.0d", 0, 0);
        return -1;
    }
    memcpy(m->pos, pos, sizeof(double) * 3 * (size_t)nv);
    m->all_quads = 1;
    h = 0;
    for (f = 0; f < nf; ++f) {
        int j;
        m->fofs[f] = h;
        for (i = 0; i < sizes[f]; ++i, ++h) {
            int vi = verts[h];
            if (vi < 0 || vi >= nv) {
                set_err(err, errlen, "face %d: vertex index %d out of range",
                        f, vi);
                bf_mesh_free(m);
                return -1;
            }
            for (j = 0; j < i; ++j)
                if (verts[m->fofs[f] + j] == vi) {
                    set_err(err, errlen, "face %d repeats vertex %d", f, vi);
                    bf_mesh_free(m);
                    return -1;
                }
            m->hvert[h] = vi;
            m->hface[h] = f;
        }
        m->fptex[f] = ptex;
        if (sizes[f] == 4) {
            unit_square(m->fuv + 8 * f);
            ptex += 1;
        } else {
            m->fngon[f] = 1;
            memset(m->fuv + 8 * f, 0, 8 * sizeof(int));
            ptex += sizes[f];
            m->all_quads = 0;
        }
    }
    m->fofs[nf] = nh;
    m->ptex_count = ptex;
    m->level = 0;

    er = (edge_rec *)malloc(sizeof(edge_rec) * (size_t)(nh > 0 ? nh : 1));
    if (!er) {
        bf_mesh_free(m);
        return -1;
    }
    for (h = 0; h < nh; ++h) {
        int a = m->hvert[h], b = m->hvert[next_he(m, h)];
        er[h].lo = a < b ? a : b;
        er[h].hi = a < b ? b : a;
        er[h].h = h;
    }
    qsort(er, (size_t)nh, sizeof *er, cmp_edge);
    for (i = 0; i < nh;) {
        int j = i;
        while (j < nh && er[j].lo == er[i].lo && er[j].hi == er[i].hi) ++j;
        if (j - i == 1) {
            set_err(err, errlen, "boundary edge %d-%d (closed meshes only)",
                    er[i].lo, er[i].hi);
            free(er);
            bf_mesh_free(m);
            return -1;
        }
        if (j - i > 2) {
            set_err(err, errlen, "non-manifold edge %d-%d", er[i].lo,
                    er[i].hi);
            free(er);
            bf_mesh_free(m);
            return -1;
        }
        if (m->hvert[er[i].h] == m->hvert[er[i + 1].h]) {
            set_err(err, errlen, "inconsistent orientation at edge %d-%d",
                    er[i].lo, er[i].hi);
            free(er);
            bf_mesh_free(m);
            return -1;
        }
        m->htwin[er[i].h] = er[i + 1].h;
        m->htwin[er[i + 1].h] = er[i].h;
        i = j;
    }
    free(er);
    if (compute_valences(m, err, errlen)) {
        bf_mesh_free(m);
        return -1;
    }
    return 0;
}

static int copy_mesh(const bf_mesh *in, bf_mesh *out)
{
    if (alloc_mesh(out, in->nv, in->nf, in->nh)) return -1;
    memcpy(out->pos, in->pos, sizeof(double) * 3 * (size_t)in->nv);
    memcpy(out->fofs, in->fofs, sizeof(int) * (size_t)(in->nf + 1));
    memcpy(out->hvert, in->hvert, sizeof(int) * (size_t)in->nh);
    memcpy(out->htwin, in->htwin, sizeof(int) * (size_t)in->nh);
    memcpy(out->hface, in->hface, sizeof(int) * (size_t)in->nh);
    memcpy(out->vhe, in->vhe, sizeof(int) * (size_t)in->nv);
    memcpy(out->valence, in->valence, sizeof(int) * (size_t)in->nv);
    memcpy(out->fptex, in->fptex, sizeof(int) * (size_t)in->nf);
    memcpy(out->fuv, in->fuv, sizeof(int) * 8 * (size_t)in->nf);
    memcpy(out->fngon, in->fngon, (size_t)in->nf);
    out->level = in->level;
    out->ptex_count = in->ptex_count;
    out->all_quads = in->all_quads;
    return 0;
}

static void add3(double *a, const double *b)
{
    a[0] += b[0];
    a[1] += b[1];
    a[2] += b[2];
}

/* Connectivity check of a refined mesh: twins are involutions and join
 * opposite directions of the same edge. */
static int check_connectivity(const bf_mesh *m)
{
    int h;
    for (h = 0; h < m->nh; ++h) {
        int t = m->htwin[h];
        if (t < 0 || t >= m->nh || m->htwin[t] != h) return -1;
        if (m->hvert[t] != m->hvert[next_he(m, h)]) return -1;
        if (m->hvert[h] != m->hvert[next_he(m, t)]) return -1;
    }
    return 0;
}

/* One step; at most one of deltas (paper) and tuned (docs/tuned.md) is used. */
static int refine_impl(const bf_mesh *in, bf_mesh *out, const double *deltas,
                       const bf_tuned *tuned)
{
    int h, f, v, ne = 0, nv2, nf2, nh2;
    int *heid;
    unsigned char *modified = NULL;
    double *ring = NULL;
    int ring_cap = 0;

    heid = (int *)malloc(sizeof(int) * (size_t)(in->nh > 0 ? in->nh : 1));
    if (!heid) return -1;
    for (h = 0; h < in->nh; ++h) heid[h] = -1;
    for (h = 0; h < in->nh; ++h)
        if (heid[h] < 0) {
            heid[h] = ne;
            heid[in->htwin[h]] = ne;
            ++ne;
        }
    nv2 = in->nv + ne + in->nf;
    nf2 = in->nh;
    nh2 = 4 * in->nh;
    if (alloc_mesh(out, nv2, nf2, nh2)) {
        free(heid);
        return -1;
    }

    /* Face points: centroids. */
    for (f = 0; f < in->nf; ++f) {
        double *fp = out->pos + 3 * (in->nv + ne + f);
        int n = in->fofs[f + 1] - in->fofs[f];
        fp[0] = fp[1] = fp[2] = 0.0;
        for (h = in->fofs[f]; h < in->fofs[f + 1]; ++h)
            add3(fp, in->pos + 3 * in->hvert[h]);
        fp[0] /= n;
        fp[1] /= n;
        fp[2] /= n;
    }
    /* Edge points (A + B + Fa + Fb)/4 with the NEW face points. */
    for (h = 0; h < in->nh; ++h) {
        int t = in->htwin[h];
        double *ep;
        if (h > t) continue;
        ep = out->pos + 3 * (in->nv + heid[h]);
        ep[0] = ep[1] = ep[2] = 0.0;
        add3(ep, in->pos + 3 * in->hvert[h]);
        add3(ep, in->pos + 3 * in->hvert[t]);
        add3(ep, out->pos + 3 * (in->nv + ne + in->hface[h]));
        add3(ep, out->pos + 3 * (in->nv + ne + in->hface[t]));
        ep[0] *= 0.25;
        ep[1] *= 0.25;
        ep[2] *= 0.25;
    }
    /* Vertex points (n-2)/n V + sum E / n^2 + sum F' / n^2, F' new. */
    for (v = 0; v < in->nv; ++v) {
        double *vp = out->pos + 3 * v;
        const double *V = in->pos + 3 * v;
        double se[3] = {0, 0, 0}, sf[3] = {0, 0, 0}, n;
        int k;
        if (in->vhe[v] < 0) {
            vp[0] = V[0];
            vp[1] = V[1];
            vp[2] = V[2];
            continue;
        }
        h = in->vhe[v];
        do {
            add3(se, in->pos + 3 * in->hvert[next_he(in, h)]);
            add3(sf, out->pos + 3 * (in->nv + ne + in->hface[h]));
            h = rot_he(in, h);
        } while (h != in->vhe[v]);
        n = (double)in->valence[v];
        for (k = 0; k < 3; ++k)
            vp[k] = (n - 2.0) / n * V[k] + se[k] / (n * n) + sf[k] / (n * n);
    }

    /* The paper's modification (docs/scheme.md §1): at every vertex of valence != 4,
     * blend the new 1-ring face points (eq. 1), then recompute the 1-ring
     * edge points from the blended face points, with V and E_j of the
     * previous level. Computed from the unmodified face points of this
     * step; 1-rings of different vertices must not overlap. */
    /* The tuned rule (docs/tuned.md "Rules") at the same places: the ring of
     * new face points is replaced by its filtered version
     * Fbar_j = sum_k h_k F^k_{j+k}, h_k = [1 + 2 kappa cos(2 pi k/n)
     * + 2 sigma cos(4 pi k/n)]/n (n = 3: kappa only, omega = 2 is
     * omega = -1 there), the 1-ring edge points are recomputed from Fbar as
     * in the paper, and the vertex point is alpha V + beta avg E + gamma
     * avg F in level k-1 points (F the old diagonal vertices). */
    if (deltas || tuned) {
        modified = (unsigned char *)calloc((size_t)(in->nf > 0 ? in->nf : 1), 1);
        if (!modified) goto fail;
        for (v = 0; v < in->nv; ++v) {
            int n = in->valence[v], j, k;
            double d = 0.0;
            int h0;
            const double *V = in->pos + 3 * v;
            double *F, *Fb, *hk;
            if (in->vhe[v] < 0 || n == 4) continue;
            if (n > BF_MAX_VALENCE) goto fail;
            if (deltas) d = deltas[n];
            if (n > ring_cap) {
                free(ring);
                ring_cap = n;
                ring = (double *)malloc(sizeof(double) * 7 * (size_t)n);
                if (!ring) goto fail;
            }
            F = ring;
            Fb = ring + 3 * n;
            hk = ring + 6 * n;
            /* Ring j: half-edge V->E_j, its face (V, E_j, F_j, E_{j+1}). */
            h0 = in->vhe[v];
            h = h0;
            for (j = 0; j < n; ++j) {
                f = in->hface[h];
                if (in->fofs[f + 1] - in->fofs[f] != 4 || modified[f])
                    goto fail;
                modified[f] = 1;
                memcpy(F + 3 * j, out->pos + 3 * (in->nv + ne + f),
                       3 * sizeof(double));
                h = rot_he(in, h);
            }
            if (h != h0) goto fail;
            if (tuned) {
                const bf_tuned *t = &tuned[n];
                int i;
                for (i = 0; i < n; ++i) {
                    double a = 2.0 * PI_D * i / n;
                    hk[i] = 1.0 + 2.0 * t->kappa * cos(a);
                    if (n > 3) hk[i] += 2.0 * t->sigma * cos(2.0 * a);
                    hk[i] /= n;
                }
                for (j = 0; j < n; ++j) {
                    double acc[3] = {0, 0, 0};
                    for (i = 0; i < n; ++i) {
                        const double *Fi = F + 3 * ((j + i) % n);
                        for (k = 0; k < 3; ++k) acc[k] += hk[i] * Fi[k];
                    }
                    memcpy(Fb + 3 * j, acc, sizeof acc);
                }
                /* vertex rule in level k-1 points */
                {
                    double se[3] = {0, 0, 0}, sd[3] = {0, 0, 0};
                    double *vp = out->pos + 3 * v;
                    h = h0;
                    for (j = 0; j < n; ++j) {
                        int e = next_he(in, h);
                        add3(se, in->pos + 3 * in->hvert[e]);
                        add3(sd, in->pos + 3 * in->hvert[next_he(in, e)]);
                        h = rot_he(in, h);
                    }
                    for (k = 0; k < 3; ++k)
                        vp[k] = t->alpha * V[k] + t->beta * se[k] / n +
                                t->gamma * sd[k] / n;
                }
            } else {
                for (j = 0; j < n; ++j) {
                    const double *Fm = F + 3 * ((j + n - 1) % n);
                    const double *Fp = F + 3 * ((j + 1) % n);
                    for (k = 0; k < 3; ++k)
                        Fb[3 * j + k] = (1.0 - d) * (Fm[k] + Fp[k]) / 2.0 +
                                        d * F[3 * j + k];
                }
            }
            h = h0;
            for (j = 0; j < n; ++j) {
                const double *E = in->pos + 3 * in->hvert[next_he(in, h)];
                const double *Fbm = Fb + 3 * ((j + n - 1) % n);
                double *ep = out->pos + 3 * (in->nv + heid[h]);
                f = in->hface[h];
                memcpy(out->pos + 3 * (in->nv + ne + f), Fb + 3 * j,
                       3 * sizeof(double));
                for (k = 0; k < 3; ++k)
                    ep[k] = ((V[k] + E[k]) / 2.0 +
                             (Fbm[k] + Fb[3 * j + k]) / 2.0) / 2.0;
                h = rot_he(in, h);
            }
        }
        free(modified);
        modified = NULL;
        free(ring);
        ring = NULL;
    }

    /* Connectivity and ptex coordinates of the children. */
    for (h = 0; h < in->nh; ++h) {
        int nh_ = next_he(in, h), ph = prev_he(in, h), c = 4 * h;
        int pf = in->hface[h], k = h - in->fofs[pf];
        out->fofs[h] = c;
        out->hvert[c + 0] = in->hvert[h];
        out->hvert[c + 1] = in->nv + heid[h];
        out->hvert[c + 2] = in->nv + ne + pf;
        out->hvert[c + 3] = in->nv + heid[ph];
        out->htwin[c + 0] = 4 * next_he(in, in->htwin[h]) + 3;
        out->htwin[c + 1] = 4 * nh_ + 2;
        out->htwin[c + 2] = 4 * ph + 1;
        out->htwin[c + 3] = 4 * in->htwin[ph] + 0;
        out->hface[c + 0] = out->hface[c + 1] = out->hface[c + 2] =
            out->hface[c + 3] = h;
        if (in->fngon[pf]) {
            out->fptex[h] = in->fptex[pf] + k;
            unit_square(out->fuv + 8 * h);
        } else {
            const int *cu = in->fuv + 8 * pf;
            int *o = out->fuv + 8 * h, i;
            int k1 = (k + 1) & 3, km = (k + 3) & 3;
            if (in->fofs[pf + 1] - in->fofs[pf] != 4) goto fail;
            out->fptex[h] = in->fptex[pf];
            for (i = 0; i < 2; ++i) {
                o[0 + i] = cu[2 * k + i];
                o[2 + i] = (cu[2 * k + i] + cu[2 * k1 + i]) / 2;
                o[4 + i] = (cu[0 + i] + cu[2 + i] + cu[4 + i] + cu[6 + i]) / 4;
                o[6 + i] = (cu[2 * km + i] + cu[2 * k + i]) / 2;
            }
        }
    }
    out->fofs[nf2] = nh2;
    for (v = 0; v < in->nv; ++v) {
        out->vhe[v] = in->vhe[v] >= 0 ? 4 * in->vhe[v] : -1;
        out->valence[v] = in->valence[v];
    }
    for (h = 0; h < in->nh; ++h) {
        int e = in->nv + heid[h];
        if (h < in->htwin[h]) {
            out->vhe[e] = 4 * h + 1;
            out->valence[e] = 4;
        }
    }
    for (f = 0; f < in->nf; ++f) {
        int fv = in->nv + ne + f;
        out->vhe[fv] = 4 * in->fofs[f] + 2;
        out->valence[fv] = in->fofs[f + 1] - in->fofs[f];
    }
    out->level = in->level + 1;
    out->ptex_count = in->ptex_count;
    out->all_quads = 1;
    free(heid);
    if (check_connectivity(out)) {
        bf_mesh_free(out);
        return -1;
    }
    return 0;

fail:
    free(heid);
    free(modified);
    free(ring);
    bf_mesh_free(out);
    return -1;
}

int bf_refine(const bf_mesh *in, bf_mesh *out, const double *deltas)
{
    return refine_impl(in, out, deltas, NULL);
}

int bf_refine_tuned(const bf_mesh *in, bf_mesh *out, const bf_tuned *tuned)
{
    return refine_impl(in, out, NULL, tuned);
}

int bf_is_isolated(const bf_mesh *m)
{
    int f, h;
    for (f = 0; f < m->nf; ++f) {
        int ev = 0;
        if (m->fofs[f + 1] - m->fofs[f] != 4) return 0;
        for (h = m->fofs[f]; h < m->fofs[f + 1]; ++h)
            if (m->valence[m->hvert[h]] != 4) ++ev;
        if (ev > 1) return 0;
    }
    return 1;
}

static int subdivide_impl(const bf_mesh *in, const double *deltas,
                          const bf_tuned *tuned, int levels, bf_mesh *out,
                          int *iso)
{
    bf_mesh cur, nxt;
    int steps = 0, l;
    if (copy_mesh(in, &cur)) return -1;
    while (!bf_is_isolated(&cur)) {
        if (steps == 2 || bf_refine(&cur, &nxt, NULL)) {
            bf_mesh_free(&cur);
            return -1;
        }
        bf_mesh_free(&cur);
        cur = nxt;
        ++steps;
    }
    if (iso) *iso = steps;
    for (l = 1; l <= levels; ++l) {
        /* Level 1 is never modified; levels >= 2 are. */
        if (refine_impl(&cur, &nxt, l >= 2 ? deltas : NULL,
                        l >= 2 ? tuned : NULL)) {
            bf_mesh_free(&cur);
            return -1;
        }
        bf_mesh_free(&cur);
        cur = nxt;
    }
    *out = cur;
    return 0;
}

int bf_subdivide(const bf_mesh *in, const double *deltas, int levels,
                 bf_mesh *out, int *iso)
{
    return subdivide_impl(in, deltas, NULL, levels, out, iso);
}

int bf_subdivide_tuned(const bf_mesh *in, const bf_tuned *tuned, int levels,
                       bf_mesh *out, int *iso)
{
    return subdivide_impl(in, NULL, tuned, levels, out, iso);
}

void bf_limit_point(const bf_mesh *m, int v, double out[3])
{
    double se[3] = {0, 0, 0}, sf[3] = {0, 0, 0};
    const double *V = m->pos + 3 * v;
    int h = m->vhe[v], k;
    double n = (double)m->valence[v];
    do {
        int e = next_he(m, h);
        add3(se, m->pos + 3 * m->hvert[e]);
        add3(sf, m->pos + 3 * m->hvert[next_he(m, e)]);
        h = rot_he(m, h);
    } while (h != m->vhe[v]);
    for (k = 0; k < 3; ++k)
        out[k] = (n * n * V[k] + 4.0 * se[k] + sf[k]) / (n * (n + 5.0));
}

int bf_vertex_corners(const bf_mesh *m, int v, int *ptex, double *uv,
                      int cap)
{
    int h = m->vhe[v], count = 0;
    const double sc = 1.0 / (double)BF_UV_ONE;
    if (h < 0) return 0;
    do {
        int f = m->hface[h], k = h - m->fofs[f];
        if (count < cap && !m->fngon[f] && k < 4) {
            ptex[count] = m->fptex[f];
            uv[2 * count] = m->fuv[8 * f + 2 * k] * sc;
            uv[2 * count + 1] = m->fuv[8 * f + 2 * k + 1] * sc;
            ++count;
        }
        h = rot_he(m, h);
    } while (h != m->vhe[v]);
    return count;
}

int bf_vertex_ring(const bf_mesh *m, int v, int *E, int *F, int cap)
{
    int h = m->vhe[v], j = 0;
    if (h < 0) return 0;
    do {
        int e = next_he(m, h), f = m->hface[h];
        if (j < cap) {
            E[j] = m->hvert[e];
            F[j] = m->fofs[f + 1] - m->fofs[f] == 4 ? m->hvert[next_he(m, e)] : -1;
        }
        ++j;
        h = rot_he(m, h);
    } while (h != m->vhe[v]);
    return j;
}

int bf_ev_distance(const bf_mesh *m, int *dist)
{
    int *queue = (int *)malloc(sizeof(int) * (size_t)(m->nv > 0 ? m->nv : 1));
    int head = 0, tail = 0, v;
    if (!queue) return -1;
    for (v = 0; v < m->nv; ++v) {
        dist[v] = INT_MAX / 2;
        if (m->vhe[v] >= 0 && m->valence[v] != 4) {
            dist[v] = 0;
            queue[tail++] = v;
        }
    }
    while (head < tail) {
        int x = queue[head++], h = m->vhe[x];
        do {
            int y = m->hvert[next_he(m, h)];
            if (dist[y] > dist[x] + 1) {
                dist[y] = dist[x] + 1;
                queue[tail++] = y;
            }
            h = rot_he(m, h);
        } while (h != m->vhe[x]);
    }
    free(queue);
    return 0;
}

/* ------------------------------------------------------------------------ */
/* B-spline evaluation of refined faces. */

/* The 4x4 block of face f: blk[a][b] is grid point (a-1, b-1) in the
 * face's frame (w0 = (0,0), w1 = (1,0), w3 = (0,1)). Returns 0 when a face
 * vertex is not regular (then the block is not a grid). */
static int gather_block(const bf_mesh *m, int f, int blk[4][4])
{
    /* For corner i: outer points x_i (next to w_i), y_i (next to w_{i+1})
     * across edge i, and the diagonal d_i at w_i. */
    static const int wpos[4][2] = {{1, 1}, {2, 1}, {2, 2}, {1, 2}};
    static const int xpos[4][2] = {{1, 0}, {3, 1}, {2, 3}, {0, 2}};
    static const int ypos[4][2] = {{2, 0}, {3, 2}, {1, 3}, {0, 1}};
    static const int dpos[4][2] = {{0, 0}, {3, 0}, {3, 3}, {0, 3}};
    int i;
    if (m->fofs[f + 1] - m->fofs[f] != 4) return 0;
    for (i = 0; i < 4; ++i)
        if (m->valence[m->hvert[m->fofs[f] + i]] != 4) return 0;
    for (i = 0; i < 4; ++i) {
        int hi = m->fofs[f] + i;
        int t = m->htwin[hi];
        int n1 = next_he(m, t);       /* w_i -> x_i */
        int n2 = next_he(m, n1);      /* x_i -> y_i */
        int q = m->htwin[n1];         /* x_i -> w_i in the diagonal face */
        int fg = m->hface[t], fd = m->hface[q];
        if (m->fofs[fg + 1] - m->fofs[fg] != 4 ||
            m->fofs[fd + 1] - m->fofs[fd] != 4)
            return 0;
        blk[wpos[i][0]][wpos[i][1]] = m->hvert[hi];
        blk[xpos[i][0]][xpos[i][1]] = m->hvert[n2];
        blk[ypos[i][0]][ypos[i][1]] = m->hvert[next_he(m, n2)];
        blk[dpos[i][0]][dpos[i][1]] = m->hvert[prev_he(m, q)];
    }
    return 1;
}

int bf_face_exact(const bf_mesh *m, int paper, int f)
{
    int blk[4][4], a, b;
    if (m->fngon[f] || !gather_block(m, f, blk)) return 0;
    if (paper)
        for (a = 0; a < 4; ++a)
            for (b = 0; b < 4; ++b)
                if (m->valence[blk[a][b]] != 4) return 0;
    return 1;
}

/* Uniform cubic B-spline basis (docs/scheme.md §2) and its first two derivatives. */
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

int bf_eval_face(const bf_mesh *m, int paper, int face, double s, double t,
                 double out[18], double *pu, double *pv)
{
    int blk[4][4], a, b, k;
    double Ns[4], Ds[4], D2s[4], Nt[4], Dt[4], D2t[4];
    double S[6][3];
    const int *c = m->fuv + 8 * face;
    const double sc = 1.0 / (double)BF_UV_ONE;
    double au, av, bu, bv, det, su, sv, tu, tv;
    if (!bf_face_exact(m, paper, face)) return 0;
    gather_block(m, face, blk);
    basis(s, Ns, Ds, D2s);
    basis(t, Nt, Dt, D2t);
    memset(S, 0, sizeof S);
    for (a = 0; a < 4; ++a)
        for (b = 0; b < 4; ++b) {
            const double *P = m->pos + 3 * blk[a][b];
            double w[6];
            w[0] = Ns[a] * Nt[b];
            w[1] = Ds[a] * Nt[b];
            w[2] = Ns[a] * Dt[b];
            w[3] = D2s[a] * Nt[b];
            w[4] = Ds[a] * Dt[b];
            w[5] = Ns[a] * D2t[b];
            for (k = 0; k < 6; ++k) {
                S[k][0] += w[k] * P[0];
                S[k][1] += w[k] * P[1];
                S[k][2] += w[k] * P[2];
            }
        }
    /* (u,v) = c0 + s (c1 - c0) + t (c3 - c0): chain rule with J^-1. */
    au = (c[2] - c[0]) * sc;
    av = (c[3] - c[1]) * sc;
    bu = (c[6] - c[0]) * sc;
    bv = (c[7] - c[1]) * sc;
    det = au * bv - av * bu;
    su = bv / det;   /* ds/du */
    sv = -bu / det;  /* ds/dv */
    tu = -av / det;  /* dt/du */
    tv = au / det;   /* dt/dv */
    for (k = 0; k < 3; ++k) {
        out[0 + k] = S[0][k];
        out[3 + k] = S[1][k] * su + S[2][k] * tu;
        out[6 + k] = S[1][k] * sv + S[2][k] * tv;
        out[9 + k] = S[3][k] * su * su + 2.0 * S[4][k] * su * tu +
                     S[5][k] * tu * tu;
        out[12 + k] = S[3][k] * su * sv + S[4][k] * (su * tv + tu * sv) +
                      S[5][k] * tu * tv;
        out[15 + k] = S[3][k] * sv * sv + 2.0 * S[4][k] * sv * tv +
                      S[5][k] * tv * tv;
    }
    if (pu) *pu = c[0] * sc + s * au + t * bu;
    if (pv) *pv = c[1] * sc + s * av + t * bv;
    return 1;
}

static int build_index(bf_mesh *m)
{
    int f, p, total = 0;
    m->ix_ofs = (int *)malloc(sizeof(int) * (size_t)(m->ptex_count + 1));
    m->ix_res = (int *)calloc((size_t)(m->ptex_count > 0 ? m->ptex_count : 1),
                              sizeof(int));
    if (!m->ix_ofs || !m->ix_res) return -1;
    for (f = 0; f < m->nf; ++f) {
        const int *c = m->fuv + 8 * f;
        int size = abs(c[2] - c[0]) + abs(c[3] - c[1]);
        int res;
        if (m->fngon[f] || size <= 0) return -1;
        res = BF_UV_ONE / size;
        p = m->fptex[f];
        if (m->ix_res[p] && m->ix_res[p] != res) return -1;
        m->ix_res[p] = res;
    }
    for (p = 0; p < m->ptex_count; ++p) {
        m->ix_ofs[p] = total;
        total += m->ix_res[p] * m->ix_res[p];
    }
    m->ix_ofs[m->ptex_count] = total;
    if (total != m->nf) return -1;
    m->ix_face = (int *)malloc(sizeof(int) * (size_t)(total > 0 ? total : 1));
    if (!m->ix_face) return -1;
    for (f = 0; f < m->nf; ++f) {
        const int *c = m->fuv + 8 * f;
        int umin = c[0], vmin = c[1], i, res, size;
        for (i = 1; i < 4; ++i) {
            if (c[2 * i] < umin) umin = c[2 * i];
            if (c[2 * i + 1] < vmin) vmin = c[2 * i + 1];
        }
        p = m->fptex[f];
        res = m->ix_res[p];
        size = BF_UV_ONE / res;
        m->ix_face[m->ix_ofs[p] + (vmin / size) * res + umin / size] = f;
    }
    return 0;
}

int bf_eval(bf_mesh *m, int paper, int ptex, double u, double v,
            double out[18])
{
    int res, iu, iv, du, dv;
    const double sc = 1.0 / (double)BF_UV_ONE;
    if (!m->ix_face && build_index(m)) return 0;
    if (ptex < 0 || ptex >= m->ptex_count) return 0;
    res = m->ix_res[ptex];
    iu = (int)floor(u * res);
    iv = (int)floor(v * res);
    /* On a cell boundary, any exact face containing the point will do (the
     * surface is C2 there); try the cells on both sides. */
    for (dv = 0; dv >= -1; --dv)
        for (du = 0; du >= -1; --du) {
            int cu = iu + du, cv = iv + dv, f;
            const int *c;
            double au, av, bu, bv, det, s, t, x, y;
            if (cu < 0 || cv < 0 || cu >= res || cv >= res) continue;
            f = m->ix_face[m->ix_ofs[ptex] + cv * res + cu];
            c = m->fuv + 8 * f;
            au = (c[2] - c[0]) * sc;
            av = (c[3] - c[1]) * sc;
            bu = (c[6] - c[0]) * sc;
            bv = (c[7] - c[1]) * sc;
            det = au * bv - av * bu;
            x = u - c[0] * sc;
            y = v - c[1] * sc;
            s = (bv * x - bu * y) / det;
            t = (-av * x + au * y) / det;
            if (s < -1e-12 || s > 1 + 1e-12 || t < -1e-12 || t > 1 + 1e-12)
                continue;
            s = s < 0 ? 0 : (s > 1 ? 1 : s);
            t = t < 0 ? 0 : (t > 1 ? 1 : t);
            if (bf_eval_face(m, paper, f, s, t, out, NULL, NULL)) return 1;
        }
    return 0;
}

/* ------------------------------------------------------------------------ */
/* Closed-form spectrum (docs/scheme.md §5) and the default delta (docs/scheme.md §8). */

static void quad_roots(double tr, double det, double *hi, double *lo)
{
    double disc = tr * tr - 4.0 * det, r;
    if (disc < 0) disc = 0; /* docs/scheme.md §5: >= 0 analytically */
    r = sqrt(disc);
    *hi = (tr + r) / 2.0;
    *lo = (tr - r) / 2.0;
}

double bf_growth_ratio(int n, double delta, int *c1)
{
    double l1 = 0, mu = 1.0 / 8.0, hi, lo;  /* I block: 1/8 is its largest */
    int w;
    quad_roots(0.75 - 7.0 / (4.0 * n), 1.0 / 16.0 - 3.0 / (16.0 * n), &hi, &lo);
    if (fabs(hi) > mu) mu = fabs(hi);
    if (fabs(lo) > mu) mu = fabs(lo);
    for (w = 1; w < n; ++w) {
        double c = cos(2.0 * PI_D * w / n);
        double s = delta + (1.0 - delta) * c;
        quad_roots(0.25 + s * (3.0 + c) / 8.0, s / 16.0, &hi, &lo);
        if (w == 1 || w == n - 1) {
            l1 = hi;
            if (fabs(lo) > mu) mu = fabs(lo);
        } else {
            if (fabs(hi) > mu) mu = fabs(hi);
            if (fabs(lo) > mu) mu = fabs(lo);
        }
    }
    if (c1) *c1 = l1 > mu;
    return mu / (l1 * l1);
}

static double dd_cost(int n, double d)
{
    int c1;
    double r = bf_growth_ratio(n, d, &c1);
    return c1 ? fabs(r - 1.0) : HUGE_VAL;
}

double bf_default_delta(int n)
{
    const int grid = 4000;
    int i, best = -1;
    double bestc = HUGE_VAL, lo, hi, x1, x2, f1, f2;
    const double g = 0.6180339887498949;
    if (n == 4) return 1.0;
    for (i = 0; i <= grid; ++i) {
        double c = dd_cost(n, (double)i / grid);
        if (c < bestc) {
            bestc = c;
            best = i;
        }
    }
    if (best < 0) return -1.0;
    lo = best > 0 ? (double)(best - 1) / grid : 0.0;
    hi = best < grid ? (double)(best + 1) / grid : 1.0;
    x1 = hi - g * (hi - lo);
    x2 = lo + g * (hi - lo);
    f1 = dd_cost(n, x1);
    f2 = dd_cost(n, x2);
    for (i = 0; i < 200 && hi - lo > 1e-15; ++i) {
        if (f1 <= f2) {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - g * (hi - lo);
            f1 = dd_cost(n, x1);
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + g * (hi - lo);
            f2 = dd_cost(n, x2);
        }
    }
    /* The boundary values may be the minimum (n >= 32: delta = 0). */
    {
        double xm = (lo + hi) / 2, fm = dd_cost(n, xm);
        if (best == 0 && dd_cost(n, 0.0) <= fm) return 0.0;
        if (best == grid && dd_cost(n, 1.0) <= fm) return 1.0;
        return xm;
    }
}

/* ------------------------------------------------------------------------ */
/* The tuned rule's parameters (docs/tuned.md "Parameters (closed form)"). */

/* The root in (0.36, 0.5) of 5 l^3 - l^2 - l + 1/4: bisection, then Newton,
 * in long double. */
static double tuned_cubic_root(void)
{
    long double lo = 0.36L, hi = 0.5L, x;
    int i;
    for (i = 0; i < 200; ++i) {
        long double mid = (lo + hi) / 2, f = ((5 * mid - 1) * mid - 1) * mid + 0.25L;
        if (f < 0) lo = mid; else hi = mid;
        if (hi - lo < 1e-19L) break;
    }
    x = (lo + hi) / 2;
    for (i = 0; i < 3; ++i) {
        long double f = ((5 * x - 1) * x - 1) * x + 0.25L;
        long double df = (15 * x - 2) * x - 1;
        x -= f / df;
    }
    return (double)x;
}

int bf_tuned_params(int n, bf_tuned *out)
{
    double L, t, disc, mup, mum, c1, c2;
    if (n < 3 || n == 4 || n > BF_MAX_VALENCE) return -1;
    if (n == 3) {
        out->lambda1 = tuned_cubic_root();
        out->kappa = 16.0 * out->lambda1 * out->lambda1 * out->lambda1;
        out->sigma = out->kappa; /* omega = 2 is omega = -1 */
        L = out->lambda1 * out->lambda1;
    } else {
        c1 = cos(2.0 * PI_D / n);
        c2 = cos(4.0 * PI_D / n);
        out->kappa = 1.0;
        out->lambda1 = (5.0 + c1 + sqrt((5.0 + c1) * (5.0 + c1) - 16.0)) / 16.0;
        L = out->lambda1 * out->lambda1;
        out->sigma = 16.0 * L * (L - 0.25) / (2.0 * L * (3.0 + c2) - 1.0);
    }
    /* mu_minus, the small CC omega = 0 eigenvalue, from the product of the
     * roots (no cancellation; 0 for n = 3) */
    t = 0.75 - 7.0 / (4.0 * n);
    disc = t * t - (1.0 - 3.0 / n) / 4.0;
    mup = (t + sqrt(disc)) / 2.0;
    mum = ((1.0 - 3.0 / n) / 16.0) / mup;
    out->alpha = 0.25 + L + mum;
    out->beta = (1.0 - 16.0 * L * mum) / 2.0;
    out->gamma = 0.25 - L - mum + 8.0 * L * mum;
    return 0;
}

void bf_tuned_table(bf_tuned tab[BF_MAX_VALENCE + 1])
{
    int n;
    memset(tab, 0, sizeof(bf_tuned) * (BF_MAX_VALENCE + 1));
    for (n = 3; n <= BF_MAX_VALENCE; ++n)
        if (n != 4) bf_tuned_params(n, &tab[n]);
}

void bf_tuned_block(int n, const bf_tuned *t, double M[3][3], double *cup,
                    double *mu_minus, double left[3])
{
    double tt = 0.75 - 7.0 / (4.0 * n), disc = tt * tt - (1.0 - 3.0 / n) / 4.0;
    double l0 = 1.0, l1, l2, s;
    M[0][0] = t->alpha;
    M[0][1] = t->beta;
    M[0][2] = t->gamma;
    M[1][0] = 3.0 / 8;
    M[1][1] = 0.5;
    M[1][2] = 1.0 / 8;
    M[2][0] = 0.25;
    M[2][1] = 0.5;
    M[2][2] = 0.25;
    if (cup) *cup = t->lambda1 * t->lambda1;
    if (mu_minus) *mu_minus = ((1.0 - 3.0 / n) / 16.0) / ((tt + sqrt(disc)) / 2.0);
    /* l M = l: column 2 gives l1 = 6 l2 - 8 gamma l0, column 1 then
     * l2 = (2/5)(beta + 4 gamma) l0 (column 0 follows from the row sums) */
    l2 = 0.4 * (t->beta + 4.0 * t->gamma) * l0;
    l1 = 6.0 * l2 - 8.0 * t->gamma * l0;
    s = l0 + l1 + l2;
    left[0] = l0 / s;
    left[1] = l1 / s;
    left[2] = l2 / s;
}

void bf_tuned_limit_point(const bf_mesh *m, int v, const bf_tuned *t,
                          double out[3])
{
    double se[3] = {0, 0, 0}, sf[3] = {0, 0, 0}, M[3][3], l[3];
    const double *V = m->pos + 3 * v;
    int h = m->vhe[v], k, n = m->valence[v];
    bf_tuned_block(n, t, M, NULL, NULL, l);
    do {
        int e = next_he(m, h);
        add3(se, m->pos + 3 * m->hvert[e]);
        add3(sf, m->pos + 3 * m->hvert[next_he(m, e)]);
        h = rot_he(m, h);
    } while (h != m->vhe[v]);
    for (k = 0; k < 3; ++k)
        out[k] = l[0] * V[k] + l[1] * se[k] / n + l[2] * sf[k] / n;
}

/* ------------------------------------------------------------------------ */
/* Minimal OBJ reader. */

static int push_int(int **a, int *n, int *cap, int x)
{
    if (*n == *cap) {
        int nc = *cap ? 2 * *cap : 64;
        int *p = (int *)realloc(*a, sizeof(int) * (size_t)nc);
        if (!p) return -1;
        *a = p;
        *cap = nc;
    }
    (*a)[(*n)++] = x;
    return 0;
}

int bf_obj_load(const char *path, int *nv_out, double **pos_out, int *nf_out,
                int **sizes_out, int **verts_out, char *err, size_t errlen)
{
    FILE *fp = fopen(path, "r");
    char line[4096];
    double *pos = NULL;
    int nv = 0, vcap = 0, nf = 0, fcap = 0, ni = 0, icap = 0, lineno = 0;
    int *sizes = NULL, *verts = NULL;
    if (!fp) {
        set_err(err, errlen, "cannot open file%.0d%.0d", 0, 0);
        return -1;
    }
    while (fgets(line, sizeof line, fp)) {
        char *p = line;
        ++lineno;
        while (*p == ' ' || *p == '\t') ++p;
        if (p[0] == 'v' && (p[1] == ' ' || p[1] == '\t')) {
            double x, y, z;
            if (sscanf(p + 2, "%lf %lf %lf", &x, &y, &z) != 3) {
                set_err(err, errlen, "line %d: bad vertex%.0d", lineno, 0);
                goto fail;
            }
            if (nv == vcap) {
                int nc = vcap ? 2 * vcap : 64;
                double *q = (double *)realloc(pos, sizeof(double) * 3 * (size_t)nc);
                if (!q) goto fail;
                pos = q;
                vcap = nc;
            }
            pos[3 * nv] = x;
            pos[3 * nv + 1] = y;
            pos[3 * nv + 2] = z;
            ++nv;
        } else if (p[0] == 'f' && (p[1] == ' ' || p[1] == '\t')) {
            int count = 0;
            p += 2;
            for (;;) {
                char *end;
                long idx;
                while (*p == ' ' || *p == '\t') ++p;
                if (*p == '\0' || *p == '\n' || *p == '\r' || *p == '#') break;
                idx = strtol(p, &end, 10);
                if (end == p || idx == 0) {
                    set_err(err, errlen, "line %d: bad face index%.0d", lineno, 0);
                    goto fail;
                }
                idx = idx < 0 ? nv + idx : idx - 1;
                if (idx < 0 || idx >= nv) {
                    set_err(err, errlen, "line %d: face index %d out of range",
                            lineno, (int)idx);
                    goto fail;
                }
                if (push_int(&verts, &ni, &icap, (int)idx)) goto fail;
                ++count;
                p = end;
                while (*p && !isspace((unsigned char)*p)) ++p; /* /vt/vn */
            }
            if (push_int(&sizes, &nf, &fcap, count)) goto fail;
        }
    }
    fclose(fp);
    *nv_out = nv;
    *pos_out = pos;
    *nf_out = nf;
    *sizes_out = sizes;
    *verts_out = verts;
    return 0;
fail:
    fclose(fp);
    free(pos);
    free(sizes);
    free(verts);
    return -1;
}
