/* One plain Catmull–Clark step of a whole mesh (any polygons, closed or
 * open), used to isolate extraordinary vertices before patches are formed
 * (docs/scheme.md §1 "In a whole mesh"); boundaries follow OpenSubdiv's rules (edge
 * midpoints, (E + 6V + E)/8, corners fixed). New vertices: vertex points,
 * then edge points, then face points. Child k of a face with corners v_0..v_{N-1} is the quad
 * (v_k, edge(k,k+1), centre, edge(k-1,k)), so it keeps the parent's
 * orientation and its first vertex is the parent's corner k; the ptex
 * bookkeeping follows from that. */
#include "ccs_internal.h"

#include <string.h>

#define A8(x) (((unsigned long long)(x) + 7u) & ~7ull)

/* The arena allocations of ccs__refine below, each rounded to 8 (in 64
 * bits: on a 32-bit target the figure may exceed size_t). */
unsigned long long ccs__refine_bytes(unsigned long long V, unsigned long long E, unsigned long long F,
                                     unsigned long long H, int sharp)
{
    unsigned long long V1 = V + E + F, F1 = H, H1 = 4 * H;
    /* edge ids, pos, vert, face_start, face_of, twin, valence, out_he, vflags, pinfo; hsharp, vsharp */
    return A8(4 * H) + A8(8 * 3 * V1) + A8(4 * H1) + A8(4 * (F1 + 1)) + 2 * A8(4 * H1) + 2 * A8(4 * V1) + A8(V1)
         + A8(sizeof(ccs_ptexinfo) * F1) + (sharp ? A8(4 * H1) + A8(4 * V1) : 0);
}

int ccs__edge_ids(const ccs_hemesh *in, int *edge_of)
{
    int E = 0;
    for (int h = 0; h < in->H; ++h) {
        if (in->twin[h] < 0) edge_of[h] = E++;
        else if (in->twin[h] > h) { edge_of[h] = E; edge_of[in->twin[h]] = E; ++E; }
    }
    return E;
}

void ccs__refine_positions(const ccs_hemesh *in, const int *edge_of, int E, const double *P, double *Q)
{
    int V = in->V, F = in->F, H = in->H;
    double *FP = Q + 3 * (size_t)(V + E), *EP = Q + 3 * (size_t)V;
    /* Face points. */
    for (int f = 0; f < F; ++f) {
        int s = in->face_start[f], n = in->face_start[f + 1] - s;
        double c[3] = {0, 0, 0};
        for (int k = 0; k < n; ++k)
            for (int x = 0; x < 3; ++x) c[x] += P[3 * (size_t)in->vert[s + k] + x];
        for (int x = 0; x < 3; ++x) FP[3 * (size_t)f + x] = c[x] / n;
    }
    /* Edge points: (A + B + Fa + Fb) / 4 with the new face points; the
     * midpoint on the boundary. */
    for (int h = 0; h < H; ++h) {
        int t = in->twin[h];
        const double *pa = P + 3 * (size_t)in->vert[h], *pb = P + 3 * (size_t)ccs__dest(in, h);
        double *e = EP + 3 * (size_t)edge_of[h];
        if (t < 0) {
            for (int x = 0; x < 3; ++x) e[x] = 0.5 * (pa[x] + pb[x]);
        } else if (t > h) {
            const double *fa = FP + 3 * (size_t)in->face_of[h], *fb = FP + 3 * (size_t)in->face_of[t];
            for (int x = 0; x < 3; ++x) e[x] = 0.25 * (pa[x] + pb[x] + fa[x] + fb[x]);
        }
    }
    /* Interior vertex points: ((n-2) V + sum E / n + sum F' / n) / n, F'
     * new (darts too: their n outgoing edges are all their edges);
     * boundary ones (E_prev + 6 V + E_next) / 8; corners stay. */
    memset(Q, 0, sizeof(double) * 3 * (size_t)V);
    for (int h = 0; h < H; ++h) {
        int v = in->vert[h];
        if (in->vflags[v] && !ccs__smooth_dart(in->vflags[v])) continue;
        double w = 1.0 / ((double)in->valence[v] * in->valence[v]);
        const double *pe = P + 3 * (size_t)ccs__dest(in, h), *pf = FP + 3 * (size_t)in->face_of[h];
        for (int x = 0; x < 3; ++x) Q[3 * (size_t)v + x] += w * (pe[x] + pf[x]);
    }
    for (int v = 0; v < V; ++v) {
        int n = in->valence[v];
        double *q = Q + 3 * (size_t)v;
        const double *p = P + 3 * (size_t)v;
        if (in->vflags[v] & CCS_VF_CORNER) {
            for (int x = 0; x < 3; ++x) q[x] = p[x];
        } else if ((in->vflags[v] & CCS_VF_BOUNDARY) && !ccs__smooth_dart(in->vflags[v])) {
            /* Fan from the outgoing boundary half-edge to the incoming one. */
            int h0 = in->out_he[v], h = h0;
            while (in->twin[ccs__prev(in, h)] >= 0) h = in->twin[ccs__prev(in, h)];
            const double *en = P + 3 * (size_t)ccs__dest(in, h0), *ep = P + 3 * (size_t)in->vert[ccs__prev(in, h)];
            for (int x = 0; x < 3; ++x) q[x] = 0.125 * (en[x] + 6.0 * p[x] + ep[x]);
        } else {
            double w = n ? (n - 2.0) / n : 1.0;
            for (int x = 0; x < 3; ++x) q[x] += w * p[x];
        }
    }

}

