/* Two threads evaluating one surface (and one patch-level net) at the same
 * time give bit-identical results to a single thread. */
#define _POSIX_C_SOURCE 200809L
#define UU_WITH_OBJ 1
#include <pthread.h>
#include "unit_util.h"

enum { NS = 20000, ROUNDS = 20 };

typedef struct job {
    const ccs_surface *s;
    const ccs_sample *smp;
    double *out;   /* 21 * NS */
    const double *patch;  /* valence-5 net */
    double *pout;  /* 18 * NS */
    int status;
} job;

static void run_job(job *j) {
    ccs_outputs o;
    ccs_error e;
    int r, i;
    o.P = j->out; o.Su = j->out + 3 * NS; o.Sv = j->out + 6 * NS; o.Suu = j->out + 9 * NS;
    o.Suv = j->out + 12 * NS; o.Svv = j->out + 15 * NS; o.N = j->out + 18 * NS; o.flags = NULL;
    j->status = 0;
    for (r = 0; r < ROUNDS; ++r)
        if (!CCS_SUCCEEDED(ccs_surface_evaluate(j->s, j->smp, NS, &o, &e))) j->status = 1;
    for (i = 0; i < NS; ++i) {
        ccs_status st = ccs_patch_evaluate(NULL, 5, j->patch, j->smp[i].u, j->smp[i].v, j->pout + 18 * i);
        if (!CCS_SUCCEEDED(st)) j->status = 1;
    }
}

static void *thread_main(void *p) { run_job((job *)p); return NULL; }

int main(void) {
    uu_mesh m;
    void *mem;
    ccs_surface *s;
    ccs_sample *smp = (ccs_sample *)malloc(NS * sizeof *smp);
    double g[3 * UU_K(5)];
    job ref, jobs[2];
    pthread_t th[2];
    tu_rng r = {31337};
    int i, np;
    if (uu_load_obj("catmark_righthanded", &m) != 0) { CHECK(0); return TEST_RESULT(); }
    s = uu_build(&m, NULL, &mem, NULL);
    CHECK(s != NULL);
    if (!s) return TEST_RESULT();
    np = ccs_surface_ptex_face_count(s);
    for (i = 0; i < NS; ++i) {
        smp[i].face = (int)(tu_uniform(&r) * np);
        smp[i].u = tu_uniform(&r); smp[i].v = tu_uniform(&r);
        if (i % 50 == 0) smp[i].u = smp[i].v = 0;
    }
    uu_nice_net(5, &r, 0.2, g);
    ref.s = s; ref.smp = smp; ref.patch = g;
    ref.out = (double *)malloc(21 * NS * sizeof(double));
    ref.pout = (double *)malloc(18 * NS * sizeof(double));
    run_job(&ref);
    CHECK(ref.status == 0);
    for (i = 0; i < 2; ++i) {
        jobs[i] = ref;
        jobs[i].out = (double *)malloc(21 * NS * sizeof(double));
        jobs[i].pout = (double *)malloc(18 * NS * sizeof(double));
        CHECK(pthread_create(&th[i], NULL, thread_main, &jobs[i]) == 0);
    }
    for (i = 0; i < 2; ++i) {
        CHECK(pthread_join(th[i], NULL) == 0);
        CHECK(jobs[i].status == 0);
        CHECK_MSG(memcmp(jobs[i].out, ref.out, 21 * NS * sizeof(double)) == 0, "thread %d: surface results differ", i);
        CHECK_MSG(memcmp(jobs[i].pout, ref.pout, 18 * NS * sizeof(double)) == 0, "thread %d: patch results differ", i);
        free(jobs[i].out); free(jobs[i].pout);
    }
    printf("test_threads: 2 threads x %d rounds x %d samples, bit-identical\n", ROUNDS, NS);
    free(ref.out); free(ref.pout); free(smp); free(mem);
    uu_mesh_free(&m);
    return TEST_RESULT();
}
