/* Every bad input of the public header answers the documented status, names
 * the offending element in ccs_error, and leaves the outputs untouched.
 * The non-manifold OpenSubdiv shapes are rejected without crashing. */
#define UU_WITH_OBJ 1
#include "unit_util.h"

#define SENT 777.25

static int untouched(const double *a, int n) {
    int i;
    for (i = 0; i < n; ++i) if (a[i] != SENT) return 0;
    return 1;
}

static int same_edge(const ccs_error *e, int a, int b) {
    return (e->edge_v0 == a && e->edge_v1 == b) || (e->edge_v0 == b && e->edge_v1 == a);
}

/* Builds mesh `m` with `scheme`, expecting status `want`; returns err. */
static ccs_error expect_build(const char *what, const uu_mesh *m, const ccs_scheme *s, ccs_status want) {
    ccs_mesh cm = uu_ccs_mesh(m);
    size_t bound = 0;
    ccs_error err;
    ccs_surface *surf = NULL;
    void *mem;
    ccs_status st;
    memset(&err, 0x5a, sizeof err);
    st = ccs_surface_memory_bound(&cm, s, &bound);
    if (st != ccs_status_ok) {
        /* memory_bound may reject what it can see from counts/sizes/scheme */
        CHECK_MSG(st == want, "%s: memory_bound says %s, want %s or ok", what, ccs_status_string(st),
                  ccs_status_string(want));
        bound = 1 << 16;
    }
    mem = malloc(bound + 16);
    st = ccs_surface_build(&cm, s, mem, bound, &surf, &err);
    CHECK_MSG(st == want, "%s: build says %s (%s), want %s", what, ccs_status_string(st),
              st == ccs_status_ok ? "" : err.message, ccs_status_string(want));
    if (st != ccs_status_ok) {
        CHECK_MSG(err.status == st, "%s: err.status %d != returned %d", what, (int)err.status, (int)st);
        CHECK_MSG(memchr(err.message, 0, sizeof err.message) && err.message[0] != 0, "%s: empty message", what);
        printf("  %-40s -> %-28s %s\n", what, ccs_status_string(st), err.message);
    }
    free(mem);
    return err;
}

/* Two copies of the unit cube; copy 2 moved by `off`, with the vertices of
 * copy 2 at local index i mapped to `share[i]` when share[i] >= 0. */
static void two_cubes(uu_mesh *m, const double off[3], const int share[8]) {
    uu_mesh c;
    int map[8], i, nv = 8, k;
    uu_cube(&c);
    for (i = 0; i < 8; ++i) map[i] = share[i] >= 0 ? share[i] : nv++;
    uu_mesh_alloc(m, nv, 12, 48, "two cubes");
    memcpy(m->pos, c.pos, 24 * sizeof(double));
    for (i = 0; i < 8; ++i)
        if (share[i] < 0) for (k = 0; k < 3; ++k) m->pos[3 * map[i] + k] = c.pos[3 * i + k] + off[k];
    for (i = 0; i < 6; ++i) { m->sizes[i] = 4; m->sizes[6 + i] = 4; }
    memcpy(m->verts, c.verts, 24 * sizeof(int));
    for (i = 0; i < 24; ++i) m->verts[24 + i] = map[c.verts[i]];
    uu_mesh_free(&c);
}

