/* Infinitely sharp creases and vertices at level 0 (docs/creases.md).
 *
 * Sdc's rules on both sides of an infinitely sharp edge are those of a
 * boundary: the edge point is the midpoint, a vertex with two sharp edges
 * takes (E_a + 6 V + E_b) / 8 from its crease neighbours, one with three or
 * more is a corner, and no rule reads across the edge. So the mesh is cut
 * along its sharp edges: their half-edges lose their twins, and a vertex
 * whose faces fall into several fans is split into one vertex per fan (the
 * copies after the input's vertices, dup_src saying whose position each
 * repeats). Every later stage then sees an open mesh and evaluates it
 * exactly as it evaluates boundaries. A dart (an interior vertex with one
 * sharp edge) keeps one fan, opened at the sharp edge, and is flagged: its
 * vertex point is the smooth one over all its edges, and its patches are
 * fans of their own (fan_kernels.h). */
#include "ccs_internal.h"

#include <math.h>
#include <string.h>

enum { HE_SEEN = 1, HE_SHARP = 2, HE_DONE = 4 };
enum { VS_SEEN = 0x80, VS_COUNT = 0x7f };

static ccs_status bad(ccs_error *err, ccs_status st, int v, int a, int b, const char *fmt, int i, double s)
{
    ccs__set_error(err, st, -1, v, a, b, fmt, i, a, b, s);
    return st;
}

/* Marks the crease edges (HE_SEEN, HE_SHARP on both half-edges of an
 * infinitely sharp interior edge) and counts sharp edges per vertex. */
static ccs_status mark_edges(const ccs_mesh *mesh, ccs_hemesh *m, const ccs_edge_finder *ef, unsigned char *he,
                             unsigned char *vs, ccs_error *err)
{
    int V = mesh->vertex_count;
    for (int i = 0; i < mesh->crease_count; ++i) {
        int a = mesh->crease_vertices[2 * i], b = mesh->crease_vertices[2 * i + 1];
        double s = mesh->crease_sharpness[i];
        if (a < 0 || a >= V || b < 0 || b >= V || a == b) {
            /* err names only ends that are vertices; the message keeps both. */
            ccs__set_error(err, ccs_status_invalid_crease, -1, -1, a >= 0 && a < V ? a : -1, b >= 0 && b < V ? b : -1,
                           "crease %d (%d,%d) is not an edge of the mesh", i, a, b);
            return ccs_status_invalid_crease;
        }
        int h = ccs__find_half_edge(m, ef, a, b);
        if (h < 0) h = ccs__find_half_edge(m, ef, b, a);
        if (h < 0)
            return bad(err, ccs_status_invalid_crease, -1, a, b, "crease %d (%d,%d) is not an edge of the mesh", i, 0);
        if (!isfinite(s) || s < 0)
            return bad(err, ccs_status_invalid_crease, -1, a, b, "crease %d (%d,%d) has sharpness %g (finite, >= 0 needed)",
                       i, s);
        if (he[h] & HE_SEEN)
            return bad(err, ccs_status_invalid_crease, -1, a, b, "crease %d (%d,%d) repeats an earlier crease of that edge",
                       i, 0);
        int t = m->twin[h];
        he[h] |= HE_SEEN;
        if (t >= 0) he[t] |= HE_SEEN;
        if (t < 0 || !(s > 0)) continue;  /* a boundary edge (sharp anyway), or smooth */
        if (s < CCS_SHARPNESS_INFINITE && (float)s < 10.0f) {
            m->hsharp[h] = m->hsharp[t] = (float)s;  /* semi-sharp: decays in the first steps */
            continue;
        }
        he[h] |= HE_SHARP;
        he[t] |= HE_SHARP;
        if ((vs[a] & VS_COUNT) < VS_COUNT) ++vs[a];
        if ((vs[b] & VS_COUNT) < VS_COUNT) ++vs[b];
    }
    return ccs_status_ok;
}

/* Sharp vertices: sharpness >= 10 is a corner (CCS_VF_CORNER on the input
 * vertex; its copies inherit it). */
