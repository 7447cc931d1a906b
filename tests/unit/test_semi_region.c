/* The region a semi-sharp value needs: the rule the build's local
 * refinement (lib/mesh_region.c, docs/creases.md "Cost") rests on, checked
 * through the public API with this test's own region and submesh.
 *
 * A semi-sharp edge or vertex value (0 < s < 10) needs ceil(s) steps. The
 * region rule, for a mesh M, a scheme, a boundary mode and a crease
 * method:
 *   1. touched vertices: both ends of every semi-sharp edge, every vertex
 *      with a semi-sharp vertex value;
 *   2. B faces: the faces with a touched corner; under `paper` and `tuned`
 *      also, repeatedly until nothing changes, all faces of every interior
 *      smooth vertex of valence != 4 (not on a boundary, not on an
 *      infinitely sharp edge, not an infinitely sharp vertex) that has a B
 *      face (the EV closure: those rules start their modification at the
 *      patch level, so the patches around one extraordinary vertex must all
 *      come from one depth);
 *   3. S = the B faces and every face sharing a vertex with one (their
 *      vertex 1-ring);
 *   4. claim: the limit surface of S as a mesh of its own (its faces, its
 *      vertices renumbered in M's order, the creases and vertex values on
 *      its edges and vertices, the same mode, method and scheme) equals
 *      M's over the B faces, to rounding. A vertex where S's faces form
 *      several fans (only on S's outer boundary) becomes one vertex per
 *      fan.
 *   5. off B, M's surface is M0's, M without its semi-sharp values (every
 *      rule: the library refines the rest of the mesh without them).
 * Measured on a 7 x 7 grid of every ptex face of every B face: |dP| over
 * the bounding-box diagonal, |dSu|, |dSv| over max(|Su|, |Sv|), the angle
 * between the normals; the flags equal. Printed with the face counts of S
 * and M, their levels (ccs_surface_isolation_level) and surface bytes.
 * The composite (M over B, M0 over the other faces) must hold together at
 * B's border: both sides of every border edge within 1e-13 of the
 * diagonal, and M must equal M0 off B within that (every rule). M's
 * surface must be local: no more bytes than S's and M0's together; and
 * (under paper) sized exactly: the bytes a build names from
 * ccs_surface_analysis_bytes suffice and 8 fewer do not.
 * Negative controls (the rule is not loose):
 *   (a) S less one ring face (one that shares only a vertex with the B
 *       faces where there is one) must move the B faces' surface by more
 *       than 1e-6 of the diagonal somewhere (0 only where that face lies
 *       behind infinitely sharp edges: catmark_cubes_infsharp);
 *   (b) under `paper`, where the closure adds faces: the rule without it
 *       (B', S' = ring(B')). On B' its own claim holds (both surfaces are
 *       refined to one depth, so S cannot see the closure); what the
 *       closure is for shows at the composite's border, which opens by
 *       more than 1e-6 somewhere without it (up to 5e-4 at depth >= 2).
 * Cases: every file of tests/data/meshes with semi-sharp tags (as written;
 * tags on no edge or repeated dropped, the last one kept, as
 * test_osd_creases does; both crease methods unless the file sets one),
 * and synthetic grids (10 x 10) and tori (16 x 8) with a short semi-sharp
 * crease (1, 2.5), the same with extraordinary vertices of valence 3 and 5
 * one edge away (an edge flip), a semi-sharp vertex, a semi-sharp crease
 * ending on an infinitely sharp one, a semi-sharp edge between a triangle
 * and a pentagon; all three rules, both boundary modes. */
#define _POSIX_C_SOURCE 200809L
#include "unit_util.h"
#include "obj_reader.h"

#include <dirent.h>

#define TOL_P 1e-14  /* of the diagonal */
#define TOL_D 1e-12  /* relative */
#define TOL_N 1e-12  /* rad */
#define CTRL_MIN 1e-6
#define TOL_GAP 1e-13  /* of the diagonal: two builds, rounding apart */

/* ---- a case: mesh, edge and vertex values ------------------------------- */

typedef struct rcase {
    char name[96];
    uu_mesh m;
    int nc, *cv;       /* crease edges (2 per crease) */
    double *cs;
    int ns, *sv;       /* vertex values */
    double *vs;
    int method;        /* ccs_crease_method, or -1: both */
} rcase;

static void rcase_free(rcase *c)
{
    uu_mesh_free(&c->m);
    free(c->cv); free(c->cs); free(c->sv); free(c->vs);
    memset(c, 0, sizeof *c);
}

/* ---- the mesh's half-edges ---------------------------------------------- */

typedef struct topo {
    int nv, nf, nidx;
    int *off;             /* nf + 1 */
    int *cface;           /* corner -> face */
    int *twin;            /* corner (half-edge v -> next) -> opposite corner, or -1 */
    int *vstart, *vcorn;  /* vertex -> its corners */
    double *esh;          /* corner -> value of its edge (0 none) */
    double *vsh;          /* vertex -> value */
    unsigned char *bnd;   /* vertex on a boundary */
    int dropped;          /* tags on no edge, or repeated */
} topo;

static int nextc(const topo *T, int i)
{
    int f = T->cface[i], n = T->off[f + 1] - T->off[f];
    return T->off[f] + (i - T->off[f] + 1) % n;
}
static int cvert(const rcase *c, int i) { return c->m.verts[i]; }

static void topo_free(topo *T)
{
    free(T->off); free(T->cface); free(T->twin); free(T->vstart); free(T->vcorn);
    free(T->esh); free(T->vsh); free(T->bnd);
}

/* Also cleans the tags: an edge's or vertex's last tag counts, tags on no
 * edge are dropped, negative values read 0. */
