/* Infinitely sharp creases (issue 18) through the public API, on grids
 * and cubes with crease lines, segments (dart ends), single edges, crease
 * corners, an L turn (one face on one side), creases through and ending at
 * extraordinary vertices, and sharp vertices, in both boundary modes:
 *   - a crease without dart ends equals the mesh cut along it, built by
 *     this test (one vertex per fan, found by walking faces through smooth
 *     edges) with its crease corners given as corner_vertices: the same
 *     values within 1e-14;
 *   - along a crease the limit is the cubic B-spline of the crease polygon,
 *     and the two sides agree there;
 *   - near a dart the surface tends to the value at the dart (the dart's
 *     limit point; a wrong one would jump: the stored nets are relative to
 *     it), |P(2^-k, 2^-k) - P(0, 0)| <= 4 * 0.7^k * size;
 *   - a topology and ccs_surface_update of moved positions equal a
 *     ccs_surface_build of them bit for bit, a sample set equals
 *     ccs_surface_evaluate bit for bit, and ccs_surface_evaluate_grid
 *     equals it to rounding (1e-13 of the size);
 *   - crease errors: not an edge, repeated edge or vertex, negative or NaN
 *     sharpness (invalid_crease, naming the edge), NULL arrays
 *     (invalid_argument); a semi-sharp vertex builds;
 *   - the update, set and grid checks also on two semi-sharp cases
 *     (Chaikin; a third of the creases and the sharp vertices semi-sharp),
 *     and their locality: faces whose corners touch no semi-sharp value
 *     keep the surface they have without those values.
 * OpenSubdiv is the oracle in tests/osd/test_osd_creases.cpp. */
#include "unit_util.h"

#define G 8  /* grid of G x G quads */
#define MAXC 64

typedef struct cfg {
    const char *name;
    int cube;                 /* else the grid */
    int nc, cv[2 * MAXC];     /* crease edges */
    int ns, sv[8];            /* sharp vertices */
    int darts;                /* has dart ends (no cut equivalent) */
    double semi;              /* > 0: every third crease and the sharp
                                 vertices semi-sharp (this value), Chaikin */
} cfg;

static int gid(int i, int j) { return j * (G + 1) + i; }

static void grid_mesh(uu_mesh *m, double phase)
{
    uu_mesh_alloc(m, (G + 1) * (G + 1), G * G, 4 * G * G, "grid");
    for (int j = 0; j <= G; ++j)
        for (int i = 0; i <= G; ++i) {
            double *p = m->pos + 3 * gid(i, j);
            p[0] = i + 0.1 * sin(2.1 * j + phase);
            p[1] = j + 0.1 * cos(1.7 * i);
            p[2] = 0.4 * sin(1.3 * i + phase) * cos(0.7 * j) + (j == G / 2 ? 0.8 : 0.0);
        }
    for (int j = 0; j < G; ++j)
        for (int i = 0; i < G; ++i) {
            int f = j * G + i;
            m->sizes[f] = 4;
            m->verts[4 * f] = gid(i, j); m->verts[4 * f + 1] = gid(i + 1, j);
            m->verts[4 * f + 2] = gid(i + 1, j + 1); m->verts[4 * f + 3] = gid(i, j + 1);
        }
}

static void add(cfg *c, int a, int b) { c->cv[2 * c->nc] = a; c->cv[2 * c->nc + 1] = b; ++c->nc; }

