/* Input validation and the level-0 half-edge mesh: every check of the
 * public header's error list, each naming the element. Twins are found
 * through an open-addressing hash of directed edges held in scratch; a
 * half-edge without one is on the boundary (twin -1). */
#include "ccs_internal.h"

#include <math.h>
#include <stdarg.h>
#include <string.h>

void ccs__set_error(ccs_error *err, ccs_status st, int face, int vertex,
                    int v0, int v1, const char *fmt, ...)
{
    if (!err) return;
    err->status = st;
    err->face = face;
    err->vertex = vertex;
    err->edge_v0 = v0;
    err->edge_v1 = v1;
    err->sample = -1;
    va_list ap;
    va_start(ap, fmt);
    ccs__vformat(err->message, sizeof err->message, fmt, ap);
    va_end(ap);
}

static unsigned long long hash_size(unsigned long long H)
{
    unsigned long long t = 16;
    while (t < 2 * H) t <<= 1;
    return t;
}

#define A8(x) (((unsigned long long)(x) + 7u) & ~7ull)

/* The arena allocations of ccs__mesh_level0 below, each rounded to 8; with
 * creases the vertex arrays have room for 2 C copies (mesh_creases.c). */
unsigned long long ccs__level0_bytes(unsigned long long V, unsigned long long F, unsigned long long H,
                                     unsigned long long C, int sharp)
{
    unsigned long long W = V + 2 * C;
    /* pos, face_start, face_of, twin, valence, out_he, vflags, pinfo, hash */
    unsigned long long b = A8(8 * 3 * W) + A8(4 * (F + 1)) + 2 * A8(4 * H) + 2 * A8(4 * W) + A8(W)
                         + A8(sizeof(ccs_ptexinfo) * F) + A8(4 * hash_size(H));
    /* he_marks, v_sharp, vert, dup_src */
    if (sharp) b += A8(H) + A8(V) + A8(4 * H) + A8(4 * 2 * C) + A8(4 * H) + 2 * A8(4 * W) + A8(4 * H);  /* ... hsharp, vsharp, mate, twin0 */
    return b;
}

static size_t edge_hash(int a, int b, size_t mask)
{
    unsigned long long k = ((unsigned long long)(unsigned)a << 32) | (unsigned)b;
    k ^= k >> 33; k *= 0xff51afd7ed558ccdULL; k ^= k >> 33; k *= 0xc4ceb9fe1a85ec53ULL; k ^= k >> 33;
    return (size_t)k & mask;
}

int ccs__find_half_edge(const ccs_hemesh *m, const ccs_edge_finder *ef, int a, int b)
{
    for (size_t s = edge_hash(a, b, ef->mask); ef->table[s] >= 0; s = (s + 1) & ef->mask) {
        int x = ef->table[s];
        if (m->vert[x] == a && ccs__dest(m, x) == b) return x;
    }
    return -1;
}

