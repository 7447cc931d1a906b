/* On-target test of the patch-level evaluator: fixed control nets of
 * valences 3, 4, 5 and 8 under every rule, at fixed (u,v) from the corner
 * to docs/scheme.md §3 level 66, against the host's double reference
 * (gen_expected.c, written at build time). Runs bare-metal under
 * qemu-system-arm (target_mps2.c) or hosted (target_hosted.c).
 *
 * Errors: P relative to the net's size (bounding-box diagonal); first and
 * second derivatives relative to max(size, largest reference component of
 * that order), since near an extraordinary vertex they scale like
 * (2 lambda)^m and (4 lambda)^m; the unit normal absolutely. Limits: 1e-5
 * for results computed or returned in float (5e-5 for second
 * derivatives), 1e-12 in double. It prints
 * the worst errors per rule, valence and entry point, the stack high-water
 * mark of the evaluator calls (stack painted before, scanned after) and
 * exits non-zero on any mismatch. A negative control checks that the
 * comparison catches a perturbed net. */
#include "ccsmooth.h"
#include "ccs_internal.h" /* ccs__format: no stdio needed on the target */
#include "target_io.h"
#include "expected.h"

#include <math.h>
#include <string.h>

/* Limits: P, first derivatives and the normal; second derivatives in
 * float (the eigen expansion costs them ~250 ulps near the vertex). */
#define TOL_FLOAT 1e-5
#define TOL_FLOAT_D2 5e-5
#define TOL_DOUBLE 1e-12

static char line[256];
#define OUT(...) do { ccs__format(line, sizeof line, __VA_ARGS__); emb_write(line); } while (0)

static const char *const rule_names[3] = {"cc", "paper", "tuned"};

/* One evaluation job: every sample of one net under one rule through one
 * entry point (float: ccs_patch_evaluatef/normalf; double:
 * ccs_patch_evaluate/normal), results widened to double. */
typedef struct job {
    int rule, net, use_float;
    float perturb; /* added to V's x (negative control) */
    int status[EXP_NUV];
    double out[EXP_NUV][21];
    /* The call's arguments live here, not on the stack, so that the stack
     * probe sees the evaluator's own use. */
    float gf[3 * EXP_KMAX], of[18], nf[3];
    double gd[3 * EXP_KMAX];
} job;

static void run_job(void *arg)
{
    job *j = (job *)arg;
    ccs_scheme sc = {(ccs_rule)j->rule, CCS_DELTA_DEFAULT};
    int n = exp_valence[j->net], K = 2 * n + 8;
    if (j->use_float) {
        for (int k = 0; k < 3 * K; ++k) j->gf[k] = (float)exp_ctrl[j->net][k];
        j->gf[0] += j->perturb;
        for (int s = 0; s < EXP_NUV; ++s) {
            float u = (float)exp_uv[s][0], v = (float)exp_uv[s][1];
            ccs_status st = ccs_patch_evaluatef(&sc, n, j->gf, u, v, j->of);
            ccs_status sn = ccs_patch_normalf(&sc, n, j->gf, u, v, j->nf);
            j->status[s] = st == sn ? (int)st : -1;
            for (int k = 0; k < 18; ++k) j->out[s][k] = j->of[k];
            for (int k = 0; k < 3; ++k) j->out[s][18 + k] = j->nf[k];
        }
    } else {
        for (int k = 0; k < 3 * K; ++k) j->gd[k] = exp_ctrl[j->net][k];
        j->gd[0] += j->perturb;
        for (int s = 0; s < EXP_NUV; ++s) {
            ccs_status st = ccs_patch_evaluate(&sc, n, j->gd, exp_uv[s][0], exp_uv[s][1], j->out[s]);
            ccs_status sn = ccs_patch_normal(&sc, n, j->gd, exp_uv[s][0], exp_uv[s][1], j->out[s] + 18);
            j->status[s] = st == sn ? (int)st : -1;
        }
    }
}

