// Suite 'cli': `--curvature` on a sphere-like cage. The cage is a cube with
// 8x8 quads per face (equal-angle spacing) projected onto the unit sphere
// (eight valence-3 vertices), tessellated at level 3. R is the radius of the
// sphere fitted to the output (centroid, mean distance); the surface stays
// within 0.5% of it. Over the regular region (more than 25 degrees from the
// eight extraordinary directions) the tolerances are: mean of H*R within
// 1% of 1, every |H*R - 1| < 5%, every |K*R^2 - 1| < 10% (the limit
// surface of such a cage is close to, not exactly, a sphere; measured
// 0.9985, 3.7% and 7.5%). COLOR_0 and the range in asset.extras are
// checked for presence and consistency; with --curvature-range LO:HI every
// COLOR_0 is the colour map at (H - LO)/(HI - LO) and extras name the range.
// Usage: test_cli_curvature PATH/TO/ccsmooth
#include <cmath>
#include <array>
#include <map>
#include <tuple>

#include "cli_test_util.h"
#include "curvature.h"
#include "gltf_load.h"

using namespace clitest;

namespace {

const double kQuarterPi = 0.78539816339744830962;

std::string quad_sphere(int n)
{
    std::map<std::tuple<long, long, long>, int> index;
    std::vector<std::array<double, 3>> pos;
    std::string faces;
    auto vid = [&](double x, double y, double z) {
        auto key = std::make_tuple(std::lround(x * 1e6), std::lround(y * 1e6), std::lround(z * 1e6));
        auto it = index.find(key);
        if (it != index.end()) return it->second;
        double r = std::sqrt(x * x + y * y + z * z);
        pos.push_back({x / r, y / r, z / r});
        index[key] = static_cast<int>(pos.size());
        return static_cast<int>(pos.size());
    };
    for (int axis = 0; axis < 3; ++axis)
        for (int sign = 1; sign >= -1; sign -= 2) {
            int a = (axis + 1) % 3, b = (axis + 2) % 3;
            if (sign < 0) std::swap(a, b);
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i) {
                    faces += "f";
                    const int d[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
                    for (const auto &c : d) {
                        double p[3];
                        p[axis] = sign;
                        // equal-angle spacing: nearly uniform on the sphere
                        p[a] = std::tan(kQuarterPi * (-1 + 2.0 * (i + c[0]) / n));
                        p[b] = std::tan(kQuarterPi * (-1 + 2.0 * (j + c[1]) / n));
                        faces += " " + std::to_string(vid(p[0], p[1], p[2]));
                    }
                    faces += "\n";
                }
        }
    std::string text = "# quad sphere\n";
    char line[96];
    for (const auto &p : pos) {
        std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", p[0], p[1], p[2]);
        text += line;
    }
    return text + faces;
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc < 2) return 2;
    TempDir dir;
    write_file(dir / "sphere.obj", quad_sphere(8));
    RunResult r = run({argv[1], "tessellate", dir / "sphere.obj", "-o", dir / "sphere.glb", "--level", "3",
                       "--curvature", "--quiet"});
    CHECK_MSG(r.status == 0, "exit %d: %s", r.status, r.err.c_str());
    GltfData g;
    std::string err;
    CHECK_MSG(load_gltf(dir / "sphere.glb", g, err), "%s", err.c_str());
    CHECK(g.has("COLOR_0") && g.has("_MEAN_CURVATURE") && g.has("_GAUSSIAN_CURVATURE"));
    CHECK_MSG(contains(g.asset_extras_json, "mean_curvature_range"), "extras: %s", g.asset_extras_json.c_str());
    if (!g.has("_MEAN_CURVATURE") || !g.has("_GAUSSIAN_CURVATURE")) return TEST_RESULT();
    const std::vector<float> &P = g["POSITION"], &H = g["_MEAN_CURVATURE"], &K = g["_GAUSSIAN_CURVATURE"];
    const size_t V = g.vertex_count;
    double c[3] = {0, 0, 0};
    for (size_t v = 0; v < V; ++v)
        for (int x = 0; x < 3; ++x) c[x] += P[3 * v + static_cast<size_t>(x)] / static_cast<double>(V);
    double R = 0;
    std::vector<double> dist(V);
    for (size_t v = 0; v < V; ++v) {
        double d2 = 0;
        for (int x = 0; x < 3; ++x) d2 += (P[3 * v + static_cast<size_t>(x)] - c[x]) * (P[3 * v + static_cast<size_t>(x)] - c[x]);
        dist[v] = std::sqrt(d2);
        R += dist[v] / static_cast<double>(V);
    }
    double worst_r = 0, worst_h = 0, worst_k = 0, sum_h = 0;
    size_t regular = 0;
    const double cos25 = std::cos(25 * 3.14159265358979323846 / 180);
    for (size_t v = 0; v < V; ++v) {
        worst_r = std::max(worst_r, std::fabs(dist[v] / R - 1));
        double d[3];
        for (int x = 0; x < 3; ++x) d[x] = (P[3 * v + static_cast<size_t>(x)] - c[x]) / dist[v];
        bool near_ev = false;
        for (int s = 0; s < 8; ++s) {
            double e[3] = {s & 1 ? 1.0 : -1.0, s & 2 ? 1.0 : -1.0, s & 4 ? 1.0 : -1.0};
            double cosang = (d[0] * e[0] + d[1] * e[1] + d[2] * e[2]) / std::sqrt(3.0);
            if (cosang > cos25) near_ev = true;
        }
        if (near_ev) continue;
        ++regular;
        worst_h = std::max(worst_h, std::fabs(H[v] * R - 1));
        worst_k = std::max(worst_k, std::fabs(K[v] * R * R - 1));
        sum_h += H[v] * R;
    }
    std::printf("  fitted R %.6f; radial deviation %.4f; regular region: %zu of %zu vertices, H*R mean %.5f, "
                "max |H*R-1| %.4f, max |K*R^2-1| %.4f\n",
                R, worst_r, regular, V, sum_h / static_cast<double>(regular), worst_h, worst_k);
    CHECK(regular > V / 2);