static void topo_build(rcase *c, topo *T)
{
    const uu_mesh *m = &c->m;
    memset(T, 0, sizeof *T);
    T->nv = m->nv; T->nf = m->nf; T->nidx = m->nidx;
    T->off = malloc(sizeof(int) * (m->nf + 1));
    T->cface = malloc(sizeof(int) * (m->nidx + 1));
    T->twin = malloc(sizeof(int) * (m->nidx + 1));
    T->vstart = calloc((size_t)m->nv + 1, sizeof(int));
    T->vcorn = malloc(sizeof(int) * (m->nidx + 1));
    T->esh = calloc((size_t)m->nidx + 1, sizeof(double));
    T->vsh = calloc((size_t)m->nv + 1, sizeof(double));
    T->bnd = calloc((size_t)m->nv + 1, 1);
    T->off[0] = 0;
    for (int f = 0; f < m->nf; ++f) {
        T->off[f + 1] = T->off[f] + m->sizes[f];
        for (int i = T->off[f]; i < T->off[f + 1]; ++i) T->cface[i] = f;
    }
    for (int i = 0; i < m->nidx; ++i) T->vstart[m->verts[i] + 1]++;
    for (int v = 0; v < m->nv; ++v) T->vstart[v + 1] += T->vstart[v];
    int *fill = malloc(sizeof(int) * (m->nv + 1));
    memcpy(fill, T->vstart, sizeof(int) * m->nv);
    for (int i = 0; i < m->nidx; ++i) T->vcorn[fill[m->verts[i]]++] = i;
    free(fill);
    for (int i = 0; i < m->nidx; ++i) {
        int v = cvert(c, i), w = cvert(c, nextc(T, i));
        T->twin[i] = -1;
        for (int k = T->vstart[w]; k < T->vstart[w + 1]; ++k) {
            int j = T->vcorn[k];
            if (cvert(c, nextc(T, j)) == v) { T->twin[i] = j; break; }
        }
        if (T->twin[i] < 0) T->bnd[v] = T->bnd[w] = 1;
    }
    /* Creases, kept as one list of the mesh's edges in corner order. */
    unsigned char *set = calloc((size_t)m->nidx + 1, 1);
    for (int e = 0; e < c->nc; ++e) {
        int a = c->cv[2 * e], b = c->cv[2 * e + 1], hit = -1;
        if (a < 0 || b < 0 || a >= m->nv || b >= m->nv) { ++T->dropped; continue; }
        for (int k = T->vstart[a]; k < T->vstart[a + 1] && hit < 0; ++k)
            if (cvert(c, nextc(T, T->vcorn[k])) == b) hit = T->vcorn[k];
        for (int k = T->vstart[b]; k < T->vstart[b + 1] && hit < 0; ++k)
            if (cvert(c, nextc(T, T->vcorn[k])) == a) hit = T->vcorn[k];
        if (hit < 0) { ++T->dropped; continue; }
        if (set[hit]) ++T->dropped;
        double s = c->cs[e] > 0 ? c->cs[e] : 0.0;
        set[hit] = 1; T->esh[hit] = s;
        if (T->twin[hit] >= 0) { set[T->twin[hit]] = 1; T->esh[T->twin[hit]] = s; }
    }
    free(set);
    for (int k = 0; k < c->ns; ++k)
        if (c->sv[k] >= 0 && c->sv[k] < m->nv) T->vsh[c->sv[k]] = c->vs[k] > 0 ? c->vs[k] : 0.0;
}

/* Edge and vertex lists of a topo (each edge once, nonzero values only). */
typedef struct tags { int nc, *cv; double *cs; int ns, *sv; double *vs; } tags;

static void tags_free(tags *t) { free(t->cv); free(t->cs); free(t->sv); free(t->vs); }

static ccs_mesh with_tags(const uu_mesh *m, const tags *t, int boundary, int method)
{
    ccs_mesh cm = uu_ccs_mesh(m);
    cm.boundary = boundary;
    cm.crease_method = method;
    cm.crease_count = t->nc; cm.crease_vertices = t->cv; cm.crease_sharpness = t->cs;
    cm.sharp_vertex_count = t->ns; cm.sharp_vertices = t->sv; cm.vertex_sharpness = t->vs;
    return cm;
}

static int is_semi(double s) { return s > 0 && s < CCS_SHARPNESS_INFINITE; }

/* ---- the rule ----------------------------------------------------------- */

static void region_B(const rcase *c, const topo *T, int closure, unsigned char *B)
{
    unsigned char *touched = calloc((size_t)T->nv + 1, 1);
    for (int i = 0; i < T->nidx; ++i)
        if (is_semi(T->esh[i])) touched[cvert(c, i)] = touched[cvert(c, nextc(T, i))] = 1;
    for (int v = 0; v < T->nv; ++v)
        if (is_semi(T->vsh[v])) touched[v] = 1;
    for (int f = 0; f < T->nf; ++f) {
        B[f] = 0;
        for (int i = T->off[f]; i < T->off[f + 1]; ++i) B[f] |= touched[cvert(c, i)];
    }
    if (closure) {
        unsigned char *ev = calloc((size_t)T->nv + 1, 1);
        for (int v = 0; v < T->nv; ++v) {
            int val = T->vstart[v + 1] - T->vstart[v], inf = T->vsh[v] >= CCS_SHARPNESS_INFINITE;
            for (int k = T->vstart[v]; k < T->vstart[v + 1]; ++k) inf |= T->esh[T->vcorn[k]] >= CCS_SHARPNESS_INFINITE;
            ev[v] = val > 0 && val != 4 && !T->bnd[v] && !inf;
        }
        for (int changed = 1; changed;) {
            changed = 0;
            for (int v = 0; v < T->nv; ++v) {
                if (!ev[v]) continue;
                int any = 0, all = 1;
                for (int k = T->vstart[v]; k < T->vstart[v + 1]; ++k) {
                    int f = T->cface[T->vcorn[k]];
                    any |= B[f]; all &= B[f];
                }
                if (any && !all) {
                    for (int k = T->vstart[v]; k < T->vstart[v + 1]; ++k) B[T->cface[T->vcorn[k]]] = 1;
                    changed = 1;
                }
            }
        }
        free(ev);
    }
    free(touched);
}

/* S = B and its vertex 1-ring. */
static void region_S(const rcase *c, const topo *T, const unsigned char *B, unsigned char *S)
{
    unsigned char *vb = calloc((size_t)T->nv + 1, 1);
    for (int f = 0; f < T->nf; ++f)
        if (B[f])
            for (int i = T->off[f]; i < T->off[f + 1]; ++i) vb[cvert(c, i)] = 1;
    for (int f = 0; f < T->nf; ++f) {
        S[f] = B[f];
        for (int i = T->off[f]; i < T->off[f + 1]; ++i) S[f] |= vb[cvert(c, i)];
    }
    free(vb);
}

static int find_root(int *p, int x) { while (p[x] != x) x = p[x] = p[p[x]]; return x; }

/* The submesh of the faces in S (M's order); vertices renumbered in M's
 * order, one per fan of S's faces; its edge and vertex values. */
