/* meshoptimizer-style size-query test for ccs_surface_build:
 *  - every buffer size below the first one that works (all sizes up to the
 *    bound for the cube and the pyramid with CC; else an odd stride and then
 *    every size near the first success) answers ccs_status_workspace_too_small
 *    with bytes_needed in (size, bound] and never below the true need, and nothing is written at or past the given size (a
 *    canary follows the buffer); every larger size works;
 *  - first success <= bytes_needed <= bound from ccs_surface_memory_bound,
 *    and ccs_surface_bytes <= first success;
 *  - the surface memcpy'd into an exactly-sized block (original wiped) and
 *    reopened with ccs_surface_at evaluates bit-identically. */
#define UU_WITH_OBJ 1
#include "unit_util.h"

#define CANARY 256
#define PAT 0xA7

static int canary_ok(const unsigned char *buf, size_t from, size_t to) {
    size_t i;
    for (i = from; i < to; ++i) if (buf[i] != PAT) return 0;
    return 1;
}

static void eval_all(const ccs_surface *s, const ccs_sample *smp, size_t ns, double *o) {
    ccs_outputs out;
    ccs_error e;
    ccs_status st;
    out.P = o; out.Su = o + 3 * ns; out.Sv = o + 6 * ns; out.Suu = o + 9 * ns;
    out.Suv = o + 12 * ns; out.Svv = o + 15 * ns; out.N = o + 18 * ns; out.flags = NULL;
    st = ccs_surface_evaluate(s, smp, ns, &out, &e);
    CHECK_MSG(CCS_SUCCEEDED(st), "evaluate: %s", ccs_status_string(st));
}

/* stride 0: chosen from the needed size. */
/* stride 0: chosen from the bound (about 2000 sizes); (size_t)-1: coarse. */
static int g_boundary = ccs_boundary_edge_and_corner;