static int make_cfgs(cfg *c)
{
    int n = 0, h = G / 2;
    memset(c, 0, sizeof(cfg) * 14);
    c[n].name = "line";
    for (int i = 0; i < G; ++i) add(&c[n], gid(i, h), gid(i + 1, h));
    ++n;
    c[n].name = "segment (darts)";
    for (int i = 2; i < 6; ++i) add(&c[n], gid(i, h), gid(i + 1, h));
    c[n].darts = 1;
    ++n;
    c[n].name = "one edge";        add(&c[n], gid(3, h), gid(4, h)); c[n].darts = 1; ++n;
    c[n].name = "T junction";
    for (int i = 0; i < G; ++i) add(&c[n], gid(i, h), gid(i + 1, h));
    for (int j = h; j < G; ++j) add(&c[n], gid(3, j), gid(3, j + 1));
    ++n;
    c[n].name = "cross";
    for (int i = 0; i < G; ++i) { add(&c[n], gid(i, h), gid(i + 1, h)); add(&c[n], gid(h, i), gid(h, i + 1)); }
    ++n;
    c[n].name = "L turn";
    for (int i = 0; i < 4; ++i) add(&c[n], gid(i, h), gid(i + 1, h));
    for (int j = h; j < G; ++j) add(&c[n], gid(4, j), gid(4, j + 1));
    ++n;
    c[n].name = "loop";
    for (int i = 2; i < 6; ++i) {
        add(&c[n], gid(i, 2), gid(i + 1, 2)); add(&c[n], gid(i, 6), gid(i + 1, 6));
        add(&c[n], gid(2, i), gid(2, i + 1)); add(&c[n], gid(6, i), gid(6, i + 1));
    }
    ++n;
    c[n].name = "line + sharp vertices";
    for (int i = 0; i < G; ++i) add(&c[n], gid(i, h), gid(i + 1, h));
    c[n].ns = 2; c[n].sv[0] = gid(3, h); c[n].sv[1] = gid(5, 2);
    ++n;
    /* uu_cube: 8 valence-3 vertices. */
    c[n].name = "cube face loop";  c[n].cube = 1; add(&c[n], 0, 1); add(&c[n], 1, 2); add(&c[n], 2, 3); add(&c[n], 3, 0); ++n;
    c[n].name = "cube edge (valence-3 darts)"; c[n].cube = 1; add(&c[n], 0, 1); c[n].darts = 1; ++n;
    c[n].name = "cube path (dart, valence-3 crease)"; c[n].cube = 1; add(&c[n], 0, 1); add(&c[n], 1, 2); c[n].darts = 1; ++n;
    /* Semi-sharp (their surfaces: test_crease_oracle): here the same paths
     * as the others, 3 steps deep. */
    c[n].name = "line + sharp vertices, semi-sharp 2.5";
    for (int i = 0; i < G; ++i) add(&c[n], gid(i, h), gid(i + 1, h));
    c[n].ns = 2; c[n].sv[0] = gid(3, h); c[n].sv[1] = gid(5, 2); c[n].semi = 2.5; c[n].darts = 1;
    ++n;
    c[n].name = "cube path, semi-sharp 1.5"; c[n].cube = 1; add(&c[n], 0, 1); add(&c[n], 1, 2); add(&c[n], 2, 3);
    c[n].semi = 1.5; c[n].darts = 1;
    ++n;
    return n;
}

static void base_mesh(const cfg *c, uu_mesh *m, double phase)
{
    if (c->cube) {
        uu_cube(m);
        for (int v = 0; v < m->nv; ++v) m->pos[3 * v + 2] += 0.2 * sin(v + phase);
    } else {
        grid_mesh(m, phase);
    }
}

static ccs_mesh creased(const cfg *c, const uu_mesh *m, int boundary, double *sharp, double *vsharp)
{
    ccs_mesh cm = uu_ccs_mesh(m);
    cm.boundary = boundary;
    for (int i = 0; i < c->nc; ++i) sharp[i] = c->semi > 0 && i % 3 == 0 ? c->semi : i % 3 ? 10.0 : 12.5;  /* >= 10 is infinite */
    for (int i = 0; i < c->ns; ++i) vsharp[i] = c->semi > 0 ? c->semi : 10.0;
    if (c->semi > 0) cm.crease_method = ccs_crease_chaikin;
    cm.crease_count = c->nc; cm.crease_vertices = c->cv; cm.crease_sharpness = sharp;
    cm.sharp_vertex_count = c->ns; cm.sharp_vertices = c->sv; cm.vertex_sharpness = vsharp;
    return cm;
}

static ccs_surface *build(const ccs_mesh *cm, void **mem, ccs_error *err)
{
    ccs_scheme sch = {ccs_rule_catmull_clark, 1.0};
    size_t b = 0;
    ccs_surface *s = NULL;
    *mem = NULL;
    if (ccs_surface_memory_bound(cm, &sch, &b) != ccs_status_ok) return NULL;
    *mem = malloc(b);
    if (ccs_surface_build(cm, &sch, *mem, b, &s, err) != ccs_status_ok) { free(*mem); *mem = NULL; return NULL; }
    return s;
}

/* A semi-sharp mesh's build sizes itself exactly, as any other's: from
 * ccs_surface_analysis_bytes it names the bytes it needs, which are
 * enough, and 8 fewer are not (the region's S is built before the figure,
 * lib/mesh_region.c); the bound covers it. */
static void check_exact_size(const ccs_mesh *cm, const char *name)
{
    ccs_scheme sch = {ccs_rule_paper, CCS_DELTA_DEFAULT};
    ccs_error err;
    ccs_surface *s = NULL;
    size_t a = ccs_surface_analysis_bytes(cm), bound = 0;
    CHECK(ccs_surface_memory_bound(cm, &sch, &bound) == ccs_status_ok);
    void *mem = malloc(bound);
    ccs_status st = ccs_surface_build(cm, &sch, mem, a, &s, &err);
    if (st == ccs_status_ok) { free(mem); return; }  /* a small mesh: those bytes are enough */
    CHECK_MSG(st == ccs_status_workspace_too_small && err.bytes_needed > a && err.bytes_needed <= bound,
              "%s: %zu analysis bytes: %s, needs %zu (bound %zu)", name, a, ccs_status_string(st), err.bytes_needed, bound);
    size_t need = err.bytes_needed;
    CHECK_MSG(ccs_surface_build(cm, &sch, mem, need, &s, &err) == ccs_status_ok, "%s: %zu bytes named: %s", name, need,
              err.message);
    CHECK_MSG(ccs_surface_build(cm, &sch, mem, need - 8, &s, &err) == ccs_status_workspace_too_small,
              "%s: %zu bytes (8 fewer than named) suffice", name, need - 8);
    free(mem);
}

