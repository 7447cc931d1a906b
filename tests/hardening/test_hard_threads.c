/* Suite 'hardening': 2 threads evaluating one surface at the same time give
 * bit-identical results to one thread. Built with -fsanitize=thread in the
 * CI hardening stage (tools/ci-hardening.sh), where ThreadSanitizer also
 * checks that evaluation reads shared data only. Beyond
 * tests/unit/test_threads.c this covers run-time tables: a surface whose
 * tables were computed into its own memory (valence 40, above the static
 * range, and delta = 0.5, which has no static table at all), one
 * ccs_table_compute() table shared by both threads through
 * ccs_patch_evaluate_table(), and the static lookups (ccs_static_table,
 * ccs_default_delta) called concurrently. */
#define _POSIX_C_SOURCE 200809L
#include <pthread.h>
#include <string.h>

#include "ccsmooth.h"
#include "testutil.h"
#include "fuzz_meshes.h"

enum { NSURF = 3, PN = 37 };

typedef struct job {
    const ccs_surface *s[NSURF];
    const ccs_sample *smp[NSURF];
    size_t ns;
    int rounds;
    double *out[NSURF];   /* 21 * ns each */
    const ccs_table *table;
    const double *net;    /* valence PN */
    double *pout;         /* 18 * ns */
    int max_lookup;       /* valences for the lookups (ccs_default_delta: ~1.5 ms each) */
    double lookups;
    int status;
} job;

static void run_job(job *j)
{
    j->status = 0;
    for (int r = 0; r < j->rounds; ++r)
        for (int k = 0; k < NSURF; ++k) {
            double *o = j->out[k];
            size_t ns = j->ns;
            ccs_outputs out = {o, o + 3 * ns, o + 6 * ns, o + 9 * ns, o + 12 * ns, o + 15 * ns, o + 18 * ns, NULL};
            ccs_error e;
            if (!CCS_SUCCEEDED(ccs_surface_evaluate(j->s[k], j->smp[k], ns, &out, &e))) j->status = 1;
        }
    for (size_t i = 0; i < j->ns; ++i) {
        const ccs_sample *sm = &j->smp[0][i];
        if (!CCS_SUCCEEDED(ccs_patch_evaluate_table(j->table, j->net, sm->u, sm->v, j->pout + 18 * i)))
            j->status = 1;
    }
    double acc = 0;
    for (int n = 3; n <= j->max_lookup; ++n) {
        ccs_scheme sch = {ccs_rule_paper, CCS_DELTA_DEFAULT};
        acc += ccs_default_delta(n) + (ccs_static_table(&sch, n) != NULL) + (ccs_static_table(NULL, n) != NULL);
    }
    j->lookups = acc;
}

static void *thread_main(void *p) { run_job((job *)p); return NULL; }

int main(void)
{
    int under_valgrind = getenv("CCS_UNDER_VALGRIND") != NULL;
    size_t ns = under_valgrind ? 500 : 4000;
    int rounds = under_valgrind ? 1 : 3;
    ccs_scheme half = {ccs_rule_paper, 0.5};
    const ccs_scheme *schemes[NSURF] = {NULL, &half, NULL};
    const int kinds[NSURF] = {2, 1, 3};  /* bipyramid 40, bipyramid 5, hexagonal prism */
    void *mem[NSURF];
    job ref, jobs[2];
    tu_rng r = {4242};
    memset(&ref, 0, sizeof ref);
    ref.ns = ns;
    ref.rounds = rounds;
    ref.max_lookup = under_valgrind ? 12 : CCS_VALENCE_HARD_CAP;
    for (int k = 0; k < NSURF; ++k) {
        fz_mesh fm;
        fz_make_mesh(&fm, kinds[k]);
        ccs_mesh m = fz_ccs_mesh(&fm);
        size_t bound;
        ccs_error e;
        ccs_surface *s = NULL;
        CHECK(ccs_surface_memory_bound(&m, schemes[k], &bound) == ccs_status_ok);
        mem[k] = malloc(bound);
        ccs_status st = ccs_surface_build(&m, schemes[k], mem[k], bound, &s, &e);
        CHECK_MSG(st == ccs_status_ok, "surface %d: %s (%s)", k, ccs_status_string(st), e.message);
        if (st != ccs_status_ok) return TEST_RESULT();
        int np = ccs_surface_ptex_face_count(s);
        ccs_sample *smp = (ccs_sample *)malloc(ns * sizeof *smp);
        for (size_t i = 0; i < ns; ++i) {
            smp[i].face = (int)(tu_uniform(&r) * np);
            smp[i].u = tu_uniform(&r);
            smp[i].v = tu_uniform(&r);
            if (i % 40 == 0) smp[i].u = smp[i].v = 0;
            if (i % 40 == 1) { smp[i].u = 1e-300; smp[i].v = 0.0; }
        }
        ref.s[k] = s;
        ref.smp[k] = smp;
        ref.out[k] = (double *)malloc(21 * ns * sizeof(double));
    }
    size_t tb = ccs_table_bytes(PN);
    void *tmem = malloc(tb);
    CHECK(ccs_table_compute(&half, PN, tmem, tb, &ref.table) == ccs_status_ok);
    double *net = (double *)malloc(sizeof(double) * 3 * (2 * PN + 8));
    for (int i = 0; i < 3 * (2 * PN + 8); ++i) net[i] = tu_range(&r, -1, 1);
    ref.net = net;
    ref.pout = (double *)malloc(18 * ns * sizeof(double));
    run_job(&ref);
    CHECK(ref.status == 0);

    for (int t = 0; t < 2; ++t) {
        jobs[t] = ref;
        for (int k = 0; k < NSURF; ++k) jobs[t].out[k] = (double *)malloc(21 * ns * sizeof(double));
        jobs[t].pout = (double *)malloc(18 * ns * sizeof(double));
    }
    pthread_t th[2];
    for (int t = 0; t < 2; ++t) CHECK(pthread_create(&th[t], NULL, thread_main, &jobs[t]) == 0);
    for (int t = 0; t < 2; ++t) {
        CHECK(pthread_join(th[t], NULL) == 0);
        CHECK(jobs[t].status == 0);
        for (int k = 0; k < NSURF; ++k)
            CHECK_MSG(memcmp(jobs[t].out[k], ref.out[k], 21 * ns * sizeof(double)) == 0,
                      "thread %d: surface %d results differ", t, k);
        CHECK_MSG(memcmp(jobs[t].pout, ref.pout, 18 * ns * sizeof(double)) == 0, "thread %d: table results differ", t);
        CHECK(jobs[t].lookups == ref.lookups);
        for (int k = 0; k < NSURF; ++k) free(jobs[t].out[k]);
        free(jobs[t].pout);
    }
    printf("test_hard_threads: 2 threads x %d rounds x %d surfaces x %zu samples + a shared run-time table: "
           "bit-identical\n", rounds, NSURF, ns);
    for (int k = 0; k < NSURF; ++k) { free(ref.out[k]); free((void *)ref.smp[k]); free(mem[k]); }
    free(ref.pout); free(net); free(tmem);
    return TEST_RESULT();
}