static ccs_status mark_vertices(const ccs_mesh *mesh, ccs_hemesh *m, unsigned char *vs, ccs_error *err)
{
    int V = mesh->vertex_count;
    for (int i = 0; i < mesh->sharp_vertex_count; ++i) {
        int v = mesh->sharp_vertices[i];
        double s = mesh->vertex_sharpness[i];
        if (v < 0 || v >= V) {
            ccs__set_error(err, ccs_status_index_out_of_range, -1, v, -1, -1,
                           "sharp vertex %d names vertex %d, outside [0,%d)", i, v, V);
            return ccs_status_index_out_of_range;
        }
        if (!isfinite(s) || s < 0) {
            ccs__set_error(err, ccs_status_invalid_crease, -1, v, -1, -1,
                           "sharp vertex %d (vertex %d) has sharpness %g (finite, >= 0 needed)", i, v, s);
            return ccs_status_invalid_crease;
        }
        if (vs[v] & VS_SEEN) {
            ccs__set_error(err, ccs_status_invalid_crease, -1, v, -1, -1,
                           "sharp vertex %d repeats vertex %d", i, v);
            return ccs_status_invalid_crease;
        }
        vs[v] |= VS_SEEN;
        if (s > 0 && s < CCS_SHARPNESS_INFINITE && (float)s < 10.0f) {
            m->vsharp[v] = (float)s;
        } else if (s > 0) {
            if (m->valence[v] > CCS_FAN_CAP) {
                ccs__set_error(err, ccs_status_valence_too_high, -1, v, -1, -1,
                               "sharp vertex %d has %d faces (at most %d)", v, m->valence[v], CCS_FAN_CAP);
                return ccs_status_valence_too_high;
            }
            m->vflags[v] |= CCS_VF_CORNER;
        }
    }
    return ccs_status_ok;
}

/* What the semi-sharp rules (mesh_sharp.c) need of the cut mesh: the
 * copies' vertex sharpness and the mates (the copies of one input vertex).
 * The steps are counted, and the arrays dropped when none is left, by
 * ccs__semi_settle once every corner is flagged. */
static void semi_sharp(const ccs_mesh *mesh, ccs_hemesh *m, ccs_crease_scratch *cs)
{
    int V = mesh->vertex_count, D = m->dups;
    for (int d = 0; d < D; ++d) m->vsharp[V + d] = m->vsharp[cs->dup_src[d]];
    m->chaikin = mesh->crease_method == ccs_crease_chaikin;
    /* An input vertex and its copies are mates: a cycle, each copy put
     * after the input vertex (two: each other's). */
    int *mate = cs->mate;
    for (int v = 0; v < V + D; ++v) mate[v] = -1;
    for (int d = 0; d < D; ++d) {
        int o = cs->dup_src[d];
        mate[V + d] = mate[o] == -1 ? o : mate[o];
        mate[o] = V + d;
    }
    m->mate = mate;
    m->mate_count = V + D;
}

void ccs__semi_settle(ccs_hemesh *m)
{
    if (!m->hsharp) return;
    float top = 0.0f;
    for (int v = 0; v < m->V; ++v) {
        if ((m->vflags[v] & CCS_VF_CORNER) || m->valence[v] == 0) m->vsharp[v] = 0.0f;
        if (m->vsharp[v] > top) top = m->vsharp[v];
    }
    for (int h = 0; h < m->H; ++h) if (m->hsharp[h] > top) top = m->hsharp[h];
    m->semi_levels = 0;
    while ((float)m->semi_levels < top) ++m->semi_levels;
    if (!m->semi_levels) { m->hsharp = m->vsharp = NULL; m->mate = NULL; m->mate_count = 0; }
}