static void make_sub(const rcase *c, const topo *T, const unsigned char *S, uu_mesh *out, int *fmap, tags *t)
{
    int N = T->nidx, *par = malloc(sizeof(int) * (N + 1)), *id = malloc(sizeof(int) * (N + 1));
    for (int i = 0; i < N; ++i) par[i] = i;
    for (int i = 0; i < N; ++i) {
        int j = T->twin[i];
        if (!S[T->cface[i]] || j < 0 || !S[T->cface[j]]) continue;
        int a = find_root(par, i), b = find_root(par, nextc(T, j));  /* both at vertex v */
        par[a] = b;
    }
    for (int i = 0; i < N; ++i) id[i] = -1;
    int nv = 0, nf = 0, nidx = 0, *src = malloc(sizeof(int) * (N + 1));
    for (int v = 0; v < T->nv; ++v)
        for (int k = T->vstart[v]; k < T->vstart[v + 1]; ++k) {
            int i = T->vcorn[k];
            if (!S[T->cface[i]]) continue;
            int r = find_root(par, i);
            if (id[r] < 0) { id[r] = nv; src[nv++] = v; }
            id[i] = id[r];
        }
    for (int f = 0; f < T->nf; ++f)
        if (S[f]) { ++nf; nidx += T->off[f + 1] - T->off[f]; }
    uu_mesh_alloc(out, nv, nf, nidx, "S");
    for (int v = 0; v < nv; ++v) memcpy(out->pos + 3 * v, c->m.pos + 3 * src[v], sizeof(double) * 3);
    int q = 0, g = 0;
    memset(t, 0, sizeof *t);
    t->cv = malloc(sizeof(int) * (2 * N + 2)); t->cs = malloc(sizeof(double) * (N + 1));
    t->sv = malloc(sizeof(int) * (nv + 1)); t->vs = malloc(sizeof(double) * (nv + 1));
    for (int f = 0; f < T->nf; ++f) {
        fmap[f] = -1;
        if (!S[f]) continue;
        fmap[f] = g;
        out->sizes[g++] = T->off[f + 1] - T->off[f];
        for (int i = T->off[f]; i < T->off[f + 1]; ++i) {
            out->verts[q++] = id[i];
            int j = T->twin[i];
            if (T->esh[i] != 0 && (j < 0 || !S[T->cface[j]] || i < j)) {
                t->cv[2 * t->nc] = id[i]; t->cv[2 * t->nc + 1] = id[nextc(T, i)];
                t->cs[t->nc++] = T->esh[i];
            }
        }
    }
    for (int v = 0; v < nv; ++v)
        if (T->vsh[src[v]] != 0) { t->sv[t->ns] = v; t->vs[t->ns++] = T->vsh[src[v]]; }
    free(par); free(id); free(src);
}

/* M's own tags, cleaned, in M's numbering. */
static void whole_tags(const rcase *c, const topo *T, tags *t)
{
    memset(t, 0, sizeof *t);
    t->cv = malloc(sizeof(int) * (2 * T->nidx + 2)); t->cs = malloc(sizeof(double) * (T->nidx + 1));
    t->sv = malloc(sizeof(int) * (T->nv + 1)); t->vs = malloc(sizeof(double) * (T->nv + 1));
    for (int i = 0; i < T->nidx; ++i)
        if (T->esh[i] != 0 && (T->twin[i] < 0 || i < T->twin[i])) {
            t->cv[2 * t->nc] = cvert(c, i); t->cv[2 * t->nc + 1] = cvert(c, nextc(T, i));
            t->cs[t->nc++] = T->esh[i];
        }
    for (int v = 0; v < T->nv; ++v)
        if (T->vsh[v] != 0) { t->sv[t->ns] = v; t->vs[t->ns++] = T->vsh[v]; }
}

/* ---- builds and comparisons --------------------------------------------- */

static ccs_surface *build(const ccs_mesh *cm, const ccs_scheme *sch, void **mem, const char *what)
{
    size_t b = 0;
    ccs_surface *s = NULL;
    ccs_error err;
    *mem = NULL;
    ccs_status st = ccs_surface_memory_bound(cm, sch, &b);
    if (st != ccs_status_ok) { fprintf(stderr, "%s: memory_bound: %s\n", what, ccs_status_string(st)); return NULL; }
    *mem = malloc(b ? b : 8);
    st = ccs_surface_build(cm, sch, *mem, b, &s, &err);
    if (st != ccs_status_ok) {
        fprintf(stderr, "%s: build: %s: %s\n", what, ccs_status_string(st), err.message);
        free(*mem); *mem = NULL;
        return NULL;
    }
    return s;
}

/* Exact sizing (under paper, the closure's rule): the bytes a build names
 * from ccs_surface_analysis_bytes are enough, 8 fewer are not. */
static void check_exact_size(const ccs_mesh *cm, const ccs_scheme *sch, const char *what)
{
    size_t a = ccs_surface_analysis_bytes(cm), bound = 0;
    ccs_error err;
    ccs_surface *s = NULL;
    if (ccs_surface_memory_bound(cm, sch, &bound) != ccs_status_ok) return;
    void *mem = malloc(bound);
    ccs_status st = ccs_surface_build(cm, sch, mem, a, &s, &err);
    if (st == ccs_status_ok) { free(mem); return; }  /* a small mesh: those bytes are enough */
    CHECK_MSG(st == ccs_status_workspace_too_small && err.bytes_needed > a && err.bytes_needed <= bound,
              "%s: at %zu analysis bytes: %s, names %zu (bound %zu)", what, a, ccs_status_string(st), err.bytes_needed,
              bound);
    size_t need = err.bytes_needed;
    CHECK_MSG(ccs_surface_build(cm, sch, mem, need, &s, &err) == ccs_status_ok, "%s: the %zu bytes named: %s", what,
              need, err.message);
    CHECK_MSG(ccs_surface_build(cm, sch, mem, need - 8, &s, &err) == ccs_status_workspace_too_small,
              "%s: 8 bytes fewer than the %zu named suffice", what, need);
    free(mem);
}

typedef struct errs { double P, D, N; long samples, identical; int flags_differ; } errs;

