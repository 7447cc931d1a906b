// Mean and Gaussian curvature from the first and second derivatives (the
// first and second fundamental forms), and the colour map that shows them.
#ifndef CCS_CLI_CURVATURE_H
#define CCS_CLI_CURVATURE_H

#include <cstddef>
#include <vector>

namespace ccs_cli {

struct Curvature {
    double mean;      // sign as in ccsmooth.h (ccs_patch_curvature): +1/r on a
                      // sphere with outward normals
    double gaussian;
};

// Su, Sv, Suu, Suv, Svv: xyz each; n: the unit normal. NaN when the first
// fundamental form is singular.
Curvature curvature_from_derivatives(const double *Su, const double *Sv, const double *Suu,
                                     const double *Suv, const double *Svv, const double *n);

// Symmetric range [-m, m] for a diverging colour map: m is the 98th
// percentile of |value| (extraordinary vertices, where curvature may
// diverge, do not wash out the rest), at least the smallest positive float.
double symmetric_range(const std::vector<float> &values);

// Moreland's cool-warm diverging map (K. Moreland, "Diverging Color Maps for
// Scientific Visualization", 2009) at t in [0,1] (0.5 = neutral grey), as
// linear RGB (glTF COLOR_0 is linear).
void cool_warm(double t, float rgb[3]);

}  // namespace ccs_cli

#endif
