/* Semi-sharp edges and vertices (0 < s < 10): OpenSubdiv's Sdc rules for
 * one refinement step (docs/creases.md, "Semi-sharp features").
 *
 * Infinitely sharp edges are cuts by now (mesh_creases.c), so a mesh
 * carries only the semi-sharp values still to decay: per half-edge (both
 * of an edge alike) and per vertex. A vertex's sharp edges are those values
 * plus its infinitely sharp ones, which the cut turned into its fan's
 * boundary: two on a boundary or a crease, one at a dart (both fan sides
 * are the same edge). The copies of a vertex that creases cut apart are
 * mates, linked in a cycle: Sdc sees one vertex, so every copy counts the
 * semi-sharp edges of all (the child values under Chaikin; the masks too
 * where one crease cuts it in two). Sharpness is single precision, as in
 * Sdc; positions and weights double. */
#include "ccs_internal.h"

#define SEMI_CAP (2 * CCS_VALENCE_HARD_CAP)

static float decrement(float s) { return s > 1.0f ? s - 1.0f : 0.0f; }

static int mate_of(const ccs_hemesh *m, int v) { return m->mate && v < m->mate_count ? m->mate[v] : -1; }

/* Semi-sharp values at v's vertex in OpenSubdiv's order (float sums of
 * three or more depend on it): s[i], and the half-edge leaving v (-1: one
 * of a mate's). A boundary vertex starts at its boundary edge (out_he);
 * a dart or a vertex with mates (whose fans joined are its edges) at the
 * edge leaving it in its lowest-numbered face, at every level (child faces
 * keep their parents' order). All mates thus sum the same floats in the
 * same order (Sdc's for two; for a corner that creases cut into three or
 * more, or a boundary vertex that one cuts, Sdc's order around the uncut
 * vertex may differ, which only the last bit of a Chaikin mean can show).
 * ccs__check_level_count keeps the mates' valences within SEMI_CAP. */
static int group_semis(const ccs_hemesh *m, int v, float *s, int *he)
{
    int hs[SEMI_CAP], cnt = 0, mate = mate_of(m, v), u = v;
    do {
        int h = m->out_he[u], n = m->valence[u];
        for (int j = 0; j < n && h >= 0 && cnt < SEMI_CAP; ++j, h = m->twin[ccs__prev(m, h)]) hs[cnt++] = h;
        u = mate_of(m, u);
    } while (u >= 0 && u != v);
    int start = 0;
    if (!(m->vflags[v] & CCS_VF_BOUNDARY) || ccs__smooth_dart(m->vflags[v]) || mate >= 0)
        for (int i = 1; i < cnt; ++i)
            if (m->face_of[hs[i]] < m->face_of[hs[start]]) start = i;
    int k = 0;
    for (int i = 0; i < cnt; ++i) {
        int h = hs[(start + i) % cnt];
        if (m->hsharp[h] > 0.0f) { s[k] = m->hsharp[h]; he[k] = m->vert[h] == v ? h : -1; ++k; }
    }
    return k;
}

/* Sharpness of the half of edge sharpness s at a vertex with k semi-sharp
 * edges summing to sum: s - 1 (uniform); Chaikin: (3/4 s + 1/4 mean of the
 * others) - 1. One float operation a statement: C99 rounds each assignment
 * to float, so where float arithmetic runs wider (x87,
 * FLT_EVAL_METHOD 2) the values still round as Sdc's do in IEEE single. */
static float child_half(const ccs_hemesh *m, float s, int k, float sum)
{
    float t = s;
    if (m->chaikin && k > 1) {
        float others = sum - s;
        others = others / (float)(k - 1);
        float a = 0.75f * s, b = 0.25f * others;
        t = a + b;
    }
    t -= 1.0f;
    return t > 0.0f ? t : 0.0f;
}

int ccs__sharp_children(const ccs_hemesh *in, float *hsharp, float *vsharp, int out_V)
{
    int any = 0;
    float s[SEMI_CAP];
    int he[SEMI_CAP];
    for (int h = 0; h < 4 * in->H; ++h) hsharp[h] = 0.0f;
    for (int v = 0; v < out_V; ++v) vsharp[v] = v < in->V ? decrement(in->vsharp[v]) : 0.0f;
    /* Each half-edge's value at its origin: child half-edge 4 h (from the
     * vertex point along h, ccs__refine's numbering) and its twin. */
    for (int v = 0; v < in->V; ++v) {
        if (in->valence[v] == 0) continue;
        int k = group_semis(in, v, s, he);
        float sum = 0.0f;
        for (int i = 0; i < k; ++i) sum += s[i];
        for (int i = 0; i < k; ++i) {
            if (he[i] < 0) continue;
            float c = in->valence[v] < 2 ? decrement(s[i]) : child_half(in, s[i], k, sum);
            hsharp[4 * he[i]] = c;
            /* The twin of 4 h: the child after the twin's corner, its 4th half-edge. */
            int t = in->twin[he[i]], g = in->face_of[t], gs = in->face_start[g], gn = in->face_start[g + 1] - gs;
            hsharp[4 * (gs + (t - gs + 1) % gn) + 3] = c;
            any |= c > 0.0f;
        }
    }
    for (int v = 0; v < out_V; ++v) any |= vsharp[v] > 0.0f;
    return any;
}

/* The fan edges of v: h[0..n-1] leaving v counterclockwise from out_he,
 * and on an open fan the incoming boundary edge last (h[n], as prev). */