/* ---- the mesh cut by this test ------------------------------------------ */

static int is_sharp(const cfg *c, int a, int b)
{
    for (int i = 0; i < c->nc; ++i)
        if ((c->cv[2 * i] == a && c->cv[2 * i + 1] == b) || (c->cv[2 * i] == b && c->cv[2 * i + 1] == a)) return 1;
    return 0;
}

static int find_root(int *p, int x) { while (p[x] != x) x = p[x] = p[p[x]]; return x; }

/* Face corners (f, k) of one vertex are joined across every smooth edge
 * the two faces share at it; each class becomes a vertex. Corners: copies
 * of vertices with 3+ sharp edges (boundary edges counted), sharp
 * vertices, and (edge-and-corner) one-face vertices of the true boundary. */
static void cut_mesh(const cfg *c, const uu_mesh *m, int boundary, uu_mesh *out, int **corners, int *ncorners)
{
    int N = m->nidx, *par = malloc(sizeof(int) * N), *id = malloc(sizeof(int) * N), *start = malloc(sizeof(int) * (m->nf + 1));
    for (int f = 0, s = 0; f <= m->nf; s += f < m->nf ? m->sizes[f] : 0, ++f) start[f] = s;
    for (int i = 0; i < N; ++i) par[i] = i;
    /* Corner (f,k) at vertex v: its edges v->next and prev->v. */
    for (int f = 0; f < m->nf; ++f)
        for (int k = 0; k < m->sizes[f]; ++k) {
            int n = m->sizes[f], v = m->verts[start[f] + k], w = m->verts[start[f] + (k + 1) % n];
            if (is_sharp(c, v, w)) continue;
            for (int g = 0; g < m->nf; ++g)
                for (int q = 0; q < m->sizes[g]; ++q) {
                    int ng = m->sizes[g];
                    if (m->verts[start[g] + q] == w && m->verts[start[g] + (q + 1) % ng] == v) {
                        /* (f,k) at v joins (g, q+1) at v; (f,k+1) at w joins (g,q) at w. */
                        int a1 = find_root(par, start[f] + k), b1 = find_root(par, start[g] + (q + 1) % ng);
                        par[a1] = b1;
                        int a2 = find_root(par, start[f] + (k + 1) % n), b2 = find_root(par, start[g] + q);
                        par[a2] = b2;
                    }
                }
        }
    int nv = 0;
    for (int i = 0; i < N; ++i) id[i] = -1;
    int *src = malloc(sizeof(int) * N);
    for (int i = 0; i < N; ++i) {
        int r = find_root(par, i);
        if (id[r] < 0) { id[r] = nv; src[nv] = m->verts[i]; ++nv; }
        id[i] = id[r];
    }
    uu_mesh_alloc(out, nv, m->nf, N, "cut");
    memcpy(out->sizes, m->sizes, sizeof(int) * m->nf);
    for (int i = 0; i < N; ++i) out->verts[i] = id[i];
    for (int v = 0; v < nv; ++v) memcpy(out->pos + 3 * v, m->pos + 3 * src[v], sizeof(double) * 3);
    /* Sharp-edge counts of input vertices (boundary edges: twice per
     * boundary vertex, found as edges with one face), faces per copy. */
    int *cnt = calloc((size_t)m->nv, sizeof(int)), *faces = calloc((size_t)nv, sizeof(int));
    int *tb = calloc((size_t)m->nv, sizeof(int));
    for (int f = 0; f < m->nf; ++f)
        for (int k = 0; k < m->sizes[f]; ++k) {
            int n = m->sizes[f], v = m->verts[start[f] + k], w = m->verts[start[f] + (k + 1) % n], twin = 0;
            for (int g = 0; g < m->nf && !twin; ++g)
                for (int q = 0; q < m->sizes[g]; ++q)
                    if (m->verts[start[g] + q] == w && m->verts[start[g] + (q + 1) % m->sizes[g]] == v) twin = 1;
            if (!twin) { cnt[v]++; cnt[w]++; tb[v] = tb[w] = 1; }
            ++faces[id[start[f] + k]];
        }
    for (int i = 0; i < c->nc; ++i) { cnt[c->cv[2 * i]]++; cnt[c->cv[2 * i + 1]]++; }
    *corners = malloc(sizeof(int) * (nv + 1));
    *ncorners = 0;
    for (int v = 0; v < nv; ++v) {
        int o = src[v], sharpv = 0;
        for (int i = 0; i < c->ns; ++i) sharpv |= c->sv[i] == o;
        int crease_edges = cnt[o] - (tb[o] ? 2 : 0);
        if (cnt[o] >= 3 || sharpv || (boundary == ccs_boundary_edge_and_corner && tb[o] && !crease_edges && faces[v] == 1))
            (*corners)[(*ncorners)++] = v;
    }
    free(par); free(id); free(start); free(src); free(cnt); free(faces); free(tb);
}

