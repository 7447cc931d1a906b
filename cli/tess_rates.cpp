#include "tess_rates.h"

#include <algorithm>
#include <cmath>

#include "surface_sampler.h"

namespace ccs_cli {

bool assign_uniform_rates(PtexTopology &topo, int level, std::vector<InnerRate> &inner,
                          std::string &err)
{
    if (level < 0 || level > kMaxLevel) {
        err = "level " + std::to_string(level) + " outside 0.." + std::to_string(kMaxLevel);
        return false;
    }
    const int r = 1 << level;
    // A quad's side spans a whole edge, an n-gon sub-face's side half of one:
    // such an edge gets 2r segments so both halves have r.
    for (size_t c = 0; c < topo.curves.size(); ++c) {
        Curve &cv = topo.curves[c];
        cv.rate = (static_cast<int>(c) < topo.original_edge_count && cv.has_mid) ? 2 * r : r;
    }
    inner.assign(topo.faces.size(), InnerRate{r, r});
    return true;
}

namespace {

constexpr int kGrid = 8;  // segments of the sampling grid per ptex side
// Aim below the tolerance: second differences on the sampling grid
// underestimate the peak curvature between samples.
constexpr double kSafety = 0.7;
constexpr int kVerifyRounds = 4;

double second_difference(const double *a, const double *b, const double *c)
{
    double x = a[0] - 2 * b[0] + c[0], y = a[1] - 2 * b[1] + c[1], z = a[2] - 2 * b[2] + c[2];
    return std::sqrt(x * x + y * y + z * z);
}

// Segments needed on a curve piece of parameter length 1 whose second
// derivative is at most k.
int segments_for(double k, double tolerance, int max_rate, bool *capped)
{
    double n = std::ceil(std::sqrt(k / (8.0 * tolerance * kSafety)));
    if (!(n >= 1)) n = 1;  // also NaN
    if (n > max_rate) {
        *capped = true;
        return max_rate;
    }
    return static_cast<int>(n);
}

}  // namespace

bool assign_adaptive_rates(PtexTopology &topo, const ccs_surface *surface, double tolerance,
                           int max_rate, std::vector<InnerRate> &inner, int *capped_sides,
                           const std::function<void(const char *, long long, long long)> &progress,
                           std::string &err)
{
    const int g = kGrid + 1;
    const size_t nfaces = topo.faces.size();
    const int batch_faces = 64;
    std::vector<ccs_sample> samples;
    std::vector<double> P;
    // Per ptex face: segments wanted on each side and inside.
    std::vector<int> side_want(4 * nfaces, 1);
    inner.assign(nfaces, InnerRate{1, 1});
    int capped = 0;
    const double k2 = static_cast<double>(kGrid) * kGrid;

    for (size_t f0 = 0; f0 < nfaces; f0 += batch_faces) {
        size_t f1 = std::min(nfaces, f0 + batch_faces);
        samples.clear();
        for (size_t f = f0; f < f1; ++f)
            for (int j = 0; j < g; ++j)
                for (int i = 0; i < g; ++i) {
                    ccs_sample s;
                    s.face = static_cast<int>(f);
                    s.u = static_cast<double>(i) / kGrid;
                    s.v = static_cast<double>(j) / kGrid;
                    samples.push_back(s);
                }
        P.resize(3 * samples.size());
        if (!evaluate_positions(surface, samples.data(), samples.size(), P.data(), err))
            return false;
        for (size_t f = f0; f < f1; ++f) {
            const double *base = &P[3 * (f - f0) * static_cast<size_t>(g * g)];
            auto at = [&](int i, int j) { return base + 3 * (j * g + i); };
            double row_max[g], col_max[g];
            for (int j = 0; j < g; ++j) {
                row_max[j] = 0;
                for (int i = 1; i < kGrid; ++i)
                    row_max[j] = std::max(row_max[j],
                                          second_difference(at(i - 1, j), at(i, j), at(i + 1, j)) * k2);
            }
            for (int i = 0; i < g; ++i) {
                col_max[i] = 0;
                for (int j = 1; j < kGrid; ++j)
                    col_max[i] = std::max(col_max[i],
                                          second_difference(at(i, j - 1), at(i, j), at(i, j + 1)) * k2);
            }
            double ku = *std::max_element(row_max, row_max + g);
            double kv = *std::max_element(col_max, col_max + g);
            double kuv = 0;  // twist: a triangle's diagonal also bends with S_uv
            for (int j = 0; j < kGrid; ++j)
                for (int i = 0; i < kGrid; ++i) {
                    const double *a = at(i, j), *b = at(i + 1, j), *c = at(i, j + 1), *d = at(i + 1, j + 1);
                    double x = d[0] - b[0] - c[0] + a[0], y = d[1] - b[1] - c[1] + a[1],
                           z = d[2] - b[2] - c[2] + a[2];
                    kuv = std::max(kuv, std::sqrt(x * x + y * y + z * z) * k2);
                }
            bool cap = false;
            side_want[4 * f + 0] = segments_for(row_max[0], tolerance, max_rate, &cap);
            side_want[4 * f + 2] = segments_for(row_max[kGrid], tolerance, max_rate, &cap);
            side_want[4 * f + 3] = segments_for(col_max[0], tolerance, max_rate, &cap);
            side_want[4 * f + 1] = segments_for(col_max[kGrid], tolerance, max_rate, &cap);
            int nu = segments_for(ku, tolerance, max_rate, &cap);
            int nv = segments_for(kv, tolerance, max_rate, &cap);
            // Chord error of a grid cell's diagonal, about
            // (Ku/nu^2 + 2 Kuv/(nu nv) + Kv/nv^2) / 8: refine both
            // directions alike until it is below the target.
            double e = (ku / (double(nu) * nu) + 2 * kuv / (double(nu) * nv) + kv / (double(nv) * nv)) / 8;
            double target = tolerance * kSafety;
            if (e > target) {
                double grow = std::sqrt(e / target);
                nu = static_cast<int>(std::min<double>(max_rate, std::ceil(nu * grow)));
                nv = static_cast<int>(std::min<double>(max_rate, std::ceil(nv * grow)));
                if (nu == max_rate || nv == max_rate) cap = true;
            }
            inner[f].nu = nu;
            inner[f].nv = nv;
            if (cap) ++capped;
        }
        if (progress) progress("sizing", static_cast<long long>(f1), static_cast<long long>(nfaces));
    }

    // One rate per curve: the most any face along it wants. A half side
    // covers half the curve, so its count doubles.
    for (Curve &c : topo.curves) c.rate = 1;
    for (size_t f = 0; f < nfaces; ++f)
        for (int k = 0; k < 4; ++k) {
            const PtexSide &s = topo.faces[f].side[k];
            int want = side_want[4 * f + static_cast<size_t>(k)] * (s.half ? 2 : 1);
            Curve &c = topo.curves[static_cast<size_t>(s.curve)];
            c.rate = std::max(c.rate, want);
        }
    for (Curve &c : topo.curves)
        if (c.has_mid && (c.rate & 1)) ++c.rate;
    // Inner grids at least as fine as the sides they face. A boundary edge
    // has no other face to agree with: it follows its face's inner grid, or
    // a straight boundary of few segments would be zipped to a fine grid by
    // long slivers.
    auto fit_inner = [&]() {
        for (size_t f = 0; f < nfaces; ++f) {
            const PtexFace &pf = topo.faces[f];
            inner[f].nu = std::max({inner[f].nu, topo.side_rate(pf.side[0]), topo.side_rate(pf.side[2])});
            inner[f].nv = std::max({inner[f].nv, topo.side_rate(pf.side[1]), topo.side_rate(pf.side[3])});
            for (int k = 0; k < 4; ++k) {
                const PtexSide &sd = pf.side[k];
                Curve &c = topo.curves[static_cast<size_t>(sd.curve)];
                if (!c.boundary) continue;
                int want = (k == 0 || k == 2 ? inner[f].nu : inner[f].nv) * (sd.half ? 2 : 1);
                if (c.has_mid && (want & 1)) ++want;
                c.rate = std::max(c.rate, want);
            }
        }
    };
    fit_inner();

    // The estimate misses curvature concentrated between grid samples (near
    // extraordinary vertices above all): measure the chord error of every
    // side segment and of every inner cell's diagonal, and refine what
    // fails, a few rounds.
    const double target = tolerance * kSafety;
    for (int round = 0; round < kVerifyRounds; ++round) {
        bool changed = false;
        for (size_t f0 = 0; f0 < nfaces; f0 += batch_faces) {
            size_t f1 = std::min(nfaces, f0 + batch_faces);
            samples.clear();
            // Per face: each side's points and midpoints, then the inner
            // grid's cell corners and centres.
            // (Rates as sampled: a curve may be refined by one face of the
            // batch before the next face along it is looked at.)
            std::vector<size_t> first(f1 - f0 + 1);
            std::vector<int> sampled(6 * (f1 - f0));
            for (size_t f = f0; f < f1; ++f) {
                first[f - f0] = samples.size();
                const PtexFace &pf = topo.faces[f];
                for (int k = 0; k < 4; ++k) {
                    int r = topo.side_rate(pf.side[k]);
                    sampled[6 * (f - f0) + static_cast<size_t>(k)] = r;
                    for (int h = 0; h <= 2 * r; ++h) {
                        double t = static_cast<double>(h) / (2 * r);
                        double u = (k == 0 || k == 2) ? t : (k == 1 ? 1.0 : 0.0);
                        double v = (k == 1 || k == 3) ? t : (k == 2 ? 1.0 : 0.0);
                        samples.push_back({static_cast<int>(f), u, v});
                    }
                }
                int nu = inner[f].nu, nv = inner[f].nv;
                sampled[6 * (f - f0) + 4] = nu;
                sampled[6 * (f - f0) + 5] = nv;
                for (int j = 0; j <= 2 * nv; ++j)
                    for (int i = 0; i <= 2 * nu; ++i)
                        samples.push_back({static_cast<int>(f), static_cast<double>(i) / (2 * nu),
                                           static_cast<double>(j) / (2 * nv)});
            }
            first[f1 - f0] = samples.size();
            P.resize(3 * samples.size());
            if (!evaluate_positions(surface, samples.data(), samples.size(), P.data(), err)) return false;
            for (size_t f = f0; f < f1; ++f) {
                const PtexFace &pf = topo.faces[f];
                const double *q = &P[3 * first[f - f0]];
                auto chord = [](const double *a, const double *m, const double *b) {
                    double x = m[0] - (a[0] + b[0]) / 2, y = m[1] - (a[1] + b[1]) / 2, z = m[2] - (a[2] + b[2]) / 2;
                    return std::sqrt(x * x + y * y + z * z);
                };
                for (int k = 0; k < 4; ++k) {
                    int r = sampled[6 * (f - f0) + static_cast<size_t>(k)];
                    double worst = 0;
                    for (int h = 0; h < r; ++h)
                        worst = std::max(worst, chord(q + 3 * (2 * h), q + 3 * (2 * h + 1), q + 3 * (2 * h + 2)));
                    q += 3 * (2 * r + 1);
                    if (worst > target && r < max_rate) {
                        int want = std::min(max_rate, static_cast<int>(std::ceil(r * std::sqrt(worst / target) * 1.05)));
                        want = std::max(want, r + 1) * (pf.side[k].half ? 2 : 1);
                        Curve &c = topo.curves[static_cast<size_t>(pf.side[k].curve)];
                        if (pf.side[k].half) want = std::max(want, c.rate);
                        if (c.has_mid && (want & 1)) ++want;
                        if (want > c.rate) {
                            c.rate = want;
                            changed = true;
                        }
                    }
                }
                int nu = sampled[6 * (f - f0) + 4], nv = sampled[6 * (f - f0) + 5], w = 2 * nu + 1;
                double worst = 0;
                for (int j = 0; j < nv; ++j)
                    for (int i = 0; i < nu; ++i) {
                        const double *a = q + 3 * ((2 * j) * w + 2 * i), *m = q + 3 * ((2 * j + 1) * w + 2 * i + 1);
                        const double *b = q + 3 * ((2 * j + 2) * w + 2 * i + 2);
                        const double *c = q + 3 * ((2 * j) * w + 2 * i + 2), *d = q + 3 * ((2 * j + 2) * w + 2 * i);
                        worst = std::max({worst, chord(a, m, b), chord(c, m, d)});
                    }
                if (worst > target && (nu < max_rate || nv < max_rate)) {
                    double grow = std::sqrt(worst / target) * 1.05;
                    inner[f].nu = std::max(inner[f].nu, std::min(max_rate, std::max(nu + 1, static_cast<int>(std::ceil(nu * grow)))));
                    inner[f].nv = std::max(inner[f].nv, std::min(max_rate, std::max(nv + 1, static_cast<int>(std::ceil(nv * grow)))));
                    changed = true;
                }
            }
        }
        fit_inner();
        if (progress) progress("refining", round + 1, kVerifyRounds);
        if (!changed) break;
    }
    *capped_sides = capped;
    return true;
}

}  // namespace ccs_cli