static double maxabs3(const double *a, const double *b)
{
    double m = 0.0;
    for (int x = 0; x < 3; ++x) m = fmax(m, fabs(a[x] - b[x]));
    return m;
}

static double norm_inf(const double *a, int count)
{
    double m = 0.0;
    for (int k = 0; k < count; ++k) m = fmax(m, fabs(a[k]));
    return m;
}

typedef struct errs { double p, d1, d2, n; int status_bad; } errs;

static errs compare(const job *j)
{
    errs e = {0, 0, 0, 0, 0};
    double size = exp_size[j->net];
    for (int s = 0; s < EXP_NUV; ++s) {
        const double *r = exp_out[j->rule][j->net][s], *o = j->out[s];
        if (j->status[s] != exp_status[j->rule][j->net][s]) { ++e.status_bad; continue; }
        double s1 = fmax(size, norm_inf(r + 3, 6)), s2 = fmax(size, norm_inf(r + 9, 9));
        e.p = fmax(e.p, maxabs3(o, r) / size);
        e.d1 = fmax(e.d1, fmax(maxabs3(o + 3, r + 3), maxabs3(o + 6, r + 6)) / s1);
        e.d2 = fmax(e.d2, fmax(maxabs3(o + 9, r + 9), fmax(maxabs3(o + 12, r + 12), maxabs3(o + 15, r + 15))) / s2);
        e.n = fmax(e.n, maxabs3(o + 18, r + 18));
        if (!(isfinite(o[0]) && isfinite(o[3]) && isfinite(o[9]) && isfinite(o[18]))) e.p = INFINITY;
    }
    return e;
}

static int within(const errs *e, double tol)
{
    double tol2 = tol == TOL_FLOAT ? TOL_FLOAT_D2 : tol;
    return !e->status_bad && e->p <= tol && e->d1 <= tol && e->d2 <= tol2 && e->n <= tol;
}

static job jb; /* large: kept off the stack */

