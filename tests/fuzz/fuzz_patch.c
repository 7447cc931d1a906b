/* libFuzzer target 4: the patch-level evaluator (ccs_patch_evaluate,
 * ccs_patch_normal, ccs_patch_evaluate_table) with arbitrary control
 * points, valences, schemes and (u,v).
 *
 * Input: [valence byte][scheme byte (+8 raw delta bytes)][flags][u][v]
 *        then 3*(2n+8) coordinates (int16/256 grid values, or raw doubles
 *        when flags & 1). flags & 2: use a run-time table from
 *        ccs_table_compute when there is no static one (valence <= 16, to
 *        keep executions fast: a valence-40 table takes ~20 ms under ASan).
 * Invariants: ok/ok_corner => P and N finite, |N| = 1, derivatives finite
 * away from the corner (max(u,v) >= 2^-200) and never NaN, for tame
 * control points (grid values); every error leaves the outputs untouched;
 * the status agrees with the documented argument checks. */
#include "ccsmooth.h"
#include "fuzz_common.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static int g_n, g_rule;
static double g_delta;

static void check_ok(ccs_status st, int raw, double u, double v, const double *out,
                     const double *nrm)
{
    int n = g_n, rule = g_rule;
    double delta = g_delta;
    if (raw) return;
    if (out) {
        FUZZ_ASSERT(fz_all_finite(out, 3), "valence %d rule %d delta %g: P not finite at (%g,%g): %g %g %g", n, rule, delta, u, v, out[0], out[1], out[2]);
        if (fz_check_nan_at(u > v ? u : v)) FUZZ_ASSERT(!fz_any_nan(out + 3, 15), "valence %d rule %d delta %g: NaN derivative at (%g,%g)", n, rule, delta, u, v);
        if ((u > v ? u : v) >= ldexp(1.0, -200))
            FUZZ_ASSERT(fz_all_finite(out + 3, 15), "valence %d rule %d delta %g: derivative not finite at (%g,%g)", n, rule, delta, u, v);
        if (st == ccs_status_ok_corner)
            FUZZ_ASSERT(fz_maxabs(out + 3, 15) == 0.0, "ok_corner with non-zero derivatives");
    }
    if (nrm) {
        double l = sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
        FUZZ_ASSERT(fz_all_finite(nrm, 3), "valence %d: N not finite at (%g,%g)", n, u, v);
        FUZZ_ASSERT(fabs(l - 1.0) < 1e-12, "|N| = %.17g at (%g,%g)", l, u, v);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_reader r = {data, size, 0};
    int n = (int)(fz_u8(&r) % 140u) - 2, rule;
    ccs_scheme sch;
    double delta;
    fz_scheme(&r, &rule, &delta);
    unsigned flags = fz_u8(&r);
    double u = fz_param(&r), v = fz_param(&r);
    int raw = (int)(flags & 1u);
    sch.rule = (ccs_rule)rule;
    sch.delta = delta;
    g_n = n; g_rule = rule; g_delta = delta;
    const ccs_scheme *sp = (flags & 4u) ? NULL : &sch;

    int k = n >= 3 && n <= CCS_VALENCE_HARD_CAP ? 2 * n + 8 : 16;
    double *ctrl = (double *)malloc(sizeof(double) * 3 * (size_t)k);
    if (!ctrl) return 0;
    for (int i = 0; i < 3 * k; ++i) ctrl[i] = fz_coord(&r, raw);
    if (!raw) FUZZ_ASSERT(fz_all_finite(ctrl, 3 * (size_t)k), "decoder");

    int valid_scheme = sp == NULL || fz_scheme_valid(rule, delta);
    int uv_ok = u >= 0.0 && u <= 1.0 && v >= 0.0 && v <= 1.0;

    double out[18], nrm[3];
    memset(out, FZ_PAT, sizeof out);
    memset(nrm, FZ_PAT, sizeof nrm);
    ccs_status st = ccs_patch_evaluate(sp, n, ctrl, u, v, out);
    ccs_status sn = ccs_patch_normal(sp, n, ctrl, u, v, nrm);
    FUZZ_ASSERT(st == sn, "evaluate says %s, normal says %s", ccs_status_string(st), ccs_status_string(sn));
    if (CCS_SUCCEEDED(st)) {
        FUZZ_ASSERT(uv_ok, "accepted (u,v) = (%g,%g)", u, v);
        FUZZ_ASSERT(n >= 3 && n <= CCS_VALENCE_HARD_CAP, "accepted valence %d", n);
        FUZZ_ASSERT(valid_scheme, "accepted rule %d delta %g", rule, delta);
        FUZZ_ASSERT((st == ccs_status_ok_corner) == (n != 4 && u == 0.0 && v == 0.0),
                    "%s at (%g,%g) valence %d", ccs_status_string(st), u, v, n);
        check_ok(st, raw, u, v, out, nrm);
    } else {
        FUZZ_ASSERT(fz_untouched(out, sizeof out), "%s wrote P", ccs_status_string(st));
        FUZZ_ASSERT(fz_untouched(nrm, sizeof nrm), "%s wrote N", ccs_status_string(sn));
        if (n > CCS_VALENCE_HARD_CAP && valid_scheme)
            FUZZ_ASSERT(st == ccs_status_valence_too_high, "valence %d: %s", n, ccs_status_string(st));
        if (n >= 3 && n <= ccs_max_static_valence() && valid_scheme && sp == NULL)
            FUZZ_ASSERT(!uv_ok, "default scheme, valence %d, (%g,%g): %s", n, u, v, ccs_status_string(st));
    }

    /* Run-time table path. */
    if ((flags & 2u) && n >= 3 && n <= 16 && n != 4 && st == ccs_status_no_static_table) {
        size_t bytes = ccs_table_bytes(n);
        FUZZ_ASSERT(bytes > 0, "ccs_table_bytes(%d) = 0", n);
        void *mem = malloc(bytes);
        const ccs_table *t = NULL;
        if (mem) {
            ccs_status ts = ccs_table_compute(sp, n, mem, bytes, &t);
            if (ts == ccs_status_ok) {
                FUZZ_ASSERT(t != NULL && ccs_table_valence(t) == n, "table");
                FUZZ_ASSERT(ccs_table_size(t) <= bytes, "table size %zu > %zu", ccs_table_size(t), bytes);
                memset(out, FZ_PAT, sizeof out);
                st = ccs_patch_evaluate_table(t, ctrl, u, v, out);
                if (CCS_SUCCEEDED(st)) check_ok(st, raw, u, v, out, NULL);
                else FUZZ_ASSERT(fz_untouched(out, sizeof out), "%s wrote P", ccs_status_string(st));
                FUZZ_ASSERT(CCS_SUCCEEDED(st) == uv_ok, "table path: %s at (%g,%g)", ccs_status_string(st), u, v);
            } else {
                FUZZ_ASSERT(ts == ccs_status_table_failed || ts == ccs_status_invalid_scheme,
                            "ccs_table_compute(%d): %s", n, ccs_status_string(ts));
            }
            free(mem);
        }
    }
    free(ctrl);
    return 0;
}
