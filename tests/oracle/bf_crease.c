/* Brute-force crease oracle (see bf_crease.h and docs/creases.md). Written
 * from the Sdc rules as stated in docs/creases.md, not from lib/. */
#include "bf_crease.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int bc_debug_flags = 0;

static size_t atl1(int n) { return (size_t)(n > 0 ? n : 1); }

static void set_err(char *err, size_t errlen, const char *msg, int a, int b)
{
    if (err && errlen) snprintf(err, errlen, msg, a, b);
}

void bc_mesh_free(bc_mesh *m)
{
    free(m->pos);
    free(m->fofs);
    free(m->fv);
    free(m->fe);
    free(m->ev);
    free(m->ef);
    free(m->enf);
    free(m->veofs);
    free(m->ve);
    free(m->vfofs);
    free(m->vf);
    free(m->esharp);
    free(m->vsharp);
    memset(m, 0, sizeof *m);
}

/* Arrays for nv vertices, nf faces with nc corners, ne edges (the
 * adjacency arrays are made by complete()). */
static int alloc_mesh(bc_mesh *m, int nv, int nf, int nc, int ne)
{
    memset(m, 0, sizeof *m);
    m->nv = nv;
    m->nf = nf;
    m->ne = ne;
    m->pos = (double *)malloc(sizeof(double) * 3 * atl1(nv));
    m->fofs = (int *)malloc(sizeof(int) * (size_t)(nf + 1));
    m->fv = (int *)malloc(sizeof(int) * atl1(nc));
    m->fe = (int *)malloc(sizeof(int) * atl1(nc));
    m->ev = (int *)malloc(sizeof(int) * 2 * atl1(ne));
    m->esharp = (float *)calloc(atl1(ne), sizeof(float));
    m->vsharp = (float *)calloc(atl1(nv), sizeof(float));
    if (!m->pos || !m->fofs || !m->fv || !m->fe || !m->ev || !m->esharp || !m->vsharp) {
        bc_mesh_free(m);
        return -1;
    }
    return 0;
}

/* Edge-face, vertex-edge and vertex-face relations from fv, fe, ev. */
static int complete(bc_mesh *m)
{
    int nc = m->fofs[m->nf], f, i, e, v;
    int *fill;
    m->ef = (int *)malloc(sizeof(int) * 2 * atl1(m->ne));
    m->enf = (int *)calloc(atl1(m->ne), sizeof(int));
    m->veofs = (int *)calloc((size_t)m->nv + 1, sizeof(int));
    m->ve = (int *)malloc(sizeof(int) * 2 * atl1(m->ne));
    m->vfofs = (int *)calloc((size_t)m->nv + 1, sizeof(int));
    m->vf = (int *)malloc(sizeof(int) * atl1(nc));
    fill = (int *)malloc(sizeof(int) * atl1(m->nv));
    if (!m->ef || !m->enf || !m->veofs || !m->ve || !m->vfofs || !m->vf || !fill) {
        free(fill);
        return -1;
    }
    for (e = 0; e < 2 * m->ne; ++e) m->ef[e] = -1;
    for (f = 0; f < m->nf; ++f)
        for (i = m->fofs[f]; i < m->fofs[f + 1]; ++i) {
            e = m->fe[i];
            if (m->enf[e] < 2) m->ef[2 * e + m->enf[e]] = f;
            ++m->enf[e];
            ++m->vfofs[m->fv[i] + 1];
        }
    for (e = 0; e < m->ne; ++e) {
        ++m->veofs[m->ev[2 * e] + 1];
        ++m->veofs[m->ev[2 * e + 1] + 1];
    }
    for (v = 0; v < m->nv; ++v) {
        m->veofs[v + 1] += m->veofs[v];
        m->vfofs[v + 1] += m->vfofs[v];
    }
    for (v = 0; v < m->nv; ++v) fill[v] = m->veofs[v];
    for (e = 0; e < m->ne; ++e) {
        m->ve[fill[m->ev[2 * e]]++] = e;
        m->ve[fill[m->ev[2 * e + 1]]++] = e;
    }
    for (v = 0; v < m->nv; ++v) fill[v] = m->vfofs[v];
    for (f = 0; f < m->nf; ++f)
        for (i = m->fofs[f]; i < m->fofs[f + 1]; ++i) m->vf[fill[m->fv[i]]++] = f;
    free(fill);
    return 0;
}

