/* Closed-form parameters of the tuned rule (docs/tuned.md "Parameters"): the
 * cup (omega = 0) and saddle (omega = +-2, or the small omega = 1 root for
 * n = 3) eigenvalues are moved to lambda1^2, every other eigenvalue stays
 * below it, and for n >= 5 lambda1 and the characteristic map stay
 * Catmull–Clark's (kappa = 1). */
#include "ccs_internal.h"

#include <math.h>

static const double ccs_pi = 3.14159265358979323846;

/* The root in (0.36, 0.5) of 5 l^3 - l^2 - l + 1/4 = 0, by Newton's method
 * from the bracket's interior (the cubic is monotone there). */
static double tuned_lambda1_n3(void)
{
    double l = 0.38;
    for (int i = 0; i < 60; ++i) {
        double f = ((5.0 * l - 1.0) * l - 1.0) * l + 0.25;
        double d = (15.0 * l - 2.0) * l - 1.0;
        double nl = l - f / d;
        if (nl == l) break;
        l = nl;
    }
    return l;
}

ccs_status ccs_tuned_parameters(int n, ccs_tuned_params *out)
{
    if (!out) return ccs_status_invalid_argument;
    if (n < 3 || n == 4) return ccs_status_invalid_valence;
    if (n > CCS_VALENCE_HARD_CAP) return ccs_status_valence_too_high;
    double l1, kappa, sigma;
    if (n == 3) {
        l1 = tuned_lambda1_n3();
        kappa = 16.0 * l1 * l1 * l1;
        sigma = kappa; /* unused: omega = 2 is omega = -1 */
    } else {
        double c1 = cos(2.0 * ccs_pi / n), c2 = cos(4.0 * ccs_pi / n);
        l1 = (5.0 + c1 + sqrt((5.0 + c1) * (5.0 + c1) - 16.0)) / 16.0;
        double L = l1 * l1;
        kappa = 1.0;
        sigma = 16.0 * L * (L - 0.25) / (2.0 * L * (3.0 + c2) - 1.0);
    }
    double L = l1 * l1, b = 0.75 - 1.75 / n;
    double mu = 0.5 * (b - sqrt(b * b - (1.0 - 3.0 / n) / 4.0));
    out->lambda1 = l1;
    out->kappa = kappa;
    out->sigma = sigma;
    out->alpha = 0.25 + L + mu;
    out->beta = 0.5 * (1.0 - 16.0 * L * mu);
    out->gamma = 0.25 - L - mu + 8.0 * L * mu;
    return ccs_status_ok;
}
