/* The local rules at an extraordinary vertex — the only place the schemes
 * differ. Based on: "Catmull-Clark Subdivision Surfaces with Smoother
 * Extra-ordinary Points" §3.1 as corrected by docs/scheme.md §1 (paper), and
 * docs/tuned.md (tuned). Everything else (sector_net.c, the eigen-structure, the
 * evaluator) is shared, so a new rule is one case here. */
#include "ccs_internal.h"

#include <math.h>

static const double ccs_pi = 3.14159265358979323846;

double ccs__rule_vertex(const ccs_rule_params *p, int modify, double V, double sum_e, double sum_f)
{
    double n = p->n;
    if (modify && p->rule == ccs_rule_tuned) {
        const ccs_tuned_params *t = &p->tuned;
        return t->alpha * V + t->beta * sum_e / n + t->gamma * sum_f / n;
    }
    /* Standard vertex point in old points (docs/scheme.md §1); the paper's rule keeps
     * it since sum Fbar = sum F. */
    return (1.0 - 7.0 / (4.0 * n)) * V + 1.5 / (n * n) * sum_e + 0.25 / (n * n) * sum_f;
}

int ccs__rule_ring(const ccs_rule_params *p, double v_old, const double *e_old,
                   double *f, double *e, double *tmp)
{
    int n = p->n;
    if (p->rule == ccs_rule_paper) {
        /* eq. 1: Fbar_j = (1-delta)(F_{j-1} + F_{j+1})/2 + delta F_j. */
        double d = p->delta;
        for (int j = 0; j < n; ++j)
            tmp[j] = (1.0 - d) * 0.5 * (f[(j + n - 1) % n] + f[(j + 1) % n]) + d * f[j];
    } else if (p->rule == ccs_rule_tuned) {
        /* Fbar_j = sum_k h_k F_{j+k}, h_k = [1 + 2 kappa cos(2 pi k/n)
         * + 2 sigma cos(4 pi k/n)] / n; for n = 3 the omega = 2 mode is
         * omega = -1, so only kappa enters. */
        double ka = p->tuned.kappa, si = n == 3 ? 0.0 : p->tuned.sigma;
        for (int j = 0; j < n; ++j) {
            double s = 0.0;
            for (int k = 0; k < n; ++k) {
                double h = (1.0 + 2.0 * ka * cos(2.0 * ccs_pi * k / n) + 2.0 * si * cos(4.0 * ccs_pi * k / n)) / n;
                s += h * f[(j + k) % n];
            }
            tmp[j] = s;
        }
    } else {
        return 0;
    }
    for (int j = 0; j < n; ++j)
        f[j] = tmp[j];
    /* Ebar_j = ((V + E_j)/2 + (Fbar_{j-1} + Fbar_j)/2)/2: ray j lies between
     * sector j-1 and sector j. */
    for (int j = 0; j < n; ++j)
        e[j] = 0.25 * (v_old + e_old[j] + f[(j + n - 1) % n] + f[j]);
    return 1;
}
