/* Patch-level public entry points: one patch from its 2n+8 control points
 * (docs/scheme.md §2 order), with a static or a run-time table, in double. The
 * evaluation itself is patch_body.h. In a real=float build the static
 * tables are float and their entry points live in patch_evalf.c; here
 * remains the double path for run-time tables. */
#include "ccs_internal.h"
#include "surface.h"
#include "eval_kernels.h"
#include "patch_body.h"

#include <math.h>
#include <string.h>

/* Evaluates with a double table (NULL for valence 4); out, nrm may be NULL.
 * c: 3 (2n+8) doubles. */
static ccs_status patch_eval(const ccs_table *t, int n, const double *ctrl, double u, double v, double *out,
                             double *nrm, double *c)
{
    if (n == 4) return ccsk_patch_eval(4, NULL, 0.0, ctrl, u, v, out, nrm, c);
    return ccsk_patch_eval(n, ccs__table_data(t), t->lambda_max, ctrl, u, v, out, nrm, c);
}

ccs_status ccs_patch_evaluate_table(const ccs_table *table, const double *ctrl,
                                    double u, double v, double *out)
{
    double c[3 * CCS_NET_SIZE(CCS_VALENCE_HARD_CAP)];
    if (!table || table->magic != CCS_TABLE_MAGIC || !ctrl || !out) return ccs_status_invalid_argument;
    if (!ccsk_uv_ok(u, v)) return ccs_status_uv_out_of_range;
    return patch_eval(table, table->valence, ctrl, u, v, out, NULL, c);
}

#if !CCS_REAL_FLOAT
/* The table for (scheme, n), or the error explaining why there is none. */
static ccs_status find_table(const ccs_scheme *scheme, int n, const ccs_table **t)
{
    *t = NULL;
    if (n >= 3 && n != 4 && (*t = ccs__static_find(scheme, n)) != NULL) return ccs_status_ok;
    ccs_rule_params p;
    ccs_status st = ccs__rule_params(scheme, n, &p);
    if (st != ccs_status_ok) return st;
    return n == 4 ? ccs_status_ok : ccs_status_no_static_table;
}

/* Static tables cover n <= CCS_MAX_STATIC_VALENCE: scratch sized for that. */
#define STATIC_C (3 * CCS_NET_SIZE(CCS_MAX_STATIC_VALENCE > 4 ? CCS_MAX_STATIC_VALENCE : 4))

ccs_status ccs_patch_evaluate(const ccs_scheme *scheme, int valence,
                              const double *ctrl, double u, double v, double *out)
{
    const ccs_table *t;
    double c[STATIC_C];
    if (!ctrl || !out) return ccs_status_invalid_argument;
    ccs_status st = find_table(scheme, valence, &t);
    if (st != ccs_status_ok) return st;
    if (!ccsk_uv_ok(u, v)) return ccs_status_uv_out_of_range;
    return patch_eval(t, valence, ctrl, u, v, out, NULL, c);
}

ccs_status ccs_patch_normal(const ccs_scheme *scheme, int valence,
                            const double *ctrl, double u, double v, double *out_normal)
{
    const ccs_table *t;
    double c[STATIC_C];
    if (!ctrl || !out_normal) return ccs_status_invalid_argument;
    ccs_status st = find_table(scheme, valence, &t);
    if (st != ccs_status_ok) return st;
    if (!ccsk_uv_ok(u, v)) return ccs_status_uv_out_of_range;
    return patch_eval(t, valence, ctrl, u, v, NULL, out_normal, c);
}

/* The float twins of a double build: float in and out, double inside. */
static ccs_status evalf(const ccs_scheme *scheme, int valence, const float *ctrl, float u, float v, float *out,
                        float *nrm)
{
    const ccs_table *t;
    double g[STATIC_C], c[STATIC_C], o[18], d[3];
    ccs_status st = find_table(scheme, valence, &t);
    if (st != ccs_status_ok) return st;
    if (!ccsk_uv_ok(u, v)) return ccs_status_uv_out_of_range;
    for (int k = 0; k < 3 * CCS_NET_SIZE(valence); ++k) g[k] = ctrl[k];
    st = patch_eval(t, valence, g, u, v, out ? o : NULL, nrm ? d : NULL, c);
    for (int k = 0; out && k < 18; ++k) out[k] = (float)o[k];
    for (int k = 0; nrm && k < 3; ++k) nrm[k] = (float)d[k];
    return st;
}

ccs_status ccs_patch_evaluatef(const ccs_scheme *scheme, int valence, const float *ctrl, float u, float v,
                               float *out)
{
    if (!ctrl || !out) return ccs_status_invalid_argument;
    return evalf(scheme, valence, ctrl, u, v, out, NULL);
}

ccs_status ccs_patch_normalf(const ccs_scheme *scheme, int valence, const float *ctrl, float u, float v,
                             float *out_normal)
{
    if (!ctrl || !out_normal) return ccs_status_invalid_argument;
    return evalf(scheme, valence, ctrl, u, v, NULL, out_normal);
}
#endif