static int other_end(const bc_mesh *m, int e, int v)
{
    return m->ev[2 * e] == v ? m->ev[2 * e + 1] : m->ev[2 * e];
}

int bc_find_edge(const bc_mesh *m, int a, int b)
{
    int i;
    if (a < 0 || a >= m->nv || b < 0 || b >= m->nv) return -1;
    for (i = m->veofs[a]; i < m->veofs[a + 1]; ++i)
        if (other_end(m, m->ve[i], a) == b) return m->ve[i];
    return -1;
}

typedef struct edge_rec { int lo, hi, c; } edge_rec;

static int cmp_edge(const void *pa, const void *pb)
{
    const edge_rec *a = (const edge_rec *)pa, *b = (const edge_rec *)pb;
    if (a->lo != b->lo) return a->lo < b->lo ? -1 : 1;
    if (a->hi != b->hi) return a->hi < b->hi ? -1 : 1;
    return a->c < b->c ? -1 : (a->c > b->c);
}

/* Corner index (in fv) of vertex v in face f. */
static int corner_of(const bc_mesh *m, int f, int v)
{
    int i;
    for (i = m->fofs[f]; i < m->fofs[f + 1]; ++i)
        if (m->fv[i] == v) return i;
    return -1;
}

static int next_corner(const bc_mesh *m, int f, int i) { return i + 1 < m->fofs[f + 1] ? i + 1 : m->fofs[f]; }
static int prev_corner(const bc_mesh *m, int f, int i) { return i > m->fofs[f] ? i - 1 : m->fofs[f + 1] - 1; }

/* Faces reached from face f0 around v by crossing edges at v (one fan). */
static int fan_size(const bc_mesh *m, int v, int f0)
{
    int count = 1, dir, nfv = m->vfofs[v + 1] - m->vfofs[v];
    for (dir = 0; dir < 2; ++dir) {
        int f = f0;
        for (;;) {
            int c = corner_of(m, f, v);
            int e = dir == 0 ? m->fe[c] : m->fe[prev_corner(m, f, c)];
            int g;
            if (m->enf[e] != 2) break;
            g = m->ef[2 * e] == f ? m->ef[2 * e + 1] : m->ef[2 * e];
            if (g == f0) return count; /* closed fan */
            f = g;
            if (++count > nfv) return count;
        }
    }
    return count;
}

/* Orders the edges (and faces) around every used vertex counterclockwise,
 * as OpenSubdiv does: an interior vertex starts with its lowest-numbered face
 * and that face's edge leaving the vertex; a boundary vertex starts with the
 * boundary edge leaving it; each next edge is the current face's edge
 * arriving at the vertex, and the next face lies across it. Only the order
 * of float sums of 3 or more sharpness values depends on it. Needs manifold
 * fans (checked before). */
static void order_fans(bc_mesh *m)
{
    int v;
    for (v = 0; v < m->nv; ++v) {
        int nfv = m->vfofs[v + 1] - m->vfofs[v], nev = m->veofs[v + 1] - m->veofs[v];
        int f = -1, c = -1, i, ne_done, nf_done;
        int *E = m->ve + m->veofs[v], *F = m->vf + m->vfofs[v];
        if (nfv == 0) continue;
        if (nev == nfv) {
            f = F[0];
            for (i = 1; i < nfv; ++i)
                if (F[i] < f) f = F[i];
            c = corner_of(m, f, v);
        } else {
            for (i = 0; i < nev; ++i) {
                int e = E[i], g = m->ef[2 * e];
                if (m->enf[e] != 1) continue;
                c = corner_of(m, g, v);
                if (m->fe[c] == e) {
                    f = g;
                    break;
                }
            }
        }
        E[0] = m->fe[c];
        F[0] = f;
        ne_done = nf_done = 1;
        while (ne_done < nev) {
            int e = m->fe[prev_corner(m, f, c)];
            E[ne_done++] = e;
            if (nf_done < nfv) {
                f = m->ef[2 * e] == f ? m->ef[2 * e + 1] : m->ef[2 * e];
                c = corner_of(m, f, v);
                F[nf_done++] = f;
            }
        }
    }
}

