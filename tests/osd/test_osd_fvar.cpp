// Face-varying texture coordinates (issue 19 item 2): the CLI's UVs
// (cli/uv_surface.h, what `ccsmooth tessellate --uv-interpolation MODE`
// writes) against OpenSubdiv's face-varying limit.
//
// Oracle: Far::TopologyRefiner (Sdc CATMARK) with one face-varying channel
// (the OBJ's vt indices), Sdc::Options::FVarLinearInterpolation = MODE, the
// vertex boundary interpolation and corner vertices the CLI honours for the
// file (t interpolateboundary, else --boundary's default edge-and-corner;
// also both modes forced), refined uniformly to level 3, values refined
// with PrimvarRefiner::InterpolateFaceVarying and pushed to the limit with
// PrimvarRefiner::LimitFaceVarying. Every corner of every refined face is
// mapped to (ptex face, u, v) through the parent/child relations
// (osd_common.h) and the UV surface evaluated there, from that face's side
// (a point on a seam is checked once per side).
//
// Checked on every tests/data/meshes/catmark_fvar_*.obj and every other
// mesh file with vt and creases or semi-sharp vertices, every mode, plus
// built-in meshes for what those do not have (regions touching at one
// vertex, darts, a 3-region vertex on the boundary, n-gons, triangles,
// corner tags, creases ending at or crossing a seam) and 120 with random
// seams (FVAR_SEEDS=N: 2 N of them), and every pair of modes must differ on
// some mesh (the comparison tells them apart): max |uv_ccs - uv_osd| <=
// 1e-12. Creases (edge and vertex sharpness, both crease methods) are given
// to OpenSubdiv and the UV surface alike: the file's, the file's in the
// other method, ones the test adds to each mesh, random ones on the random
// meshes (level >= ceil(s), at most 6, so no semi-sharp value is left).
// Not compared: darts inside a UV region (OpenSubdiv's Limit takes the
// smooth mask there, docs/creases.md; counted and their distance printed)
// and the cases where build() warns that Chaikin over a UV region's own
// edges parts from OpenSubdiv's over all the vertex's (cli/uv_surface.h;
// counted, and how many do differ). --drop-uv-creases: the UV surface
// without the creases, which must fail (test_osd_fvar_drops_creases).
//
// Then the tessellator (ccs_cli::tessellate with TexMode::obj): its
// TEXCOORD_0 are the UV surface's values (rounded to float, v flipped),
// output vertices are split exactly where TEXCOORD_0 differs (seams kept,
// nothing else split; the UV mesh has a vertex per distinct value), and
// --uv-interpolation all is the bilinear interpolation of each face's vt.
//
// OpenSubdiv 3.5's LimitFaceVarying weighs crease values with float
// constants (see Uv below); the oracle undoes that, else it is off by 3e-8
// (--osd-float-weights prints that figure).
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <dirent.h>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "ccsmooth.h"
#include "mesh_boundary.h"
#include "obj_reader.h"
#include "obj_tags.h"
#include "osd_common.h"
#include "tessellator.h"
#include "uv_surface.h"

using namespace OpenSubdiv;
using ccs_cli::UvInterpolation;

static int failures = 0;
static double tol = 1e-12;

#define CHECK(c, ...)                                  \
    do {                                               \
        if (!(c)) {                                    \
            ++failures;                                \
            std::printf("FAIL %s:%d: ", __FILE__, __LINE__); \
            std::printf(__VA_ARGS__);                  \
            std::printf("\n");                         \
        }                                              \
    } while (0)

// A 2D value for PrimvarRefiner. OpenSubdiv 3.5's LimitFaceVarying weighs
// the values tagged crease (the smooth sides of a seam) with the float
// constants 1.0f/6.0f and 2.0f/3.0f (far/primvarRefiner.h, limitFVar): a
// relative error of 3e-8 of its own. Those two weights, which no double
// mask produces, are taken as the 1/6 and 2/3 they stand for (exact = true);
// with exact = false the comparison shows OpenSubdiv's float figure.
static bool exact_weights = true;
struct Uv {
    double p[2];
    void Clear(void * = 0) { p[0] = p[1] = 0; }
    void AddWithWeight(Uv const &s, double w) {
        if (exact_weights) {
            if (w == static_cast<double>(1.0f / 6.0f)) w = 1.0 / 6.0;
            else if (w == static_cast<double>(2.0f / 3.0f)) w = 2.0 / 3.0;
        }
        p[0] += w * s.p[0];
        p[1] += w * s.p[1];
    }
};

static const Sdc::Options::FVarLinearInterpolation kOsdMode[6] = {
    Sdc::Options::FVAR_LINEAR_NONE,       Sdc::Options::FVAR_LINEAR_CORNERS_ONLY,
    Sdc::Options::FVAR_LINEAR_CORNERS_PLUS1, Sdc::Options::FVAR_LINEAR_CORNERS_PLUS2,
    Sdc::Options::FVAR_LINEAR_BOUNDARIES, Sdc::Options::FVAR_LINEAR_ALL};

static double worst_by_mode[6] = {0, 0, 0, 0, 0, 0};
static long long points_by_mode[6] = {0, 0, 0, 0, 0, 0};

// Edge and vertex sharpness (control vertex indices) and the crease
// method, for both OpenSubdiv and the UV surface.
struct Sharp {
    std::vector<int> cv;      // 2 per crease
    std::vector<double> cs;   // 1 per crease
    std::vector<int> vv;      // semi-sharp vertices (corners: their own list)
    std::vector<double> vs;
    int method = ccs_crease_uniform;
    ccs_cli::UvCreases uv() const {
        ccs_cli::UvCreases c;
        c.crease_count = static_cast<int>(cs.size());
        c.crease_vertices = cv.empty() ? 0 : &cv[0];
        c.crease_sharpness = cs.empty() ? 0 : &cs[0];
        c.sharp_vertex_count = static_cast<int>(vs.size());
        c.sharp_vertices = vv.empty() ? 0 : &vv[0];
        c.vertex_sharpness = vs.empty() ? 0 : &vs[0];
        c.crease_method = method;
        return c;
    }
    bool empty() const { return cs.empty() && vs.empty(); }
};
static Sharp sharp_of_plan(const ccs_cli::TagPlan &t)
{
    Sharp s;
    s.cv = t.crease_vertices;
    s.cs = t.crease_sharpness;
    s.vv = t.sharp_vertices;
    s.vs = t.vertex_sharpness;
    s.method = t.crease_method;
    return s;
}
// --drop-uv-creases: the UV surface without them, the oracle with them
// (must fail).
static bool drop_uv_creases = false;
// Cases where the UV surface warns that Chaikin over a UV region's own
// edges parts from OpenSubdiv's (cli/uv_surface.h): not checked against
// the tolerance, counted, their worst difference shown.
static int chaikin_warned = 0, chaikin_warned_differ = 0, crease_cases = 0;
static double chaikin_warned_worst = 0;
static long long crease_points = 0, dart_points = 0;
static double dart_worst = 0;
static double crease_worst = 0;