/* ---- checks ------------------------------------------------------------- */

static double size_of(const uu_mesh *m) { return uu_bbox_diag(m); }

static void check_cut(const cfg *c, const uu_mesh *m, int boundary, ccs_surface *s)
{
    uu_mesh cm;
    int *corners, nco;
    cut_mesh(c, m, boundary, &cm, &corners, &nco);
    ccs_mesh k = uu_ccs_mesh(&cm);
    k.boundary = ccs_boundary_edge_only;
    k.corner_count = nco; k.corner_vertices = corners;
    void *mem;
    ccs_error err;
    ccs_surface *t = build(&k, &mem, &err);
    CHECK_MSG(t != NULL, "%s: cut mesh build: %s", c->name, err.message);
    if (t) {
        int P = ccs_surface_ptex_face_count(s);
        CHECK(P == ccs_surface_ptex_face_count(t));
        double worst = 0, tol = 1e-14 * size_of(m);
        for (int f = 0; f < P; ++f)
            for (int q = 0; q < 25; ++q) {
                ccs_sample smp = {f, (q % 5) / 4.0, (q / 5) / 4.0};
                double a[9], b[9];
                ccs_outputs oa = {0}, ob = {0};
                oa.P = a; oa.Su = a + 3; oa.Sv = a + 6; ob.P = b; ob.Su = b + 3; ob.Sv = b + 6;
                ccs_status sa = ccs_surface_evaluate(s, &smp, 1, &oa, &err), sb = ccs_surface_evaluate(t, &smp, 1, &ob, &err);
                CHECK(sa == sb);
                for (int x = 0; x < 3; ++x) worst = fmax(worst, fabs(a[x] - b[x]));
            }
        CHECK_MSG(worst <= tol, "%s boundary %d: creased vs cut mesh %.3g", c->name, boundary, worst);
        printf("  %-36s cut mesh: worst |dP| %.2g\n", c->name, worst);
        free(mem);
    }
    free(corners);
    uu_mesh_free(&cm);
}

/* Along a full grid crease line (row G/2, faces below have v = 1 there):
 * the B-spline of the crease polygon, both sides. */
static void check_bspline(const uu_mesh *m, ccs_surface *s, int i0, int i1)
{
    double worst = 0;
    ccs_error err;
    for (int i = i0; i < i1; ++i)
        for (int q = 0; q <= 8; ++q) {
            double t = q / 8.0, w[4] = {(1 - t) * (1 - t) * (1 - t) / 6, (3 * t * t * t - 6 * t * t + 4) / 6,
                                        (-3 * t * t * t + 3 * t * t + 3 * t + 1) / 6, t * t * t / 6};
            double ref[3] = {0, 0, 0};
            for (int k = 0; k < 4; ++k)
                for (int x = 0; x < 3; ++x) ref[x] += w[k] * m->pos[3 * gid(i - 1 + k, G / 2) + x];
            ccs_sample smp[2] = {{(G / 2 - 1) * G + i, t, 1.0}, {(G / 2) * G + i, t, 0.0}};
            double P[6];
            ccs_outputs o = {0};
            o.P = P;
            CHECK(CCS_SUCCEEDED(ccs_surface_evaluate(s, smp, 2, &o, &err)));
            for (int x = 0; x < 3; ++x) worst = fmax(worst, fmax(fabs(P[x] - ref[x]), fabs(P[3 + x] - ref[x])));
        }
    CHECK_MSG(worst <= 1e-13 * size_of(m), "crease B-spline %.3g", worst);
}