ccs_status ccs__mesh_level0(const ccs_mesh *mesh, ccs_arena *a, ccs_hemesh *m,
                            int *ptex_first, ccs_error *err)
{
    int V = mesh->vertex_count, F = mesh->face_count;
    size_t stride = mesh->position_stride ? mesh->position_stride : 3 * sizeof(double);
    const int *fv = mesh->face_vertices;

    /* Faces: sizes, indices, repeated vertices. */
    long long H = 0;
    int P = 0;
    for (int f = 0; f < F; ++f) {
        int n = mesh->face_sizes[f];
        if (n < 3) {
            ccs__set_error(err, ccs_status_face_too_small, f, -1, -1, -1, "face %d has %d vertices (at least 3 needed)", f, n);
            return ccs_status_face_too_small;
        }
        if (n > CCS_MAX_FACE_SIZE) {
            ccs__set_error(err, ccs_status_face_too_large, f, -1, -1, -1, "face %d has %d vertices (at most %d)", f, n, CCS_MAX_FACE_SIZE);
            return ccs_status_face_too_large;
        }
        for (int k = 0; k < n; ++k) {
            int v = fv[H + k];
            if (v < 0 || v >= V) {
                ccs__set_error(err, ccs_status_index_out_of_range, f, v, -1, -1,
                               "face %d uses vertex index %d, outside [0,%d)", f, v, V);
                return ccs_status_index_out_of_range;
            }
            for (int q = 0; q < k; ++q)
                if (fv[H + q] == v) {
                    ccs__set_error(err, ccs_status_repeated_vertex, f, v, -1, -1, "face %d uses vertex %d twice", f, v);
                    return ccs_status_repeated_vertex;
                }
        }
        ptex_first[f] = P;
        P += n == 4 ? 1 : n;
        H += n;
    }
    ptex_first[F] = P;
    for (int v = 0; v < V && mesh->positions; ++v) {
        const double *p = (const double *)((const char *)mesh->positions + (size_t)v * stride);
        if (!(isfinite(p[0]) && isfinite(p[1]) && isfinite(p[2]))) {
            ccs__set_error(err, ccs_status_non_finite_coordinate, -1, v, -1, -1, "vertex %d has a non-finite coordinate", v);
            return ccs_status_non_finite_coordinate;
        }
    }

    size_t C = (size_t)mesh->crease_count, W = (size_t)V + 2 * C;
    m->V = V; m->F = F; m->H = (int)H;
    m->dups = 0; m->dup_src = NULL;
    m->hsharp = m->vsharp = NULL; m->mate = NULL; m->mate_count = 0; m->chaikin = 0; m->semi_levels = 0;
    m->twin0 = NULL; m->drop = NULL;
    m->pos = mesh->positions ? ccs__back(a, sizeof(double) * 3 * W) : NULL;
    m->face_start = ccs__back(a, sizeof(int) * ((size_t)F + 1));
    m->face_of = ccs__back(a, sizeof(int) * (size_t)H);
    m->twin = ccs__back(a, sizeof(int) * (size_t)H);
    m->valence = ccs__back(a, sizeof(int) * W);
    m->out_he = ccs__back(a, sizeof(int) * W);
    m->vflags = ccs__back(a, W);
    m->pinfo = ccs__back(a, sizeof(ccs_ptexinfo) * (size_t)F);
    size_t T = (size_t)hash_size((unsigned long long)H), mask = T - 1;
    int *table = ccs__back(a, sizeof(int) * T);
    ccs_crease_scratch cs = {NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL};
    int sharp = C || mesh->sharp_vertex_count;
    if (sharp) {
        cs.he_marks = ccs__back(a, (size_t)H);
        cs.v_sharp = ccs__back(a, (size_t)V);
        cs.vert = ccs__back(a, sizeof(int) * (size_t)H);
        cs.dup_src = ccs__back(a, sizeof(int) * 2 * C);
        cs.hsharp = ccs__back(a, sizeof(float) * (size_t)H);
        cs.vsharp = ccs__back(a, sizeof(float) * W);
        cs.mate = ccs__back(a, sizeof(int) * W);
        cs.twin0 = ccs__back(a, sizeof(int) * (size_t)H);
    }
    if (a->failed) return ccs_status_workspace_too_small;
    m->vert = fv;

    for (int v = 0; v < V; ++v) {
        if (m->pos) memcpy(m->pos + 3 * (size_t)v, (const char *)mesh->positions + (size_t)v * stride, sizeof(double) * 3);
        m->valence[v] = 0;
        m->out_he[v] = -1;
        m->vflags[v] = 0;
    }
    int h = 0;
    for (int f = 0; f < F; ++f) {
        int n = mesh->face_sizes[f];
        m->face_start[f] = h;
        ccs_ptexinfo pi = {n == 4 ? ptex_first[f] : -1, 0, 0, 0, 0};
        m->pinfo[f] = pi;
        for (int k = 0; k < n; ++k, ++h) {
            m->face_of[h] = f;
            if (m->out_he[fv[h]] < 0) m->out_he[fv[h]] = h;
            m->valence[fv[h]]++;
        }
    }
    m->face_start[F] = h;

    /* Directed-edge hash; every half-edge is kept, so a probe sequence sees
     * all half-edges of its key. */
    for (size_t k = 0; k < T; ++k) table[k] = -1;
    for (int e = 0; e < H; ++e) {
        size_t s = edge_hash(fv[e], ccs__dest(m, e), mask);
        while (table[s] >= 0) s = (s + 1) & mask;
        table[s] = e;
    }
    for (int e = 0; e < H; ++e) {
        int o = fv[e], d = ccs__dest(m, e);
        int same = 0, opp = 0, tw = -1;
        for (size_t s = edge_hash(o, d, mask); table[s] >= 0; s = (s + 1) & mask) {
            int x = table[s];
            if (fv[x] == o && ccs__dest(m, x) == d) ++same;
        }
        for (size_t s = edge_hash(d, o, mask); table[s] >= 0; s = (s + 1) & mask) {
            int x = table[s];
            if (fv[x] == d && ccs__dest(m, x) == o) { ++opp; tw = x; }
        }
        int f = m->face_of[e];
        if (same + opp > 2) {
            ccs__set_error(err, ccs_status_non_manifold_edge, f, -1, o, d,
                           "edge (%d,%d) is used by %d faces (face %d among them)", o, d, same + opp, f);
            return ccs_status_non_manifold_edge;
        }
        if (same > 1) {
            ccs__set_error(err, ccs_status_inconsistent_orientation, f, -1, o, d,
                           "edge (%d,%d) is used twice in the same direction (face %d): faces are not consistently oriented", o, d, f);
            return ccs_status_inconsistent_orientation;
        }
        m->twin[e] = tw;
        if (tw < 0) {
            /* A boundary vertex's fan starts at its outgoing boundary
             * half-edge; two of them mean two fans. */
            if (m->vflags[o] & CCS_VF_BOUNDARY) {
                ccs__set_error(err, ccs_status_non_manifold_vertex, f, o, -1, -1,
                               "vertex %d is non-manifold: it lies on two separate boundaries (its faces form more than one fan)", o);
                return ccs_status_non_manifold_vertex;
            }
            m->vflags[o] |= CCS_VF_BOUNDARY;
            m->out_he[o] = e;
        }
    }
    /* Tagged corners (infinitely sharp vertices). */
    for (int i = 0; i < mesh->corner_count; ++i) {
        int v = mesh->corner_vertices[i];
        if (v < 0 || v >= V) {
            ccs__set_error(err, ccs_status_index_out_of_range, -1, v, -1, -1,
                           "corner %d names vertex %d, outside [0,%d)", i, v, V);
            return ccs_status_index_out_of_range;
        }
        if (m->valence[v] > CCS_FAN_CAP) {
            ccs__set_error(err, ccs_status_valence_too_high, -1, v, -1, -1,
                           "corner vertex %d has %d faces (at most %d)", v, m->valence[v], CCS_FAN_CAP);
            return ccs_status_valence_too_high;
        }
        m->vflags[v] |= CCS_VF_CORNER;
    }
    if (sharp) {
        ccs_edge_finder ef = {table, mask};
        ccs_status st = ccs__cut_creases(mesh, m, &ef, &cs, err);
        if (st != ccs_status_ok) return st;
    }
    /* Vertices: the faces around each must form one fan, a cycle inside
     * and an open fan from the boundary half-edge on the boundary. */
    for (int v = 0; v < m->V; ++v) {
        if (m->out_he[v] < 0) continue;
        int h0 = m->out_he[v], x = h0, steps = 0, iv = v < V ? v : m->dup_src[v - V];  /* the input's id */
        do {
            x = m->twin[ccs__prev(m, x)];
            ++steps;
        } while (x != h0 && x >= 0 && steps <= m->valence[v]);
        if (steps != m->valence[v]) {
            ccs__set_error(err, ccs_status_non_manifold_vertex, m->face_of[h0], iv, -1, -1,
                           "vertex %d is non-manifold: its faces form more than one fan", iv);
            return ccs_status_non_manifold_vertex;
        }
        if ((m->vflags[v] & CCS_VF_BOUNDARY) && m->valence[v] > CCS_FAN_CAP) {
            ccs__set_error(err, ccs_status_valence_too_high, m->face_of[h0], iv, -1, -1, "%s vertex %d has %d faces (at most %d)",
                           m->vflags[v] & CCS_VF_DART ? "dart" : m->vflags[v] & CCS_VF_CUT ? "crease" : "boundary", iv,
                           m->valence[v], CCS_FAN_CAP);
            return ccs_status_valence_too_high;
        }
        if ((m->vflags[v] & (CCS_VF_BOUNDARY | CCS_VF_CUT)) == CCS_VF_BOUNDARY && m->valence[v] == 1 &&
            mesh->boundary == ccs_boundary_edge_and_corner)
            m->vflags[v] |= CCS_VF_CORNER;
    }
    ccs__semi_settle(m);
    return ccs_status_ok;
}