// One mesh, one boundary interpolation, one mode: the worst |duv|.
// osd_index: OpenSubdiv's mode, when it is not mode_index's (the test's
// own sensitivity: how far the other modes are): no check then.
static double compare(const std::string &name, const ccs_obj &o, int boundary, const std::vector<int> &corners,
                      const Sharp &sharp, int mode_index, int level, int osd_index = -1)
{
    const UvInterpolation mode = static_cast<UvInterpolation>(mode_index);
    const bool own = osd_index < 0 || osd_index == mode_index;
    // OpenSubdiv's limit is the limit only once no semi-sharp value is
    // left: at least ceil(s) levels.
    for (double x : sharp.cs)
        if (x < CCS_SHARPNESS_INFINITE) level = std::max(level, std::min(6, static_cast<int>(std::ceil(x))));
    for (double x : sharp.vs)
        if (x < CCS_SHARPNESS_INFINITE) level = std::max(level, std::min(6, static_cast<int>(std::ceil(x))));
    if (osd_index < 0) osd_index = mode_index;
    ccs_cli::UvSurface uvs;
    std::string warning;
    const ccs_cli::UvCreases uvc = sharp.uv();
    uvs.build(o, mode, boundary, corners, warning, drop_uv_creases ? 0 : &uvc);
    const bool chaikin_apart = warning.find("Chaikin") != std::string::npos;
    CHECK(warning.empty() || (chaikin_apart && sharp.method == ccs_crease_chaikin), "%s %s: %s", name.c_str(),
          ccs_cli::uv_interpolation_name(mode), warning.c_str());
    CHECK(uvs.smooth() == (mode != UvInterpolation::all), "%s: smooth()", name.c_str());

    Sdc::Options opts;
    opts.SetVtxBoundaryInterpolation(boundary == ccs_boundary_edge_only ? Sdc::Options::VTX_BOUNDARY_EDGE_ONLY
                                                                        : Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
    opts.SetTriangleSubdivision(Sdc::Options::TRI_SUB_CATMARK);
    opts.SetFVarLinearInterpolation(kOsdMode[osd_index]);
    opts.SetCreasingMethod(sharp.method == ccs_crease_chaikin ? Sdc::Options::CREASE_CHAIKIN
                                                              : Sdc::Options::CREASE_UNIFORM);
    // Corners (infinitely sharp) and semi-sharp vertices; creases.
    std::vector<int> vsharp = corners;
    std::vector<float> weights(corners.size(), Sdc::Crease::SHARPNESS_INFINITE);
    for (size_t i = 0; i < sharp.vv.size(); ++i) {
        vsharp.push_back(sharp.vv[i]);
        weights.push_back(static_cast<float>(sharp.vs[i]));
    }
    weights.push_back(0);
    std::vector<float> cweights(sharp.cs.begin(), sharp.cs.end());
    Far::TopologyDescriptor desc;
    desc.numVertices = o.vertex_count;
    desc.numFaces = o.face_count;
    desc.numVertsPerFace = o.face_sizes;
    desc.vertIndicesPerFace = o.face_vertices;
    desc.numCorners = static_cast<int>(vsharp.size());
    desc.cornerVertexIndices = vsharp.empty() ? 0 : &vsharp[0];
    desc.cornerWeights = &weights[0];
    desc.numCreases = static_cast<int>(cweights.size());
    desc.creaseVertexIndexPairs = sharp.cv.empty() ? 0 : &sharp.cv[0];
    desc.creaseWeights = cweights.empty() ? 0 : &cweights[0];
    Far::TopologyDescriptor::FVarChannel ch;
    ch.numValues = o.texcoord_count;
    ch.valueIndices = o.face_texcoords;
    desc.numFVarChannels = 1;
    desc.fvarChannels = &ch;
    typedef Far::TopologyRefinerFactory<Far::TopologyDescriptor> Factory;
    Far::TopologyRefiner *ref = Factory::Create(desc, Factory::Options(Sdc::SCHEME_CATMARK, opts));
    if (!ref) {
        CHECK(false, "%s: OpenSubdiv refiner failed", name.c_str());
        return 1;
    }
    Far::TopologyRefiner::UniformOptions uo(level);
    uo.fullTopologyInLastLevel = true;
    ref->RefineUniform(uo);
    std::vector<Uv> vals(ref->GetNumFVarValuesTotal(0));
    for (int i = 0; i < o.texcoord_count; ++i) {
        vals[i].p[0] = o.texcoords[2 * i];
        vals[i].p[1] = o.texcoords[2 * i + 1];
    }
    Far::PrimvarRefinerReal<double> pr(*ref);
    Uv *src = &vals[0];
    for (int lev = 1; lev <= level; ++lev) {
        Uv *dst = src + ref->GetLevel(lev - 1).GetNumFVarValues(0);
        pr.InterpolateFaceVarying(lev, src, dst, 0);
        src = dst;
    }
    const Far::TopologyLevel &last = ref->GetLevel(level);
    std::vector<Uv> lim(last.GetNumFVarValues(0));
    pr.LimitFaceVarying(src, lim, 0);

    std::vector<ccs_osd::PtexLoc> vloc;
    std::vector<std::vector<ccs_osd::PtexLoc> > floc;
    if (!ccs_osd::map_vertices_ptex(*ref, o.face_count, o.face_sizes, vloc, &floc)) {
        CHECK(false, "%s: ptex mapping failed", name.c_str());
        delete ref;
        return 1;
    }
    std::vector<ccs_sample> smp;
    std::vector<int> value;
    std::vector<char> dart;
    for (int f = 0; f < last.GetNumFaces(); ++f) {
        Far::ConstIndexArray fvals = last.GetFaceFVarValues(f, 0), fverts = last.GetFaceVertices(f);
        for (int q = 0; q < fvals.size(); ++q) {
            ccs_sample s = {floc[f][q].ptex, floc[f][q].u, floc[f][q].v};
            smp.push_back(s);
            value.push_back(fvals[q]);
            // A dart inside a UV region: OpenSubdiv's limit there is the
            // smooth vertex's mask, not the limit of the dart's rules that
            // ccsmooth evaluates (docs/creases.md), as for positions.
            dart.push_back(mode != UvInterpolation::all && last.GetVertexRule(fverts[q]) == Sdc::Crease::RULE_DART &&
                           last.DoesVertexFVarTopologyMatch(fverts[q], 0));
        }
    }
    std::vector<double> uv(2 * smp.size());
    std::string err;
    bool ok = uvs.evaluate(&smp[0], smp.size(), &uv[0], err);
    CHECK(ok, "%s: %s", name.c_str(), err.c_str());
    double worst = 0;
    int bad = 0;
    for (size_t i = 0; ok && i < smp.size(); ++i) {
        const Uv &w = lim[value[i]];
        double e = std::max(std::fabs(uv[2 * i] - w.p[0]), std::fabs(uv[2 * i + 1] - w.p[1]));
        if (dart[i]) {
            ++dart_points;
            dart_worst = std::max(dart_worst, e);
            continue;
        }
        worst = std::max(worst, e);
        if (own && !chaikin_apart && !(e <= tol) && bad++ < (getenv("FVAR_DEBUG") ? 100000 : 4))
            std::printf("  %s %s: ptex %d (%.4g, %.4g): ccs (%.12g, %.12g) osd (%.12g, %.12g)\n", name.c_str(),
                        ccs_cli::uv_interpolation_name(mode), smp[i].face, smp[i].u, smp[i].v, uv[2 * i],
                        uv[2 * i + 1], w.p[0], w.p[1]);
    }
    CHECK(bad == 0, "%s %s: %d of %zu corners beyond %g (worst %.3g)", name.c_str(),
          ccs_cli::uv_interpolation_name(mode), bad, smp.size(), tol, worst);
    if (own && chaikin_apart) {
        ++chaikin_warned;
        chaikin_warned_differ += worst > tol;
        chaikin_warned_worst = std::max(chaikin_warned_worst, worst);
        delete ref;
        return worst;
    }
    if (own && !sharp.empty()) {
        ++crease_cases;
        crease_points += static_cast<long long>(smp.size());
        crease_worst = std::max(crease_worst, worst);
    }
    if (own) {
        worst_by_mode[mode_index] = std::max(worst_by_mode[mode_index], worst);
        points_by_mode[mode_index] += static_cast<long long>(smp.size());
    }
    delete ref;
    return worst;
}

// The tessellator's TEXCOORD_0 for one mode.
// The file's vertices and faces as a ccs_mesh with that boundary mode
// (no tags).
static ccs_mesh bare_mesh(const ccs_obj &o, int boundary)
{
    ccs_mesh m;
    std::memset(&m, 0, sizeof m);
    m.vertex_count = o.vertex_count;
    m.positions = o.positions;
    m.face_count = o.face_count;
    m.face_sizes = o.face_sizes;
    m.face_vertices = o.face_vertices;
    m.boundary = boundary;
    return m;
}

static void check_tessellator(const std::string &name, const ccs_obj &o, const ccs_cli::TagPlan &tags, int mode_index)
{
    const UvInterpolation mode = static_cast<UvInterpolation>(mode_index);
    ccs_cli::TessOptions opt;
    opt.level = 3;
    opt.tex = ccs_cli::TexMode::obj;
    opt.uv_interpolation = mode;
    // The file's creases, for the positions and the UVs alike.
    opt.tags = &tags;
    opt.record_triangle_uv = true;
    opt.threads = 1;
    // The positions do not matter here: a plain Catmull-Clark surface.
    ccs_mesh m = bare_mesh(o, tags.boundary);
    m.corner_count = static_cast<int>(tags.corners.size());
    m.corner_vertices = tags.corners.empty() ? 0 : &tags.corners[0];
    m.crease_count = static_cast<int>(tags.crease_sharpness.size());
    m.crease_vertices = tags.crease_vertices.empty() ? 0 : &tags.crease_vertices[0];
    m.crease_sharpness = tags.crease_sharpness.empty() ? 0 : &tags.crease_sharpness[0];
    m.sharp_vertex_count = static_cast<int>(tags.sharp_vertices.size());
    m.sharp_vertices = tags.sharp_vertices.empty() ? 0 : &tags.sharp_vertices[0];
    m.vertex_sharpness = tags.vertex_sharpness.empty() ? 0 : &tags.vertex_sharpness[0];
    m.crease_method = tags.crease_method;
    ccs_scheme cc = {ccs_rule_catmull_clark, 1};
    size_t bound = 0;
    ccs_surface_memory_bound(&m, &cc, &bound);
    std::vector<double> mem(bound / 8 + 1);
    ccs_surface *s = 0;
    ccs_error e;
    if (ccs_surface_build(&m, &cc, &mem[0], bound, &s, &e) != ccs_status_ok) {
        CHECK(false, "%s: position surface: %s", name.c_str(), e.message);
        return;
    }
    ccs_cli::TessMesh tm;
    std::string err;
    if (!ccs_cli::tessellate(o, s, opt, tm, err)) {
        CHECK(false, "%s %s: tessellate: %s", name.c_str(), ccs_cli::uv_interpolation_name(mode), err.c_str());
        return;
    }
    CHECK(tm.uv_warning.empty() || tm.uv_warning.find("Chaikin") != std::string::npos, "%s: %s", name.c_str(),
          tm.uv_warning.c_str());
    ccs_cli::UvSurface uvs;
    std::string warning;
    const ccs_cli::UvCreases uvc = ccs_cli::uv_creases(tags);
    uvs.build(o, mode, tags.boundary, tags.corners, warning, &uvc);
    // Per triangle corner: its vertex's texcoord against the UV surface at
    // the corner's (face, u, v), and the bilinear value for `all`.
    const size_t T = tm.indices.size() / 3;
    std::vector<ccs_sample> smp(3 * T);
    for (size_t t = 0; t < T; ++t)
        for (int c = 0; c < 3; ++c) {
            smp[3 * t + c].face = tm.triangle_face[t];
            smp[3 * t + c].u = tm.triangle_uv[6 * t + 2 * c];
            smp[3 * t + c].v = tm.triangle_uv[6 * t + 2 * c + 1];
        }
    std::vector<double> uv(2 * smp.size());
    CHECK(uvs.evaluate(&smp[0], smp.size(), &uv[0], err), "%s: %s", name.c_str(), err.c_str());
    double worst = 0;
    for (size_t i = 0; i < smp.size(); ++i) {
        const float *t = &tm.texcoord[2 * tm.indices[i]];
        worst = std::max(worst, std::max(std::fabs(t[0] - uv[2 * i]), std::fabs(t[1] - (1 - uv[2 * i + 1]))));
    }
    CHECK(worst <= 2e-7, "%s %s: TEXCOORD_0 differs from the UV surface by %.3g", name.c_str(),
          ccs_cli::uv_interpolation_name(mode), worst);
    // Seams kept, nothing else split: every point has as many output
    // vertices as distinct (TEXCOORD_0, NORMAL) among its triangle corners
    // (no two vertices of a point alike; normals differ across infinitely
    // sharp creases), and the point of each control vertex off those
    // creases as many as the distinct values (float) the UV surface takes
    // there from its faces: one per UV vertex, but for UV vertices of equal
    // values.
    std::map<uint32_t, std::set<std::vector<float> > > by_point;
    std::map<uint32_t, std::set<uint32_t> > verts_by_point;
    for (size_t i = 0; i < tm.indices.size(); ++i) {
        uint32_t x = tm.indices[i], p = tm.vertex_point[x];
        verts_by_point[p].insert(x);
        const float *nx = tm.normal_of_vertex(x);
        by_point[p].insert(std::vector<float>{tm.texcoord[2 * x], tm.texcoord[2 * x + 1], nx[0], nx[1], nx[2]});
    }
    long long alike = 0, points_split = 0;
    for (std::map<uint32_t, std::set<uint32_t> >::const_iterator it = verts_by_point.begin();
         it != verts_by_point.end(); ++it) {
        if (it->second.size() != by_point[it->first].size()) ++alike;
        if (it->second.size() > 1) ++points_split;
    }
    // (Along infinitely sharp creases each side has a vertex, also where
    // the normals agree, as at a crease's end: not counted then.)
    CHECK(alike == 0 || !ccs_cli::infinite_crease_vertices(tags).empty(),
          "%s %s: %lld points with two vertices of equal TEXCOORD_0", name.c_str(),
          ccs_cli::uv_interpolation_name(mode), alike);
    {
        // The point of each control vertex: the triangle corner at (0,0) of
        // a ptex face is its corner's control vertex (corner k of an n-gon:
        // sub-face k; of a quad: corner 0, else found by (u,v)).
        std::vector<int> ptex_first(o.face_count + 1, 0), face_at(o.face_count + 1, 0);
        for (int f = 0; f < o.face_count; ++f) {
            ptex_first[f + 1] = ptex_first[f] + (o.face_sizes[f] == 4 ? 1 : o.face_sizes[f]);
            face_at[f + 1] = face_at[f] + o.face_sizes[f];
        }
        std::vector<long long> point_of(o.vertex_count, -1);
        for (size_t i = 0; i < smp.size(); ++i) {
            int f = static_cast<int>(std::upper_bound(ptex_first.begin(), ptex_first.end(), smp[i].face) - ptex_first.begin()) - 1;
            int k = -1;
            if (o.face_sizes[f] != 4) {
                if (smp[i].u == 0 && smp[i].v == 0) k = smp[i].face - ptex_first[f];
            } else if ((smp[i].u == 0 || smp[i].u == 1) && (smp[i].v == 0 || smp[i].v == 1)) {
                k = smp[i].v == 0 ? (smp[i].u == 0 ? 0 : 1) : (smp[i].u == 0 ? 3 : 2);
            }
            if (k >= 0) point_of[o.face_vertices[face_at[f] + k]] = tm.vertex_point[tm.indices[i]];
        }
        // The UV surface's values at each control vertex from each face.
        std::vector<std::set<std::pair<float, float> > > want(o.vertex_count);
        std::vector<ccs_sample> cs;
        std::vector<int> cv;
        for (int f = 0; f < o.face_count; ++f)
            for (int k = 0; k < o.face_sizes[f]; ++k) {
                static const double qu[4] = {0, 1, 1, 0}, qv[4] = {0, 0, 1, 1};
                ccs_sample x = {o.face_sizes[f] == 4 ? ptex_first[f] : ptex_first[f] + k,
                                o.face_sizes[f] == 4 ? qu[k] : 0.0, o.face_sizes[f] == 4 ? qv[k] : 0.0};
                cs.push_back(x);
                cv.push_back(o.face_vertices[face_at[f] + k]);
            }
        std::vector<double> cuv(2 * cs.size());
        CHECK(uvs.evaluate(&cs[0], cs.size(), &cuv[0], err), "%s: %s", name.c_str(), err.c_str());
        for (size_t i = 0; i < cs.size(); ++i)
            // (to 1e-7: after semi-sharp steps a vertex's patches agree
            // to rounding only, which float may round apart)
            want[cv[i]].insert(std::make_pair(static_cast<float>(std::round(cuv[2 * i] * 1e7) / 1e7),
                                              static_cast<float>(std::round((1.0 - cuv[2 * i + 1]) * 1e7) / 1e7)));
        long long wrong = 0, seams = 0;
        std::vector<char> on_crease(o.vertex_count, 0);
        for (int v : ccs_cli::infinite_crease_vertices(tags)) on_crease[v] = 1;
        for (int v = 0; v < o.vertex_count; ++v) {
            if (point_of[v] < 0 || on_crease[v]) continue;
            size_t have = verts_by_point[static_cast<uint32_t>(point_of[v])].size();
            seams += want[v].size() > 1;
            if (have != want[v].size() && wrong++ < 3)
                std::printf("  %s %s: control vertex %d: %zu output vertices, %zu distinct UVs\n", name.c_str(),
                            ccs_cli::uv_interpolation_name(mode), v + 1, have, want[v].size());
        }
        CHECK(wrong == 0, "%s %s: %lld control vertices split otherwise than their UVs", name.c_str(),
              ccs_cli::uv_interpolation_name(mode), wrong);
        if (uvs.smooth()) {
            // And the UV mesh has a vertex per distinct value.
            std::vector<std::set<int> > uv_at(o.vertex_count);
            for (int c = 0; c < face_at[o.face_count]; ++c) uv_at[o.face_vertices[c]].insert(uvs.corner_uv_vertex()[c]);
            long long fewer = 0;
            for (int v = 0; v < o.vertex_count; ++v) fewer += !on_crease[v] && uv_at[v].size() < want[v].size();
            CHECK(fewer == 0, "%s: %lld control vertices with more values than UV vertices", name.c_str(), fewer);
        }
    }
    if (mode == UvInterpolation::all) {
        // Today's bilinear, independently: quads only (these meshes).
        double wb = 0;
        std::vector<int> first(o.face_count + 1, 0), pf;
        for (int f = 0; f < o.face_count; ++f) {
            first[f + 1] = first[f] + o.face_sizes[f];
            for (int k = 0; k < (o.face_sizes[f] == 4 ? 1 : o.face_sizes[f]); ++k) pf.push_back(f);
        }
        for (size_t i = 0; i < smp.size(); ++i) {
            int f = pf[smp[i].face];
            if (o.face_sizes[f] != 4) continue;
            double u = smp[i].u, v = smp[i].v, w[4] = {(1 - u) * (1 - v), u * (1 - v), u * v, (1 - u) * v}, b[2] = {0, 0};
            for (int k = 0; k < 4; ++k)
                for (int d = 0; d < 2; ++d) b[d] += w[k] * o.texcoords[2 * o.face_texcoords[first[f] + k] + d];
            const float *t = &tm.texcoord[2 * tm.indices[i]];
            wb = std::max(wb, std::max(std::fabs(t[0] - b[0]), std::fabs(t[1] - (1 - b[1]))));
        }
        CHECK(wb <= 2e-7, "%s all: TEXCOORD_0 differs from bilinear by %.3g", name.c_str(), wb);
    }
    std::printf("  %-26s %-14s tessellated: %zu vertices for %zu points, %lld points split\n", name.c_str(),
                ccs_cli::uv_interpolation_name(mode), tm.vertex_count(), tm.point_count, points_split);
}

// Pairs of modes told apart by some mesh (|uv| differing by > 1e-6).
static bool told_apart[6][6];

// Sharpness added by the test to a mesh (its own tags dropped): every 4th
// edge (in the order the faces first use them, from the second) and every
// 7th vertex (from the fourth), kind 0 infinitely sharp, 1 semi-sharp 1.5,
// 2 mixed (1.5, 2.5, 10 in turn; vertices 2.5); `scatter` picks edges and
// sharpness pseudo-randomly instead (mostly smooth).
static Sharp added_sharp(const ccs_obj &o, int kind, int method, unsigned scatter = 0)
{
    Sharp s;
    s.method = method;
    std::set<std::pair<int, int> > seen;
    unsigned r = scatter * 2654435761u + 99u;
    auto rnd = [&r]() { r = r * 1103515245u + 12345u; return (r >> 16) & 0x7fff; };
    int e = 0;
    for (int f = 0, at = 0; f < o.face_count; at += o.face_sizes[f++])
        for (int k = 0; k < o.face_sizes[f]; ++k) {
            int a = o.face_vertices[at + k], b = o.face_vertices[at + (k + 1) % o.face_sizes[f]];
            if (!seen.insert(std::make_pair(std::min(a, b), std::max(a, b))).second) continue;
            double x = 0;
            if (scatter) {
                unsigned q = rnd() % 12;
                x = q < 8 ? 0 : (q < 9 ? 1.5 : (q < 10 ? 2.5 : (q < 11 ? 0.75 : 10)));
            } else if (e++ % 4 == 1) {
                x = kind == 0 ? 10 : (kind == 1 ? 1.5 : (e / 4) % 3 == 0 ? 1.5 : ((e / 4) % 3 == 1 ? 2.5 : 10));
            }
            if (x > 0) {
                s.cv.push_back(a);
                s.cv.push_back(b);
                s.cs.push_back(x);
            }
        }
    for (int v = 0; v < o.vertex_count; ++v) {
        double x = 0;
        if (scatter) {
            unsigned q = rnd() % 16;
            x = q == 0 ? 1.5 : (q == 1 ? 10 : 0);
        } else if (v % 7 == 3) {
            x = kind == 0 ? 10 : (kind == 1 ? 1.5 : 2.5);
        }
        if (x > 0) {
            s.vv.push_back(v);
            s.vs.push_back(x);
        }
    }
    return s;
}
static const char *const kKind[3] = {"inf", "semi-1.5", "mixed"};

static void run_mesh(const std::string &name, const ccs_obj &o)
{
    const bool open = ccs_cli::boundary_edge_count(o) > 0;
    // As the CLI reads the file, then both boundary modes forced.
    for (int b = -1; b < 2; ++b) {
        ccs_cli::BoundaryChoice choice;
        if (b >= 0) {
            choice.given = true;
            choice.mode = b;
        }
        ccs_cli::TagPlan tags = ccs_cli::plan_tags(o, name, choice, open);
        if (!tags.error.empty()) {
            std::printf("  %s: %s\n", name.c_str(), tags.error.c_str());
            continue;
        }
        // The file's own creases (and semi-sharp vertices), in its crease
        // method and the other one.
        const Sharp own = sharp_of_plan(tags);
        std::printf("%-28s boundary %-15s:", name.c_str(), b < 0 ? "(as tagged)" : ccs_cli::boundary_name(b));
        for (int m = 0; m < 6; ++m) std::printf(" %s %.2g", ccs_cli::uv_interpolation_name(static_cast<UvInterpolation>(m)),
                                                compare(name, o, tags.boundary, tags.corners, own, m, 3));
        std::printf("%s\n", own.empty() ? "" : own.method == ccs_crease_chaikin ? " (creases, chaikin)" : " (creases)");
        if (!own.empty()) {
            Sharp other = own;
            other.method = 1 - own.method;
            std::printf("  %-26s %s method:", name.c_str(), other.method == ccs_crease_chaikin ? "chaikin" : "uniform");
            for (int m = 0; m < 6; ++m)
                std::printf(" %.2g", compare(name + " (other method)", o, tags.boundary, tags.corners, other, m, 3));
            std::printf("\n");
        }
        // Creases added by the test, both methods (the file's corner tags
        // kept).
        std::printf("  %-26s added:", name.c_str());
        for (int kind = 0; kind < 3; ++kind)
            for (int method = 0; method < 2; ++method) {
                const Sharp add = added_sharp(o, kind, method);
                double w = 0;
                for (int m = 0; m < 6; ++m)
                    w = std::max(w, compare(name + " +" + kKind[kind] + (method ? " chaikin" : ""), o, tags.boundary,
                                            tags.corners, add, m, 3));
                std::printf(" %s%s %.2g", kKind[kind], method ? "/chaikin" : "", w);
            }
        std::printf("\n");
        if (b < 0) {
            for (int m = 0; m < 6; ++m) check_tessellator(name, o, tags, m);
            int apart = 0;
            std::string same;
            for (int m = 0; m < 6; ++m)
                for (int k = m + 1; k < 6; ++k) {
                    if (compare(name, o, tags.boundary, tags.corners, own, m, 2, k) > 1e-6) {
                        told_apart[m][k] = told_apart[k][m] = true;
                        ++apart;
                    } else {
                        same += std::string(" ") + ccs_cli::uv_interpolation_name(static_cast<UvInterpolation>(m)) +
                                "=" + ccs_cli::uv_interpolation_name(static_cast<UvInterpolation>(k));
                    }
                }
            std::printf("  %-26s modes told apart: %d of 15 pairs%s%s\n", name.c_str(), apart,
                        same.empty() ? "" : "; alike here:", same.c_str());
        }
    }
}

// Built-in meshes for what the catmark_fvar files lack.
// A 4x4 grid of quads (25 vertices, 0-based v = 5 j + i). Face (i, j)
// takes its vt from `chart(i, j, corner vertex)`: charts made of separate
// vt ranges give seams.
static std::string grid_obj(int (*chart)(int fi, int fj, int vi, int vj), const char *extra)
{
    std::string t;
    char b[160];
    for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 5; ++i) {
            std::snprintf(b, sizeof b, "v %d %d %.3f\n", i, j, 0.1 * ((i * 7 + j * 3) % 5));
            t += b;
        }
    // vt: chart c, vertex (i, j) -> index 25 c + 5 j + i (1-based +1), at a
    // position moved by the chart so that seams are real, and bent (an
    // affine layout would make most modes alike).
    for (int c = 0; c < 4; ++c)
        for (int j = 0; j < 5; ++j)
            for (int i = 0; i < 5; ++i) {
                std::snprintf(b, sizeof b, "vt %.6f %.6f\n", 0.2 * i + 0.037 * c + 0.02 * std::sin(i * j + c),
                              0.2 * j + 0.011 * c * c + 0.03 * std::cos(i + 2 * j + c));
                t += b;
            }
    for (int fj = 0; fj < 4; ++fj)
        for (int fi = 0; fi < 4; ++fi) {
            const int ci[4] = {fi, fi + 1, fi + 1, fi}, cj[4] = {fj, fj, fj + 1, fj + 1};
            t += "f";
            for (int k = 0; k < 4; ++k) {
                int v = 5 * cj[k] + ci[k];
                int vt = 25 * chart(fi, fj, ci[k], cj[k]) + v;
                std::snprintf(b, sizeof b, " %d/%d", v + 1, vt + 1);
                t += b;
            }
            t += "\n";
        }
    return t + extra;
}
// A dart: the faces above the line from the centre (2,2) to the boundary
// (4,2) take chart 1 there except at the centre.
static int chart_dart(int fi, int fj, int vi, int vj)
{
    return (fj >= 2 && fi >= 2 && vj == 2 && vi > 2) ? 1 : 0;
}
// Quadrants as charts, the centre's vt shared by two opposite quadrants
// (regions touching at a point) and a third one.
static int chart_bowtie3(int fi, int fj, int vi, int vj)
{
    int q = (fi >= 2) + 2 * (fj >= 2);
    if (vi == 2 && vj == 2) return q == 3 ? 0 : q;
    return q;
}
// Two charts, each of two opposite quadrants (both values disjoint at the
// centre).
static int chart_bowtie2(int fi, int fj, int, int)
{
    int q = (fi >= 2) + 2 * (fj >= 2);
    return q == 0 || q == 3 ? 0 : 1;
}
// A seam along the column i = 2 from the bottom boundary to the top one:
// two charts; (2,0) and (2,4) are where the seam meets the boundary.
static int chart_column(int fi, int, int, int)
{
    return fi >= 2 ? 1 : 0;
}
// Three charts meeting at the boundary vertex (2,0) and at the centre.
static int chart_three(int fi, int fj, int, int)
{
    if (fi < 2) return 0;
    return fj < 2 ? 1 : 2;
}