/* Every ptex corner that is a dart: P(2^-k, 2^-k) -> P(0, 0). */
static void check_dart_limit(const cfg *c, const uu_mesh *m, ccs_surface *s, const int *is_dart_vertex)
{
    ccs_error err;
    double size = size_of(m), worst_ratio = 0;
    int seen = 0;
    for (int f = 0; f < m->nf; ++f) {
        for (int k = 0; k < 4; ++k) {
            if (!is_dart_vertex[m->verts[4 * f + k]]) continue;
            /* ptex (0,0) of a quad is its corner 0; rotate the sample. */
            static const double cu[4] = {0, 1, 1, 0}, cv[4] = {0, 0, 1, 1};
            double P0[3];
            ccs_outputs o = {0};
            o.P = P0;
            ccs_sample s0 = {f, cu[k], cv[k]};
            CHECK(CCS_SUCCEEDED(ccs_surface_evaluate(s, &s0, 1, &o, &err)));
            for (int e = 4; e <= 40; e += 4) {
                double d = ldexp(1.0, -e), P[3];
                ccs_sample s1 = {f, cu[k] ? 1 - d : d, cv[k] ? 1 - d : d};
                o.P = P;
                CHECK(CCS_SUCCEEDED(ccs_surface_evaluate(s, &s1, 1, &o, &err)));
                double dist = uu_dist(P, P0), bound = 4 * pow(0.7, e) * size;
                worst_ratio = fmax(worst_ratio, dist / bound);
                CHECK_MSG(dist <= bound + 1e-15 * size, "%s: face %d corner %d at 2^-%d: %.3g from the dart's value",
                          c->name, f, k, e, dist);
            }
            ++seen;
        }
    }
    CHECK_MSG(seen > 0, "%s: no dart corner found", c->name);
    printf("  %-36s darts: %d corners, worst |P(d,d) - P(0,0)| / (4 0.7^k size) %.2g\n", c->name, seen, worst_ratio);
}

static void check_update_and_set(const cfg *c, int boundary)
{
    uu_mesh a, b;
    base_mesh(c, &a, 0.0);
    base_mesh(c, &b, 1.3);
    double sharp[MAXC], vsharp[8];
    ccs_mesh cm = creased(c, &a, boundary, sharp, vsharp);
    ccs_scheme sch = {ccs_rule_catmull_clark, 1.0};
    ccs_error err;
    size_t sb = ccs_topology_scratch_bytes(&cm), tb = 0, ub = 0;
    void *scr = malloc(sb);
    CHECK(ccs_topology_measure(&cm, &sch, scr, sb, &tb, &ub, &err) == ccs_status_ok);
    void *tm = malloc(tb), *um = malloc(ub);
    ccs_topology *topo = NULL;
    CHECK_MSG(ccs_topology_build(&cm, &sch, tm, tb, scr, sb, &topo, &err) == ccs_status_ok, "%s", err.message);
    ccs_surface *us = NULL;
    CHECK(ccs_surface_update(topo, b.pos, 0, um, ub, &us, &err) == ccs_status_ok);
    ccs_mesh cb = creased(c, &b, boundary, sharp, vsharp);
    void *bm;
    ccs_surface *bs = build(&cb, &bm, &err);
    CHECK(bs != NULL);
    if (us && bs) {
        int P = ccs_surface_ptex_face_count(bs), n = P * 49;
        ccs_sample *smp = malloc(sizeof(ccs_sample) * n);
        for (int i = 0; i < n; ++i) {
            int q = (i * 7919) % 49;  /* shuffled order */
            smp[i].face = (i * 31) % P;
            smp[i].u = (q % 7) / 6.0;
            smp[i].v = (q / 7) / 6.0;
        }
        double *x = malloc(sizeof(double) * 9 * n), *y = malloc(sizeof(double) * 9 * n), *z = malloc(sizeof(double) * 9 * n);
        ccs_outputs ox = {0}, oy = {0}, oz = {0};
        ox.P = x; ox.Su = x + 3 * n; ox.Sv = x + 6 * n;
        oy.P = y; oy.Su = y + 3 * n; oy.Sv = y + 6 * n;
        oz.P = z; oz.Su = z + 3 * n; oz.Sv = z + 6 * n;
        CHECK(ccs_surface_evaluate(bs, smp, (size_t)n, &ox, &err) == ccs_status_ok || err.status == ccs_status_ok_corner);
        ccs_surface_evaluate(us, smp, (size_t)n, &oy, &err);
        CHECK_MSG(memcmp(x, y, sizeof(double) * 9 * n) == 0, "%s: update differs from build", c->name);
        size_t setb = ccs_sample_set_bytes(bs, (size_t)n);
        void *setm = malloc(setb);
        ccs_sample_set *set = NULL;
        CHECK(ccs_sample_set_build(us, smp, (size_t)n, setm, setb, &set, &err) == ccs_status_ok);
        if (set) ccs_sample_set_evaluate(bs, set, &oz, &err);
        CHECK_MSG(memcmp(x, z, sizeof(double) * 9 * n) == 0, "%s: sample set differs", c->name);
        /* The grid path: ccs_surface_evaluate's values to rounding. */
        double gw = 0, g[3 * 81], e[3];
        for (int f = 0; f < P; ++f) {
            ccs_outputs og = {0}, oe = {0};
            og.P = g; oe.P = e;
            CHECK(ccs_surface_evaluate_grid(us, f, 8, &og, &err) == ccs_status_ok);
            for (int q = 0; q < 81; ++q) {
                ccs_sample one = {f, (q % 9) / 8.0, (q / 9) / 8.0};
                ccs_surface_evaluate(us, &one, 1, &oe, &err);
                gw = fmax(gw, uu_dist(g + 3 * q, e));
            }
        }
        CHECK_MSG(gw <= 1e-13 * uu_bbox_diag(&b), "%s: grid differs by %.3g", c->name, gw);
        free(setm); free(smp); free(x); free(y); free(z);
    }
    free(bm); free(scr); free(tm); free(um);
    uu_mesh_free(&a); uu_mesh_free(&b);
}

