// Open meshes (issue 3): plain Catmull-Clark (ccs_rule_catmull_clark)
// against OpenSubdiv's exact limit, as test_osd_limit does for closed
// meshes: Far::TopologyRefiner (Sdc CATMARK) refined uniformly, positions
// interpolated with PrimvarRefiner and pushed to the limit with
// PrimvarRefiner::Limit; every refined vertex is mapped to (ptex face, u, v)
// through the refiner's parent/child relations (osd_common.h) and ccsmooth
// is evaluated there.
//
// Both boundary options: ccs_boundary_edge_only against
// Sdc::Options::VTX_BOUNDARY_EDGE_ONLY and ccs_boundary_edge_and_corner
// against VTX_BOUNDARY_EDGE_AND_CORNER; every `t corner` vertex is given to
// both as infinitely sharp (ccs_mesh.corner_vertices /
// Sdc::Crease::SHARPNESS_INFINITE), whatever sharpness the file names.
// Meshes: every open (or corner-tagged) manifold mesh of tests/data/meshes
// without crease, hole or hierarchical-edit tags.
//   - positions: |P_ccs - P_osd| <= 1e-12 x bounding-box diagonal;
//   - tangent planes: angle(N_ccs, du x dv) <= 1e-9 rad (OpenSubdiv's
//     tangents are not ptex derivatives) at every vertex without
//     CCS_FLAG_CORNER. At flagged (irregular) vertices the angle is only
//     reported: there OpenSubdiv's crease / corner limit-tangent masks are
//     not the tangent plane of the limit surface of the standard boundary
//     rules: they depend on the level they are applied at
//     (catmark_xord_boundary, edge+corner, vertex 0: du x dv is 0.134 rad
//     from the oracle's surface normal at 2^-16 from the vertex when taken
//     on the input mesh, 7.7e-3 rad after 3 levels), while the oracle's
//     normals approaching the vertex converge to ccsmooth's vertex normal
//     (7e-3, 6e-4, 4e-5 rad at 2^-8, 2^-12, 2^-16). At interior corners and
//     at boundary corners of 2+ faces the surface has no tangent plane.
// Non-manifold shapes must be rejected with their named status.
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyLevel.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <dirent.h>
#include <string>
#include <vector>

#include "ccsmooth.h"
#include "bf_boundary.h"
#include "osd_common.h"

using namespace OpenSubdiv;
using ccs_osd::Pt;
using ccs_osd::PtexLoc;

static int failures = 0;
static double pos_tol = 1e-12, nrm_tol = 1e-9;

static double norm3(const double *a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }
static void cross3(const double *a, const double *b, double *c) {
    c[0] = a[1] * b[2] - a[2] * b[1]; c[1] = a[2] * b[0] - a[0] * b[2]; c[2] = a[0] * b[1] - a[1] * b[0];
}

struct MeshIn {
    std::string name;
    int nv, nf, *sizes, *verts, ncorners, *corners;
    double *pos;
};

static ccs_status build(const MeshIn &mi, bool ec, std::vector<double> &mem, ccs_surface **s, ccs_error *err) {
    ccs_mesh m;
    std::memset(&m, 0, sizeof m);
    m.vertex_count = mi.nv; m.positions = mi.pos;
    m.face_count = mi.nf; m.face_sizes = mi.sizes; m.face_vertices = mi.verts;
    m.boundary = ec ? ccs_boundary_edge_and_corner : ccs_boundary_edge_only;
    m.corner_count = mi.ncorners; m.corner_vertices = mi.corners;
    ccs_scheme cc = {ccs_rule_catmull_clark, 0};
    size_t bound = 0;
    std::memset(err, 0, sizeof *err);
    ccs_status st = ccs_surface_memory_bound(&m, &cc, &bound);
    if (st != ccs_status_ok) return st;
    mem.assign(bound / 8 + 1, 0.0);
    return ccs_surface_build(&m, &cc, &mem[0], bound, s, err);
}

// Returns false when skipped.
static double g_worst_p = 0, g_worst_n = 0;

