/* meshoptimizer-style size-query test for ccs_surface_build:
 *  - with every buffer size below the needed one (all sizes when that is
 *    below 150000; else the first and last 4096 sizes and ~40000 in between)
 *    answers ccs_status_workspace_too_small, reports bytes_needed, and writes
 *    nothing at or past the given size (a canary follows the buffer);
 *  - it succeeds at the bound from ccs_surface_memory_bound, and at
 *    err.bytes_needed; ccs_surface_bytes <= bound;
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
static void run(const uu_mesh *m, const ccs_scheme *sch, const char *sname, size_t stride) {
    ccs_mesh cm = uu_ccs_mesh(m);
    size_t bound = 0, size, needed = 0, first_ok = 0, tried = 0;
    unsigned char *buf;
    ccs_surface *s = NULL;
    ccs_error e;
    ccs_status st;
    int bad_canary = 0, bad_status = 0;
    CHECK(ccs_surface_memory_bound(&cm, sch, &bound) == ccs_status_ok);
    buf = (unsigned char *)malloc(bound + CANARY);
    /* the needed size: from the error of a 0-byte attempt */
    memset(&e, 0, sizeof e);
    st = ccs_surface_build(&cm, sch, buf, 0, &s, &e);
    CHECK_MSG(st == ccs_status_workspace_too_small, "%s: 0 bytes -> %s", m->name, ccs_status_string(st));
    needed = e.bytes_needed;
    CHECK_MSG(needed > 0 && needed <= bound, "%s %s: bytes_needed %zu, bound %zu", m->name, sname, needed, bound);
    if (needed == 0 || needed > bound) needed = bound;
    /* every size for small needs; otherwise the first and last 4096 sizes
     * and an odd stride in between (about 40000 builds) */
    if (stride == 0) stride = needed <= 150000 ? 1 : (needed / 40000) | 1;
    for (size = 0; size < needed; size += (size < 4096 || size + 4096 >= needed) ? 1 : stride) {
        memset(buf, PAT, size + CANARY);
        memset(&e, 0, sizeof e);
        s = NULL;
        st = ccs_surface_build(&cm, sch, buf, size, &s, &e);
        ++tried;
        if (st != ccs_status_workspace_too_small) {
            if (!bad_status++)
                fprintf(stderr, "%s %s: %zu bytes (< needed %zu) -> %s\n", m->name, sname, size, needed, ccs_status_string(st));
            if (st == ccs_status_ok && !first_ok) first_ok = size;
        } else if (e.bytes_needed != needed) {
            if (!bad_status++) fprintf(stderr, "%s: bytes_needed %zu at size %zu, %zu at size 0\n", m->name, e.bytes_needed, size, needed);
        }
        if (!canary_ok(buf, size, size + CANARY)) {
            if (!bad_canary++) fprintf(stderr, "%s %s: build with %zu bytes wrote past the end\n", m->name, sname, size);
        }
    }
    CHECK(bad_status == 0);
    CHECK(bad_canary == 0);
    /* success at exactly `needed`, canary intact, and at the bound */
    memset(buf, PAT, bound + CANARY);
    st = ccs_surface_build(&cm, sch, buf, needed, &s, &e);
    CHECK_MSG(st == ccs_status_ok, "%s %s: build with bytes_needed %zu -> %s", m->name, sname, needed, ccs_status_string(st));
    CHECK(canary_ok(buf, needed, needed + CANARY));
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
        CHECK_MSG(sb <= bound && sb <= needed, "%s: surface bytes %zu, needed %zu, bound %zu", m->name, sb, needed, bound);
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
        printf("%-24s %-14s bound %8zu needed %8zu surface %8zu bytes; %zu sizes tried\n", m->name, sname, bound, needed, sb, tried);
        free(copy); free(smp); free(o1); free(o2);
    }
    free(buf);
}

int main(void) {
    ccs_scheme cc = {ccs_rule_catmull_clark, 0}, pd = {ccs_rule_paper, CCS_DELTA_DEFAULT}, p4 = {ccs_rule_paper, 0.4};
    uu_mesh m;
    uu_cube(&m);
    run(&m, &cc, "CC", 0); run(&m, &pd, "paper-default", 0); run(&m, &p4, "paper-0.4", 0);
    uu_mesh_free(&m);
    uu_pyramid(&m);
    run(&m, &cc, "CC", 0); run(&m, &p4, "paper-0.4", 0);
    uu_mesh_free(&m);
    uu_prism(&m, 5);
    run(&m, &pd, "paper-default", 0); run(&m, &p4, "paper-0.4", 0);
    uu_mesh_free(&m);
    if (uu_load_obj("catmark_torus", &m) == 0) { run(&m, &cc, "CC", 0); uu_mesh_free(&m); } else CHECK(0);
    if (uu_load_obj("catmark_righthanded", &m) == 0) { run(&m, &pd, "paper-default", 0); uu_mesh_free(&m); } else CHECK(0);
    return TEST_RESULT();
}