/* Locality of semi-sharp values (the premise of refining only near them):
 * the limit over a face none of whose corners has a semi-sharp edge or
 * vertex sharpness equals the limit without those values (plain
 * Catmull-Clark: the extra steps change nothing there); over faces that
 * touch them it differs. */
static void check_semi_locality(const cfg *c, int boundary)
{
    uu_mesh m;
    base_mesh(c, &m, 0.0);
    double sharp[MAXC], vsharp[8], sharp0[MAXC], vsharp0[8];
    ccs_mesh cm = creased(c, &m, boundary, sharp, vsharp), c0 = creased(c, &m, boundary, sharp0, vsharp0);
    unsigned char *touched = calloc((size_t)m.nv, 1);
    for (int i = 0; i < c->nc; ++i)
        if (sharp[i] < 10) { sharp0[i] = 0; touched[c->cv[2 * i]] = touched[c->cv[2 * i + 1]] = 1; }
    for (int i = 0; i < c->ns; ++i)
        if (vsharp[i] < 10) { vsharp0[i] = 0; touched[c->sv[i]] = 1; }
    void *ma, *mb;
    ccs_error err;
    ccs_surface *sa = build(&cm, &ma, &err), *sb = build(&c0, &mb, &err);
    CHECK(sa && sb);
    double far = 0, near = 0;
    for (int f = 0; f < m.nf && sa && sb; ++f) {
        int t = 0;
        for (int k = 0; k < 4; ++k) t |= touched[m.verts[4 * f + k]];
        for (int q = 0; q < 49; ++q) {
            ccs_sample one = {f, (q % 7) / 6.0, (q / 7) / 6.0};
            double pa[3], pb[3];
            ccs_outputs oa = {0}, ob = {0};
            oa.P = pa; ob.P = pb;
            ccs_surface_evaluate(sa, &one, 1, &oa, NULL);
            ccs_surface_evaluate(sb, &one, 1, &ob, NULL);
            double d = uu_dist(pa, pb);
            if (t) near = fmax(near, d); else far = fmax(far, d);
        }
    }
    double size = uu_bbox_diag(&m);
    printf("  %-38s faces off the semi-sharp values: %.2g of the size; on them: %.2g\n", c->name, far / size, near / size);
    CHECK_MSG(far <= 1e-13 * size, "%s: a face off the semi-sharp values moved by %.3g", c->name, far);
    CHECK_MSG(near >= 1e-4 * size, "%s: the semi-sharp values moved nothing (%.3g)", c->name, near);
    free(ma); free(mb); free(touched);
    uu_mesh_free(&m);
}

/* A large mesh with one short semi-sharp crease: only its region takes
 * the 6 steps. Refining the whole of this 260 x 260 grid would pass the
 * 32-bit indices (and take some 100 GB); the build and the topology size
 * themselves from the figures they name, and an update equals the build
 * bit for bit near the crease. */