// A closed hexagonal prism (two hexagons, six quads): caps of their own,
// the sides one strip with a seam along one vertical edge.
static std::string prism_obj(const char *extra)
{
    std::string t;
    char b[160];
    for (int z = 0; z < 2; ++z)
        for (int k = 0; k < 6; ++k) {
            std::snprintf(b, sizeof b, "v %.6f %.6f %d\n", std::cos(k * M_PI / 3), std::sin(k * M_PI / 3), z);
            t += b;
        }
    // vt 1..6 bottom cap, 7..12 top cap, 13..26 the strip (7 columns x 2)
    for (int c = 0; c < 2; ++c)
        for (int k = 0; k < 6; ++k) {
            std::snprintf(b, sizeof b, "vt %.6f %.6f\n", 0.25 + 0.2 * std::cos(k * M_PI / 3) + 0.5 * c,
                          0.75 + 0.2 * std::sin(k * M_PI / 3));
            t += b;
        }
    for (int z = 0; z < 2; ++z)
        for (int k = 0; k <= 6; ++k) {
            std::snprintf(b, sizeof b, "vt %.6f %.6f\n", k / 6.0, 0.4 * z + 0.05 * std::sin(2 * k + z));
            t += b;
        }
    t += "f 6/6 5/5 4/4 3/3 2/2 1/1\n";
    t += "f 7/7 8/8 9/9 10/10 11/11 12/12\n";
    for (int k = 0; k < 6; ++k) {
        int a = k, c = (k + 1) % 6;
        std::snprintf(b, sizeof b, "f %d/%d %d/%d %d/%d %d/%d\n", a + 1, 13 + k, c + 1, 13 + k + 1, c + 7, 20 + k + 1,
                      a + 7, 20 + k);
        t += b;
    }
    return t + extra;
}