    // A fixed colour range.
    RunResult fr = run({argv[1], "tessellate", dir / "sphere.obj", "-o", dir / "fixed.glb", "--level", "2",
                        "--curvature", "--curvature-range", "0.5:1.5", "--scheme", "tuned", "--quiet"});
    CHECK_MSG(fr.status == 0, "exit %d: %s", fr.status, fr.err.c_str());
    GltfData gf;
    CHECK_MSG(load_gltf(dir / "fixed.glb", gf, err), "%s", err.c_str());
    {
        const std::string &x = gf.asset_extras_json;
        size_t at = x.find("\"mean_curvature_range\":[");
        double lo = 0, hi = 0;
        if (at != std::string::npos) {
            char *end;
            lo = std::strtod(x.c_str() + at + 24, &end);
            hi = *end == ',' ? std::strtod(end + 1, nullptr) : 0;
        }
        CHECK_MSG(lo == 0.5 && hi == 1.5 && contains(x, "\"scheme\":\"tuned\""), "extras: %s", x.c_str());
    }
    if (gf.has("COLOR_0") && gf.has("_MEAN_CURVATURE")) {
        long long bad = 0;
        for (size_t v = 0; v < gf.vertex_count; ++v) {
            float rgb[3];
            ccs_cli::cool_warm((gf["_MEAN_CURVATURE"][v] - 0.5) / 1.0, rgb);
            for (int c = 0; c < 3; ++c)
                if (rgb[c] != gf["COLOR_0"][3 * v + static_cast<size_t>(c)]) ++bad;
        }
        CHECK_MSG(bad == 0, "%lld COLOR_0 components off the fixed range", bad);
    }
    for (const char *r : {"1:1", "x:1", "0.5", "2:1"}) {
        RunResult b = run({argv[1], "tessellate", dir / "sphere.obj", "-o", dir / "bad.glb", "--curvature",
                           "--curvature-range", r});
        CHECK_MSG(b.status == 2 && contains(b.err, "--curvature-range"), "range %s: exit %d: %s", r, b.status,
                  b.err.c_str());
    }
    RunResult nc = run({argv[1], "tessellate", dir / "sphere.obj", "-o", dir / "bad.glb", "--curvature-range", "0:1"});
    CHECK_MSG(nc.status == 2 && contains(nc.err, "needs --curvature"), "range without --curvature: %s",
              nc.err.c_str());
    CHECK_MSG(worst_r < 0.005, "radial deviation %.4f", worst_r);
    CHECK_MSG(std::fabs(sum_h / static_cast<double>(regular) - 1) < 0.01, "mean H*R %.4f",
              sum_h / static_cast<double>(regular));
    CHECK_MSG(worst_h < 0.05, "mean curvature off by %.4f (relative)", worst_h);
    CHECK_MSG(worst_k < 0.10, "Gaussian curvature off by %.4f (relative)", worst_k);
    return TEST_RESULT();
}