static void check_large_region(void)
{
    enum { N = 260 };
    uu_mesh m;
    uu_mesh_alloc(&m, (N + 1) * (N + 1), N * N, 4 * N * N, "grid260");
    for (int j = 0; j <= N; ++j)
        for (int i = 0; i <= N; ++i) {
            double *p = m.pos + 3 * (j * (N + 1) + i);
            p[0] = i; p[1] = j; p[2] = 0.1 * sin(0.3 * i + 0.2 * j);
        }
    for (int j = 0, f = 0; j < N; ++j)
        for (int i = 0; i < N; ++i, ++f) {
            int a = j * (N + 1) + i;
            m.sizes[f] = 4;
            m.verts[4 * f] = a; m.verts[4 * f + 1] = a + 1; m.verts[4 * f + 2] = a + N + 2; m.verts[4 * f + 3] = a + N + 1;
        }
    int c0 = 130 * (N + 1) + 130, cv[4] = {c0, c0 + 1, c0 + 1, c0 + 2};
    double cs[2] = {5.5, 5.5};
    ccs_mesh cm = uu_ccs_mesh(&m);
    cm.crease_count = 2; cm.crease_vertices = cv; cm.crease_sharpness = cs;
    ccs_scheme sch = {ccs_rule_catmull_clark, 1.0};
    ccs_error err;
    ccs_surface *s = NULL, *u = NULL;
    size_t a = ccs_surface_analysis_bytes(&cm);
    void *mem = malloc(a);
    ccs_status st = ccs_surface_build(&cm, &sch, mem, a, &s, &err);
    CHECK_MSG(st == ccs_status_workspace_too_small && err.bytes_needed > a, "large region: %s", err.message);
    size_t need = err.bytes_needed;
    free(mem);
    mem = malloc(need);
    st = ccs_surface_build(&cm, &sch, mem, need, &s, &err);
    CHECK_MSG(st == ccs_status_ok, "large region: build in %zu bytes: %s", need, err.message);
    if (st != ccs_status_ok) { free(mem); uu_mesh_free(&m); return; }
    CHECK(ccs_surface_isolation_level(s) == 6);
    void *scr = malloc(a);
    size_t tb = 0, ub = 0;
    st = ccs_topology_measure(&cm, &sch, scr, a, &tb, &ub, &err);
    CHECK_MSG(st == ccs_status_workspace_too_small && err.bytes_needed > a, "large region: measure: %s", err.message);
    size_t sneed = err.bytes_needed;
    free(scr);
    scr = malloc(sneed);
    CHECK(ccs_topology_measure(&cm, &sch, scr, sneed, &tb, &ub, &err) == ccs_status_ok);
    void *tmem = malloc(tb), *umem = malloc(ub);
    ccs_topology *t = NULL;
    CHECK_MSG(ccs_topology_build(&cm, &sch, tmem, tb, scr, sneed, &t, &err) == ccs_status_ok, "large region: %s",
              err.message);
    CHECK(t && ccs_surface_update(t, m.pos, 0, umem, ub, &u, &err) == ccs_status_ok);
    printf("  large region: %d quads, build %zu bytes (surface %zu), topology %zu, scratch %zu\n", N * N, need,
           ccs_surface_bytes(s), tb, sneed);
    CHECK(need < (size_t)256 << 20 && tb < (size_t)64 << 20 && sneed < (size_t)256 << 20);  /* the whole: ~100 GB */
    if (u) {
        enum { K = 64 };
        ccs_sample q[K];
        double P1[3 * K], P2[3 * K];
        ccs_outputs o1 = {0}, o2 = {0};
        o1.P = P1; o2.P = P2;
        for (int k = 0; k < K; ++k) {
            q[k].face = (129 + k / 16) * N + 128 + (k / 4) % 4;
            q[k].u = (k % 4) / 3.0; q[k].v = 0.37;
        }
        CHECK(ccs_surface_evaluate(s, q, K, &o1, &err) == ccs_status_ok);
        CHECK(ccs_surface_evaluate(u, q, K, &o2, &err) == ccs_status_ok);
        CHECK_MSG(memcmp(P1, P2, sizeof P1) == 0, "large region: update differs from the build");
    }
    free(mem); free(scr); free(tmem); free(umem);
    uu_mesh_free(&m);
}