// A disc of 7 triangles around vertex 1 with a seam from it to the rim
// (a dart of triangles), and a second ring of quads outside.
static std::string tri_fan_obj()
{
    std::string t = "v 0 0 0.3\nvt 0.5 0.5\n";
    char b[160];
    const int n = 7;
    for (int r = 1; r <= 2; ++r)
        for (int k = 0; k < n; ++k) {
            double a = 2 * M_PI * k / n + 0.2 * r;
            std::snprintf(b, sizeof b, "v %.6f %.6f %.3f\nvt %.6f %.6f\n", r * std::cos(a), r * std::sin(a), 0.1 * (k % 3),
                          0.5 + 0.2 * r * std::cos(a) + 0.01 * k, 0.5 + 0.2 * r * std::sin(a));
            t += b;
        }
    t += "vt 0.75 0.47\nvt 0.93 0.52\n";  // vt 16, 17: vertices 2 and 9 seen from the seam's other side
    for (int k = 0; k < n; ++k) {
        int a = 2 + k, c = 2 + (k + 1) % n;
        std::snprintf(b, sizeof b, "f 1/1 %d/%d %d/%d\n", a, a, c, k + 1 == n ? 16 : c);
        t += b;
    }
    for (int k = 0; k < n; ++k) {
        int a = 2 + k, c = 2 + (k + 1) % n, A = a + n, Cc = c + n;
        bool last = k + 1 == n;
        std::snprintf(b, sizeof b, "f %d/%d %d/%d %d/%d %d/%d\n", a, a, A, A, Cc, last ? 17 : Cc, c, last ? 16 : c);
        t += b;
    }
    return t;
}

