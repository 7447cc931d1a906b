// Plain Catmull-Clark (ccs_rule_catmull_clark) against OpenSubdiv's exact
// limit: Far::TopologyRefiner (Sdc CATMARK) refined uniformly, positions
// interpolated with Far::PrimvarRefiner and pushed to the limit with
// PrimvarRefiner::Limit (limit masks: exact limit points, also at
// extraordinary vertices). Each refined vertex is mapped to (ptex face, u, v)
// of the input mesh through the refiner's parent/child relations only
// (GetFaceChildFaces / GetFaceChildVertex / GetEdgeChildVertex /
// GetVertexChildVertex): the (u,v) of a parent face's corners, edge midpoints
// and centre are propagated to the children, with no assumption about child
// ordering. ccsmooth is then evaluated there.
//
// Checked on every closed manifold mesh of tests/data/meshes that has no
// crease/corner/hole tags (catmark_smoothtris0's tag selects the default
// Catmark triangle rule, so it is included) and that ccs_surface_build
// accepts:
//   - positions: |P_ccs - P_osd| <= 1e-12 x bounding-box diagonal;
//   - tangent planes: OpenSubdiv's Limit tangents are not ptex derivatives
//     (they are taken along the vertex's first edge and scaled by its own
//     masks), so they are compared as normals: angle(N_ccs, du x dv) <= 1e-9
//     rad (at extraordinary vertices N_ccs is ccsmooth's limit normal).
//     The ratio |du| / |Su| at regular vertices is printed for information.
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyLevel.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <dirent.h>
#include <string>
#include <vector>
#include <algorithm>

#include "ccsmooth.h"
#include "obj_reader.h"
#include "osd_common.h"

using namespace OpenSubdiv;
using ccs_osd::Pt;

static int failures = 0;
static double pos_tol = 1e-12, nrm_tol = 1e-9;

typedef ccs_osd::PtexLoc Loc;

// (ptex, u, v) of every vertex of the last level (osd_common.h); here,
// closed meshes, every vertex must get one.
static bool map_vertices(const Far::TopologyRefiner &ref, const ccs_obj &o, std::vector<Loc> &out) {
    if (!ccs_osd::map_vertices_ptex(ref, o.face_count, o.face_sizes, out)) return false;
    for (size_t i = 0; i < out.size(); ++i) if (out[i].ptex < 0) return false;
    return true;
}

static double norm3(const double *a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }
static void cross3(const double *a, const double *b, double *c) {
    c[0] = a[1] * b[2] - a[2] * b[1]; c[1] = a[2] * b[0] - a[0] * b[2]; c[2] = a[0] * b[1] - a[1] * b[0];
}

// Returns true when the mesh was compared (false: skipped).
static bool check_mesh(const std::string &name, const ccs_obj &o, int level) {
    // ccsmooth surface
    ccs_mesh m = {};
    m.vertex_count = o.vertex_count; m.positions = o.positions; m.position_stride = 0;
    m.face_count = o.face_count; m.face_sizes = o.face_sizes; m.face_vertices = o.face_vertices;
    ccs_scheme cc = {ccs_rule_catmull_clark, 0};
    size_t bound = 0;
    ccs_error err;
    if (ccs_surface_memory_bound(&m, &cc, &bound) != ccs_status_ok) { std::printf("%-28s skipped: memory_bound failed\n", name.c_str()); return false; }
    std::vector<double> mem(bound / 8 + 1);
    ccs_surface *s = 0;
    ccs_status st = ccs_surface_build(&m, &cc, &mem[0], bound, &s, &err);
    if (st != ccs_status_ok) {
        std::printf("%-28s skipped: ccs_surface_build: %s (%s)\n", name.c_str(), ccs_status_string(st), err.message);
        return false;
    }
    Far::TopologyRefiner *ref = ccs_osd::make_refiner(o.vertex_count, o.face_count, o.face_sizes, o.face_vertices);
    if (!ref) { std::printf("%s: OpenSubdiv refiner failed\n", name.c_str()); ++failures; return true; }
    std::vector<Pt> refined, lp, ldu, ldv;
    ccs_osd::refine_and_limit(*ref, level, o.vertex_count, o.positions, refined, lp, ldu, ldv);
    int nl = (int)lp.size();

    std::vector<Loc> loc;
    if (!map_vertices(*ref, o, loc)) { std::printf("%s: vertex mapping failed\n", name.c_str()); ++failures; delete ref; return true; }

    std::vector<ccs_sample> smp(nl);
    for (int i = 0; i < nl; ++i) { smp[i].face = loc[i].ptex; smp[i].u = loc[i].u; smp[i].v = loc[i].v; }
    std::vector<double> P(3 * nl), Su(3 * nl), Sv(3 * nl), N(3 * nl);
    std::vector<unsigned char> flags(nl);
    ccs_outputs out;
    std::memset(&out, 0, sizeof out);
    out.P = &P[0]; out.Su = &Su[0]; out.Sv = &Sv[0]; out.N = &N[0]; out.flags = &flags[0];
    st = ccs_surface_evaluate(s, &smp[0], nl, &out, &err);
    if (!CCS_SUCCEEDED(st)) { std::printf("%s: evaluate: %s\n", name.c_str(), err.message); ++failures; delete ref; return true; }

    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (int i = 0; i < nl; ++i) for (int c = 0; c < 3; ++c) { lo[c] = std::min(lo[c], lp[i].p[c]); hi[c] = std::max(hi[c], lp[i].p[c]); }
    double diag = std::sqrt((hi[0]-lo[0])*(hi[0]-lo[0]) + (hi[1]-lo[1])*(hi[1]-lo[1]) + (hi[2]-lo[2])*(hi[2]-lo[2]));
    double worst_p = 0, worst_n = 0, rmin = 1e300, rmax = 0;
    int bad_p = 0, bad_n = 0, corners = 0, flipped = 0;
    for (int i = 0; i < nl; ++i) {
        double d[3] = {P[3*i] - lp[i].p[0], P[3*i+1] - lp[i].p[1], P[3*i+2] - lp[i].p[2]};
        double e = norm3(d) / diag;
        if (e > worst_p) worst_p = e;
        if (!(e <= pos_tol)) {
            if (bad_p++ < 5) std::printf("  %s: vertex %d at ptex %d (%.6g,%.6g): ccs (%.17g %.17g %.17g) osd (%.17g %.17g %.17g), rel %.3g\n",
                name.c_str(), i, loc[i].ptex, loc[i].u, loc[i].v, P[3*i], P[3*i+1], P[3*i+2], lp[i].p[0], lp[i].p[1], lp[i].p[2], e);
        }
        double on[3];
        cross3(ldu[i].p, ldv[i].p, on);
        double cn[3];
        cross3(on, &N[3*i], cn);
        double dot = on[0]*N[3*i] + on[1]*N[3*i+1] + on[2]*N[3*i+2];
        double ang = std::atan2(norm3(cn), std::fabs(dot));
        if (dot < 0) ++flipped;
        if (ang > worst_n) worst_n = ang;
        if (flags[i] & CCS_FLAG_CORNER) ++corners;
        else {
            double r = norm3(ldu[i].p) / norm3(&Su[3*i]);
            rmin = std::min(rmin, r); rmax = std::max(rmax, r);
        }
        if (!(ang <= nrm_tol)) {
            if (bad_n++ < 5) std::printf("  %s: vertex %d ptex %d (%.6g,%.6g)%s: normal angle %.3g rad\n", name.c_str(), i,
                loc[i].ptex, loc[i].u, loc[i].v, (flags[i] & CCS_FLAG_CORNER) ? " [corner]" : "", ang);
        }
    }
    failures += bad_p + bad_n;
    std::printf("%-28s level %d: %6d limit points (%d at EVs): max |dP|/diag %.3g, max normal angle %.3g rad, "
                "normals opposite %d, |du_osd|/|Su_ccs| in [%.4g, %.4g]%s\n",
                name.c_str(), level, nl, corners, worst_p, worst_n, flipped, rmin, rmax, (bad_p || bad_n) ? "  FAIL" : "");
    delete ref;
    return true;
}