#define Q 7
static void compare(const ccs_surface *sm, const ccs_surface *ss, const topo *T, const unsigned char *E,
                    const int *fmap, double diag, errs *e)
{
    memset(e, 0, sizeof *e);
    long n = 0;
    for (int f = 0; f < T->nf; ++f)
        if (E[f]) n += (long)Q * Q * (T->off[f + 1] - T->off[f] == 4 ? 1 : T->off[f + 1] - T->off[f]);
    if (!n) return;
    ccs_sample *a = malloc(sizeof(ccs_sample) * n), *b = malloc(sizeof(ccs_sample) * n);
    long k = 0;
    for (int f = 0; f < T->nf; ++f) {
        if (!E[f]) continue;
        int sz = T->off[f + 1] - T->off[f], np = sz == 4 ? 1 : sz;
        int pm = ccs_surface_ptex_first(sm, f), ps = ccs_surface_ptex_first(ss, fmap[f]);
        for (int p = 0; p < np; ++p)
            for (int q = 0; q < Q * Q; ++q, ++k) {
                a[k].face = pm + p; b[k].face = ps + p;
                a[k].u = b[k].u = (q % Q) / (double)(Q - 1);
                a[k].v = b[k].v = (q / Q) / (double)(Q - 1);
            }
    }
    double *x = malloc(sizeof(double) * 12 * n), *y = malloc(sizeof(double) * 12 * n);
    unsigned char *fx = malloc((size_t)n), *fy = malloc((size_t)n);
    ccs_outputs ox = {0}, oy = {0};
    ox.P = x; ox.Su = x + 3 * n; ox.Sv = x + 6 * n; ox.N = x + 9 * n; ox.flags = fx;
    oy.P = y; oy.Su = y + 3 * n; oy.Sv = y + 6 * n; oy.N = y + 9 * n; oy.flags = fy;
    ccs_error err;
    ccs_status s1 = ccs_surface_evaluate(sm, a, (size_t)n, &ox, &err);
    CHECK_MSG(CCS_SUCCEEDED(s1), "evaluate M: %s", err.message);
    ccs_status s2 = ccs_surface_evaluate(ss, b, (size_t)n, &oy, &err);
    CHECK_MSG(CCS_SUCCEEDED(s2), "evaluate S: %s", err.message);
    for (long i = 0; i < n; ++i) {
        const double *P = x + 3 * i, *Pu = x + 3 * (n + i), *Pv = x + 3 * (2 * n + i), *PN = x + 3 * (3 * n + i);
        const double *R = y + 3 * i, *Ru = y + 3 * (n + i), *Rv = y + 3 * (2 * n + i), *RN = y + 3 * (3 * n + i);
        e->P = fmax(e->P, uu_dist(P, R) / diag);
        double du = uu_dist(Pu, Ru), dv = uu_dist(Pv, Rv), sc = fmax(uu_norm(Pu), uu_norm(Pv));
        double d = fmax(du, dv);
        if (d > 0) e->D = fmax(e->D, sc > 0 ? d / sc : 1.0);
        double ang = memcmp(PN, RN, sizeof(double) * 3) ? uu_angle(PN, RN) : 0.0;
        e->N = fmax(e->N, ang != ang ? 1.0 : ang);
        e->identical += memcmp(P, R, sizeof(double) * 3) == 0 && memcmp(Pu, Ru, sizeof(double) * 3) == 0 &&
                        memcmp(Pv, Rv, sizeof(double) * 3) == 0;
        e->flags_differ += fx[i] != fy[i];
    }
    e->samples = n;
    free(a); free(b); free(x); free(y); free(fx); free(fy);
}

/* The point at fraction t along half-edge i (its vertex to the next) as a
 * ptex sample: a quad's edge k, or half of the edges of two n-gon
 * sub-faces. */
static ccs_sample edge_point(const ccs_surface *s, const topo *T, int i, double t)
{
    int f = T->cface[i], n = T->off[f + 1] - T->off[f], k = i - T->off[f];
    ccs_sample r;
    if (n == 4) {
        double uv[2], al[2], in[2];
        uu_edge_param(k, t, uv, al, in);
        r.face = ccs_surface_ptex_first(s, f); r.u = uv[0]; r.v = uv[1];
    } else if (t <= 0.5) {
        r.face = ccs_surface_ptex_first(s, f) + k; r.u = 2 * t; r.v = 0;
    } else {
        r.face = ccs_surface_ptex_first(s, f) + (k + 1) % n; r.u = 0; r.v = 2 * (1 - t);
    }
    return r;
}

/* The border of B in a surface made of two (as a region refinement would
 * make it): sa over the B faces, sb over the others. Largest |dP| between
 * the two sides of B's border edges, over the diagonal; -1 when B has no
 * border. */
static double border_gap(const ccs_surface *sa, const ccs_surface *sb, const topo *T, const unsigned char *B,
                         double diag)
{
    long n = 0, k = 0;
    const int steps = 8;
    for (int i = 0; i < T->nidx; ++i)
        if (B[T->cface[i]] && T->twin[i] >= 0 && !B[T->cface[T->twin[i]]]) n += steps + 1;
    if (!n) return -1;
    ccs_sample *a = malloc(sizeof(ccs_sample) * n), *b = malloc(sizeof(ccs_sample) * n);
    for (int i = 0; i < T->nidx; ++i)
        if (B[T->cface[i]] && T->twin[i] >= 0 && !B[T->cface[T->twin[i]]])
            for (int q = 0; q <= steps; ++q, ++k) {
                a[k] = edge_point(sa, T, i, q / (double)steps);
                b[k] = edge_point(sb, T, T->twin[i], 1 - q / (double)steps);
            }
    double *x = malloc(sizeof(double) * 3 * n), *y = malloc(sizeof(double) * 3 * n), gap = 0;
    ccs_outputs ox = {0}, oy = {0};
    ox.P = x; oy.P = y;
    ccs_error err;
    CHECK_MSG(CCS_SUCCEEDED(ccs_surface_evaluate(sa, a, (size_t)n, &ox, &err)), "border: %s", err.message);
    CHECK_MSG(CCS_SUCCEEDED(ccs_surface_evaluate(sb, b, (size_t)n, &oy, &err)), "border: %s", err.message);
    for (long q = 0; q < n; ++q) gap = fmax(gap, uu_dist(x + 3 * q, y + 3 * q) / diag);
    free(a); free(b); free(x); free(y);
    return gap;
}

/* A surface of the faces in S, or NULL. */
typedef struct subsurf { uu_mesh m; tags t; int *fmap; void *mem; ccs_surface *s; int faces; } subsurf;