// Random seams: the 4x4 grid and the prism with each corner's vt drawn
// from three values per control vertex (so seams, darts, touching regions
// and 3-region vertices fall anywhere), vt positions perturbed.
static std::string random_obj(unsigned seed, bool prism)
{
    unsigned s = seed * 2654435761u + 12345u;
    auto rnd = [&s]() { s = s * 1103515245u + 12345u; return (s >> 16) & 0x7fff; };
    ccs_obj base;
    char err[256];
    std::string text = prism ? prism_obj("") : grid_obj(chart_column, "");
    if (ccs_obj_parse(text.data(), text.size(), "base", &base, err, sizeof err) != 0) return "";
    std::string t;
    char b[160];
    for (int v = 0; v < base.vertex_count; ++v) {
        std::snprintf(b, sizeof b, "v %.6f %.6f %.6f\n", base.positions[3 * v], base.positions[3 * v + 1],
                      base.positions[3 * v + 2]);
        t += b;
    }
    for (int v = 0; v < base.vertex_count; ++v)
        for (int k = 0; k < 3; ++k) {
            std::snprintf(b, sizeof b, "vt %.6f %.6f\n", 0.3 * std::cos(v) + 0.05 * k + 0.001 * (rnd() % 100),
                          0.3 * std::sin(1.7 * v) + 0.04 * k * k + 0.001 * (rnd() % 100));
            t += b;
        }
    // Mostly value 0; now and then 1 or 2.
    for (int f = 0, at = 0; f < base.face_count; at += base.face_sizes[f++]) {
        t += "f";
        for (int k = 0; k < base.face_sizes[f]; ++k) {
            int v = base.face_vertices[at + k], r = static_cast<int>(rnd() % 10);
            int which = r < 6 ? 0 : (r < 8 ? 1 : 2);
            std::snprintf(b, sizeof b, " %d/%d", v + 1, 3 * v + which + 1);
            t += b;
        }
        t += "\n";
    }
    ccs_obj_free(&base);
    return t;
}