// Whether some edge has one face (directed edges without their reverse).
static bool has_boundary(const ccs_obj &o) {
    std::vector<std::pair<int, int> > e;
    for (int f = 0, h = 0; f < o.face_count; h += o.face_sizes[f++])
        for (int k = 0; k < o.face_sizes[f]; ++k)
            e.push_back(std::make_pair(o.face_vertices[h + k], o.face_vertices[h + (k + 1) % o.face_sizes[f]]));
    std::sort(e.begin(), e.end());
    for (size_t i = 0; i < e.size(); ++i)
        if (!std::binary_search(e.begin(), e.end(), std::make_pair(e[i].second, e[i].first))) return true;
    return false;
}

int main(int argc, char **argv) {
    if (argc > 1 && std::strcmp(argv[1], "--fail-demo") == 0) { pos_tol = 1e-17; nrm_tol = 1e-18; }
    std::string dir = std::string(CCS_DATA_DIR) + "/meshes";
    const std::vector<std::string> names = ccs_osd::obj_names(dir);
    int tested = 0, failed_meshes = 0;
    for (size_t i = 0; i < names.size(); ++i) {
        ccs_obj o;
        char err[256];
        std::string path = dir + "/" + names[i] + ".obj";
        if (ccs_obj_load(path.c_str(), &o, err, sizeof err) != 0) { std::printf("%s: %s\n", names[i].c_str(), err); ++failures; continue; }
        std::string tags = o.ignored_tags;
        bool ok_tags = o.corner_count == 0 && o.hole_count == 0 && o.crease_count == 0 &&
                       (tags.empty() || tags == "smoothtriangles");
        if (tags == "smoothtriangles") {
            // only the default rule ("catmark") keeps OpenSubdiv's defaults
            FILE *f = std::fopen(path.c_str(), "rb");
            std::string text;
            char buf[4096];
            size_t k;
            while (f && (k = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, k);
            if (f) std::fclose(f);
            ok_tags = text.find("smoothtriangles 0/0/1 catmark") != std::string::npos;
        }
        if (!ok_tags || has_boundary(o)) { ccs_obj_free(&o); continue; }  // open meshes: test_osd_boundary
        int total = 0;
        for (int f = 0; f < o.face_count; ++f) total += o.face_sizes[f];
        int before = failures;
        if (check_mesh(names[i], o, total > 1000 ? 2 : 3)) {
            ++tested;
            if (failures > before) ++failed_meshes;
        }
        ccs_obj_free(&o);
    }
    std::printf("test_osd_limit: %d meshes compared, %d failed (%d bad points)\n", tested, failed_meshes, failures);
    return failures || tested < 6 ? 1 : 0;
}