static void run(const uu_mesh *m, const ccs_scheme *sch, const char *sname, size_t stride) {
    ccs_mesh cm = uu_ccs_mesh(m);
    cm.boundary = g_boundary;
    size_t bound = 0, size, reported = 0, first_ok = 0, tried = 0;
    unsigned char *buf;
    ccs_surface *s = NULL;
    ccs_error e;
    ccs_status st;
    int bad_canary = 0, bad_status = 0;
    size_t last_needed_floor = 0, min_reported = (size_t)-1, dense_until = 64;
    CHECK(ccs_surface_memory_bound(&cm, sch, &bound) == ccs_status_ok);
    buf = (unsigned char *)malloc(bound + CANARY);
    /* the size the library asks for, from a 0-byte attempt */
    memset(&e, 0, sizeof e);
    st = ccs_surface_build(&cm, sch, buf, 0, &s, &e);
    CHECK_MSG(st == ccs_status_workspace_too_small, "%s: 0 bytes -> %s", m->name, ccs_status_string(st));
    reported = e.bytes_needed;
    /* Walk up from 0: every size fails with workspace_too_small (never
     * writing past it) until the first that succeeds; from there on every
     * size succeeds. All sizes when the bound is below 150000; else the
     * first 64 (8 when coarse), an odd stride, bisection to the first success and every
     * size within 64 bytes of it. */
    if (stride == 0) stride = (bound / 2000) | 1;
    if (stride == (size_t)-1) { stride = (bound / 150) | 1; dense_until = 8; }   /* coarse, for big meshes */
    for (size = 0; size <= bound;) {
        memset(buf, PAT, size + CANARY);
        memset(&e, 0, sizeof e);
        s = NULL;
        st = ccs_surface_build(&cm, sch, buf, size, &s, &e);
        ++tried;
        if (!canary_ok(buf, size, size + CANARY) && !bad_canary++)
            fprintf(stderr, "%s %s: build with %zu bytes wrote past the end\n", m->name, sname, size);
        if (!first_ok) {
            if (st == ccs_status_ok) {
                if (stride > 1 && size > dense_until) {
                    /* bisect (lo fails, hi works), then try every size in
                     * [first-64, first+64] */
                    size_t lo = size - stride, hi = size, q;
                    while (hi - lo > 1) {
                        size_t mid = lo + (hi - lo) / 2;
                        memset(buf, PAT, mid + CANARY);
                        st = ccs_surface_build(&cm, sch, buf, mid, &s, &e);
                        ++tried;
                        if (!canary_ok(buf, mid, mid + CANARY) && !bad_canary++)
                            fprintf(stderr, "%s %s: build with %zu bytes wrote past the end\n", m->name, sname, mid);
                        if (st == ccs_status_ok) hi = mid; else lo = mid;
                    }
                    first_ok = hi;
                    for (q = first_ok > 64 ? first_ok - 64 : 0; q <= first_ok + 64 && q <= bound; ++q) {
                        memset(buf, PAT, q + CANARY);
                        st = ccs_surface_build(&cm, sch, buf, q, &s, &e);
                        ++tried;
                        if (!canary_ok(buf, q, q + CANARY) && !bad_canary++)
                            fprintf(stderr, "%s %s: build with %zu bytes wrote past the end\n", m->name, sname, q);
                        if ((q < first_ok) != (st == ccs_status_workspace_too_small) && !bad_status++)
                            fprintf(stderr, "%s %s: %zu bytes -> %s (first success %zu)\n", m->name, sname, q,
                                    ccs_status_string(st), first_ok);
                    }
                } else first_ok = size;
                size = first_ok + 1;
                continue;
            }
            if (st != ccs_status_workspace_too_small) {
                if (!bad_status++) fprintf(stderr, "%s %s: %zu bytes -> %s\n", m->name, sname, size, ccs_status_string(st));
            } else if (e.status != st || e.bytes_needed <= size || e.bytes_needed > bound) {
                if (!bad_status++) fprintf(stderr, "%s %s: %zu bytes: err.status %d, bytes_needed %zu (bound %zu)\n",
                                           m->name, sname, size, (int)e.status, e.bytes_needed, bound);
            } else if (e.bytes_needed < last_needed_floor) {
                /* bytes_needed must never undercut the true need */
                if (!bad_status++) fprintf(stderr, "%s %s: %zu bytes: bytes_needed %zu below an earlier failure\n",
                                           m->name, sname, size, e.bytes_needed);
            } else {
                last_needed_floor = size + 1;
                if (e.bytes_needed < min_reported) min_reported = e.bytes_needed;
            }
        } else if (st != ccs_status_ok) {
            if (!bad_status++) fprintf(stderr, "%s %s: %zu bytes (>= first success %zu) -> %s\n", m->name, sname, size, first_ok, ccs_status_string(st));
        }
        if (!first_ok) size += (size < dense_until || stride == 1) ? 1 : stride;
        else size += stride > 1 ? ((bound - first_ok) / 50) | 1 : 1;   /* ~50 successes */
    }
    CHECK(bad_status == 0);
    CHECK(bad_canary == 0);
    CHECK_MSG(first_ok > 0, "%s %s: never succeeded up to the bound %zu", m->name, sname, bound);
    CHECK_MSG(reported >= first_ok && reported <= bound, "%s %s: bytes_needed %zu, first success %zu, bound %zu",
              m->name, sname, reported, first_ok, bound);
    CHECK_MSG(min_reported >= first_ok, "%s %s: a failure reported bytes_needed %zu < first success %zu",
              m->name, sname, min_reported, first_ok);
    /* success at exactly the bound and at bytes_needed, canary intact */
    memset(buf, PAT, bound + CANARY);
    st = ccs_surface_build(&cm, sch, buf, reported <= bound ? reported : bound, &s, &e);
    CHECK_MSG(st == ccs_status_ok, "%s %s: build with bytes_needed %zu -> %s", m->name, sname, reported, ccs_status_string(st));
    memset(buf, PAT, bound + CANARY);
    st = ccs_surface_build(&cm, sch, buf, bound, &s, &e);
    CHECK_MSG(st == ccs_status_ok, "%s %s: build with bound -> %s", m->name, sname, ccs_status_string(st));
    CHECK(canary_ok(buf, bound, bound + CANARY));
    if (st == ccs_status_ok) {
        size_t sb = ccs_surface_bytes(s), ns = 500, i;
        ccs_sample *smp = (ccs_sample *)malloc(ns * sizeof *smp);
        double *o1 = (double *)malloc(21 * ns * sizeof(double)), *o2 = (double *)malloc(21 * ns * sizeof(double));
        unsigned char *copy;
        ccs_surface *s2;
        tu_rng r = {77};
        int np = ccs_surface_ptex_face_count(s);
        CHECK_MSG(sb <= bound && sb <= first_ok, "%s: surface bytes %zu, first success %zu, bound %zu", m->name, sb, first_ok, bound);
        CHECK((void *)s == (void *)buf);
        for (i = 0; i < ns; ++i) {
            smp[i].face = (int)(tu_uniform(&r) * np);
            smp[i].u = i % 7 == 0 ? 0 : tu_uniform(&r);
            smp[i].v = i % 7 == 0 ? 0 : tu_uniform(&r);
        }
        eval_all(s, smp, ns, o1);
        copy = (unsigned char *)malloc(sb);
        memcpy(copy, buf, sb);
        memset(buf, 0xFF, bound);   /* nothing may point back here */
        s2 = ccs_surface_at(copy);
        CHECK(s2 != NULL);
        if (s2) {
            CHECK(ccs_surface_bytes(s2) == sb);
            eval_all(s2, smp, ns, o2);
            CHECK_MSG(memcmp(o1, o2, 21 * ns * sizeof(double)) == 0, "%s: moved surface differs", m->name);
        }
        CHECK(ccs_surface_at(buf) == NULL);
        printf("%-22s %-14s bound %8zu bytes_needed at 0 bytes %8zu, smallest %8zu, first success %8zu surface %8zu; %zu sizes tried\n",
               m->name, sname, bound, reported, min_reported, first_ok, sb, tried);
        free(copy); free(smp); free(o1); free(o2);
    }
    free(buf);
}