int main(int argc, char **argv)
{
    // --fail-demo: a tolerance nothing meets; --osd-float-weights:
    // OpenSubdiv's own float weights (fails at 1e-12: prints its figure).
    if (argc > 1 && std::strcmp(argv[1], "--fail-demo") == 0) tol = 1e-18;
    if (argc > 1 && std::strcmp(argv[1], "--osd-float-weights") == 0) exact_weights = false;
    if (argc > 1 && std::strcmp(argv[1], "--drop-uv-creases") == 0) drop_uv_creases = true;
    std::string dir = std::string(CCS_DATA_DIR) + "/meshes";
    std::vector<std::string> names;
    if (DIR *d = opendir(dir.c_str())) {
        while (dirent *e = readdir(d)) {
            std::string n = e->d_name;
            if (n.size() > 4 && n.compare(n.size() - 4, 4, ".obj") == 0) names.push_back(n);
        }
        closedir(d);
    }
    std::sort(names.begin(), names.end());
    // Every catmark_fvar_* mesh, and the other files with vt and creases
    // or semi-sharp vertices.
    int fvar_files = 0, creased_files = 0;
    for (size_t i = 0; i < names.size(); ++i) {
        const bool fvar = names[i].compare(0, 12, "catmark_fvar") == 0;
        ccs_obj o;
        char err[256];
        if (ccs_obj_load((dir + "/" + names[i]).c_str(), &o, err, sizeof err) != 0) {
            CHECK(!fvar, "%s", err);
            continue;
        }
        bool creased = false;
        if (!fvar && o.face_texcoords) {
            ccs_cli::TagPlan t = ccs_cli::plan_tags(o, names[i], ccs_cli::BoundaryChoice(), ccs_cli::boundary_edge_count(o) > 0);
            creased = t.error.empty() && (!t.crease_sharpness.empty() || !t.sharp_vertices.empty());
            // Only meshes the library builds (not valence 2, non-manifold).
            ccs_mesh m = bare_mesh(o, t.boundary);
            ccs_scheme cc = {ccs_rule_catmull_clark, 1};
            size_t bound = 0;
            creased = creased && ccs_surface_memory_bound(&m, &cc, &bound) == ccs_status_ok;
            std::vector<double> mem(creased ? bound / 8 + 1 : 1);
            ccs_surface *sf = 0;
            ccs_error e;
            creased = creased && ccs_surface_build(&m, &cc, &mem[0], bound, &sf, &e) == ccs_status_ok;
        }
        if (fvar || creased) {
            run_mesh(names[i], o);
            ++(fvar ? fvar_files : creased_files);
        }
        ccs_obj_free(&o);
    }
    CHECK(fvar_files >= 4, "only %d catmark_fvar meshes", fvar_files);
    CHECK(creased_files >= 10, "only %d creased meshes with vt", creased_files);
    // --drop-uv-creases has only to fail (its should_fail run): the files'
    // creases show it, and the rest would only add time (CI's ASan stage).
    if (drop_uv_creases && failures) {
        std::printf("test_osd_fvar --drop-uv-creases: %d failures on the files (expected)\n", failures);
        return 1;
    }
    struct Builtin { const char *name; std::string text; };
    const Builtin builtin[] = {
        {"grid_dart", grid_obj(chart_dart, "")},
        {"grid_bowtie3", grid_obj(chart_bowtie3, "")},
        {"grid_bowtie2", grid_obj(chart_bowtie2, "")},
        {"grid_column", grid_obj(chart_column, "")},
        {"grid_three", grid_obj(chart_three, "")},
        {"grid_three_corner", grid_obj(chart_three, "t corner 1/1/0 12 10\nt corner 1/1/0 2 10\n")},
        {"prism", prism_obj("")},
        {"tri_fan", tri_fan_obj()},
        {"prism_corner", prism_obj("t corner 1/1/0 0 10\n")},
        // A crease in one UV region ending at a 2-value seam vertex:
        // infinitely sharp (a disjoint value: both sharp in corners-plus1
        // and -plus2) and semi-sharp (the other value dependent on it).
        {"grid_column_halfcrease_inf", grid_obj(chart_column, "t crease 2/1/0 10 11 10\nt crease 2/1/0 11 12 10\n")},
        {"grid_column_halfcrease_semi", grid_obj(chart_column, "t crease 2/1/0 10 11 1.5\nt crease 2/1/0 11 12 1.5\n")},
        {"grid_column_halfcrease_chaikin",
         grid_obj(chart_column, "t creasemethod 0/0/1 chaikin\nt crease 2/1/0 10 11 2.5\nt crease 2/1/0 11 12 1.5\n")},
        // ... and with the seam itself semi-sharp, longer: the dependent
        // value turns smooth a step after the other.
        {"grid_column_seam_semi",
         grid_obj(chart_column, "t crease 2/1/0 7 12 2.5\nt crease 2/1/0 12 17 2.5\nt crease 2/1/0 12 11 1.5\n")},
        // A crease across the seam, unequal under Chaikin: the UV surface
        // warns (Chaikin averages the other region's edge in OpenSubdiv).
        {"grid_column_cross_chaikin",
         grid_obj(chart_column, "t creasemethod 0/0/1 chaikin\nt crease 2/1/0 11 12 1.5\nt crease 2/1/0 12 13 2.5\n")},
    };
    for (const Builtin &bi : builtin) {
        ccs_obj o;
        char err[256];
        if (ccs_obj_parse(bi.text.data(), bi.text.size(), bi.name, &o, err, sizeof err) != 0) {
            CHECK(false, "%s", err);
            continue;
        }
        run_mesh(bi.name, o);
        ccs_obj_free(&o);
    }
    // Random seams: oracle only (both boundary modes), quietly.
    {
        int before = failures, cases = 0;
        double worst = 0;
        for (unsigned seed = 1; seed <= (getenv("FVAR_SEEDS") ? unsigned(atoi(getenv("FVAR_SEEDS"))) : 60u); ++seed)
            for (int prism = 0; prism < 2; ++prism) {
                std::string text = random_obj(seed, prism != 0);
                ccs_obj o;
                char err[256];
                if (text.empty() || ccs_obj_parse(text.data(), text.size(), "random", &o, err, sizeof err) != 0) {
                    CHECK(false, "random mesh %u", seed);
                    continue;
                }
                char name[64];
                std::snprintf(name, sizeof name, "random_%s_%u", prism ? "prism" : "grid", seed);
                for (int b = 0; b < 2; ++b)
                    for (int m = 0; m < 6; ++m) {
                        worst = std::max(worst, compare(name, o, b, std::vector<int>(), Sharp(), m, 2));
                        ++cases;
                        // The same seams with random creases, both methods
                        // (level 3: semi-sharp values up to 2.5 are gone).
                        for (int method = 0; method < 2; ++method) {
                            const int warned = chaikin_warned;
                            const double w = compare(std::string(name) + " +creases", o, b, std::vector<int>(),
                                                     added_sharp(o, 0, method, seed * 2 + prism + 1), m, 3);
                            if (chaikin_warned == warned) worst = std::max(worst, w);
                            ++cases;
                        }
                    }
                ccs_obj_free(&o);
            }
        std::printf("random seams: %d cases (%d meshes x 2 boundary modes x 6 modes x no creases and random ones in "
                    "2 methods), worst |duv| %.3g%s\n",
                    cases, cases / 36, worst, failures > before ? "  FAIL" : "");
    }
    std::printf("with creases: %d cases, %lld corners compared, worst |uv_ccs - uv_osd| %.3g; %d cases warned (Chaikin "
                "over a UV region's own edges; not compared), %d of them beyond %g, worst there %.3g\n",
                crease_cases, crease_points, crease_worst, chaikin_warned, chaikin_warned_differ, tol,
                chaikin_warned_worst);
    std::printf("darts inside UV regions (OpenSubdiv's smooth limit mask there, not compared): %lld corners, "
                "ccsmooth's limit of the dart rules %.3g from it\n",
                dart_points, dart_worst);
    CHECK(drop_uv_creases || chaikin_warned > 0, "no case of Chaikin over a UV region's edges parting from OpenSubdiv's");
    for (int m = 0; m < 6; ++m)
        std::printf("mode %-14s: %lld corners compared, worst |uv_ccs - uv_osd| %.3g\n",
                    ccs_cli::uv_interpolation_name(static_cast<UvInterpolation>(m)), points_by_mode[m],
                    worst_by_mode[m]);
    // Every mode must differ from every other on some mesh, or the
    // comparison would not tell them apart.
    for (int m = 0; m < 6; ++m)
        for (int k = 0; k < 6; ++k)
            CHECK(k == m || told_apart[m][k], "no mesh tells %s from OpenSubdiv's %s",
                  ccs_cli::uv_interpolation_name(static_cast<UvInterpolation>(m)),
                  ccs_cli::uv_interpolation_name(static_cast<UvInterpolation>(k)));
    std::printf("test_osd_fvar: %s\n", failures ? "FAILED" : "ok");
    return failures ? 1 : 0;
}