static void check_errors(void)
{
    uu_mesh m;
    grid_mesh(&m, 0.0);
    ccs_mesh cm = uu_ccs_mesh(&m);
    ccs_scheme sch = {ccs_rule_catmull_clark, 1.0};
    size_t b = 0;
    CHECK(ccs_surface_memory_bound(&cm, &sch, &b) == ccs_status_ok);
    b *= 2;
    void *mem = malloc(b);
    ccs_surface *s;
    ccs_error err;
    struct { int a, b; double s; ccs_status want; } cases[] = {
        {gid(0, 0), gid(1, 1), 10, ccs_status_invalid_crease},   /* a diagonal: no edge */
        {gid(0, 0), gid(0, 0), 10, ccs_status_invalid_crease},
        {-1, gid(0, 0), 10, ccs_status_invalid_crease},
        {gid(2, 2), gid(3, 2), -1, ccs_status_invalid_crease},
        {gid(2, 2), gid(3, 2), NAN, ccs_status_invalid_crease},
        {gid(2, 2), gid(3, 2), INFINITY, ccs_status_invalid_crease},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        int cv[4] = {gid(5, 5), gid(6, 5), cases[i].a, cases[i].b};
        double sh[2] = {10, cases[i].s};
        cm.crease_count = 2; cm.crease_vertices = cv; cm.crease_sharpness = sh;
        ccs_status st = ccs_surface_build(&cm, &sch, mem, b, &s, &err);
        CHECK_MSG(st == cases[i].want, "case %zu: %s (%s)", i, ccs_status_string(st), err.message);
        CHECK_MSG(err.edge_v0 == cases[i].a && err.edge_v1 == cases[i].b, "case %zu: edge (%d,%d)", i, err.edge_v0, err.edge_v1);
        CHECK_MSG(strstr(err.message, "crease 1 ") != NULL, "case %zu: message '%s'", i, err.message);
    }
    /* An end beyond the mesh: named in the message, -1 in err. */
    {
        int cv[2] = {m.nv + 5, gid(1, 1)};
        double sh[1] = {10};
        cm.crease_count = 1; cm.crease_vertices = cv; cm.crease_sharpness = sh;
        CHECK(ccs_surface_build(&cm, &sch, mem, b, &s, &err) == ccs_status_invalid_crease);
        CHECK_MSG(err.edge_v0 == -1 && err.edge_v1 == gid(1, 1), "edge (%d,%d)", err.edge_v0, err.edge_v1);
        CHECK(strstr(err.message, "86") != NULL);
        cm.crease_count = 2;
    }
    /* The same edge twice, in either direction. */
    int rep[4] = {gid(2, 2), gid(3, 2), gid(3, 2), gid(2, 2)};
    double rs[2] = {10, 0};
    cm.crease_vertices = rep; cm.crease_sharpness = rs;
    CHECK(ccs_surface_build(&cm, &sch, mem, b, &s, &err) == ccs_status_invalid_crease);
    CHECK(strstr(err.message, "repeats") != NULL);
    /* Sharpness 0 and creases on boundary edges are fine. */
    int ok[4] = {gid(2, 2), gid(3, 2), gid(0, 0), gid(1, 0)};
    double os[2] = {0, 10};
    cm.crease_vertices = ok; cm.crease_sharpness = os;
    CHECK(ccs_surface_build(&cm, &sch, mem, b, &s, &err) == ccs_status_ok);
    /* Sharp vertices. */
    int sv[2] = {gid(3, 3), gid(3, 3)};
    double ss[2] = {10, 10};
    cm.crease_count = 0;
    cm.sharp_vertex_count = 2; cm.sharp_vertices = sv; cm.vertex_sharpness = ss;
    CHECK(ccs_surface_build(&cm, &sch, mem, b, &s, &err) == ccs_status_invalid_crease);
    /* A semi-sharp vertex is valid (its surface: tests/oracle/test_crease_oracle.c). */
    ss[1] = 0.5; sv[1] = gid(4, 4);
    {
        size_t b2 = 0;
        CHECK(ccs_surface_memory_bound(&cm, &sch, &b2) == ccs_status_ok);
        void *mem2 = malloc(b2);
        CHECK(ccs_surface_build(&cm, &sch, mem2, b2, &s, &err) == ccs_status_ok);
        free(mem2);
    }
    sv[1] = m.nv;
    CHECK(ccs_surface_build(&cm, &sch, mem, b, &s, &err) == ccs_status_index_out_of_range);
    /* NULL arrays and an unknown method. */
    cm.sharp_vertex_count = 0;
    cm.crease_count = 1; cm.crease_vertices = NULL;
    CHECK(ccs_surface_build(&cm, &sch, mem, b, &s, &err) == ccs_status_invalid_argument);
    cm.crease_vertices = ok; cm.crease_method = 2;
    CHECK(ccs_surface_build(&cm, &sch, mem, b, &s, &err) == ccs_status_invalid_argument);
    free(mem);
    uu_mesh_free(&m);
}

int main(void)
{
    cfg cfgs[14];
    int n = make_cfgs(cfgs);
    for (int bmode = 0; bmode < 2; ++bmode) {
        printf("boundary %s\n", bmode ? "edge-only" : "edge-and-corner");
        for (int i = 0; i < n; ++i) {
            const cfg *c = &cfgs[i];
            uu_mesh m;
            base_mesh(c, &m, 0.0);
            double sharp[MAXC], vsharp[8];
            ccs_mesh cm = creased(c, &m, bmode, sharp, vsharp);
            void *mem;
            ccs_error err;
            ccs_surface *s = build(&cm, &mem, &err);
            CHECK_MSG(s != NULL, "%s: build: %s", c->name, err.message);
            if (!s) { uu_mesh_free(&m); continue; }
            if (!c->darts) check_cut(c, &m, bmode, s);
            if (i == 0) check_bspline(&m, s, 1, G - 1);  /* the full line */
            if (c->darts && !c->semi) {
                /* Darts: vertices with exactly one sharp edge, inside. */
                int *cnt = calloc((size_t)m.nv, sizeof(int)), *dart = calloc((size_t)m.nv, sizeof(int));
                for (int e = 0; e < c->nc; ++e) { cnt[c->cv[2 * e]]++; cnt[c->cv[2 * e + 1]]++; }
                for (int v = 0; v < m.nv; ++v) {
                    int inside = c->cube || (v % (G + 1) && v % (G + 1) != G && v > G && v < G * (G + 1));
                    dart[v] = cnt[v] == 1 && inside;
                }
                check_dart_limit(c, &m, s, dart);
                free(cnt); free(dart);
            }
            check_update_and_set(c, bmode);
            if (c->semi > 0 && !c->cube) check_semi_locality(c, bmode);
            if (c->semi > 0) check_exact_size(&cm, c->name);
            if (c->semi > 0) printf("  %-38s %d steps: update, sample set and grid checked\n", c->name, ccs_surface_isolation_level(s));
            free(mem);
            uu_mesh_free(&m);
        }
    }
    check_errors();
    check_large_region();
    return TEST_RESULT();
}