static void subsurf_free(subsurf *u)
{
    uu_mesh_free(&u->m); tags_free(&u->t); free(u->fmap); free(u->mem);
}

static int subsurf_build(const rcase *c, const topo *T, const unsigned char *S, int boundary, int method,
                         const ccs_scheme *sch, subsurf *u, const char *what)
{
    u->fmap = malloc(sizeof(int) * (T->nf + 1));
    make_sub(c, T, S, &u->m, u->fmap, &u->t);
    u->faces = u->m.nf;
    ccs_mesh cm = with_tags(&u->m, &u->t, boundary, method);
    u->s = build(&cm, sch, &u->mem, what);
    return u->s != NULL;
}

/* ---- the summary -------------------------------------------------------- */

typedef struct summary {
    int configs, skipped, levels_differ;
    double P, D, N;
    long samples, identical;
    long faces_S, faces_M;
    double bytes_S, bytes_M;
    int ctrl_a_cases, ctrl_a_small;
    double ctrl_a_max, ctrl_a_min;
    int ctrl_b_cases;
    double ctrl_b1_max, ctrl_b2_min, ctrl_b2_max, ctrl_b_gap_min, ctrl_b_gap_max;
    double off[3], gap[3];  /* per rule: M against M0 off B; the composite's border */
} summary;

static const char *rule_name(int r) { return r == 0 ? "cc" : r == 1 ? "paper" : "tuned"; }

static void run_config(const rcase *c, topo *T, int method, int boundary, int r, summary *z)
{
    static const ccs_scheme schemes[3] = {{ccs_rule_catmull_clark, 1.0}, {ccs_rule_paper, CCS_DELTA_DEFAULT},
                                          {ccs_rule_tuned, 0.0}};
    const ccs_scheme *sch = &schemes[r];
    char what[160];
    snprintf(what, sizeof what, "%s %s %s %s", c->name, method ? "chaikin" : "uniform",
             boundary ? "edge-only" : "edge+corner", rule_name(r));
    tags tm;
    whole_tags(c, T, &tm);
    ccs_mesh cm = with_tags(&c->m, &tm, boundary, method);
    void *mm;
    ccs_surface *sm = build(&cm, sch, &mm, what);
    if (!sm) { printf("  %-58s skipped: M does not build\n", what); ++z->skipped; tags_free(&tm); return; }
    if (r == 1) check_exact_size(&cm, sch, what);
    double diag = uu_bbox_diag(&c->m);
    unsigned char *B = malloc((size_t)T->nf + 1), *S = malloc((size_t)T->nf + 1);
    region_B(c, T, r != 0, B);
    region_S(c, T, B, S);
    /* M0: M without its semi-sharp values (what a region refinement leaves
     * outside B); the composite of M on B and M0 elsewhere. */
    tags t0 = tm;
    double *cs0 = malloc(sizeof(double) * (tm.nc + 1)), *vs0 = malloc(sizeof(double) * (tm.ns + 1));
    for (int k = 0; k < tm.nc; ++k) cs0[k] = is_semi(tm.cs[k]) ? 0.0 : tm.cs[k];
    for (int k = 0; k < tm.ns; ++k) vs0[k] = is_semi(tm.vs[k]) ? 0.0 : tm.vs[k];
    t0.cs = cs0; t0.vs = vs0;
    ccs_mesh cm0 = with_tags(&c->m, &t0, boundary, method);
    void *m0mem;
    ccs_surface *s0 = build(&cm0, sch, &m0mem, what);
    CHECK_MSG(s0 != NULL, "%s: M0 does not build", what);
    double gap = -1, off = 0;
    if (s0) {
        unsigned char *nb = malloc((size_t)T->nf + 1);
        int *ident = malloc(sizeof(int) * (T->nf + 1));
        for (int f = 0; f < T->nf; ++f) { nb[f] = !B[f]; ident[f] = f; }
        errs eo;
        compare(sm, s0, T, nb, ident, diag, &eo);
        off = eo.P;
        gap = border_gap(sm, s0, T, B, diag);
        free(nb); free(ident);
        z->off[r] = fmax(z->off[r], off);
        z->gap[r] = fmax(z->gap[r], gap);
        CHECK_MSG(gap <= TOL_GAP, "%s: the composite (M on B, M0 elsewhere) opens by %.3g at B's border", what, gap);
        CHECK_MSG(off <= TOL_GAP, "%s: off B, M and M0 differ by %.3g", what, off);
    }
    subsurf u = {0};
    int ok = subsurf_build(c, T, S, boundary, method, sch, &u, what);
    CHECK_MSG(ok, "%s: S does not build", what);
    if (ok) {
        errs e;
        compare(sm, u.s, T, B, u.fmap, diag, &e);
        int LM = ccs_surface_isolation_level(sm), LS = ccs_surface_isolation_level(u.s), nb = 0;
        for (int f = 0; f < T->nf; ++f) nb += B[f];
        size_t bm = ccs_surface_bytes(sm), bs = ccs_surface_bytes(u.s), b0 = s0 ? ccs_surface_bytes(s0) : 0;
        CHECK_MSG(!s0 || bm <= bs + b0, "%s: M's surface (%zu bytes) is not local: S %zu and M0 %zu", what, bm, bs, b0);
        CHECK_MSG(e.P <= TOL_P && e.D <= TOL_D && e.N <= TOL_N && !e.flags_differ,
                  "%s: S differs from M on the B faces: P %.3g D %.3g N %.3g flags %d (levels M %d S %d)", what,
                  e.P, e.D, e.N, e.flags_differ, LM, LS);
        z->levels_differ += LM != LS;
        z->P = fmax(z->P, e.P); z->D = fmax(z->D, e.D); z->N = fmax(z->N, e.N);
        z->samples += e.samples; z->identical += e.identical;
        z->faces_S += u.faces; z->faces_M += T->nf;
        z->bytes_S += (double)ccs_surface_bytes(u.s); z->bytes_M += (double)ccs_surface_bytes(sm);
        ++z->configs;
        printf("  %-58s B %4d S %4d M %4d  L %d/%d (4^L %d)  bytes S/M %.3f  P %.2g D %.2g N %.2g  same %ld/%ld"
               "  off B %.2g  border %.2g",
               what, nb, u.faces, T->nf, LS, LM, 1 << (2 * LM), (double)ccs_surface_bytes(u.s) / (double)ccs_surface_bytes(sm),
               e.P, e.D, e.N, e.identical, e.samples, off, gap);
        /* (a) one ring face fewer, preferring one that shares only a vertex. */
        unsigned char *vb = calloc((size_t)T->nv + 1, 1);
        for (int f = 0; f < T->nf; ++f)
            if (B[f]) for (int i = T->off[f]; i < T->off[f + 1]; ++i) vb[cvert(c, i)] = 1;
        int pick = -1, pick_shared = 1 << 30;
        for (int f = 0; f < T->nf; ++f) {
            if (!S[f] || B[f]) continue;
            int sh = 0;
            for (int i = T->off[f]; i < T->off[f + 1]; ++i) sh += vb[cvert(c, i)];
            if (sh < pick_shared) { pick_shared = sh; pick = f; }
        }
        free(vb);
        if (pick >= 0) {
            S[pick] = 0;
            subsurf u2 = {0};
            if (subsurf_build(c, T, S, boundary, method, sch, &u2, what)) {
                errs e2;
                compare(sm, u2.s, T, B, u2.fmap, diag, &e2);
                printf("  (a) face %d out: %.2g", pick, e2.P);
                if (!z->ctrl_a_cases || e2.P < z->ctrl_a_min) z->ctrl_a_min = e2.P;
                z->ctrl_a_max = fmax(z->ctrl_a_max, e2.P);
                ++z->ctrl_a_cases;
                z->ctrl_a_small += e2.P <= CTRL_MIN;
            } else {
                printf("  (a) face %d out: S' does not build", pick);
            }
            subsurf_free(&u2);
            S[pick] = 1;
        } else {
            printf("  (a) S = M");
        }
        /* (b) paper without the closure. */
        if (r == 1) {
            unsigned char *B1 = malloc((size_t)T->nf + 1), *S1 = malloc((size_t)T->nf + 1);
            region_B(c, T, 0, B1);
            int diff = 0;
            for (int f = 0; f < T->nf; ++f) diff += B1[f] != B[f];
            if (diff) {
                region_S(c, T, B1, S1);
                subsurf u3 = {0};
                if (subsurf_build(c, T, S1, boundary, method, sch, &u3, what)) {
                    errs e3, e4;
                    compare(sm, u3.s, T, B1, u3.fmap, diag, &e3);
                    /* B's faces that S' holds (a face the closure added
                     * from a face it added is not in S'). */
                    for (int f = 0; f < T->nf; ++f) S1[f] &= B[f];
                    compare(sm, u3.s, T, S1, u3.fmap, diag, &e4);
                    double g1 = s0 ? border_gap(sm, s0, T, B1, diag) : -1;
                    printf("  (b) no closure: B' %d S' %d: on B' %.2g, on B %.2g, border %.2g", nb - diff, u3.faces,
                           e3.P, e4.P, g1);
                    z->ctrl_b_gap_max = fmax(z->ctrl_b_gap_max, g1);
                    if (z->ctrl_b_cases == 0 || g1 < z->ctrl_b_gap_min) z->ctrl_b_gap_min = g1;
                    ++z->ctrl_b_cases;
                    z->ctrl_b1_max = fmax(z->ctrl_b1_max, e3.P);
                    if (z->ctrl_b_cases == 1 || e4.P < z->ctrl_b2_min) z->ctrl_b2_min = e4.P;
                    z->ctrl_b2_max = fmax(z->ctrl_b2_max, e4.P);
                }
                subsurf_free(&u3);
            }
            free(B1); free(S1);
        }
        printf("\n");
    }
    subsurf_free(&u);
    free(B); free(S); free(mm); free(m0mem); free(cs0); free(vs0);
    tags_free(&tm);
}