int main(void) {
    ccs_scheme cc = {ccs_rule_catmull_clark, 0}, pd = {ccs_rule_paper, CCS_DELTA_DEFAULT}, p4 = {ccs_rule_paper, 0.4};
    uu_mesh m;
    uu_cube(&m);
    run(&m, &cc, "CC", 1); run(&m, &pd, "paper-default", 0); run(&m, &p4, "paper-0.4", 0);
    uu_mesh_free(&m);
    uu_pyramid(&m);
    run(&m, &cc, "CC", 1); run(&m, &p4, "paper-0.4", 0);
    uu_mesh_free(&m);
    uu_prism(&m, 5);
    run(&m, &pd, "paper-default", 0); run(&m, &p4, "paper-0.4", 0);
    uu_mesh_free(&m);
    if (uu_load_obj("catmark_torus", &m) == 0) { run(&m, &cc, "CC", 0); uu_mesh_free(&m); } else CHECK(0);
    if (uu_load_obj("catmark_righthanded", &m) == 0) { run(&m, &pd, "paper-default", (size_t)-1); uu_mesh_free(&m); } else CHECK(0);
    /* Open meshes: boundary half-edges in the level sizes, fan records and
     * their scratch, two isolation steps for non-quads at the boundary. */
    if (uu_load_obj("catmark_xord_boundary", &m) == 0) {
        run(&m, &pd, "paper-default edge+corner", 0);
        g_boundary = ccs_boundary_edge_only;
        run(&m, &cc, "CC edge-only", 0);
        g_boundary = ccs_boundary_edge_and_corner;
        uu_mesh_free(&m);
    } else CHECK(0);
    if (uu_load_obj("catmark_nonquads", &m) == 0) { run(&m, &pd, "paper-default", 0); uu_mesh_free(&m); } else CHECK(0);
    if (uu_load_obj("catmark_quadstrips", &m) == 0) {
        g_boundary = ccs_boundary_edge_only;
        run(&m, &cc, "CC edge-only", 0);
        g_boundary = ccs_boundary_edge_and_corner;
        uu_mesh_free(&m);
    } else CHECK(0);
    return TEST_RESULT();
}