int bc_mesh_build(bc_mesh *m, int nv, const double *pos, int nf, const int *sizes,
                  const int *verts, int ncreases, const int *cverts, const float *csharp,
                  int ncorners, const int *corners, const float *csharpv, int mode,
                  int method, unsigned *problems, char *err, size_t errlen)
{
    int f, i, j, nc = 0, ne = 0, v;
    unsigned bad = 0;
    edge_rec *er;
    if (problems) *problems = 0;
    if (err && errlen) err[0] = '\0';
    memset(m, 0, sizeof *m);
    for (f = 0; f < nf; ++f) {
        if (sizes[f] < 3) {
            set_err(err, errlen, "face %d has %d vertices", f, sizes[f]);
            if (problems) *problems = BC_BAD_FACE_SIZE;
            return -1;
        }
        nc += sizes[f];
    }
    for (i = 0; i < nc; ++i)
        if (verts[i] < 0 || verts[i] >= nv) {
            set_err(err, errlen, "vertex index %d out of range (corner %d)", verts[i], i);
            if (problems) *problems = BC_BAD_INDEX;
            return -1;
        }
    er = (edge_rec *)malloc(sizeof(edge_rec) * atl1(nc));
    if (!er) return -1;
    for (f = 0, i = 0; f < nf; ++f) {
        int k;
        for (k = 0; k < sizes[f]; ++k, ++i) {
            int a = verts[i], b = verts[i - k + (k + 1) % sizes[f]];
            for (j = i - k; j < i; ++j)
                if (verts[j] == a) {
                    set_err(err, errlen, "face %d repeats vertex %d", f, a);
                    if (problems) *problems = BC_BAD_REPEATED;
                    free(er);
                    return -1;
                }
            er[i].lo = a < b ? a : b;
            er[i].hi = a < b ? b : a;
            er[i].c = i;
        }
    }
    qsort(er, (size_t)nc, sizeof *er, cmp_edge);
    for (i = 0; i < nc;) {
        j = i;
        while (j < nc && er[j].lo == er[i].lo && er[j].hi == er[i].hi) ++j;
        ++ne;
        i = j;
    }
    if (alloc_mesh(m, nv, nf, nc, ne)) {
        free(er);
        return -1;
    }
    m->mode = mode;
    m->method = method;
    memcpy(m->pos, pos, sizeof(double) * 3 * (size_t)nv);
    for (f = 0, i = 0; f < nf; ++f) {
        m->fofs[f] = i;
        i += sizes[f];
    }
    m->fofs[nf] = nc;
    memcpy(m->fv, verts, sizeof(int) * (size_t)nc);
    ne = 0;
    for (i = 0; i < nc;) {
        j = i;
        while (j < nc && er[j].lo == er[i].lo && er[j].hi == er[i].hi) ++j;
        if (j - i > 2) {
            if (!(bad & (BC_BAD_NM_EDGE | BC_BAD_ORIENT)))
                set_err(err, errlen, "non-manifold edge %d-%d", er[i].lo, er[i].hi);
            bad |= BC_BAD_NM_EDGE;
        } else if (j - i == 2 && verts[er[i].c] == verts[er[i + 1].c]) {
            if (!(bad & (BC_BAD_NM_EDGE | BC_BAD_ORIENT)))
                set_err(err, errlen, "inconsistent orientation at edge %d-%d", er[i].lo, er[i].hi);
            bad |= BC_BAD_ORIENT;
        }
        m->ev[2 * ne] = er[i].lo;
        m->ev[2 * ne + 1] = er[i].hi;
        for (; i < j; ++i) m->fe[er[i].c] = ne;
        ++ne;
    }
    free(er);
    if (bad) {
        if (problems) *problems = bad;
        bc_mesh_free(m);
        return -1;
    }
    if (complete(m)) {
        bc_mesh_free(m);
        return -1;
    }
    /* one fan per vertex; no interior vertex of 2 faces */
    for (v = 0; v < nv; ++v) {
        int nfv = m->vfofs[v + 1] - m->vfofs[v], nev = m->veofs[v + 1] - m->veofs[v], nb = 0;
        if (nfv == 0) {
            bad |= BC_BAD_UNUSED;
            continue;
        }
        for (i = m->veofs[v]; i < m->veofs[v + 1]; ++i) nb += m->enf[m->ve[i]] == 1;
        if (fan_size(m, v, m->vf[m->vfofs[v]]) != nfv || !((nb == 0 && nev == nfv) || (nb == 2 && nev == nfv + 1))) {
            if (!(bad & BC_BAD_NM_VERTEX)) set_err(err, errlen, "non-manifold vertex %d", v, 0);
            bad |= BC_BAD_NM_VERTEX;
        } else if (nb == 0 && nfv == 2) {
            if (!(bad & BC_BAD_VALENCE2)) set_err(err, errlen, "interior vertex %d has 2 faces", v, 0);
            bad |= BC_BAD_VALENCE2;
        }
    }
    if (bad & (BC_BAD_NM_VERTEX | BC_BAD_VALENCE2)) {
        if (problems) *problems = bad;
        bc_mesh_free(m);
        return -1;
    }
    order_fans(m);
    /* tags (a later tag replaces an earlier one), then the boundary rules */
    for (i = 0; i < ncreases; ++i) {
        int e = bc_find_edge(m, cverts[2 * i], cverts[2 * i + 1]);
        if (e < 0) {
            if (!(bad & BC_BAD_NO_EDGE))
                set_err(err, errlen, "crease tag %d-%d is no edge", cverts[2 * i], cverts[2 * i + 1]);
            bad |= BC_BAD_NO_EDGE;
            continue;
        }
        m->esharp[e] = csharp[i];
    }
    for (i = 0; i < ncorners; ++i) {
        if (corners[i] < 0 || corners[i] >= nv) {
            set_err(err, errlen, "corner tag: vertex %d out of range", corners[i], 0);
            if (problems) *problems = bad | BC_BAD_INDEX;
            bc_mesh_free(m);
            return -1;
        }
        m->vsharp[corners[i]] = csharpv[i];
    }
    for (i = 0; i < ne; ++i)
        if (m->enf[i] == 1) m->esharp[i] = BC_INFINITE;
    if (mode == BC_EDGE_AND_CORNER)
        for (v = 0; v < nv; ++v)
            if (m->vfofs[v + 1] - m->vfofs[v] == 1 && m->veofs[v + 1] - m->veofs[v] == 2)
                m->vsharp[v] = BC_INFINITE;
    if (problems) *problems = bad;
    return 0;
}

