#include "curvature.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ccs_cli {

namespace {
double dot(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
}  // namespace

Curvature curvature_from_derivatives(const double *Su, const double *Sv, const double *Suu,
                                     const double *Suv, const double *Svv, const double *n)
{
    // First fundamental form E, F, G; second L, M, N (along the normal).
    const double E = dot(Su, Su), F = dot(Su, Sv), G = dot(Sv, Sv);
    const double L = dot(Suu, n), M = dot(Suv, n), N = dot(Svv, n);
    const double det = E * G - F * F;
    Curvature k;
    if (!(det > 0)) {
        k.mean = k.gaussian = std::numeric_limits<double>::quiet_NaN();
        return k;
    }
    k.gaussian = (L * N - M * M) / det;
    // Minus: with an outward normal a convex surface has L, N < 0.
    k.mean = -(E * N - 2 * F * M + G * L) / (2 * det);
    return k;
}

double symmetric_range(const std::vector<float> &values)
{
    std::vector<float> a;
    a.reserve(values.size());
    for (float v : values)
        if (std::isfinite(v)) a.push_back(std::fabs(v));
    if (a.empty()) return 1.0;
    size_t k = static_cast<size_t>(0.98 * static_cast<double>(a.size() - 1));
    std::nth_element(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(k), a.end());
    double m = a[k];
    return m > 0 ? m : 1.0;
}

void cool_warm(double t, float rgb[3])
{
    // sRGB control points at t = i/32 (Moreland's table, every entry).
    static const unsigned char table[33][3] = {
        {59, 76, 192},   {68, 90, 204},   {77, 104, 215},  {87, 117, 225},  {98, 130, 234},
        {108, 142, 241}, {119, 154, 247}, {130, 165, 251}, {141, 176, 254}, {152, 185, 255},
        {163, 194, 255}, {174, 201, 253}, {184, 208, 249}, {194, 213, 244}, {204, 217, 238},
        {213, 219, 230}, {221, 221, 221}, {229, 216, 209}, {236, 211, 197}, {241, 204, 185},
        {245, 196, 173}, {247, 187, 160}, {247, 177, 148}, {247, 166, 135}, {244, 154, 123},
        {241, 141, 111}, {236, 127, 99},  {229, 112, 88},  {222, 96, 77},   {213, 80, 66},
        {203, 62, 56},   {192, 40, 47},   {180, 4, 38}};
    if (!(t >= 0)) t = 0;  // also NaN
    if (t > 1) t = 1;
    double x = t * 32;
    int i = std::min(31, static_cast<int>(x));
    double f = x - i;
    for (int c = 0; c < 3; ++c) {
        double s = ((1 - f) * table[i][c] + f * table[i + 1][c]) / 255.0;
        double lin = s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
        rgb[c] = static_cast<float>(lin);
    }
}

}  // namespace ccs_cli