int main(void)
{
    int failures = 0;
    int real = ccs_real_bytes();
    OUT("ccsmooth on-target test (%s): real %s, static valences 3..%d, pointers %d bytes\n", emb_platform,
        real == 4 ? "float" : "double", ccs_max_static_valence(), (int)sizeof(void *));
    for (int r = 0; r < 3; ++r)
        for (int i = 0; i < EXP_NNETS; ++i) {
            ccs_scheme sc = {(ccs_rule)r, CCS_DELTA_DEFAULT};
            if (exp_valence[i] != 4 && !ccs_has_static_table(&sc, exp_valence[i])) {
                OUT("FAIL: no static table for %s n=%d (the test needs every rule baked in)\n", rule_names[r],
                    exp_valence[i]);
                ++failures;
            }
        }
    if (failures) { emb_write("FAIL\n"); emb_exit(1); }

    /* One call first, so that a hosted run's lazy symbol binding (the
     * dynamic loader's first call into libm) is not measured as ours. */
    memset(&jb, 0, sizeof jb);
    jb.rule = 0; jb.net = EXP_NNETS - 1; jb.use_float = 1;
    run_job(&jb);
    jb.use_float = 0;
    run_job(&jb);

    /* Worst errors per entry point, and the stack high-water mark. */
    errs worst[2] = {{0, 0, 0, 0, 0}, {0, 0, 0, 0, 0}};
    size_t stack[2] = {0, 0};
    int stack_n[2] = {0, 0};
    for (int api = 0; api < 2; ++api) {
        int use_float = api == 0;
        /* A result is float when the entry point or the build is. */
        double tol = (use_float || real == 4) ? TOL_FLOAT : TOL_DOUBLE;
        for (int r = 0; r < 3; ++r)
            for (int i = 0; i < EXP_NNETS; i += 2) {
                errs e = {0, 0, 0, 0, 0};
                size_t used = 0;
                for (int k = i; k < i + 2; ++k) { /* both nets of the valence */
                    memset(&jb, 0, sizeof jb);
                    jb.rule = r; jb.net = k; jb.use_float = use_float;
                    size_t u = emb_stack_used(run_job, &jb);
                    if (u > used) used = u;
                    errs ek = compare(&jb);
                    e.p = fmax(e.p, ek.p); e.d1 = fmax(e.d1, ek.d1); e.d2 = fmax(e.d2, ek.d2);
                    e.n = fmax(e.n, ek.n); e.status_bad += ek.status_bad;
                }
                int ok = within(&e, tol);
                failures += !ok;
                OUT("%s %s n=%d %s: P %g  D1 %g  D2 %g  N %g  status %s  stack %zu B%s\n", ok ? "ok  " : "FAIL",
                    rule_names[r], exp_valence[i], use_float ? "ccs_patch_evaluatef" : "ccs_patch_evaluate", e.p,
                    e.d1, e.d2, e.n, e.status_bad ? "MISMATCH" : "ok", used, ok ? "" : "  <-- over the limit");
                worst[api].p = fmax(worst[api].p, e.p); worst[api].d1 = fmax(worst[api].d1, e.d1);
                worst[api].d2 = fmax(worst[api].d2, e.d2); worst[api].n = fmax(worst[api].n, e.n);
                if (used > stack[api]) { stack[api] = used; stack_n[api] = exp_valence[i]; }
            }
    }
    for (int api = 0; api < 2; ++api)
        OUT("worst %s: P %g  D1 %g  D2 %g  N %g (limits %g, D2 %g)\n",
            api == 0 ? "ccs_patch_evaluatef" : "ccs_patch_evaluate", worst[api].p, worst[api].d1, worst[api].d2,
            worst[api].n, (api == 0 || real == 4) ? TOL_FLOAT : TOL_DOUBLE,
            (api == 0 || real == 4) ? TOL_FLOAT_D2 : TOL_DOUBLE);
    if (stack[0] || stack[1])
        OUT("stack high-water: ccs_patch_evaluatef + normalf %zu bytes (n=%d), ccs_patch_evaluate + normal %zu bytes"
            " (n=%d)\n", stack[0], stack_n[0], stack[1], stack_n[1]);
    else
        emb_write("stack high-water: not measured here (sanitizer or valgrind)\n");

    /* Negative control: V moved by 1e-3 of a unit net must be caught. */
    memset(&jb, 0, sizeof jb);
    jb.rule = ccs_rule_tuned; jb.net = EXP_NNETS - 1; jb.use_float = 1; jb.perturb = 1e-3f;
    run_job(&jb);
    errs bad = compare(&jb);
    if (within(&bad, TOL_FLOAT)) { OUT("FAIL: a perturbed net passed the comparison (P %g)\n", bad.p); ++failures; }
    else OUT("negative control: perturbed net caught (P %g)\n", bad.p);

    /* Refusals. */
    float g[3 * EXP_KMAX] = {0}, o[18];
    int beyond = ccs_max_static_valence() + 1;
    ccs_status st = ccs_patch_evaluatef(NULL, beyond, g, 0.5f, 0.5f, o);
    if (beyond <= CCS_VALENCE_HARD_CAP && st != ccs_status_no_static_table) {
        OUT("FAIL: n=%d beyond the static tables gave %s\n", beyond, ccs_status_string(st)); ++failures;
    }
    if (ccs_patch_evaluatef(NULL, 5, g, 1.5f, 0.0f, o) != ccs_status_uv_out_of_range
        || ccs_patch_evaluatef(NULL, 5, NULL, 0.5f, 0.5f, o) != ccs_status_invalid_argument
        || ccs_patch_evaluatef(NULL, 2, g, 0.5f, 0.5f, o) != ccs_status_invalid_valence) {
        emb_write("FAIL: a bad argument was not refused\n"); ++failures;
    }

    OUT("%s (%d failure%s)\n", failures ? "FAIL" : "PASS", failures, failures == 1 ? "" : "s");
    return failures ? 1 : 0;
}