/* ---- sharpness ---- */

static int is_semi(float s) { return s > 0.0f && s < BC_INFINITE; }

/* Uniform rule: smooth stays smooth, infinite stays infinite (10), a
 * semi-sharp value loses 1 (to 0 at most). */
static float decrement(float s)
{
    if (s <= 0.0f) return 0.0f;
    if (s >= BC_INFINITE) return BC_INFINITE;
    if (s > 1.0f) return s - 1.0f;
    return 0.0f;
}

/* Sharpness of the half of edge e (sharpness s) at its end vertex v. */
static float child_edge_sharpness(const bc_mesh *m, int v, float s)
{
    int n = m->veofs[v + 1] - m->veofs[v], i, count = 0;
    float sum = 0.0f, t;
    if (m->method == BC_CREASE_UNIFORM || n < 2) return decrement(s);
    if (s <= 0.0f) return 0.0f;
    if (s >= BC_INFINITE) return BC_INFINITE;
    for (i = m->veofs[v]; i < m->veofs[v + 1]; ++i) {
        float x = m->esharp[m->ve[i]];
        if (is_semi(x)) {
            sum += x;
            ++count;
        }
    }
    t = s;
    if (count > 1) {
        /* one float operation a statement: each assignment rounds to float
         * (C99), also where float arithmetic runs wider (x87) */
        float others = sum - s, a, b;
        others = others / (float)(count - 1);
        a = (bc_debug_flags & 1 ? 0.5f : 0.75f) * s;
        b = (bc_debug_flags & 1 ? 0.5f : 0.25f) * others;
        t = a + b;
    }
    t = t - 1.0f;
    return t > 0.0f ? t : 0.0f;
}