static bool check_mesh(const MeshIn &mi, bool ec, int level, double diag) {
    const char *mode = ec ? "edge+corner" : "edge-only";
    std::vector<double> mem;
    ccs_surface *s = 0;
    ccs_error err;
    ccs_status st = build(mi, ec, mem, &s, &err);
    if (st == ccs_status_valence_too_high) {
        std::printf("%-26s %-11s skipped: %s (%s): above CCS_VALENCE_HARD_CAP\n", mi.name.c_str(), mode,
                    ccs_status_string(st), err.message);
        return false;
    }
    if (st != ccs_status_ok) {
        std::printf("%-26s %-11s ccs_surface_build: %s (%s)  FAIL\n", mi.name.c_str(), mode, ccs_status_string(st), err.message);
        ++failures;
        return true;
    }
    Far::TopologyRefiner *ref = ccs_osd::make_refiner_open(mi.nv, mi.nf, mi.sizes, mi.verts, ec, mi.ncorners, mi.corners);
    if (!ref) { std::printf("%s: OpenSubdiv refiner failed\n", mi.name.c_str()); ++failures; return true; }
    std::vector<Pt> refined, lp, ldu, ldv;
    ccs_osd::refine_and_limit(*ref, level, mi.nv, mi.pos, refined, lp, ldu, ldv);
    int nl = (int)lp.size();
    std::vector<PtexLoc> loc;
    if (!ccs_osd::map_vertices_ptex(*ref, mi.nf, mi.sizes, loc)) {
        std::printf("%s: vertex mapping failed\n", mi.name.c_str()); ++failures; delete ref; return true;
    }
    std::vector<int> idx;
    std::vector<ccs_sample> smp;
    for (int i = 0; i < nl; ++i) {
        if (loc[i].ptex < 0) continue;  // vertex in no face
        ccs_sample q; q.face = loc[i].ptex; q.u = loc[i].u; q.v = loc[i].v;
        smp.push_back(q); idx.push_back(i);
    }
    int n = (int)smp.size();
    std::vector<double> P(3 * n), N(3 * n);
    std::vector<unsigned char> flags(n);
    ccs_outputs out;
    std::memset(&out, 0, sizeof out);
    out.P = &P[0]; out.N = &N[0]; out.flags = &flags[0];
    st = ccs_surface_evaluate(s, &smp[0], n, &out, &err);
    if (!CCS_SUCCEEDED(st)) { std::printf("%s: evaluate: %s\n", mi.name.c_str(), err.message); ++failures; delete ref; return true; }
    double worst_p = 0, worst_n = 0, worst_nc = 0;
    int bad = 0, corners = 0, flipped = 0;
    for (int k = 0; k < n; ++k) {
        int i = idx[k];
        double d[3] = {P[3*k] - lp[i].p[0], P[3*k+1] - lp[i].p[1], P[3*k+2] - lp[i].p[2]};
        double e = norm3(d) / diag;
        double on[3], cn[3];
        cross3(ldu[i].p, ldv[i].p, on);
        cross3(on, &N[3*k], cn);
        double dot = on[0]*N[3*k] + on[1]*N[3*k+1] + on[2]*N[3*k+2];
        double ang = norm3(on) > 0 ? std::atan2(norm3(cn), std::fabs(dot)) : 0;
        bool flagged = (flags[k] & CCS_FLAG_CORNER) != 0;
        if (dot < 0 && !flagged) ++flipped;
        if (flagged) ++corners;
        worst_p = std::max(worst_p, e);
        if (flagged) worst_nc = std::max(worst_nc, ang);
        else worst_n = std::max(worst_n, ang);
        if (!(e <= pos_tol) || (!flagged && !(ang <= nrm_tol))) {
            if (bad++ < 5)
                std::printf("  %s %s: vertex %d at ptex %d (%.6g,%.6g)%s: ccs (%.17g %.17g %.17g) osd (%.17g %.17g %.17g), "
                            "rel %.3g, normal angle %.3g rad\n", mi.name.c_str(), mode, i, loc[i].ptex, loc[i].u, loc[i].v,
                            (flags[k] & CCS_FLAG_CORNER) ? " [corner flag]" : "", P[3*k], P[3*k+1], P[3*k+2],
                            lp[i].p[0], lp[i].p[1], lp[i].p[2], e, ang);
        }
    }
    failures += bad;
    g_worst_p = std::max(g_worst_p, worst_p);
    g_worst_n = std::max(g_worst_n, worst_n);
    std::printf("%-26s %-11s level %d: %6d limit points (%4d flagged corner): max |dP|/diag %.2e, max normal angle %.2e rad "
                "(at flagged vertices %.2e, not checked), normals opposite %d%s\n", mi.name.c_str(), mode, level, n,
                corners, worst_p, worst_n, worst_nc, flipped, bad ? "  FAIL" : "");
    delete ref;
    return true;
}