static void mesh_cases(void) {
    uu_mesh m;
    ccs_error e;
    ccs_scheme cc = {ccs_rule_catmull_clark, 0};
    int i;

    /* sanity: the unmodified cube builds */
    uu_cube(&m);
    expect_build("cube (valid)", &m, &cc, ccs_status_ok);
    expect_build("cube, NULL scheme (valid)", &m, NULL, ccs_status_ok);
    {   ccs_scheme ccd = {ccs_rule_catmull_clark, 1.5};  /* CC ignores delta */
        expect_build("cube, CC with delta 1.5 (ignored)", &m, &ccd, ccs_status_ok); }

    /* index out of range */
    m.verts[9] = 8;   /* face 2, corner 1 */
    e = expect_build("index 8 of 8 vertices", &m, &cc, ccs_status_index_out_of_range);
    CHECK(e.face == 2);
    m.verts[9] = -1;
    e = expect_build("index -1", &m, &cc, ccs_status_index_out_of_range);
    CHECK(e.face == 2);
    uu_mesh_free(&m);

    /* repeated vertex: face 0 = 0,3,3,1 */
    uu_cube(&m);
    m.verts[2] = 3;
    e = expect_build("repeated vertex", &m, &cc, ccs_status_repeated_vertex);
    CHECK(e.face == 0); CHECK(e.vertex == 3);
    uu_mesh_free(&m);

    /* face with 2 vertices: cube faces + a 2-gon */
    {
        uu_mesh c;
        uu_cube(&c);
        uu_mesh_alloc(&m, 8, 7, 26, "cube+2gon");
        memcpy(m.pos, c.pos, 24 * sizeof(double));
        memcpy(m.verts, c.verts, 24 * sizeof(int));
        for (i = 0; i < 6; ++i) m.sizes[i] = 4;
        m.sizes[6] = 2; m.verts[24] = 0; m.verts[25] = 6;
        e = expect_build("face of 2 vertices", &m, &cc, ccs_status_face_too_small);
        CHECK(e.face == 6);
        m.sizes[6] = 0;
        m.nidx = 24;
        e = expect_build("face of 0 vertices", &m, &cc, ccs_status_face_too_small);
        CHECK(e.face == 6);
        uu_mesh_free(&m);
        /* face of CCS_MAX_FACE_SIZE + 1 vertices */
        uu_mesh_alloc(&m, 8 + CCS_MAX_FACE_SIZE + 1, 7, 24 + CCS_MAX_FACE_SIZE + 1, "cube+bigface");
        memcpy(m.pos, c.pos, 24 * sizeof(double));
        memcpy(m.verts, c.verts, 24 * sizeof(int));
        for (i = 0; i < 6; ++i) m.sizes[i] = 4;
        m.sizes[6] = CCS_MAX_FACE_SIZE + 1;
        for (i = 0; i <= CCS_MAX_FACE_SIZE; ++i) {
            m.verts[24 + i] = 8 + i;
            m.pos[3 * (8 + i)] = cos(i * 0.01); m.pos[3 * (8 + i) + 1] = sin(i * 0.01);
        }
        e = expect_build("face of 129 vertices", &m, &cc, ccs_status_face_too_large);
        CHECK(e.face == 6);
        uu_mesh_free(&m);
        uu_mesh_free(&c);
    }

    /* edge used by 4 faces: two cubes sharing the edge (2,6) */
    {
        static const double off[3] = {1, 1, 0};
        static const int share[8] = {2, -1, -1, -1, 6, -1, -1, -1};
        two_cubes(&m, off, share);
        e = expect_build("edge in 4 faces", &m, &cc, ccs_status_non_manifold_edge);
        CHECK(same_edge(&e, 2, 6));
        uu_mesh_free(&m);
    }
    /* non-manifold vertex: two cubes sharing vertex 6 only (two closed fans) */
    {
        static const double off[3] = {1, 1, 1};
        static const int share[8] = {6, -1, -1, -1, -1, -1, -1, -1};
        two_cubes(&m, off, share);
        e = expect_build("vertex with two fans", &m, &cc, ccs_status_non_manifold_vertex);
        CHECK(e.vertex == 6);
        uu_mesh_free(&m);
    }
    /* inconsistent orientation: face 1 reversed */
    uu_cube(&m);
    { int t = m.verts[5]; m.verts[5] = m.verts[7]; m.verts[7] = t; }  /* 4,5,6,7 -> 4,7,6,5 */
    e = expect_build("face 1 flipped", &m, &cc, ccs_status_inconsistent_orientation);
    CHECK(e.edge_v0 >= 4 && e.edge_v0 <= 7 && e.edge_v1 >= 4 && e.edge_v1 <= 7);
    uu_mesh_free(&m);

    /* boundary: cube without face 1 (4,5,6,7) is an open mesh: it builds */
    uu_cube(&m);
    memmove(m.verts + 4, m.verts + 8, 16 * sizeof(int));
    m.nf = 5; m.nidx = 20;
    expect_build("open cube", &m, &cc, ccs_status_ok);
    uu_mesh_free(&m);
    /* two quads sharing only vertex 0: two boundary fans at one vertex */
    {
        static const double bp[7 * 3] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, -1, 0, 0, -1, -1, 0, 0, -1, 0};
        static const int bs[2] = {4, 4}, bv[8] = {0, 1, 2, 3, 0, 4, 5, 6};
        ccs_mesh bm = {.vertex_count = 7, .positions = bp, .face_count = 2, .face_sizes = bs, .face_vertices = bv};
        size_t bound = 0;
        ccs_surface *bsurf;
        void *mem;
        CHECK(ccs_surface_memory_bound(&bm, &cc, &bound) == ccs_status_ok);
        mem = malloc(bound);
        memset(&e, 0, sizeof e);
        CHECK(ccs_surface_build(&bm, &cc, mem, bound, &bsurf, &e) == ccs_status_non_manifold_vertex);
        CHECK(e.vertex == 0);
        printf("  %-40s -> %-28s %s\n", "bow-tie vertex", ccs_status_string(e.status), e.message);
        free(mem);
    }

    /* non-finite coordinates */
    uu_cube(&m);
    m.pos[3 * 5 + 1] = NAN;
    e = expect_build("NaN at vertex 5", &m, &cc, ccs_status_non_finite_coordinate);
    CHECK(e.vertex == 5);
    m.pos[3 * 5 + 1] = 0;
    m.pos[3 * 2 + 2] = -INFINITY;
    e = expect_build("-Inf at vertex 2", &m, &cc, ccs_status_non_finite_coordinate);
    CHECK(e.vertex == 2);
    m.pos[3 * 2 + 2] = 0;

    /* bad schemes */
    {
        ccs_scheme bad[4] = {{ccs_rule_paper, 1.5}, {ccs_rule_paper, -0.5}, {ccs_rule_paper, NAN}, {(ccs_rule)7, 1.0}};
        const char *nm[4] = {"paper delta 1.5", "paper delta -0.5", "paper delta NaN", "rule 7"};
        for (i = 0; i < 4; ++i) expect_build(nm[i], &m, &bad[i], ccs_status_invalid_scheme);
    }

    /* workspace too small, and NULL arguments */
    {
        ccs_mesh cm = uu_ccs_mesh(&m);
        size_t bound = 0;
        ccs_surface *s = NULL;
        void *mem;
        ccs_status st;
        CHECK(ccs_surface_memory_bound(&cm, &cc, &bound) == ccs_status_ok);
        mem = malloc(bound);
        memset(&e, 0, sizeof e);
        st = ccs_surface_build(&cm, &cc, mem, 64, &s, &e);
        CHECK_MSG(st == ccs_status_workspace_too_small, "64 bytes: %s", ccs_status_string(st));
        CHECK(e.status == st);
        CHECK_MSG(e.bytes_needed > 64 && e.bytes_needed <= bound, "bytes_needed %zu (bound %zu)", e.bytes_needed, bound);
        CHECK(ccs_surface_build(&cm, &cc, NULL, bound, &s, &e) == ccs_status_invalid_argument);
        CHECK(ccs_surface_build(NULL, &cc, mem, bound, &s, &e) == ccs_status_invalid_argument);
        CHECK(ccs_surface_build(&cm, &cc, mem, bound, NULL, &e) == ccs_status_invalid_argument);
        CHECK(ccs_surface_memory_bound(NULL, &cc, &bound) == ccs_status_invalid_argument);
        CHECK(ccs_surface_memory_bound(&cm, &cc, NULL) == ccs_status_invalid_argument);
        /* misaligned memory */
        st = ccs_surface_build(&cm, &cc, (char *)mem + 4, bound - 8, &s, &e);
        CHECK_MSG(st == ccs_status_invalid_argument, "misaligned memory: %s", ccs_status_string(st));
        /* negative counts */
        cm.face_count = -1;
        CHECK(ccs_surface_memory_bound(&cm, &cc, &bound) != ccs_status_ok);
        cm = uu_ccs_mesh(&m);
        cm.vertex_count = -3;
        st = ccs_surface_build(&cm, &cc, mem, bound, &s, &e);
        CHECK_MSG(!CCS_SUCCEEDED(st), "vertex_count -3 accepted");
        free(mem);
    }

    /* evaluation errors: face out of range, (u,v) out of range; nothing written */
    {
        void *mem;
        ccs_surface *s = uu_build(&m, &cc, &mem, NULL);
        ccs_sample smp[6];
        double P[18], N[18];
        unsigned char fl[6];
        ccs_outputs out;
        ccs_status st;
        int j, np;
        static const double badu[6] = {-0.1, 1.1, NAN, 0.5, INFINITY, -0.0};
        static const double badv[6] = {0.5, 0.5, 0.5, NAN, 0.5, 1.0000000000000002};
        CHECK(s != NULL);
        if (s) {
            np = ccs_surface_ptex_face_count(s);
            memset(&out, 0, sizeof out);
            out.P = P; out.N = N; out.flags = fl;
            for (j = 0; j < 6; ++j) { smp[j].face = j % np; smp[j].u = 0.5; smp[j].v = 0.5; }
            for (i = -1; i < 3; ++i) {
                int bad = i == -1 ? -1 : (i == 0 ? np : (i == 1 ? np + 100 : 1 << 30));
                for (j = 0; j < 18; ++j) P[j] = N[j] = SENT;
                memset(fl, 0xEE, sizeof fl);
                smp[4].face = bad;
                memset(&e, 0, sizeof e);
                st = ccs_surface_evaluate(s, smp, 6, &out, &e);
                CHECK_MSG(st == ccs_status_face_out_of_range, "face %d: %s", bad, ccs_status_string(st));
                CHECK(e.status == st);
                CHECK(e.sample == 4);
                CHECK(e.face == bad);
                CHECK(untouched(P, 18) && untouched(N, 18));
                CHECK(fl[0] == 0xEE && fl[5] == 0xEE);
            }
            smp[4].face = 0;
            for (i = 0; i < 6; ++i) {
                if (i == 5) { smp[3].u = badu[i]; smp[3].v = badv[i]; }  /* v just above 1 */
                else { smp[3].u = badu[i]; smp[3].v = badv[i]; }
                for (j = 0; j < 18; ++j) P[j] = N[j] = SENT;
                memset(&e, 0, sizeof e);
                st = ccs_surface_evaluate(s, smp, 6, &out, &e);
                CHECK_MSG(st == ccs_status_uv_out_of_range, "sample (%g,%g): %s", smp[3].u, smp[3].v, ccs_status_string(st));
                CHECK(e.sample == 3);
                CHECK(untouched(P, 18) && untouched(N, 18));
            }
            smp[3].u = smp[3].v = 0.25;
            CHECK(ccs_surface_evaluate(s, smp, 6, &out, &e) == ccs_status_ok);
            CHECK(ccs_surface_evaluate(s, smp, 0, &out, &e) == ccs_status_ok);
            CHECK(ccs_surface_evaluate(s, NULL, 6, &out, &e) == ccs_status_invalid_argument);
            CHECK(ccs_surface_evaluate(NULL, smp, 6, &out, &e) == ccs_status_invalid_argument);
            CHECK(ccs_surface_ptex_base_face(s, -1) == -1);
            CHECK(ccs_surface_ptex_base_face(s, np) == -1);
            CHECK(ccs_surface_ptex_first(s, m.nf) == -1);
            CHECK(ccs_surface_ptex_first(s, -1) == -1);
        }
        free(mem);
    }
    /* a buffer that is not a surface */
    {
        double junk[64];
        memset(junk, 0, sizeof junk);
        CHECK(ccs_surface_at(junk) == NULL);
    }
    uu_mesh_free(&m);

    /* valence 2 (closed pillow of two quads) and above the hard cap
     * (bipyramid over a 130-gon: poles of valence 130) */
    {
        static const double p[4][3] = {{0,0,0},{1,0,0},{1,1,0},{0,1,0}};
        static const int f[8] = {0,1,2,3, 0,3,2,1};
        uu_mesh_alloc(&m, 4, 2, 8, "pillow");
        memcpy(m.pos, p, sizeof p);
        m.sizes[0] = m.sizes[1] = 4;
        memcpy(m.verts, f, sizeof f);
        e = expect_build("valence-2 pillow", &m, &cc, ccs_status_invalid_valence);
        CHECK(e.vertex >= 0 && e.vertex < 4);
        uu_mesh_free(&m);
        /* OpenSubdiv's catmark_gregory_test8: closed, vertex 1 has valence 2 */
        if (uu_load_obj("catmark_gregory_test8", &m) == 0) {
            e = expect_build("catmark_gregory_test8 (valence 2)", &m, &cc, ccs_status_invalid_valence);
            CHECK(e.vertex == 1);
            uu_mesh_free(&m);
        } else CHECK(0);
    }
    {
        int n = CCS_VALENCE_HARD_CAP + 2, k = 0;
        uu_mesh_alloc(&m, n + 2, 2 * n, 6 * n, "bipyramid");
        for (i = 0; i < n; ++i) {
            m.pos[3 * i] = cos(2 * M_PI * i / n); m.pos[3 * i + 1] = sin(2 * M_PI * i / n);
        }
        m.pos[3 * n + 2] = 1; m.pos[3 * (n + 1) + 2] = -1;
        for (i = 0; i < n; ++i) {
            m.sizes[2 * i] = m.sizes[2 * i + 1] = 3;
            m.verts[k++] = i; m.verts[k++] = (i + 1) % n; m.verts[k++] = n;
            m.verts[k++] = (i + 1) % n; m.verts[k++] = i; m.verts[k++] = n + 1;
        }
        e = expect_build("vertex valence 130", &m, &cc, ccs_status_valence_too_high);
        CHECK(e.vertex == n || e.vertex == n + 1);
        /* at the cap: valence 128 must build (run-time tables) */
        uu_mesh_free(&m);
    }

    /* OpenSubdiv's non-manifold shapes: rejected, never crash */
    {
        /* (catmark_nonman_bareverts is a manifold open grid plus vertices
         * in no face, which are ignored: it builds.) */
        static const char *names[] = {"catmark_nonman_edge100",
            "catmark_nonman_quadpole360", "catmark_nonman_quadpole8", "catmark_nonman_verts",
            "catmark_val2_nonman"};
        for (i = 0; i < 5; ++i) {
            ccs_mesh cm = {0};
            size_t bound = 0;
            ccs_status st;
            ccs_surface *s = NULL;
            void *mem;
            if (uu_load_obj(names[i], &m) != 0) { CHECK(0); continue; }
            cm = uu_ccs_mesh(&m);
            st = ccs_surface_memory_bound(&cm, &cc, &bound);
            if (st == ccs_status_ok) {
                mem = malloc(bound ? bound : 1);
                memset(&e, 0, sizeof e);
                st = ccs_surface_build(&cm, &cc, mem, bound, &s, &e);
                free(mem);
            }
            CHECK_MSG(!CCS_SUCCEEDED(st), "%s accepted", names[i]);
            printf("  %-40s -> %-28s %s\n", names[i], ccs_status_string(st), e.message);
            uu_mesh_free(&m);
        }
    }
}