static int rule_of(float vsharp, int nsharp)
{
    if (vsharp > 0.0f || nsharp > 2) return BC_RULE_CORNER;
    if (nsharp == 2) return BC_RULE_CREASE;
    return nsharp == 1 ? BC_RULE_DART : BC_RULE_SMOOTH;
}

int bc_vertex_rule(const bc_mesh *m, int v)
{
    int i, n = 0;
    for (i = m->veofs[v]; i < m->veofs[v + 1]; ++i) n += m->esharp[m->ve[i]] > 0.0f;
    return rule_of(m->vsharp[v], n);
}

int bc_has_semisharp(const bc_mesh *m)
{
    int i;
    for (i = 0; i < m->ne; ++i)
        if (is_semi(m->esharp[i])) return 1;
    for (i = 0; i < m->nv; ++i)
        if (is_semi(m->vsharp[i])) return 1;
    return 0;
}

/* ---- refinement ---- */

static void axpy(double *y, double a, const double *x)
{
    y[0] += a * x[0];
    y[1] += a * x[1];
    y[2] += a * x[2];
}

/* Vertex-point mask of a rule: smooth (also dart), crease (sharp pair from
 * the sharpness values sh[] of v's edges, in ve order) or corner. Adds
 * scale * mask to acc. fpos: the new face points. */
static void vertex_mask(const bc_mesh *m, int v, int rule, const float *sh, const double *fpos,
                        double scale, double *acc)
{
    const double *V = m->pos + 3 * v;
    int i;
    if (rule == BC_RULE_SMOOTH || rule == BC_RULE_DART) {
        int n = m->vfofs[v + 1] - m->vfofs[v];
        double vw = (double)(n - 2) / (double)n, ew = 1.0 / ((double)n * n);
        for (i = m->vfofs[v]; i < m->vfofs[v + 1]; ++i) axpy(acc, scale * ew, fpos + 3 * m->vf[i]);
        for (i = m->veofs[v]; i < m->veofs[v + 1]; ++i)
            axpy(acc, scale * ew, m->pos + 3 * other_end(m, m->ve[i], v));
        axpy(acc, scale * vw, V);
    } else if (rule == BC_RULE_CREASE) {
        int k = 0;
        for (i = m->veofs[v]; i < m->veofs[v + 1]; ++i, ++k)
            if (sh[k] > 0.0f) axpy(acc, scale * 0.125, m->pos + 3 * other_end(m, m->ve[i], v));
        axpy(acc, scale * 0.75, V);
    } else {
        axpy(acc, scale, V);
    }
}