static bool load(const std::string &dir, const std::string &name, MeshIn &mi, unsigned &tags) {
    char err[256];
    std::string path = dir + "/" + name + ".obj";
    mi.name = name;
    mi.pos = 0; mi.sizes = mi.verts = mi.corners = 0;
    if (bf_obj_load(path.c_str(), &mi.nv, &mi.pos, &mi.nf, &mi.sizes, &mi.verts, err, sizeof err) ||
        bb_obj_tags(path.c_str(), &mi.ncorners, &mi.corners, &tags)) {
        std::printf("%s: cannot read (%s)\n", name.c_str(), err);
        ++failures;
        return false;
    }
    return true;
}

static void free_in(MeshIn &mi) {
    std::free(mi.pos); std::free(mi.sizes); std::free(mi.verts); std::free(mi.corners);
}

static void check_rejections(const std::string &dir) {
    struct { const char *name; ccs_status expect; } cases[] = {
        {"catmark_nonman_edge100", ccs_status_non_manifold_edge},
        {"catmark_nonman_quadpole8", ccs_status_repeated_vertex},     // faces like "4 3 5 5"
        {"catmark_nonman_quadpole360", ccs_status_repeated_vertex},
        {"catmark_nonman_verts", ccs_status_non_manifold_vertex},
        {"catmark_val2_nonman", ccs_status_non_manifold_edge},
        {"catmark_fan", ccs_status_non_manifold_edge},
        {"catmark_gregory_test4", ccs_status_non_manifold_vertex},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        MeshIn mi;
        unsigned tags;
        if (!load(dir, cases[i].name, mi, tags)) continue;
        for (int e = 0; e < 2; ++e) {
            std::vector<double> mem;
            ccs_surface *s = 0;
            ccs_error err;
            ccs_status st = build(mi, e == 1, mem, &s, &err);
            bool ok = st == cases[i].expect && err.status == st;
            if (!ok) ++failures;
            if (e == 0 || !ok)
                std::printf("rejected %-28s %s: '%s'%s\n", cases[i].name, ccs_status_string(st), err.message,
                            ok ? "" : "  FAIL (expected another status)");
        }
        free_in(mi);
    }
}

int main(int argc, char **argv) {
    if (argc > 1 && std::strcmp(argv[1], "--fail-demo") == 0) { pos_tol = 1e-17; nrm_tol = 1e-18; }
    std::string dir = std::string(CCS_DATA_DIR) + "/meshes";
    check_rejections(dir);
    std::vector<std::string> names = ccs_osd::obj_names(dir);
    int tested = 0, failed_meshes = 0;
    for (size_t i = 0; i < names.size(); ++i) {
        MeshIn mi;
        unsigned tags = 0, probs = 0;
        char err[256];
        if (!load(dir, names[i], mi, tags)) continue;
        bool skip = (tags & (BB_TAG_CREASE | BB_TAG_HOLE | BB_TAG_HEDIT | BB_TAG_OTHER)) != 0, open = false;
        bb_mesh m0;  // only to select open manifold meshes
        if (!skip) {
            if (bb_mesh_build(&m0, mi.nv, mi.pos, mi.nf, mi.sizes, mi.verts, 0, 0, 0, &probs, err, sizeof err)) skip = true;
            else {
                for (int h = 0; h < m0.nh; ++h) open |= m0.htwin[h] == BB_OPEN;
                if (probs & BB_BAD_VALENCE2) skip = true;
                bb_mesh_free(&m0);
            }
        }
        if (!skip && (open || mi.ncorners > 0)) {
            int total = 0;
            for (int f = 0; f < mi.nf; ++f) total += mi.sizes[f];
            double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
            for (int k = 0; k < total; ++k)
                for (int c = 0; c < 3; ++c) {
                    lo[c] = std::min(lo[c], mi.pos[3 * mi.verts[k] + c]);
                    hi[c] = std::max(hi[c], mi.pos[3 * mi.verts[k] + c]);
                }
            double dd[3] = {hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]};
            int before = failures;
            bool any = false;
            for (int e = 0; e < 2; ++e) any |= check_mesh(mi, e == 0, total > 1000 ? 2 : 3, norm3(dd));
            if (any) ++tested;
            if (failures > before) ++failed_meshes;
        }
        free_in(mi);
    }
    std::printf("test_osd_boundary: %d open meshes compared in both boundary modes, %d failed (%d bad points or statuses); "
                "max |dP|/diag %.2e, max normal angle %.2e rad\n", tested, failed_meshes, failures, g_worst_p, g_worst_n);
    return failures || tested < 10 ? 1 : 0;
}
