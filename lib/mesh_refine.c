/* One plain Catmull–Clark step of a whole closed mesh (any polygons), used
 * to isolate extraordinary vertices before patches are formed (SPEC §1
 * "In a whole mesh"). New vertices: vertex points, then edge points, then
 * face points. Child k of a face with corners v_0..v_{N-1} is the quad
 * (v_k, edge(k,k+1), centre, edge(k-1,k)), so it keeps the parent's
 * orientation and its first vertex is the parent's corner k; the ptex
 * bookkeeping follows from that. */
#include "ccs_internal.h"

#include <string.h>

size_t ccs__refine_bytes(size_t V, size_t E, size_t F, size_t H)
{
    size_t V1 = V + E + F, F1 = H, H1 = 4 * H;
    return 8 * 3 * V1 + 4 * (F1 + 1) + 4 * H1 * 3 + 4 * V1 * 2 + sizeof(ccs_ptexinfo) * F1
         + 4 * H /* edge ids */ + 8 * 8;
}

ccs_status ccs__refine(const ccs_hemesh *in, const int *ptex_first, ccs_arena *a, ccs_hemesh *out)
{
    int V = in->V, F = in->F, H = in->H;
    int *edge_of = ccs__back(a, sizeof(int) * (size_t)H);
    if (a->failed) return ccs_status_workspace_too_small;
    int E = 0;
    for (int h = 0; h < H; ++h)
        if (in->twin[h] > h) { edge_of[h] = E; edge_of[in->twin[h]] = E; ++E; }
    int V1 = V + E + F, F1 = H, H1 = 4 * H;
    out->V = V1; out->F = F1; out->H = H1;
    out->pos = ccs__back(a, sizeof(double) * 3 * (size_t)V1);
    int *vert = ccs__back(a, sizeof(int) * (size_t)H1);
    out->face_start = ccs__back(a, sizeof(int) * ((size_t)F1 + 1));
    out->face_of = ccs__back(a, sizeof(int) * (size_t)H1);
    out->twin = ccs__back(a, sizeof(int) * (size_t)H1);
    out->valence = ccs__back(a, sizeof(int) * (size_t)V1);
    out->out_he = ccs__back(a, sizeof(int) * (size_t)V1);
    out->pinfo = ccs__back(a, sizeof(ccs_ptexinfo) * (size_t)F1);
    if (a->failed) return ccs_status_workspace_too_small;
    out->vert = vert;

    const double *P = in->pos;
    double *Q = out->pos, *FP = Q + 3 * (size_t)(V + E), *EP = Q + 3 * (size_t)V;
    /* Face points. */
    for (int f = 0; f < F; ++f) {
        int s = in->face_start[f], n = in->face_start[f + 1] - s;
        double c[3] = {0, 0, 0};
        for (int k = 0; k < n; ++k)
            for (int x = 0; x < 3; ++x) c[x] += P[3 * (size_t)in->vert[s + k] + x];
        for (int x = 0; x < 3; ++x) FP[3 * (size_t)f + x] = c[x] / n;
    }
    /* Edge points: (A + B + Fa + Fb) / 4 with the new face points. */
    for (int h = 0; h < H; ++h) {
        int t = in->twin[h];
        if (t < h) continue;
        const double *pa = P + 3 * (size_t)in->vert[h], *pb = P + 3 * (size_t)in->vert[t];
        const double *fa = FP + 3 * (size_t)in->face_of[h], *fb = FP + 3 * (size_t)in->face_of[t];
        for (int x = 0; x < 3; ++x) EP[3 * (size_t)edge_of[h] + x] = 0.25 * (pa[x] + pb[x] + fa[x] + fb[x]);
    }
    /* Vertex points: ((n-2) V + sum E / n + sum F' / n) / n, F' new. */
    memset(Q, 0, sizeof(double) * 3 * (size_t)V);
    for (int h = 0; h < H; ++h) {
        int v = in->vert[h];
        double w = 1.0 / ((double)in->valence[v] * in->valence[v]);
        const double *pe = P + 3 * (size_t)ccs__dest(in, h), *pf = FP + 3 * (size_t)in->face_of[h];
        for (int x = 0; x < 3; ++x) Q[3 * (size_t)v + x] += w * (pe[x] + pf[x]);
    }
    for (int v = 0; v < V; ++v) {
        int n = in->valence[v];
        double w = n ? (n - 2.0) / n : 1.0;
        for (int x = 0; x < 3; ++x) Q[3 * (size_t)v + x] += w * P[3 * (size_t)v + x];
    }

    for (int v = 0; v < V1; ++v) { out->valence[v] = 0; out->out_he[v] = -1; }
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
            int t = in->twin[hk], g = in->face_of[t], gs = in->face_start[g], gn = in->face_start[g + 1] - gs;
            out->twin[b + 0] = 4 * (gs + (t - gs + 1) % gn) + 3;
            int t2 = in->twin[hp], g2 = in->face_of[t2], g2s = in->face_start[g2];
            out->twin[b + 3] = 4 * (g2s + (t2 - g2s)) + 0;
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
                c.ci = (unsigned char)(2 * pi.ci + (q == 1 || q == 2));
                c.cj = (unsigned char)(2 * pi.cj + (q == 2 || q == 3));
            }
            out->pinfo[cf] = c;
        }
    }
    out->face_start[F1] = H1;
    return ccs_status_ok;
}