int bc_refine(const bc_mesh *in, bc_mesh *out)
{
    int nf = in->nf, ne = in->ne, nv = in->nv, nc = in->fofs[nf];
    int f, k, e, v, i, maxval = 1;
    float *psh = NULL, *csh = NULL;
    double *fpos;
    if (alloc_mesh(out, nf + ne + nv, nc, 4 * nc, 2 * ne + nc)) return -1;
    out->mode = in->mode;
    out->method = in->method;
    /* topology */
    for (f = 0; f < nf; ++f)
        for (i = in->fofs[f]; i < in->fofs[f + 1]; ++i) {
            int ip = prev_corner(in, f, i), ek = in->fe[i], ep = in->fe[ip], vk = in->fv[i];
            int *cfv = out->fv + 4 * i, *cfe = out->fe + 4 * i;
            out->fofs[i] = 4 * i;
            cfv[0] = nf + ne + vk;
            cfv[1] = nf + ek;
            cfv[2] = f;
            cfv[3] = nf + ep;
            cfe[0] = 2 * ek + (in->ev[2 * ek] == vk ? 0 : 1);
            cfe[1] = 2 * ne + i;
            cfe[2] = 2 * ne + ip;
            cfe[3] = 2 * ep + (in->ev[2 * ep] == vk ? 0 : 1);
            out->ev[2 * (2 * ne + i)] = f;
            out->ev[2 * (2 * ne + i) + 1] = nf + ek;
        }
    out->fofs[nc] = 4 * nc;
    for (e = 0; e < ne; ++e) {
        out->ev[4 * e] = nf + ne + in->ev[2 * e];
        out->ev[4 * e + 1] = nf + e;
        out->ev[4 * e + 2] = nf + e;
        out->ev[4 * e + 3] = nf + ne + in->ev[2 * e + 1];
        out->esharp[2 * e] = child_edge_sharpness(in, in->ev[2 * e], in->esharp[e]);
        out->esharp[2 * e + 1] = child_edge_sharpness(in, in->ev[2 * e + 1], in->esharp[e]);
    }
    for (v = 0; v < nv; ++v) {
        int n = in->veofs[v + 1] - in->veofs[v];
        if (n > maxval) maxval = n;
        out->vsharp[nf + ne + v] = decrement(in->vsharp[v]);
    }
    if (complete(out)) {
        bc_mesh_free(out);
        return -1;
    }
    /* a vertex point's edges in the order of its parent's edges (the halves
     * at it), as OpenSubdiv keeps them; others need no order (at most two
     * of their edges are ever sharp) */
    for (v = 0; v < nv; ++v) {
        int cvv = nf + ne + v, j, n = in->veofs[v + 1] - in->veofs[v];
        if (out->veofs[cvv + 1] - out->veofs[cvv] != n) continue;
        for (j = 0; j < n; ++j) {
            int ej = in->ve[in->veofs[v] + j];
            out->ve[out->veofs[cvv] + j] = 2 * ej + (in->ev[2 * ej] == v ? 0 : 1);
        }
    }
    /* face points */
    fpos = out->pos;
    for (f = 0; f < nf; ++f) {
        double *P = fpos + 3 * f, w = 1.0 / (double)(in->fofs[f + 1] - in->fofs[f]);
        P[0] = P[1] = P[2] = 0.0;
        for (i = in->fofs[f]; i < in->fofs[f + 1]; ++i) axpy(P, w, in->pos + 3 * in->fv[i]);
    }
    /* edge points */
    for (e = 0; e < ne; ++e) {
        double *P = out->pos + 3 * (nf + e);
        const double *A = in->pos + 3 * in->ev[2 * e], *B = in->pos + 3 * in->ev[2 * e + 1];
        float s = in->esharp[e];
        double vw, fw;
        P[0] = P[1] = P[2] = 0.0;
        if (s <= 0.0f) {
            vw = 0.25;
            fw = 0.5 / (double)in->enf[e];
        } else if (out->esharp[2 * e] > 0.0f && out->esharp[2 * e + 1] > 0.0f) {
            vw = 0.5;
            fw = 0.0;
        } else {
            /* crease to smooth: the parent sharpness is the weight of the
             * crease mask (not clamped: with Chaikin, s > 1 can decay) */
            double w = (double)s;
            vw = 0.5 * w + 0.25 * (1.0 - w);
            fw = 0.25 * (1.0 - w);
            if (bc_debug_flags & 2) {
                vw = 0.5;
                fw = 0.0;
            }
        }
        axpy(P, vw, A);
        axpy(P, vw, B);
        if (fw != 0.0)
            for (k = 0; k < in->enf[e] && k < 2; ++k) axpy(P, fw, fpos + 3 * in->ef[2 * e + k]);
    }
    /* vertex points */
    psh = (float *)malloc(sizeof(float) * (size_t)maxval);
    csh = (float *)malloc(sizeof(float) * (size_t)maxval);
    if (!psh || !csh) {
        free(psh);
        free(csh);
        bc_mesh_free(out);
        return -1;
    }
    for (v = 0; v < nv; ++v) {
        double *P = out->pos + 3 * (nf + ne + v);
        int n = in->veofs[v + 1] - in->veofs[v], np = 0, ncs = 0, prule, crule, j;
        float pvs = in->vsharp[v], cvs = out->vsharp[nf + ne + v];
        P[0] = P[1] = P[2] = 0.0;
        if (in->vfofs[v + 1] == in->vfofs[v]) {
            memcpy(P, in->pos + 3 * v, 3 * sizeof(double));
            continue;
        }
        for (j = 0; j < n; ++j) {
            int ej = in->ve[in->veofs[v] + j];
            psh[j] = in->esharp[ej];
            csh[j] = out->esharp[2 * ej + (in->ev[2 * ej] == v ? 0 : 1)];
            np += psh[j] > 0.0f;
            ncs += csh[j] > 0.0f;
        }
        prule = rule_of(pvs, np);
        crule = rule_of(cvs, ncs);
        if (prule == BC_RULE_SMOOTH || prule == BC_RULE_DART || prule == crule || (bc_debug_flags & 2)) {
            vertex_mask(in, v, prule, psh, fpos, 1.0, P);
        } else {
            /* fractional weight: the mean of the sharpness values that
             * decay to 0 on this step, at most 1 (float, as in Sdc) */
            int count = 0;
            float sum = 0.0f, fw;
            double w;
            if (pvs > 0.0f && cvs <= 0.0f) {
                count = 1;
                sum = pvs;
            }
            for (j = 0; j < n; ++j) {
                int decays = in->method == BC_CREASE_UNIFORM ? (psh[j] > 0.0f && psh[j] <= 1.0f)
                                                             : (psh[j] > 0.0f && csh[j] <= 0.0f);
                if (decays) {
                    sum += psh[j];
                    ++count;
                }
            }
            fw = count ? sum / (float)count : 0.0f;
            if (fw > 1.0f) fw = 1.0f;
            w = (double)fw;
            vertex_mask(in, v, prule, psh, fpos, w, P);
            vertex_mask(in, v, crule, csh, fpos, 1.0 - w, P);
        }
    }
    free(psh);
    free(csh);
    return 0;
}