static void patch_cases(void) {
    double g[3 * UU_K(CCS_VALENCE_HARD_CAP + 1)], out[18], nrm[3];
    ccs_scheme cc = {ccs_rule_catmull_clark, 0};
    ccs_scheme bad[4] = {{ccs_rule_paper, 1.5}, {ccs_rule_paper, -0.5}, {ccs_rule_paper, NAN}, {(ccs_rule)7, 1.0}};
    static const double bu[5] = {-1e-300, 1.0000000000000002, NAN, 0.5, -INFINITY};
    static const double bv[5] = {0.5, 0.5, 0.5, NAN, 0.5};
    tu_rng r = {1};
    int i;
    ccs_status st;
#define PE(expr, want) do { for (i = 0; i < 18; ++i) out[i] = SENT; nrm[0] = nrm[1] = nrm[2] = SENT; \
        st = (expr); CHECK_MSG(st == (want), "%s -> %s, want %s", #expr, ccs_status_string(st), ccs_status_string(want)); \
        CHECK_MSG(untouched(out, 18) && untouched(nrm, 3), "%s wrote its output", #expr); } while (0)
    uu_random_net(CCS_VALENCE_HARD_CAP + 1, &r, g);
    PE(ccs_patch_evaluate(&cc, 2, g, 0.5, 0.5, out), ccs_status_invalid_valence);
    PE(ccs_patch_evaluate(&cc, 0, g, 0.5, 0.5, out), ccs_status_invalid_valence);
    PE(ccs_patch_evaluate(&cc, -5, g, 0.5, 0.5, out), ccs_status_invalid_valence);
    PE(ccs_patch_evaluate(&cc, CCS_VALENCE_HARD_CAP + 1, g, 0.5, 0.5, out), ccs_status_valence_too_high);
    PE(ccs_patch_normal(&cc, 2, g, 0.5, 0.5, nrm), ccs_status_invalid_valence);
    PE(ccs_patch_normal(&cc, CCS_VALENCE_HARD_CAP + 1, g, 0.5, 0.5, nrm), ccs_status_valence_too_high);
    if (ccs_max_static_valence() < CCS_VALENCE_HARD_CAP)
        PE(ccs_patch_evaluate(&cc, ccs_max_static_valence() + 1, g, 0.5, 0.5, out), ccs_status_no_static_table);
    {   ccs_scheme p3 = {ccs_rule_paper, 0.3};  /* no static table for a chosen delta */
        CHECK(ccs_static_table(&p3, 5) == NULL);
        PE(ccs_patch_evaluate(&p3, 5, g, 0.5, 0.5, out), ccs_status_no_static_table); }
    for (i = 0; i < 4; ++i) {
        int j;
        for (j = 0; j < 18; ++j) out[j] = SENT;
        st = ccs_patch_evaluate(&bad[i], 5, g, 0.5, 0.5, out);
        CHECK_MSG(st == ccs_status_invalid_scheme, "bad scheme %d: %s", i, ccs_status_string(st));
        CHECK(untouched(out, 18));
        st = ccs_patch_normal(&bad[i], 5, g, 0.5, 0.5, nrm);
        CHECK_MSG(st == ccs_status_invalid_scheme, "normal, bad scheme %d: %s", i, ccs_status_string(st));
        CHECK(ccs_static_table(&bad[i], 5) == NULL);
    }
    for (i = 0; i < 5; ++i) {
        int j, n;
        for (n = 3; n <= 5; ++n) {
            for (j = 0; j < 18; ++j) out[j] = SENT;
            st = ccs_patch_evaluate(&cc, n, g, bu[i], bv[i], out);
            CHECK_MSG(st == ccs_status_uv_out_of_range, "n=%d (%g,%g): %s", n, bu[i], bv[i], ccs_status_string(st));
            CHECK(untouched(out, 18));
            st = ccs_patch_normal(&cc, n, g, bu[i], bv[i], nrm);
            CHECK_MSG(st == ccs_status_uv_out_of_range, "normal n=%d (%g,%g): %s", n, bu[i], bv[i], ccs_status_string(st));
        }
    }
    PE(ccs_patch_evaluate(&cc, 5, NULL, 0.5, 0.5, out), ccs_status_invalid_argument);
    st = ccs_patch_evaluate(&cc, 5, g, 0.5, 0.5, NULL);
    CHECK(st == ccs_status_invalid_argument);
    CHECK(ccs_patch_evaluate_table(NULL, g, 0.5, 0.5, out) == ccs_status_invalid_argument);

    /* tables */
    CHECK(ccs_table_bytes(2) == 0);
    CHECK(ccs_table_bytes(-1) == 0);
    CHECK(ccs_table_bytes(CCS_VALENCE_HARD_CAP + 1) == 0);
    CHECK(ccs_table_bytes(CCS_VALENCE_HARD_CAP) > 0);
    CHECK(ccs_default_delta(2) == -1.0);
    CHECK(ccs_default_delta(CCS_VALENCE_HARD_CAP + 1) == -1.0);
    CHECK(ccs_default_delta(4) == 1.0);
    {
        size_t bytes = ccs_table_bytes(5);
        void *mem = malloc(bytes + 8);
        const ccs_table *t = (const ccs_table *)&r;  /* sentinel */
        for (i = 0; i < 4; ++i) {
            st = ccs_table_compute(&bad[i], 5, mem, bytes, &t);
            CHECK_MSG(st == ccs_status_invalid_scheme, "table, bad scheme %d: %s", i, ccs_status_string(st));
        }
        CHECK(ccs_table_compute(&cc, 2, mem, bytes, &t) == ccs_status_invalid_valence);
        CHECK(ccs_table_compute(&cc, CCS_VALENCE_HARD_CAP + 1, mem, bytes, &t) == ccs_status_valence_too_high);
        st = ccs_table_compute(&cc, 5, mem, bytes - 1, &t);
        CHECK_MSG(st == ccs_status_workspace_too_small, "table bytes-1: %s", ccs_status_string(st));
        CHECK(ccs_table_compute(&cc, 5, NULL, bytes, &t) == ccs_status_invalid_argument);
        CHECK(ccs_table_compute(&cc, 5, mem, bytes, NULL) == ccs_status_invalid_argument);
        CHECK(t == (const ccs_table *)&r);  /* untouched on every error */
        CHECK(ccs_table_compute(&cc, 5, mem, bytes, &t) == ccs_status_ok);
        free(mem);
    }
    /* status names */
    for (i = 0; i < (int)ccs_status_count_; ++i)
        CHECK_MSG(strcmp(ccs_status_string((ccs_status)i), "unknown") != 0, "status %d has no name", i);
    CHECK(strcmp(ccs_status_string(ccs_status_count_), "unknown") == 0);
    CHECK(strcmp(ccs_status_string(ccs_status_non_manifold_edge), "non_manifold_edge") == 0);
#undef PE
}

int main(void) {
    patch_cases();
    mesh_cases();
    return TEST_RESULT();
}