static void run_case(rcase *c, summary *z)
{
    topo T;
    topo_build(c, &T);
    if (T.dropped) printf("  %s: %d tags on no edge or repeated, dropped\n", c->name, T.dropped);
    for (int method = 0; method < 2; ++method) {
        if (c->method >= 0 && method != c->method) continue;
        for (int b = 0; b < 2; ++b)
            for (int r = 0; r < 3; ++r) run_config(c, &T, method, b, r, z);
    }
    topo_free(&T);
}

/* ---- the files ---------------------------------------------------------- */

static int by_name(const void *a, const void *b) { return strcmp(*(char *const *)a, *(char *const *)b); }

static int load_file(const char *dir, const char *fname, rcase *c)
{
    char path[2048], msg[256];
    ccs_obj o;
    snprintf(path, sizeof path, "%s/%s", dir, fname);
    if (ccs_obj_load(path, &o, msg, sizeof msg)) { fprintf(stderr, "%s\n", msg); return -1; }
    int semi = 0;
    for (int k = 0; k < o.crease_count; ++k) semi |= is_semi(o.crease_sharpness[k]);
    for (int k = 0; k < o.corner_count; ++k) semi |= is_semi(o.corner_sharpness[k]);
    if (!semi) { ccs_obj_free(&o); return 1; }
    memset(c, 0, sizeof *c);
    snprintf(c->name, sizeof c->name, "%.*s", (int)(strlen(fname) - 4), fname);
    int nidx = 0;
    for (int f = 0; f < o.face_count; ++f) nidx += o.face_sizes[f];
    uu_mesh_alloc(&c->m, o.vertex_count, o.face_count, nidx, "M");
    memcpy(c->m.pos, o.positions, sizeof(double) * 3 * (size_t)o.vertex_count);
    memcpy(c->m.sizes, o.face_sizes, sizeof(int) * (size_t)o.face_count);
    memcpy(c->m.verts, o.face_vertices, sizeof(int) * (size_t)nidx);
    c->nc = o.crease_count;
    c->cv = malloc(sizeof(int) * (2 * c->nc + 2)); c->cs = malloc(sizeof(double) * (c->nc + 1));
    if (c->nc) {  /* memcpy's source may not be NULL, even for 0 bytes */
        memcpy(c->cv, o.crease_vertices, sizeof(int) * 2 * (size_t)c->nc);
        memcpy(c->cs, o.crease_sharpness, sizeof(double) * (size_t)c->nc);
    }
    c->ns = o.corner_count;
    c->sv = malloc(sizeof(int) * (c->ns + 1)); c->vs = malloc(sizeof(double) * (c->ns + 1));
    if (c->ns) {
        memcpy(c->sv, o.corner_vertices, sizeof(int) * (size_t)c->ns);
        for (int i = 0; i < c->ns; ++i) c->vs[i] = o.corner_sharpness ? o.corner_sharpness[i] : CCS_SHARPNESS_INFINITE;
    }
    c->method = o.crease_method;
    ccs_obj_free(&o);
    return 0;
}