/* ---- limit ---- */

int bc_limit(const bc_mesh *m, double *out)
{
    int v, f, i;
    for (f = 0; f < m->nf; ++f)
        if (m->fofs[f + 1] - m->fofs[f] != 4) return -1;
    if (bc_has_semisharp(m)) return -1;
    for (v = 0; v < m->nv; ++v) {
        double *P = out + 3 * v;
        const double *V = m->pos + 3 * v;
        int rule, n = m->vfofs[v + 1] - m->vfofs[v];
        P[0] = P[1] = P[2] = 0.0;
        if (n == 0) {
            memcpy(P, V, 3 * sizeof(double));
            continue;
        }
        rule = bc_vertex_rule(m, v);
        if (rule == BC_RULE_CORNER) {
            memcpy(P, V, 3 * sizeof(double));
        } else if (rule == BC_RULE_CREASE) {
            for (i = m->veofs[v]; i < m->veofs[v + 1]; ++i)
                if (m->esharp[m->ve[i]] > 0.0f) axpy(P, 1.0 / 6.0, m->pos + 3 * other_end(m, m->ve[i], v));
            axpy(P, 2.0 / 3.0, V);
        } else {
            /* smooth or dart: interior, n faces and n edges */
            double fw, ew, vw;
            if (n != m->veofs[v + 1] - m->veofs[v] || n < 3) return -1;
            fw = 1.0 / ((double)n * (n + 5.0));
            ew = 4.0 * fw;
            vw = (double)n / (n + 5.0);
            for (i = m->vfofs[v]; i < m->vfofs[v + 1]; ++i) {
                int c = corner_of(m, m->vf[i], v);
                int opp = m->fv[next_corner(m, m->vf[i], next_corner(m, m->vf[i], c))];
                axpy(P, fw, m->pos + 3 * opp);
            }
            for (i = m->veofs[v]; i < m->veofs[v + 1]; ++i)
                axpy(P, ew, m->pos + 3 * other_end(m, m->ve[i], v));
            axpy(P, vw, V);
        }
    }
    return 0;
}