void ccs__refine_positions_sharp(const ccs_hemesh *in, const float *child_h, const float *child_v,
                                 const int *edge_of, int E, const double *P, double *Q)
{
    ccs__refine_positions(in, edge_of, E, P, Q);
    if (!in->hsharp) return;
    const double *FP = Q + 3 * (size_t)(in->V + E);
    /* Semi-sharp edges: the sharp midpoint blended in. */
    for (int h = 0; h < in->H; ++h) {
        int t = in->twin[h];
        if (t < h || !(in->hsharp[h] > 0.0f)) continue;
        double w = ccs__sharp_edge_weight(in, child_h, h);
        const double *pa = P + 3 * (size_t)in->vert[h], *pb = P + 3 * (size_t)ccs__dest(in, h);
        const double *fa = FP + 3 * (size_t)in->face_of[h], *fb = FP + 3 * (size_t)in->face_of[t];
        double *e = Q + 3 * ((size_t)in->V + (size_t)edge_of[h]);
        for (int x = 0; x < 3; ++x)
            e[x] = w * (0.5 * (pa[x] + pb[x])) + (1.0 - w) * (0.25 * (pa[x] + pb[x] + fa[x] + fb[x]));
    }
    double w[2 * CCS_VALENCE_HARD_CAP + 2];
    int ends[CCS_VALENCE_HARD_CAP + 1], faces[CCS_VALENCE_HARD_CAP];
    for (int v = 0; v < in->V; ++v) {
        int n = ccs__sharp_vertex_mask(in, child_h, child_v, v, w, ends, faces);
        if (n < 0) continue;
        double q[3];
        for (int x = 0; x < 3; ++x) q[x] = w[0] * P[3 * (size_t)v + x];
        for (int j = 0; j <= n; ++j)
            if (w[1 + j] != 0.0)
                for (int x = 0; x < 3; ++x) q[x] += w[1 + j] * P[3 * (size_t)ends[j] + x];
        for (int j = 0; j < n; ++j)
            if (w[2 + n + j] != 0.0)
                for (int x = 0; x < 3; ++x) q[x] += w[2 + n + j] * FP[3 * (size_t)faces[j] + x];
        for (int x = 0; x < 3; ++x) Q[3 * (size_t)v + x] = q[x];
    }
}