ccs_status ccs__cut_creases(const ccs_mesh *mesh, ccs_hemesh *m, const ccs_edge_finder *ef, ccs_crease_scratch *cs,
                            ccs_error *err)
{
    int V = mesh->vertex_count, H = m->H;
    unsigned char *he = cs->he_marks, *vs = cs->v_sharp;
    int *vert = cs->vert;
    memset(he, 0, (size_t)H);
    memset(vs, 0, (size_t)V);
    m->hsharp = cs->hsharp;
    m->vsharp = cs->vsharp;
    for (int h = 0; h < H; ++h) m->hsharp[h] = 0.0f;
    for (int v = 0; v < V + 2 * mesh->crease_count; ++v) m->vsharp[v] = 0.0f;
    ccs_status st;
    if ((st = mark_edges(mesh, m, ef, he, vs, err)) != ccs_status_ok) return st;
    if ((st = mark_vertices(mesh, m, vs, err)) != ccs_status_ok) return st;

    /* Rules at the input vertices: three sharp edges or more (a boundary
     * vertex's two boundary edges count) make a corner; an interior vertex
     * with one is a dart. */
    for (int v = 0; v < V; ++v) {
        int c = vs[v] & VS_COUNT;
        if (!c) continue;
        int on_boundary = (m->vflags[v] & CCS_VF_BOUNDARY) != 0;
        if (c + 2 * on_boundary >= 3) m->vflags[v] |= CCS_VF_CORNER;
        else if (c == 1 && !(m->vflags[v] & CCS_VF_CORNER)) m->vflags[v] |= CCS_VF_DART;
    }
    memcpy(cs->twin0, m->twin, sizeof(int) * (size_t)H);
    m->twin0 = cs->twin0;
    for (int h = 0; h < H; ++h)
        if (he[h] & HE_SHARP) m->twin[h] = -1;

    /* One vertex per fan: the first fan met keeps the input vertex, the
     * others get copies. Fans are walked from their outgoing boundary
     * half-edge; closed fans keep their vertex. */
    memcpy(vert, m->vert, sizeof(int) * (size_t)H);
    int D = 0;
    for (int v = 0; v < V; ++v) vs[v] &= (unsigned char)~VS_SEEN;  /* now: "has a fan" */
    for (int h0 = 0; h0 < H; ++h0) {
        if (m->twin[h0] >= 0 || (he[h0] & HE_DONE)) continue;
        int o = m->vert[h0], id = o;
        if (vs[o] & VS_SEEN) {
            id = V + D;
            cs->dup_src[D++] = o;
        }
        vs[o] |= VS_SEEN;
        int x = h0, steps = 0;
        do {
            vert[x] = id;
            he[x] |= HE_DONE;
            x = m->twin[ccs__prev(m, x)];
        } while (x >= 0 && x != h0 && ++steps <= H);
    }
    int V1 = V + D;
    m->vert = vert;
    m->V = V1;
    m->dups = D;
    m->dup_src = cs->dup_src;
    /* Valences, fan starts and flags of the split mesh. A copy repeats its
     * input vertex's flags; every vertex on a cut is marked so that the
     * one-face corner rule of ccs_boundary_edge_and_corner stays with true
     * boundaries. */
    for (int d = 0; d < D; ++d) m->vflags[V + d] = m->vflags[cs->dup_src[d]];
    for (int v = 0; v < V1; ++v) { m->valence[v] = 0; m->out_he[v] = -1; }
    for (int h = 0; h < H; ++h) {
        int o = vert[h];
        if (m->out_he[o] < 0) m->out_he[o] = h;
        m->valence[o]++;
    }
    for (int h = 0; h < H; ++h)
        if (m->twin[h] < 0) {
            int o = vert[h];
            m->vflags[o] |= (unsigned char)(CCS_VF_BOUNDARY | (he[h] & HE_SHARP ? CCS_VF_CUT : 0));
            m->out_he[o] = h;
        }
    for (int v = 0; v < V1; ++v)
        if ((m->vflags[v] & CCS_VF_DART) && m->valence[v] < 3) {
            int iv = v < V ? v : cs->dup_src[v - V];
            ccs__set_error(err, ccs_status_invalid_valence, m->face_of[m->out_he[v]], iv, -1, -1,
                           "vertex %d has valence %d: valences below 3 are not supported", iv, m->valence[v]);
            return ccs_status_invalid_valence;
        }
    semi_sharp(mesh, m, cs);
    if (m->pos)
        for (int d = 0; d < D; ++d) memcpy(m->pos + 3 * (size_t)(V + d), m->pos + 3 * (size_t)cs->dup_src[d], sizeof(double) * 3);
    return ccs_status_ok;
}
