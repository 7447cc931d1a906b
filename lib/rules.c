/* The local rules at an extraordinary vertex — the only place the schemes
 * differ. Based on: "Catmull-Clark Subdivision Surfaces with Smoother
 * Extra-ordinary Points" §3.1, as corrected by SPEC §1. Everything else
 * (the machinery in sector_net.c, the eigen-structure, the evaluator) is
 * shared, so a new rule is one case here. */
#include "ccs_internal.h"

double ccs__rule_vertex(const ccs_rule_params *p, double V, double sum_e, double sum_f)
{
    /* Both rules keep the standard vertex point (SPEC §1: sum Fbar = sum F),
     * in old points: (1 - 7/(4n)) V + 3/(2n^2) sum E + 1/(4n^2) sum F. */
    double n = p->n;
    return (1.0 - 7.0 / (4.0 * n)) * V + 1.5 / (n * n) * sum_e + 0.25 / (n * n) * sum_f;
}

int ccs__rule_ring(const ccs_rule_params *p, double v_old, const double *e_old,
                   double *f, double *e, double *tmp)
{
    int n = p->n;
    if (p->rule != ccs_rule_paper)
        return 0;
    /* eq. 1: Fbar_j = (1-delta)(F_{j-1} + F_{j+1})/2 + delta F_j. */
    double d = p->delta;
    for (int j = 0; j < n; ++j)
        tmp[j] = (1.0 - d) * 0.5 * (f[(j + n - 1) % n] + f[(j + 1) % n]) + d * f[j];
    for (int j = 0; j < n; ++j)
        f[j] = tmp[j];
    /* Ebar_j = ((V + E_j)/2 + (Fbar_{j-1} + Fbar_j)/2)/2: ray j lies between
     * sector j-1 and sector j. */
    for (int j = 0; j < n; ++j)
        e[j] = 0.25 * (v_old + e_old[j] + f[(j + n - 1) % n] + f[j]);
    return 1;
}