/* ---- synthetic cases ---------------------------------------------------- */

/* A lattice of nx x ny quads (periodic: a torus of radii 3 and 1), vertex
 * (i, j) at i + j (nx + !periodic); positions from the parameters, moved by
 * (dx, dy) where a flip needs it. */
typedef struct lattice { int nx, ny, per; double *dx, *dy; } lattice;

static int lid(const lattice *L, int i, int j)
{
    if (L->per) { i = (i % L->nx + L->nx) % L->nx; j = (j % L->ny + L->ny) % L->ny; return j * L->nx + i; }
    return j * (L->nx + 1) + i;
}
static int lq(const lattice *L, int i, int j) { return j * L->nx + i; }

static void lattice_init(lattice *L, rcase *c, int per, const char *name)
{
    memset(c, 0, sizeof *c);
    L->per = per; L->nx = per ? 16 : 10; L->ny = per ? 8 : 10;
    int nv = per ? L->nx * L->ny : (L->nx + 1) * (L->ny + 1), nf = L->nx * L->ny;
    uu_mesh_alloc(&c->m, nv, nf, 4 * nf, "M");
    snprintf(c->name, sizeof c->name, "%s", name);
    L->dx = calloc((size_t)nv, sizeof(double)); L->dy = calloc((size_t)nv, sizeof(double));
    for (int j = 0; j < L->ny; ++j)
        for (int i = 0; i < L->nx; ++i) {
            int f = lq(L, i, j);
            c->m.sizes[f] = 4;
            c->m.verts[4 * f] = lid(L, i, j); c->m.verts[4 * f + 1] = lid(L, i + 1, j);
            c->m.verts[4 * f + 2] = lid(L, i + 1, j + 1); c->m.verts[4 * f + 3] = lid(L, i, j + 1);
        }
    c->cv = malloc(sizeof(int) * 64); c->cs = malloc(sizeof(double) * 32);
    c->sv = malloc(sizeof(int) * 8); c->vs = malloc(sizeof(double) * 8);
    c->method = -1;
}

static void lattice_positions(lattice *L, rcase *c)
{
    int ni = L->per ? L->nx : L->nx + 1, nj = L->per ? L->ny : L->ny + 1;
    for (int j = 0; j < nj; ++j)
        for (int i = 0; i < ni; ++i) {
            int v = lid(L, i, j);
            double x = i + L->dx[v], y = j + L->dy[v], *p = c->m.pos + 3 * v;
            if (L->per) {
                double t = 2 * M_PI * x / L->nx, s = 2 * M_PI * y / L->ny;
                p[0] = (3 + cos(s)) * cos(t); p[1] = (3 + cos(s)) * sin(t); p[2] = sin(s) + 0.1 * sin(3 * t);
            } else {
                p[0] = x + 0.05 * sin(1.9 * y); p[1] = y + 0.05 * cos(1.3 * x);
                p[2] = 0.4 * sin(0.9 * x) * cos(0.6 * y) + 0.1 * x;
            }
        }
    free(L->dx); free(L->dy);
}

static void crease(rcase *c, int a, int b, double s)
{
    c->cv[2 * c->nc] = a; c->cv[2 * c->nc + 1] = b; c->cs[c->nc++] = s;
}

static void set_face(rcase *c, int f, int n, const int *v)
{
    /* Faces keep their slots; a triangle takes a quad's slot (sizes change,
     * so the index array is rebuilt by the caller when n != 4). */
    for (int k = 0; k < n; ++k) c->m.verts[4 * f + k] = v[k];
    c->m.sizes[f] = n;
}

/* Compacts verts after set_face with sizes < 4 (slots are 4 wide) and
 * pentagons (stored in an extra slot). */
static void compact(rcase *c, const int *extra, int nextra)
{
    int *nv = malloc(sizeof(int) * (c->m.nidx + nextra + 1)), k = 0;
    for (int f = 0; f < c->m.nf; ++f) {
        if (c->m.sizes[f] == 5) { for (int q = 0; q < 5; ++q) nv[k++] = extra[q]; continue; }
        for (int q = 0; q < c->m.sizes[f]; ++q) nv[k++] = c->m.verts[4 * f + q];
    }
    free(c->m.verts);
    c->m.verts = nv; c->m.nidx = k;
}

/* The hexagon of the quads (i, j), (i + 1, j) (vertical=1: their shared
 * edge is vertical) or (i, j), (i, j + 1); its shared edge flipped so that
 * the ends of the old edge get valence 3 and two corners valence 5. */
static void flip(lattice *L, rcase *c, int i, int j, int vertical)
{
    if (vertical) {
        int h[6] = {lid(L, i, j), lid(L, i + 1, j), lid(L, i + 2, j), lid(L, i + 2, j + 1), lid(L, i + 1, j + 1),
                    lid(L, i, j + 1)};
        int a[4] = {h[0], h[1], h[2], h[3]}, b[4] = {h[3], h[4], h[5], h[0]};
        set_face(c, lq(L, i, j), 4, a); set_face(c, lq(L, i + 1, j), 4, b);
        L->dy[h[1]] = -0.25; L->dy[h[4]] = 0.25;
    } else {
        int h[6] = {lid(L, i, j), lid(L, i + 1, j), lid(L, i + 1, j + 1), lid(L, i + 1, j + 2), lid(L, i, j + 2),
                    lid(L, i, j + 1)};
        int a[4] = {h[0], h[1], h[2], h[3]}, b[4] = {h[3], h[4], h[5], h[0]};
        set_face(c, lq(L, i, j), 4, a); set_face(c, lq(L, i, j + 1), 4, b);
        L->dx[h[2]] = 0.25; L->dx[h[5]] = -0.25;
    }
}