static int fan_of(const ccs_hemesh *m, int v, int *h, int *open)
{
    int n = m->valence[v], x = m->out_he[v];
    h[0] = x;
    for (int j = 1; j < n; ++j) h[j] = x = m->twin[ccs__prev(m, x)];
    *open = m->twin[h[0]] < 0;
    if (*open) h[n] = ccs__prev(m, h[n - 1]);
    return n;
}

enum { R_SMOOTH, R_CREASE, R_CORNER };

/* Rule from the vertex sharpness and the sharp edges: inf of them
 * infinitely sharp, the semi-sharp ones' values in s (fan order, the
 * vertex's own edges flagged in own), count of those positive. Crease ends:
 * fan edge indices (n: the incoming boundary edge). */
static int rule_of(float vs, int inf, const float *s, const int *own_j, int k, int n, int open, int ends[2])
{
    int c = inf, e = 0;
    if (inf == 1 || inf == 2) ends[e++] = 0;
    if (inf == 2) ends[e++] = n;
    for (int i = 0; i < k; ++i)
        if (s[i] > 0.0f) { ++c; if (e < 2 && own_j[i] >= 0) ends[e++] = own_j[i]; }
    (void)open;
    if (vs > 0.0f || c > 2) return R_CORNER;
    return c == 2 ? R_CREASE : R_SMOOTH;
}

static void add_mask(const ccs_hemesh *m, int rule, const int ends[2], int n, double scale, double *w)
{
    if (rule == R_CORNER) { w[0] += scale; return; }
    if (rule == R_CREASE) {
        w[0] += 0.75 * scale;
        w[1 + ends[0]] += 0.125 * scale;
        w[1 + ends[1]] += 0.125 * scale;
        return;
    }
    (void)m;
    double q = scale / ((double)n * n);
    w[0] += scale * (n - 2.0) / n;
    for (int j = 0; j < n; ++j) { w[1 + j] += q; w[2 + n + j] += q; }
}

int ccs__sharp_vertex_mask(const ccs_hemesh *m, const float *child_h, const float *child_v, int v, double *w,
                           int *ends, int *faces)
{
    unsigned f = m->vflags[v];
    if (!m->hsharp || (f & CCS_VF_CORNER) || m->valence[v] == 0) return -1;
    float s[SEMI_CAP], cs[SEMI_CAP];
    int he[SEMI_CAP], own_j[SEMI_CAP], fan[CCS_VALENCE_HARD_CAP + 1], open;
    int k = group_semis(m, v, s, he);
    if (k == 0 && !(m->vsharp[v] > 0.0f)) return -1;
    int n = fan_of(m, v, fan, &open);
    for (int j = 0; j < n; ++j) { ends[j] = ccs__dest(m, fan[j]); faces[j] = m->face_of[fan[j]]; }
    ends[n] = open ? m->vert[fan[n]] : v;
    int inf = (f & CCS_VF_BOUNDARY) ? (ccs__smooth_dart(f) ? 1 : 2) : 0;
    /* Fan index of each own semi-sharp edge (in Sdc's order, which need
     * not be the fan's); the children's halves at v. */
    for (int i = 0; i < k; ++i) {
        own_j[i] = -1;
        for (int j = 0; he[i] >= 0 && j < n; ++j)
            if (fan[j] == he[i]) { own_j[i] = j; break; }
        cs[i] = 0.0f;
    }
    if (child_h) {
        /* The mate's halves: recomputed the way ccs__sharp_children does. */
        float sum = 0.0f;
        for (int i = 0; i < k; ++i) sum += s[i];
        for (int i = 0; i < k; ++i)
            cs[i] = he[i] >= 0 ? child_h[4 * he[i]] : child_half(m, s[i], k, sum);
    }
    float pvs = m->vsharp[v], cvs = child_v ? child_v[v] : 0.0f;
    int pe[2] = {0, 0}, ce[2] = {0, 0};
    int pr = rule_of(pvs, inf, s, own_j, k, n, open, pe);
    int cr = rule_of(cvs, inf, cs, own_j, k, n, open, ce);
    for (int j = 0; j < 2 + 2 * n; ++j) w[j] = 0.0;
    if (pr == R_SMOOTH || pr == cr) {
        add_mask(m, pr, pe, n, 1.0, w);
        return n;
    }
    /* A rule changes on this step: blend by the mean of the values that
     * decay to 0 (at most 1, in float as Sdc). */
    int cnt = 0;
    float sum = 0.0f;
    if (pvs > 0.0f && cvs <= 0.0f) { cnt = 1; sum = pvs; }
    for (int i = 0; i < k; ++i) {
        int decays = m->chaikin ? cs[i] <= 0.0f : s[i] <= 1.0f;
        if (decays) { sum += s[i]; ++cnt; }
    }
    float fw = cnt ? sum / (float)cnt : 0.0f;
    if (fw > 1.0f) fw = 1.0f;
    add_mask(m, pr, pe, n, (double)fw, w);
    add_mask(m, cr, ce, n, 1.0 - (double)fw, w);
    return n;
}

double ccs__sharp_edge_weight(const ccs_hemesh *m, const float *child_h, int h)
{
    float s = m->hsharp ? m->hsharp[h] : 0.0f;
    if (!(s > 0.0f)) return 0.0;
    int t = m->twin[h];
    float a = child_h ? child_h[4 * h] : 0.0f, b = child_h ? child_h[4 * t] : 0.0f;
    return a > 0.0f && b > 0.0f ? 1.0 : (double)s;
}
