/* Patch-level entry points of a real=float build: the static tables are
 * float and the evaluation (patch_body.h on eval_kernels.h) runs in float,
 * for cores with a single-precision FPU only. ccs_patch_evaluate() and
 * ccs_patch_normal() keep their double signature here and round their
 * input to float. Only compiled in real=float builds (lib/meson.build). */
#if defined(__GNUC__)
/* The float patch level must not slip into double arithmetic. */
#  pragma GCC diagnostic error "-Wdouble-promotion"
#endif
#include "ccs_internal.h"
#include "surface.h"
#define CCSK_C_FLOAT 1
#include "eval_kernels.h"
#include "patch_body.h"

#include <string.h>

#if !CCS_REAL_FLOAT
#  error "patch_evalf.c belongs to real=float builds"
#endif

/* Static tables cover n <= CCS_MAX_STATIC_VALENCE: scratch sized for that. */
#define STATIC_C (3 * CCS_NET_SIZE(CCS_MAX_STATIC_VALENCE > 4 ? CCS_MAX_STATIC_VALENCE : 4))

static ccs_status find_table(const ccs_scheme *scheme, int n, const ccs_table **t)
{
    *t = NULL;
    if (n >= 3 && n != 4 && (*t = ccs__static_find(scheme, n)) != NULL) return ccs_status_ok;
    ccs_status st = ccs__scheme_check(scheme, n);
    if (st != ccs_status_ok) return st;
    return n == 4 ? ccs_status_ok : ccs_status_no_static_table;
}

static ccs_status evalf(const ccs_table *t, int n, const float *ctrl, float u, float v, float *out, float *nrm)
{
    float c[STATIC_C];
    if (n == 4) return ccsk_patch_eval(4, NULL, 0.0f, ctrl, u, v, out, nrm, c);
    /* lambda_max from the float eigenvalues (the header's is double):
     * rounding is monotonic, so this is (float)t->lambda_max exactly. */
    const float *td = (const float *)t->data;
    float L = 0.0f;
    for (int j = 1; j < t->K; ++j) L = fmaxf(L, fabsf(td[j]));
    return ccsk_patch_eval(n, td, L, ctrl, u, v, out, nrm, c);
}

ccs_status ccs_patch_evaluatef(const ccs_scheme *scheme, int valence, const float *ctrl, float u, float v,
                               float *out)
{
    const ccs_table *t;
    if (!ctrl || !out) return ccs_status_invalid_argument;
    ccs_status st = find_table(scheme, valence, &t);
    if (st != ccs_status_ok) return st;
    if (!ccsk_uv_ok(u, v)) return ccs_status_uv_out_of_range;
    return evalf(t, valence, ctrl, u, v, out, NULL);
}

ccs_status ccs_patch_normalf(const ccs_scheme *scheme, int valence, const float *ctrl, float u, float v,
                             float *out_normal)
{
    const ccs_table *t;
    if (!ctrl || !out_normal) return ccs_status_invalid_argument;
    ccs_status st = find_table(scheme, valence, &t);
    if (st != ccs_status_ok) return st;
    if (!ccsk_uv_ok(u, v)) return ccs_status_uv_out_of_range;
    return evalf(t, valence, ctrl, u, v, NULL, out_normal);
}

/* The double signature of a float build: rounded to float, evaluated in
 * float, widened back. */
static ccs_status eval_double(const ccs_scheme *scheme, int valence, const double *ctrl, double u, double v,
                              double *out, double *nrm)
{
    const ccs_table *t;
    float g[STATIC_C], o[18], d[3];
    ccs_status st = find_table(scheme, valence, &t);
    if (st != ccs_status_ok) return st;
    if (!(u >= 0.0 && u <= 1.0 && v >= 0.0 && v <= 1.0)) return ccs_status_uv_out_of_range;
    for (int k = 0; k < 3 * CCS_NET_SIZE(valence); ++k) g[k] = (float)ctrl[k];
    /* A u or v below float's range rounds to 0: still inside the patch, at
     * its corner or edge. */
    st = evalf(t, valence, g, (float)u, (float)v, out ? o : NULL, nrm ? d : NULL);
    for (int k = 0; out && k < 18; ++k) out[k] = (double)o[k];
    for (int k = 0; nrm && k < 3; ++k) nrm[k] = (double)d[k];
    return st;
}

ccs_status ccs_patch_evaluate(const ccs_scheme *scheme, int valence, const double *ctrl, double u, double v,
                              double *out)
{
    if (!ctrl || !out) return ccs_status_invalid_argument;
    return eval_double(scheme, valence, ctrl, u, v, out, NULL);
}

ccs_status ccs_patch_normal(const ccs_scheme *scheme, int valence, const double *ctrl, double u, double v,
                            double *out_normal)
{
    if (!ctrl || !out_normal) return ccs_status_invalid_argument;
    return eval_double(scheme, valence, ctrl, u, v, NULL, out_normal);
}