ccs_status ccs__refine(const ccs_hemesh *in, const int *ptex_first, ccs_arena *a, ccs_hemesh *out)
{
    int V = in->V, F = in->F, H = in->H;
    int *edge_of = ccs__back(a, sizeof(int) * (size_t)H);
    if (a->failed) return ccs_status_workspace_too_small;
    int E = ccs__edge_ids(in, edge_of);
    int V1 = V + E + F, F1 = H, H1 = 4 * H;
    out->V = V1; out->F = F1; out->H = H1;
    out->dups = 0; out->dup_src = NULL;
    out->twin0 = NULL; out->drop = NULL;
    out->hsharp = out->vsharp = NULL;
    out->mate = in->mate; out->mate_count = in->mate_count; out->chaikin = in->chaikin;
    out->semi_levels = in->semi_levels > 0 ? in->semi_levels - 1 : 0;
    if (in->hsharp) {
        out->hsharp = ccs__back(a, sizeof(float) * (size_t)H1);
        out->vsharp = ccs__back(a, sizeof(float) * (size_t)V1);
    }
    out->pos = in->pos ? ccs__back(a, sizeof(double) * 3 * (size_t)V1) : NULL;
    int *vert = ccs__back(a, sizeof(int) * (size_t)H1);
    out->face_start = ccs__back(a, sizeof(int) * ((size_t)F1 + 1));
    out->face_of = ccs__back(a, sizeof(int) * (size_t)H1);
    out->twin = ccs__back(a, sizeof(int) * (size_t)H1);
    out->valence = ccs__back(a, sizeof(int) * (size_t)V1);
    out->out_he = ccs__back(a, sizeof(int) * (size_t)V1);
    out->vflags = ccs__back(a, (size_t)V1);
    out->pinfo = ccs__back(a, sizeof(ccs_ptexinfo) * (size_t)F1);
    if (a->failed) return ccs_status_workspace_too_small;
    out->vert = vert;
    if (in->hsharp && !ccs__sharp_children(in, out->hsharp, out->vsharp, V1)) out->hsharp = out->vsharp = NULL;
    if (in->pos) ccs__refine_positions_sharp(in, out->hsharp, out->vsharp, edge_of, E, in->pos, out->pos);

    for (int v = 0; v < V1; ++v) { out->valence[v] = 0; out->out_he[v] = -1; out->vflags[v] = 0; }
    for (int v = 0; v < V; ++v) out->vflags[v] = in->vflags[v];
    for (int h = 0; h < H; ++h)
        if (in->twin[h] < 0) out->vflags[V + edge_of[h]] = CCS_VF_BOUNDARY;
    for (int f = 0; f < F; ++f) {
        int s = in->face_start[f], n = in->face_start[f + 1] - s;
        ccs_ptexinfo pi = in->pinfo[f];
        for (int k = 0; k < n; ++k) {
            int cf = s + k, b = 4 * cf;
            int hk = s + k, hp = s + (k + n - 1) % n;
            vert[b + 0] = in->vert[hk];
            vert[b + 1] = V + edge_of[hk];
            vert[b + 2] = V + E + f;
            vert[b + 3] = V + edge_of[hp];
            out->face_start[cf] = b;
            for (int q = 0; q < 4; ++q) {
                out->face_of[b + q] = cf;
                if (out->out_he[vert[b + q]] < 0) out->out_he[vert[b + q]] = b + q;
                out->valence[vert[b + q]]++;
            }
            /* Inside the parent: child k's (edge k -> centre) pairs with
             * child k+1's (centre -> edge k). */
            out->twin[b + 1] = 4 * (s + (k + 1) % n) + 2;
            out->twin[b + 2] = 4 * (s + (k + n - 1) % n) + 1;
            /* Across parent edge k: (v_k -> edge k) pairs with the twin
             * face's child after the twin's corner; across edge k-1:
             * (edge k-1 -> v_k) pairs with the twin face's child at the
             * twin's corner. */
            int t = in->twin[hk];
            if (t >= 0) {
                int g = in->face_of[t], gs = in->face_start[g], gn = in->face_start[g + 1] - gs;
                out->twin[b + 0] = 4 * (gs + (t - gs + 1) % gn) + 3;
            } else {
                out->twin[b + 0] = -1;
            }
            int t2 = in->twin[hp];
            out->twin[b + 3] = t2 >= 0 ? 4 * t2 + 0 : -1;
            ccs_ptexinfo c;
            if (pi.ptex < 0) {
                /* Sub-face k of an n-gon: its own ptex face, origin at corner k. */
                c.ptex = ptex_first[f] + k;
                c.depth = 0; c.r = 0; c.ci = 0; c.cj = 0;
            } else {
                int q = (pi.r + k) & 3;
                c.ptex = pi.ptex;
                c.depth = (unsigned char)(pi.depth + 1);
                c.r = (unsigned char)q;
                c.ci = (unsigned short)(2 * pi.ci + (q == 1 || q == 2));
                c.cj = (unsigned short)(2 * pi.cj + (q == 2 || q == 3));
            }
            out->pinfo[cf] = c;
        }
    }
    out->face_start[F1] = H1;
    /* Boundary vertices start their fan at the outgoing boundary half-edge. */
    for (int h = 0; h < H1; ++h)
        if (out->twin[h] < 0) out->out_he[vert[h]] = h;
    return ccs_status_ok;
}
