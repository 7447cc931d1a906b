// `ccsmooth curvature`: max |K| and max |H| per level band along rays
// towards the extraordinary points of a mesh, as CSV, with the growth per
// level.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "args.h"
#include "commands.h"
#include "ray_curvature.h"
#include "surface_loader.h"

namespace ccs_cli {

namespace {

const char kHelp[] =
    "Usage: ccsmooth curvature MESH.obj [--scheme cc|paper|tuned] [--delta D]\n"
    "                          [--boundary edge-and-corner|edge-only]\n"
    "                          [--vertex V | --centre F] [--levels N]\n"
    "\n"
    "Curvature near extraordinary points: for every interior vertex of valence\n"
    "!= 4, every boundary vertex of other than 2 faces, every corner (t corner,\n"
    "or with edge-and-corner a boundary vertex of one face) of more than one\n"
    "face or inside the mesh, and every centre of an n-gon face (n != 4), or\n"
    "only vertex V / the centre of face F (0-based indices, in file order),\n"
    "prints one CSV row per level band\n"
    "m = 1..N: max |K| (Gaussian) and max |H| (mean curvature) over the samples\n"
    "of band m, and their growth per level max(m)/max(m-1) (empty at m = 1).\n"
    "Band m: the points at parameter distance in [2^-m, 2^(1-m)) (max norm of\n"
    "the ptex face's (u,v)) from the point's corner, in every ptex face around\n"
    "it, on several rays per face and several distances per band; band m is\n"
    "band 1 scaled by 2^(1-m). Curvature is the library's robust one\n"
    "(ccs_surface_curvature), accurate down to the deepest levels. Bounded\n"
    "curvature shows as growth tending to 1; plain Catmull-Clark at valence >= 5\n"
    "grows without bound.\n"
    "\n"
    "Options:\n"
    CCS_CLI_SCHEME_HELP
    CCS_CLI_BOUNDARY_HELP
    "  --vertex V          only input vertex V (any valence)\n"
    "  --centre F          only the centre of input face F (an n-gon, n != 4)\n"
    "  --levels N          deepest level band (default 40; 1..50: beyond ~45 the\n"
    "                      samples near a corner with u or v = 1 are limited by\n"
    "                      double rounding)\n"
    "  --rays R            ray directions per ptex face (default 8)\n"
    "  --points P          distances per band and ray (default 4)\n"
    "  --quiet             no summary on stderr\n"
    "  -h, --help          this help\n"
    "\n"
    "Columns: scheme, delta (the paper's blend at that valence; empty for tuned\n"
    "and at boundary and corner targets, where the plain Catmull-Clark boundary\n"
    "and corner rules apply whatever the scheme), target (vertex: interior,\n"
    "boundary, corner or centre), index, valence (faces around the point),\n"
    "level, max_abs_K, max_abs_H, growth_K, growth_H, samples. Unless --quiet,\n"
    "stderr gets per point the range of growth per level over the last 10\n"
    "levels.\n";

std::string scheme_name(const SchemeChoice &s)
{
    if (s.use_default) return "paper";
    switch (s.scheme.rule) {
    case ccs_rule_catmull_clark: return "cc";
    case ccs_rule_tuned: return "tuned";
    default: return "paper";
    }
}

// The blend delta in effect at valence n ("" where there is none: the
// tuned rule, and the plain rules of boundary and corner vertices).
std::string delta_column(const SchemeChoice &s, const RayTarget &t)
{
    if (t.kind == RayTarget::boundary_vertex || t.kind == RayTarget::corner_vertex) return "";
    const int n = t.valence;
    const ccs_scheme *sc = s.get();
    double d;
    if (!sc || (sc->rule == ccs_rule_paper && sc->delta == CCS_DELTA_DEFAULT)) d = ccs_default_delta(n);
    else if (sc->rule == ccs_rule_catmull_clark) d = 1.0;
    else if (sc->rule == ccs_rule_paper) d = sc->delta;
    else return "";
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", d);
    return b;
}

std::string growth(double now, double before)
{
    if (!(before > 0) || !std::isfinite(now)) return "";
    char b[40];
    std::snprintf(b, sizeof b, "%.12f", now / before);
    return b;
}

}  // namespace

int run_curvature(int argc, char **argv)
{
    const std::string cmd = "curvature";
    std::string input;
    SchemeChoice scheme;
    BoundaryChoice boundary;
    RayOptions ro;
    bool rule_given = false, delta_given = false, quiet = false;
    int vertex = -1, centre = -1;
    for (int i = 0; i < argc; ++i) {
        std::string a = argv[i], err;
        if (a == "-h" || a == "--help") {
            std::fputs(kHelp, stdout);
            return kExitOk;
        }
        int s = parse_scheme_option(argc, argv, &i, scheme, &delta_given, err);
        if (s < 0) return usage_error(cmd, err);
        if (s > 0) {
            if (a == "--scheme") rule_given = true;
            continue;
        }
        s = parse_boundary_option(argc, argv, &i, boundary, err);
        if (s < 0) return usage_error(cmd, err);
        if (s > 0) continue;
        if (a == "--vertex" || a == "--centre" || a == "--levels" || a == "--rays" || a == "--points") {
            if (i + 1 >= argc) return usage_error(cmd, a + " needs a value");
            std::string v = argv[++i];
            int x;
            if (!parse_int_arg(v, &x)) return usage_error(cmd, a + " needs an integer, not '" + v + "'");
            if (a == "--vertex") {
                if (x < 0) return usage_error(cmd, "--vertex must be >= 0, not '" + v + "'");
                vertex = x;
            } else if (a == "--centre") {
                if (x < 0) return usage_error(cmd, "--centre must be >= 0, not '" + v + "'");
                centre = x;
            } else if (a == "--levels") {
                if (x < 1 || x > kMaxRayLevel)
                    return usage_error(cmd, "--levels must be in 1.." + std::to_string(kMaxRayLevel) +
                                                ", not '" + v + "'");
                ro.levels = x;
            } else if (a == "--rays") {
                if (x < 1 || x > 1000) return usage_error(cmd, "--rays must be in 1..1000, not '" + v + "'");
                ro.rays = x;
            } else {
                if (x < 1 || x > 1000) return usage_error(cmd, "--points must be in 1..1000, not '" + v + "'");
                ro.points = x;
            }
        } else if (a == "--quiet") {
            quiet = true;
        } else if (!a.empty() && a[0] == '-') {
            return usage_error(cmd, "unknown option '" + a + "'");
        } else if (input.empty()) {
            input = a;
        } else {
            return usage_error(cmd, "unexpected argument '" + a + "'");
        }
    }
    if (input.empty()) return usage_error(cmd, "no input OBJ file");
    if (vertex >= 0 && centre >= 0) return usage_error(cmd, "--vertex and --centre exclude each other");
    std::string err;
    if (!finish_scheme(scheme, rule_given, delta_given, err)) return usage_error(cmd, err);

    LoadedMesh mesh;
    if (!mesh.load(input, err, boundary) || !mesh.build(scheme, err)) {
        std::fprintf(stderr, "ccsmooth: %s\n", err.c_str());
        return kExitFailure;
    }
    if (!quiet) std::fputs(mesh.tag_warnings().c_str(), stderr);
    const ccs_obj &o = mesh.obj();
    const MeshBoundary mb = mesh_boundary(o, mesh.tags().boundary, mesh.tags().corners);
    std::vector<RayTarget> targets;
    if (vertex >= 0 || centre >= 0) {
        RayTarget t;
        if (vertex >= 0 && !vertex_target(o, mesh.surface(), mb, vertex, t)) {
            std::fprintf(stderr, "ccsmooth: %s: vertex %d: %s\n", input.c_str(), vertex,
                         vertex < o.vertex_count ? "in no face" : ("out of range (the mesh has " +
                                                                   std::to_string(o.vertex_count) + " vertices)").c_str());
            return kExitFailure;
        }
        if (centre >= 0 && !centre_target(o, mesh.surface(), centre, t)) {
            std::fprintf(stderr, "ccsmooth: %s: face %d: %s\n", input.c_str(), centre,
                         centre < o.face_count ? "a quad (its centre is a regular point)"
                                               : ("out of range (the mesh has " + std::to_string(o.face_count) +
                                                  " faces)").c_str());
            return kExitFailure;
        }
        targets.push_back(t);
    } else {
        targets = extraordinary_targets(o, mesh.surface(), mb);
        if (targets.empty() && !quiet)
            std::fprintf(stderr, "ccsmooth: %s: no extraordinary points (every vertex is regular: valence 4 "
                                 "inside, 2 faces on the boundary, 1 at a corner; every face is a quad)\n",
                         input.c_str());
    }

    const std::string name = scheme_name(scheme);
    std::printf("scheme,delta,target,index,valence,level,max_abs_K,max_abs_H,growth_K,growth_H,samples\n");
    for (const RayTarget &t : targets) {
        std::vector<BandCurvature> bands;
        if (!ray_curvature(mesh.surface(), t, ro, bands, err)) {
            std::fprintf(stderr, "ccsmooth: %s: %s %d: %s\n", input.c_str(),
                         t.kind == RayTarget::centre ? "centre of face" : "vertex", t.index, err.c_str());
            return kExitFailure;
        }
        const std::string delta = delta_column(scheme, t);
        const char *kind = target_kind_name(t.kind);
        double gk_lo = INFINITY, gk_hi = -INFINITY, gh_lo = INFINITY, gh_hi = -INFINITY;
        for (size_t m = 0; m < bands.size(); ++m) {
            const BandCurvature &b = bands[m];
            std::string gk = m ? growth(b.max_abs_K, bands[m - 1].max_abs_K) : "";
            std::string gh = m ? growth(b.max_abs_H, bands[m - 1].max_abs_H) : "";
            std::printf("%s,%s,%s,%d,%d,%d,%.12e,%.12e,%s,%s,%lld\n", name.c_str(), delta.c_str(), kind, t.index,
                        t.valence, b.level, b.max_abs_K, b.max_abs_H, gk.c_str(), gh.c_str(), b.samples);
            if (m >= 1 && m + 10 >= bands.size()) {
                double k = b.max_abs_K / bands[m - 1].max_abs_K, h = b.max_abs_H / bands[m - 1].max_abs_H;
                gk_lo = std::fmin(gk_lo, k);
                gk_hi = std::fmax(gk_hi, k);
                gh_lo = std::fmin(gh_lo, h);
                gh_hi = std::fmax(gh_hi, h);
            }
        }
        if (!quiet && bands.size() >= 2) {
            int from = static_cast<int>(bands.size() >= 11 ? bands.size() - 10 : 2);
            std::fprintf(stderr,
                         "ccsmooth: %s %d (valence %d, %s): growth per level, levels %d..%d: |K| %.6f..%.6f, "
                         "|H| %.6f..%.6f\n",
                         kind, t.index, t.valence, name.c_str(), from, static_cast<int>(bands.size()), gk_lo,
                         gk_hi, gh_lo, gh_hi);
        }
    }
    if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
        std::fprintf(stderr, "ccsmooth: error writing stdout\n");
        return kExitFailure;
    }
    return kExitOk;
}

}  // namespace ccs_cli