static int make_synthetic(rcase *out)
{
    int n = 0;
    const double vals[2] = {1.0, 2.5};
    for (int per = 0; per < 2; ++per) {
        const char *base = per ? "torus" : "grid";
        int h = per ? 0 : 5;  /* the crease's row */
        for (int ev = 0; ev < 4; ++ev)
            for (int k = 0; k < 2; ++k) {
                char name[96];
                lattice L;
                snprintf(name, sizeof name, "%s crease %.1f%s", base, vals[k],
                         ev == 1 ? " + EV3 beside" : ev == 2 ? " + EV5 beside" : ev == 3 ? " + EVs far" : "");
                rcase *c = &out[n++];
                lattice_init(&L, c, per, name);
                for (int i = 3; i < 6; ++i) crease(c, lid(&L, i, h), lid(&L, i + 1, h), vals[k]);
                if (ev == 1) flip(&L, c, 3, h + 1, 1);  /* valence 3 at (4, h+1), 5 at (3, h+1) */
                if (ev == 2) flip(&L, c, 4, h + 1, 0);  /* valence 5 at (4, h+1), 3 at row h+2 */
                if (ev == 3) flip(&L, c, 7, h + 3, 1);  /* outside S: valence 3 at (8, h+3), (8, h+4) */
                lattice_positions(&L, c);
            }
        {   /* a semi-sharp vertex beside an EV */
            lattice L;
            rcase *c = &out[n++];
            lattice_init(&L, c, per, per ? "torus vertex 2.5 + EV3 beside" : "grid vertex 2.5 + EV3 beside");
            c->sv[0] = lid(&L, 4, h); c->vs[0] = 2.5; c->ns = 1;
            flip(&L, c, 3, h + 1, 1);
            lattice_positions(&L, c);
        }
        {   /* a semi-sharp crease ending on an infinitely sharp one */
            lattice L;
            rcase *c = &out[n++];
            lattice_init(&L, c, per, per ? "torus semi 1.5 meets infinite" : "grid semi 1.5 meets infinite");
            int jn = per ? L.ny : L.ny;
            for (int j = 0; j < jn; ++j) crease(c, lid(&L, 6, j), lid(&L, 6, j + 1), 10.0);
            for (int i = 3; i < 6; ++i) crease(c, lid(&L, i, h), lid(&L, i + 1, h), 1.5);
            crease(c, lid(&L, 6, h), lid(&L, 7, h), 0.5);
            lattice_positions(&L, c);
        }
        {   /* a triangle and a pentagon with a semi-sharp edge between them */
            lattice L;
            rcase *c = &out[n++];
            lattice_init(&L, c, per, per ? "torus tri+pentagon 2" : "grid tri+pentagon 2");
            int hx[6] = {lid(&L, 4, h + 1), lid(&L, 5, h + 1), lid(&L, 6, h + 1), lid(&L, 6, h + 2),
                         lid(&L, 5, h + 2), lid(&L, 4, h + 2)};
            int tri[3] = {hx[1], hx[2], hx[3]}, pent[5] = {hx[3], hx[4], hx[5], hx[0], hx[1]};
            set_face(c, lq(&L, 5, h + 1), 3, tri);
            c->m.sizes[lq(&L, 4, h + 1)] = 5;
            compact(c, pent, 1);
            crease(c, hx[1], hx[3], 2.0);
            L.dy[hx[4]] = 0.25;
            lattice_positions(&L, c);
        }
    }
    return n;
}

int main(void)
{
    summary z;
    memset(&z, 0, sizeof z);
    char dir[1024];
    snprintf(dir, sizeof dir, "%s/meshes", CCS_DATA_DIR);
    DIR *d = opendir(dir);
    CHECK_MSG(d != NULL, "cannot open %s", dir);
    char *names[256];
    int nn = 0, files = 0;
    for (struct dirent *e; d && (e = readdir(d)) && nn < 256;) {
        size_t l = strlen(e->d_name);
        if (l > 4 && strcmp(e->d_name + l - 4, ".obj") == 0) names[nn++] = strdup(e->d_name);
    }
    if (d) closedir(d);
    qsort(names, (size_t)nn, sizeof names[0], by_name);
    printf("files with semi-sharp tags (columns: faces of B, S, M; levels S/M; bytes of S over M; max errors on B;\n"
           "samples bit-identical; (a) one ring face out; (b) paper without the EV closure)\n");
    for (int i = 0; i < nn; ++i) {
        rcase c;
        if (load_file(dir, names[i], &c) == 0) {
            ++files;
            run_case(&c, &z);
            rcase_free(&c);
        }
        free(names[i]);
    }
    printf("synthetic cases\n");
    rcase syn[32];
    int ns = make_synthetic(syn);
    for (int i = 0; i < ns; ++i) { run_case(&syn[i], &z); rcase_free(&syn[i]); }

    printf("summary: %d files, %d synthetic cases, %d configurations (%d skipped, %d with other levels in S than M);\n"
           "  %ld samples on B faces, %ld bit-identical; max P %.3g of the diagonal, D %.3g relative, N %.3g rad;\n"
           "  faces S/M %ld/%ld (%.3f), surface bytes S/M %.3f;\n"
           "  (a) %d cases: one ring face out moves B by %.3g..%.3g of the diagonal, %d of them <= %.0e;\n"
           "  (b) %d paper cases where the closure adds faces: without it %.3g on B' (its own claim), %.3g..%.3g on B,\n"
           "      border of the composite %.3g..%.3g;\n"
           "  composite (M on B, M0 without the semi-sharp values elsewhere): border cc %.3g paper %.3g tuned %.3g;\n"
           "  M against M0 off B: cc %.3g paper %.3g tuned %.3g of the diagonal\n",
           files, ns, z.configs, z.skipped, z.levels_differ, z.samples, z.identical, z.P, z.D, z.N, z.faces_S,
           z.faces_M, (double)z.faces_S / (double)z.faces_M, z.bytes_S / z.bytes_M, z.ctrl_a_cases, z.ctrl_a_min,
           z.ctrl_a_max, z.ctrl_a_small, CTRL_MIN, z.ctrl_b_cases, z.ctrl_b1_max, z.ctrl_b2_min, z.ctrl_b2_max, z.ctrl_b_gap_min,
           z.ctrl_b_gap_max, z.gap[0], z.gap[1], z.gap[2], z.off[0], z.off[1], z.off[2]);
    CHECK(files >= 15);
    CHECK(z.configs >= 150);
    CHECK_MSG(z.ctrl_a_cases > 0 && z.ctrl_a_max > CTRL_MIN, "control (a): removing a ring face changed nothing");
    CHECK_MSG(z.ctrl_b_cases > 0 && z.ctrl_b_gap_max > CTRL_MIN, "control (b): no case where the closure matters");
    return TEST_RESULT();
}
