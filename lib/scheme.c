/* Scheme resolution and the per-valence default delta*(n) of docs/scheme.md §8,
 * from the closed-form spectrum of docs/scheme.md §5:
 *   omega = 0:      {1, roots of x^2 - (3/4 - 7/(4n)) x + (1/16 - 3/(16n))}
 *   omega = 1..n-1: roots of x^2 - (1/4 + s(3+c)/8) x + s/16,
 *                   c = cos(2 pi omega/n), s = delta + (1 - delta) c
 *   I block:        {1/8, 1/8, 1/16, 1/16, 1/32, 1/32, 1/64}. */
#include "ccs_internal.h"

#include <math.h>

static const double ccs_pi = 3.14159265358979323846;

static void quad_roots(double b, double c, double *hi, double *lo)
{
    /* x^2 - b x + c = 0; docs/scheme.md §5: the discriminant is >= 0. */
    double d = b * b - 4.0 * c;
    double r = sqrt(d > 0.0 ? d : 0.0);
    double q = 0.5 * (b + (b >= 0.0 ? r : -r));
    if (q != 0.0) {
        double x1 = q, x2 = c / q;
        *hi = x1 > x2 ? x1 : x2;
        *lo = x1 > x2 ? x2 : x1;
    } else {
        *hi = *lo = 0.0;
    }
}

/* lambda1 and mu (largest |eigenvalue| other than 1 and the lambda1 pair)
 * of the paper's rule at (n, delta). */
static void paper_spectrum(int n, double delta, double *lambda1, double *mu)
{
    double hi, lo, m = 1.0 / 8.0;
    quad_roots(0.75 - 1.75 / n, 1.0 / 16.0 - 3.0 / (16.0 * n), &hi, &lo);
    if (fabs(hi) > m) m = fabs(hi);
    if (fabs(lo) > m) m = fabs(lo);
    for (int w = 1; w <= n / 2; ++w) {
        double c = cos(2.0 * ccs_pi * w / n);
        double s = delta + (1.0 - delta) * c;
        quad_roots(0.25 + s * (3.0 + c) / 8.0, s / 16.0, &hi, &lo);
        if (w == 1) {
            *lambda1 = hi;
            if (fabs(lo) > m) m = fabs(lo);
        } else {
            if (fabs(hi) > m) m = fabs(hi);
            if (fabs(lo) > m) m = fabs(lo);
        }
    }
    *mu = m;
}

/* Distance of mu/lambda1^2 from 1, or +inf where lambda1 is not strictly
 * subdominant (no C1 spectrum). */
static double delta_cost(int n, double delta)
{
    double l1 = 0.0, mu = 0.0;
    paper_spectrum(n, delta, &l1, &mu);
    if (!(l1 > mu * (1.0 + 1e-9)) || !(l1 < 1.0))
        return INFINITY;
    return fabs(mu / (l1 * l1) - 1.0);
}

double ccs__default_delta_search(int valence)
{
    if (valence < 3 || valence > CCS_VALENCE_HARD_CAP)
        return -1.0;
    if (valence == 4)
        return 1.0;
    /* A grid finds the basin (the cost is a max of smooth branches, with a
     * kink at the root for n = 3), golden-section search refines it. */
    const int steps = 2000;
    int best = steps;
    double best_cost = delta_cost(valence, 1.0);
    for (int i = steps - 1; i >= 0; --i) {
        double c = delta_cost(valence, (double)i / steps);
        if (c < best_cost) { best_cost = c; best = i; }
    }
    double a = (best > 0 ? best - 1 : 0) / (double)steps;
    double b = (best < steps ? best + 1 : steps) / (double)steps;
    const double g = 0.61803398874989484820;
    double x1 = b - g * (b - a), x2 = a + g * (b - a);
    double f1 = delta_cost(valence, x1), f2 = delta_cost(valence, x2);
    for (int it = 0; it < 200 && b - a > 1e-15; ++it) {
        if (f1 <= f2) { b = x2; x2 = x1; f2 = f1; x1 = b - g * (b - a); f1 = delta_cost(valence, x1); }
        else          { a = x1; x1 = x2; f1 = f2; x2 = a + g * (b - a); f2 = delta_cost(valence, x2); }
    }
    double x = 0.5 * (a + b), fx = delta_cost(valence, x);
    double grid = (double)best / steps;
    if (best_cost < fx) { x = grid; fx = best_cost; }
    /* The search ends within ~1e-14 of a bound when the optimum is there. */
    if (x < 1e-12) x = 0.0;
    if (x > 1.0 - 1e-12) x = 1.0;
    return x;
}

ccs_status ccs__rule_params(const ccs_scheme *scheme, int n, ccs_rule_params *out)
{
    if (n < 3) return ccs_status_invalid_valence;
    if (n > CCS_VALENCE_HARD_CAP) return ccs_status_valence_too_high;
    out->n = n;
    if (!scheme) {
        out->rule = ccs_rule_paper;
        out->delta = ccs_default_delta(n);
        return ccs_status_ok;
    }
    switch (scheme->rule) {
    case ccs_rule_catmull_clark:
        out->rule = ccs_rule_catmull_clark;
        out->delta = 1.0;
        return ccs_status_ok;
    case ccs_rule_paper:
        if (scheme->delta == CCS_DELTA_DEFAULT) {
            out->rule = ccs_rule_paper;
            out->delta = ccs_default_delta(n);
            return ccs_status_ok;
        }
        if (!(scheme->delta >= 0.0 && scheme->delta <= 1.0))
            return ccs_status_invalid_scheme;
        /* delta = 1 is exactly plain Catmull–Clark: share its tables. */
        out->rule = scheme->delta == 1.0 ? ccs_rule_catmull_clark : ccs_rule_paper;
        out->delta = scheme->delta;
        return ccs_status_ok;
    case ccs_rule_tuned:
        out->rule = ccs_rule_tuned;
        out->delta = 0.0;
        if (n != 4) return ccs_tuned_parameters(n, &out->tuned);
        return ccs_status_ok;
    default:
        return ccs_status_invalid_scheme;
    }
}
