#include "tessellator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <future>
#include <limits>
#include <system_error>
#include <unordered_map>

#include <sys/resource.h>

#include "crease_sides.h"
#include "curvature.h"
#include "face_triangulation.h"
#include "ptex_topology.h"
#include "surface_sampler.h"
#include "tess_rates.h"

namespace ccs_cli {

namespace {

constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();

struct UV {
    double u, v;
};

// Linear interpolation that returns its ends exactly, so a point reached
// from two faces gets bit-identical texture coordinates.
UV lerp(UV a, UV b, int i, int n)
{
    if (i == 0) return a;
    if (i == n) return b;
    double t = static_cast<double>(i) / n;
    return {a.u + (b.u - a.u) * t, a.v + (b.v - a.v) * t};
}

// c: the values at (0,0), (1,0), (1,1), (0,1).
UV bilinear(const UV c[4], double u, double v)
{
    double w00 = (1 - u) * (1 - v), w10 = u * (1 - v), w11 = u * v, w01 = (1 - u) * v;
    return {w00 * c[0].u + w10 * c[1].u + w11 * c[2].u + w01 * c[3].u,
            w00 * c[0].v + w10 * c[1].v + w11 * c[2].v + w01 * c[3].v};
}

// Walks the ptex faces, allocating each surface point the first time a face
// reaches it (that face's (u,v) is where it will be evaluated), splitting
// points into vertices where texture coordinates differ, and triangulating.
class Builder {
public:
    Builder(const ccs_obj &obj, const PtexTopology &topo, const TessOptions &opt, TessMesh &out)
        : obj_(obj), topo_(topo), opt_(opt), out_(out) {}
    // Exact numbers of points and indices the run will make.
    void count(const std::vector<InnerRate> &inner, size_t *points, size_t *indices) const;
    // Where complete points are announced while building (may be null).
    PointEvaluator *evaluator = nullptr;
    // With TexMode::obj and a smooth UV surface: vertices are split by the
    // UV-mesh element they lie on, and their texture coordinates evaluated
    // afterwards at uv_samples (one per output vertex).
    const UvSurface *uv_surface = nullptr;
    std::vector<ccs_sample> uv_samples;
    // With interior creases: vertices are split by side along them, and
    // vertex sharp_vertices[k]'s normal evaluated at sharp_samples[k].
    const CreaseSides *crease_sides = nullptr;
    std::vector<uint32_t> sharp_vertices;
    std::vector<ccs_sample> sharp_samples;

    void run(const std::vector<InnerRate> &inner);
    bool stream_ok() const { return stream_ok_; }
    bool too_many_vertices() const { return too_many_; }

private:
    const ccs_obj &obj_;
    const PtexTopology &topo_;
    const TessOptions &opt_;
    TessMesh &out_;

    std::vector<uint32_t> vertex_point_;   // original vertex -> point
    std::vector<uint32_t> centre_point_;   // input face -> point (n-gons)
    std::vector<size_t> curve_offset_;     // curve -> its first interior slot
    std::vector<uint32_t> curve_points_;   // interior samples of all curves
    std::vector<uint32_t> point_vertex_;   // point -> first output vertex
    std::vector<uint32_t> vertex_next_;    // vertex -> next vertex of its point

    std::vector<uint32_t> local_vertex_;   // per face: local id -> vertex
    std::vector<UV> local_uv_;             // per face: local id -> (u,v)
    std::vector<uint32_t> local_tris_;
    size_t published_ = 0;
    // Streaming: triangles are gathered here and handed on in chunks.
    std::vector<uint32_t> chunk_;
    size_t chunk_first_ = 0;
    bool stream_ok_ = true;
    void flush_chunk();

    int face_ = 0;  // ptex face being processed
    int base_ = 0;  // its input face

    uint32_t new_point(double u, double v);  // on a side: explicit (u,v)
    uint32_t new_inner_point();              // next of the inner grid
    uint32_t curve_point(int c, int i, double u, double v);
    UV corner_tex_at(int corner) const;
    UV corner_tex(int vertex) const;
    UV centre_tex() const;
    UV curve_tex(int c, int i) const;
    uint32_t vertex(uint32_t point, UV uv);
    uint64_t uv_vertex_key(int vertex) const;
    uint64_t curve_key(int c, int i) const;
    uint32_t keyed_vertex(uint32_t point, uint64_t key, double u, double v);
    std::vector<uint64_t> vertex_key_;     // vertex -> its UV-mesh element
    // Crease sides: a vertex made as above is the first side's; the others'
    // copies are numbered down from kTop while faces are made (the vertex
    // count is known only at the end) and renumbered after the rest.
    static constexpr uint32_t kTop = kNone - 1;
    struct SideVertex {
        uint32_t vertex, side, next;
    };
    std::vector<SideVertex> side_vertices_;
    std::unordered_map<uint32_t, uint32_t> side_head_;  // vertex -> first entry
    std::vector<uint32_t> copy_of_;                     // copy k -> its vertex
    bool too_many_ = false;
    uint32_t side_of(int c, int i) const;
    uint32_t side_vertex(uint32_t x, uint32_t side, double u, double v);
    void number_copies();
    void process_face(const PtexFace &pf, const int r[4], int nu, int nv, FaceVertices &fv);
};

uint32_t Builder::new_point(double u, double v)
{
    out_.explicit_uv.push_back(u);
    out_.explicit_uv.push_back(v);
    ++out_.blocks.back().explicit_count;
    if (opt_.tex != TexMode::none) point_vertex_.push_back(kNone);
    return static_cast<uint32_t>(out_.point_count++);
}

uint32_t Builder::new_inner_point()
{
    if (opt_.tex != TexMode::none) point_vertex_.push_back(kNone);
    return static_cast<uint32_t>(out_.point_count++);
}

// Point of sample i of curve c, created at (u, v) of the current face.
uint32_t Builder::curve_point(int c, int i, double u, double v)
{
    const Curve &cv = topo_.curves[static_cast<size_t>(c)];
    uint32_t *slot;
    if (i == 0) {
        if (cv.start_vertex < 0) {
            const Curve &sc = topo_.curves[static_cast<size_t>(cv.start_curve)];
            return curve_point(cv.start_curve, sc.rate / 2, u, v);
        }
        slot = &vertex_point_[static_cast<size_t>(cv.start_vertex)];
    } else if (i == cv.rate) {
        slot = cv.end_vertex >= 0 ? &vertex_point_[static_cast<size_t>(cv.end_vertex)]
                                  : &centre_point_[static_cast<size_t>(cv.face)];
    } else {
        slot = &curve_points_[curve_offset_[static_cast<size_t>(c)] + static_cast<size_t>(i - 1)];
    }
    if (*slot == kNone) *slot = new_point(u, v);
    return *slot;
}

UV Builder::corner_tex_at(int corner) const
{
    int t = obj_.face_texcoords ? obj_.face_texcoords[corner] : -1;
    if (t < 0) return {0.0, 0.0};
    return {obj_.texcoords[2 * t], obj_.texcoords[2 * t + 1]};
}

UV Builder::corner_tex(int vertex) const
{
    int at = topo_.face_corner_offset[static_cast<size_t>(base_)];
    int n = obj_.face_sizes[base_];
    for (int k = 0; k < n; ++k)
        if (obj_.face_vertices[at + k] == vertex) return corner_tex_at(at + k);
    return {0.0, 0.0};
}

UV Builder::centre_tex() const
{
    int at = topo_.face_corner_offset[static_cast<size_t>(base_)];
    int n = obj_.face_sizes[base_];
    UV s = {0.0, 0.0};
    for (int k = 0; k < n; ++k) {
        UV t = corner_tex_at(at + k);
        s.u += t.u;
        s.v += t.v;
    }
    return {s.u / n, s.v / n};
}

// Texture coordinates of sample i of curve c in the current base face,
// computed the same way from every face that reaches it.
UV Builder::curve_tex(int c, int i) const
{
    const Curve &cv = topo_.curves[static_cast<size_t>(c)];
    if (cv.start_vertex >= 0)
        return lerp(corner_tex(cv.start_vertex), corner_tex(cv.end_vertex), i, cv.rate);
    const Curve &sc = topo_.curves[static_cast<size_t>(cv.start_curve)];
    return lerp(curve_tex(cv.start_curve, sc.rate / 2), centre_tex(), i, cv.rate);
}

// Output vertex of a point with texture coordinates uv: an existing vertex
// of the point with bit-identical coordinates, else a new one (a seam).
uint32_t Builder::vertex(uint32_t point, UV uv)
{
    if (opt_.tex == TexMode::none) return point;
    // glTF puts the texture origin top-left, OBJ bottom-left.
    float tu = static_cast<float>(uv.u);
    float tv = static_cast<float>(opt_.tex == TexMode::obj ? 1.0 - uv.v : uv.v);
    for (uint32_t x = point_vertex_[point]; x != kNone; x = vertex_next_[x]) {
        const float *t = &out_.texcoord[2 * static_cast<size_t>(x)];
        if (std::memcmp(&t[0], &tu, sizeof tu) == 0 && std::memcmp(&t[1], &tv, sizeof tv) == 0)
            return x;
    }
    uint32_t x = static_cast<uint32_t>(out_.vertex_point.size());
    out_.vertex_point.push_back(point);
    out_.texcoord.push_back(tu);
    out_.texcoord.push_back(tv);
    vertex_next_.push_back(point_vertex_[point]);
    point_vertex_[point] = x;
    return x;
}

// The UV-mesh vertex (+1) at a control vertex of the current base face.
uint64_t Builder::uv_vertex_key(int vertex) const
{
    int at = topo_.face_corner_offset[static_cast<size_t>(base_)];
    int n = obj_.face_sizes[base_];
    for (int k = 0; k < n; ++k)
        if (obj_.face_vertices[at + k] == vertex)
            return static_cast<uint64_t>(uv_surface->corner_uv_vertex()[static_cast<size_t>(at + k)]) + 1;
    return 0;
}

// What a sample of curve c lies on in the UV mesh, seen from the current
// base face: a UV vertex, a UV edge (its two UV vertices), or the face's
// inside (0). Faces that share it share its texture coordinates.
uint64_t Builder::curve_key(int c, int i) const
{
    const Curve &cv = topo_.curves[static_cast<size_t>(c)];
    if (cv.start_vertex >= 0) {
        uint64_t a = uv_vertex_key(cv.start_vertex), b = uv_vertex_key(cv.end_vertex);
        if (i == 0) return a;
        if (i == cv.rate) return b;
        return (std::min(a, b) << 32) | std::max(a, b);
    }
    if (i == 0) return curve_key(cv.start_curve, topo_.curves[static_cast<size_t>(cv.start_curve)].rate / 2);
    return 0;
}

// Output vertex of a point on UV-mesh element `key`, sampled at (u, v) of
// the current ptex face when new.
uint32_t Builder::keyed_vertex(uint32_t point, uint64_t key, double u, double v)
{
    for (uint32_t x = point_vertex_[point]; x != kNone; x = vertex_next_[x])
        if (vertex_key_[x] == key) return x;
    uint32_t x = static_cast<uint32_t>(out_.vertex_point.size());
    out_.vertex_point.push_back(point);
    vertex_key_.push_back(key);
    uv_samples.push_back({face_, u, v});
    vertex_next_.push_back(point_vertex_[point]);
    point_vertex_[point] = x;
    return x;
}

// The crease side of sample i of curve c seen from the current base face:
// the face along a creased edge, its sector at a split control vertex;
// kNone where the point is not split.
uint32_t Builder::side_of(int c, int i) const
{
    const Curve &cv = topo_.curves[static_cast<size_t>(c)];
    if (cv.start_vertex < 0) {
        if (i != 0) return kNone;
        const int sc = cv.start_curve;
        return side_of(sc, topo_.curves[static_cast<size_t>(sc)].rate / 2);
    }
    if (i == 0 || i == cv.rate) {
        const int v = i == 0 ? cv.start_vertex : cv.end_vertex;
        return crease_sides->vertex_split(v) ? crease_sides->sector(base_, v) : kNone;
    }
    return crease_sides->curve_split(c) ? static_cast<uint32_t>(base_) : kNone;
}

// Vertex x as seen from `side`, whose normal is N at (u, v) of the current
// ptex face.
uint32_t Builder::side_vertex(uint32_t x, uint32_t side, double u, double v)
{
    auto head = side_head_.emplace(x, static_cast<uint32_t>(side_vertices_.size()));
    uint32_t y = x;
    if (!head.second) {
        for (uint32_t e = head.first->second; e != kNone; e = side_vertices_[e].next)
            if (side_vertices_[e].side == side) return side_vertices_[e].vertex;
        y = kTop - static_cast<uint32_t>(copy_of_.size());
        copy_of_.push_back(x);
        side_vertices_.push_back({y, side, head.first->second});
        head.first->second = static_cast<uint32_t>(side_vertices_.size() - 1);
    } else {
        side_vertices_.push_back({y, side, kNone});
    }
    sharp_vertices.push_back(y);
    sharp_samples.push_back({face_, u, v});
    return y;
}

// Copies become vertices V.. (V the count without them), keeping their
// vertex's point and texture coordinates.
void Builder::number_copies()
{
    const size_t V = out_.vertex_point.size(), E = copy_of_.size();
    if (E == 0) return;
    if (V + E >= kTop - E) {
        too_many_ = true;
        return;
    }
    auto id = [&](uint32_t x) { return x > kTop - E ? static_cast<uint32_t>(V + (kTop - x)) : x; };
    for (uint32_t x : copy_of_) {
        out_.vertex_point.push_back(out_.vertex_point[x]);
        if (!out_.texcoord.empty()) {
            out_.texcoord.push_back(out_.texcoord[2 * static_cast<size_t>(x)]);
            out_.texcoord.push_back(out_.texcoord[2 * static_cast<size_t>(x) + 1]);
        }
        if (uv_surface) uv_samples.push_back(uv_samples[x]);
    }
    for (uint32_t &i : out_.indices) i = id(i);
    for (uint32_t &x : sharp_vertices) x = id(x);
}

void Builder::process_face(const PtexFace &pf, const int r[4], int nu, int nv, FaceVertices &fv)
{
    UV ctex[4] = {{0, 0}, {0, 0}, {0, 0}, {0, 0}};
    const bool keyed = uv_surface != nullptr;
    if (opt_.tex == TexMode::obj && !keyed) {
        // (0,0) and (1,0) end side 0, (0,1) and (1,1) end side 2.
        int first, last;
        topo_.side_range(pf.side[0], &first, &last);
        ctex[0] = curve_tex(pf.side[0].curve, first);
        ctex[1] = curve_tex(pf.side[0].curve, last);
        topo_.side_range(pf.side[2], &first, &last);
        ctex[3] = curve_tex(pf.side[2].curve, first);
        ctex[2] = curve_tex(pf.side[2].curve, last);
    }
    // When triangles record their (u,v), the face's vertices get local ids
    // (0, 1, ...): local_vertex_ maps them to output vertices, local_uv_
    // holds their (u,v) in this face. Otherwise fv holds output vertices.
    const bool local = opt_.record_triangle_uv;
    local_vertex_.clear();
    local_uv_.clear();
    PointBlock blk;
    blk.face = face_;
    blk.first = static_cast<uint32_t>(out_.point_count);
    blk.explicit_first = static_cast<uint32_t>(out_.explicit_uv.size() / 2);
    blk.nu = nu;
    blk.nv = nv;
    out_.blocks.push_back(blk);
    auto add_local = [&](uint32_t vtx, double u, double v) {
        if (!local) return vtx;
        local_vertex_.push_back(vtx);
        local_uv_.push_back({u, v});
        return static_cast<uint32_t>(local_vertex_.size() - 1);
    };
    for (int k = 0; k < 4; ++k) {
        const PtexSide &s = pf.side[k];
        int first, last;
        topo_.side_range(s, &first, &last);
        const int step = last >= first ? 1 : -1;
        fv.side[k].resize(static_cast<size_t>(r[k] + 1));
        for (int j = 0; j <= r[k]; ++j) {
            double t = j == r[k] ? 1.0 : static_cast<double>(j) / r[k];
            double u = (k == 0 || k == 2) ? t : (k == 1 ? 1.0 : 0.0);
            double v = (k == 1 || k == 3) ? t : (k == 2 ? 1.0 : 0.0);
            int i = first + step * j;
            uint32_t p = curve_point(s.curve, i, u, v), x;
            if (keyed) {
                x = keyed_vertex(p, curve_key(s.curve, i), u, v);
            } else {
                UV uv = {u, v};
                if (opt_.tex == TexMode::obj) uv = curve_tex(s.curve, i);
                x = vertex(p, uv);
            }
            if (crease_sides) {
                const uint32_t side = side_of(s.curve, i);
                if (side != kNone) x = side_vertex(x, side, u, v);
            }
            fv.side[k][static_cast<size_t>(j)] = add_local(x, u, v);
        }
    }
    fv.nu = nu;
    fv.nv = nv;
    fv.inner.clear();
    if (opt_.tex == TexMode::none && !local) {
        // Points are vertices and the inner grid is numbered in order.
        const size_t count = static_cast<size_t>(nu - 1) * static_cast<size_t>(nv - 1);
        const uint32_t p0 = static_cast<uint32_t>(out_.point_count);
        out_.point_count += count;
        fv.inner.resize(count);
        for (size_t q = 0; q < count; ++q) fv.inner[q] = p0 + static_cast<uint32_t>(q);
    } else
    for (int j = 1; j < nv; ++j)
        for (int i = 1; i < nu; ++i) {
            double u = static_cast<double>(i) / nu, v = static_cast<double>(j) / nv;
            uint32_t p = new_inner_point();
            if (keyed) {
                fv.inner.push_back(add_local(keyed_vertex(p, 0, u, v), u, v));
                continue;
            }
            UV uv = {u, v};
            if (opt_.tex == TexMode::obj) uv = bilinear(ctex, u, v);
            fv.inner.push_back(add_local(vertex(p, uv), u, v));
        }
    if (!local) {
        if (out_.streamed) {
            triangulate_face(fv, chunk_);
            if (chunk_.size() >= (size_t(1) << 18)) flush_chunk();
        } else {
            triangulate_face(fv, out_.indices);
        }
        return;
    }
    local_tris_.clear();
    triangulate_face(fv, local_tris_);
    for (uint32_t l : local_tris_) out_.indices.push_back(local_vertex_[l]);
    {
        for (size_t t = 0; t < local_tris_.size(); t += 3) {
            out_.triangle_face.push_back(face_);
            for (int c = 0; c < 3; ++c) {
                const UV &uv = local_uv_[local_tris_[t + static_cast<size_t>(c)]];
                out_.triangle_uv.push_back(uv.u);
                out_.triangle_uv.push_back(uv.v);
            }
        }
    }
}

void Builder::count(const std::vector<InnerRate> &inner, size_t *points, size_t *indices) const
{
    // Points: every input vertex in a face, every n-gon centre, the inner
    // samples of every curve, every face's inner grid.
    std::vector<char> used(static_cast<size_t>(obj_.vertex_count), 0);
    size_t p = 0, t = 0;
    for (int f = 0, at = 0; f < obj_.face_count; at += obj_.face_sizes[f], ++f) {
        for (int k = 0; k < obj_.face_sizes[f]; ++k) {
            char &u = used[static_cast<size_t>(obj_.face_vertices[at + k])];
            p += u == 0;
            u = 1;
        }
        p += obj_.face_sizes[f] != 4;
    }
    for (const Curve &c : topo_.curves) p += static_cast<size_t>(c.rate - 1);
    // Triangles: a grid has two per cell; otherwise the inner cells and a
    // zipper per side (r outer and n - 2 inner segments, a triangle each).
    for (size_t q = 0; q < topo_.faces.size(); ++q) {
        int r[4];
        for (int k = 0; k < 4; ++k) r[k] = topo_.side_rate(topo_.faces[q].side[k]);
        size_t nu = static_cast<size_t>(inner[q].nu), nv = static_cast<size_t>(inner[q].nv);
        if (face_is_grid(r[0], r[1], r[2], r[3], inner[q].nu, inner[q].nv)) {
            p += (nu - 1) * (nv - 1);
            t += 2 * nu * nv;
            continue;
        }
        nu = std::max<size_t>(nu, 2);
        nv = std::max<size_t>(nv, 2);
        p += (nu - 1) * (nv - 1);
        t += 2 * (nu - 2) * (nv - 2);
        t += static_cast<size_t>(r[0] + r[2]) + 2 * (nu - 2) + static_cast<size_t>(r[1] + r[3]) + 2 * (nv - 2);
    }
    *points = p;
    *indices = 3 * t;
}

void Builder::flush_chunk()
{
    if (chunk_.empty()) return;
    stream_ok_ = stream_ok_ && opt_.sink->indices(chunk_first_, chunk_.data(), chunk_.size());
    chunk_first_ += chunk_.size();
    chunk_.clear();
}

void Builder::run(const std::vector<InnerRate> &inner)
{
    // Upper bounds (points on shared sides counted once per face; a ring
    // stitched to the inner grid has at most a triangle per segment on either
    // side): reserving touches no memory, and the arrays never move.
    size_t points_bound = 0, indices_bound = 0, points_min = 0;
    for (size_t p = 0; p < topo_.faces.size(); ++p) {
        size_t nu = static_cast<size_t>(std::max(inner[p].nu, 2)), nv = static_cast<size_t>(std::max(inner[p].nv, 2));
        size_t sides = 0;
        int r[4];
        for (int k = 0; k < 4; ++k) sides += static_cast<size_t>(r[k] = topo_.side_rate(topo_.faces[p].side[k]));
        points_bound += (nu - 1) * (nv - 1) + sides + 4;
        indices_bound += 3 * (2 * nu * nv + sides + 2 * (nu + nv));
        // Inner grid points are the face's own.
        if (face_is_grid(r[0], r[1], r[2], r[3], inner[p].nu, inner[p].nv))
            points_min += static_cast<size_t>(inner[p].nu - 1) * static_cast<size_t>(inner[p].nv - 1);
        else
            points_min += (nu - 1) * (nv - 1);
    }
    (void)points_min;
    // Evaluation threads read blocks and explicit_uv while they grow: they
    // must never move (one block per ptex face; a face's explicit points lie
    // on its four sides).
    out_.blocks.reserve(topo_.faces.size());
    {
        size_t explicit_bound = 0;
        for (size_t p = 0; p < topo_.faces.size(); ++p)
            for (int k = 0; k < 4; ++k) explicit_bound += static_cast<size_t>(topo_.side_rate(topo_.faces[p].side[k])) + 1;
        out_.explicit_uv.reserve(2 * explicit_bound);
    }
    if (out_.streamed) chunk_.reserve(size_t(1) << 19);
    else out_.indices.reserve(indices_bound);
    if (opt_.tex != TexMode::none) point_vertex_.reserve(points_bound);
    vertex_point_.assign(static_cast<size_t>(obj_.vertex_count), kNone);
    centre_point_.assign(static_cast<size_t>(obj_.face_count), kNone);
    curve_offset_.resize(topo_.curves.size());
    size_t slots = 0;
    for (size_t c = 0; c < topo_.curves.size(); ++c) {
        curve_offset_[c] = slots;
        slots += static_cast<size_t>(topo_.curves[c].rate - 1);
    }
    curve_points_.assign(slots, kNone);

    FaceVertices fv;
    for (size_t p = 0; p < topo_.faces.size(); ++p) {
        const PtexFace &pf = topo_.faces[p];
        face_ = static_cast<int>(p);
        base_ = pf.base_face;
        int r[4];
        for (int k = 0; k < 4; ++k) r[k] = topo_.side_rate(pf.side[k]);
        int nu = inner[p].nu, nv = inner[p].nv;
        if (!face_is_grid(r[0], r[1], r[2], r[3], nu, nv)) {
            nu = std::max(nu, 2);
            nv = std::max(nv, 2);
        }
        process_face(pf, r, nu, nv, fv);
        if (opt_.record_face_ranges && !out_.streamed) {
            out_.ptex_base_face.push_back(base_);
            out_.ptex_index_end.push_back(out_.indices.size());
        }
        if (evaluator && out_.point_count >= published_ + 4096) {
            if (evaluator->failed()) return;  // its error is the one to report
            published_ = out_.point_count;
            evaluator->publish(out_.point_count, out_.blocks.size());
        }
    }
    if (out_.streamed) {
        flush_chunk();
        out_.index_count = chunk_first_;
        std::vector<uint32_t>().swap(chunk_);
        return;
    }
    out_.index_count = out_.indices.size();
    if (opt_.tex == TexMode::none) {
        out_.vertex_point.resize(out_.point_count);
        for (size_t i = 0; i < out_.vertex_point.size(); ++i)
            out_.vertex_point[i] = static_cast<uint32_t>(i);
    }
    number_copies();
}

// TEXCOORD_0 of every output vertex from the UV surface at its sample (v
// flipped to glTF's top-left origin), on up to `threads` threads.
bool evaluate_texcoords(const UvSurface &uvs, const std::vector<ccs_sample> &samples, int threads, TessMesh &out,
                        std::string &err)
{
    const size_t n = samples.size();
    out.texcoord.assign(2 * n, 0.0f);
    const int T = std::max(1, std::min(eval_threads(threads, n), static_cast<int>(n / 4096 + 1)));
    std::vector<std::string> errs(static_cast<size_t>(T));
    std::vector<char> ok(static_cast<size_t>(T), 1);
    auto work = [&](int t) {
        const size_t lo = n * static_cast<size_t>(t) / static_cast<size_t>(T);
        const size_t hi = n * static_cast<size_t>(t + 1) / static_cast<size_t>(T);
        std::vector<double> uv(2 * 4096);
        for (size_t first = lo; first < hi; first += 4096) {
            const size_t m = std::min<size_t>(4096, hi - first);
            if (!uvs.evaluate(samples.data() + first, m, uv.data(), errs[static_cast<size_t>(t)])) {
                ok[static_cast<size_t>(t)] = 0;
                return;
            }
            for (size_t i = 0; i < m; ++i) {
                out.texcoord[2 * (first + i)] = static_cast<float>(uv[2 * i]);
                out.texcoord[2 * (first + i) + 1] = static_cast<float>(1.0 - uv[2 * i + 1]);
            }
        }
    };
    std::vector<std::future<void>> running;
    for (int t = 1; t < T; ++t) {
        try {
            running.push_back(std::async(std::launch::async, work, t));
        } catch (const std::system_error &) {
            work(t);
        }
    }
    work(0);
    for (auto &f : running) f.get();
    for (int t = 0; t < T; ++t)
        if (!ok[static_cast<size_t>(t)]) {
            err = errs[static_cast<size_t>(t)];
            return false;
        }
    return true;
}

// Vertices of one point on different UV-mesh vertices whose texture
// coordinates are equal (a vt shared by two fans that touch at a point,
// both sharp) become one: vertices are split only where TEXCOORD_0
// differs.
void merge_equal_texcoords(TessMesh &out)
{
    const size_t V = out.vertex_point.size();
    std::vector<uint32_t> first(out.point_count, kNone), remap(V);
    bool any = false;
    std::vector<uint32_t> chain(V, kNone);  // vertex -> next kept vertex of its point
    for (size_t x = 0; x < V; ++x) {
        const uint32_t p = out.vertex_point[x];
        remap[x] = static_cast<uint32_t>(x);
        for (uint32_t y = first[p]; y != kNone; y = chain[y])
            if (std::memcmp(&out.texcoord[2 * y], &out.texcoord[2 * x], 2 * sizeof(float)) == 0 &&
                (out.vertex_normal.empty() ||
                 std::memcmp(&out.vertex_normal[3 * y], &out.vertex_normal[3 * x], 3 * sizeof(float)) == 0)) {
                remap[x] = y;
                any = true;
                break;
            }
        if (remap[x] == x) {
            chain[x] = first[p];
            first[p] = static_cast<uint32_t>(x);
        }
    }
    if (!any) return;
    std::vector<uint32_t> id(V);
    size_t kept = 0;
    for (size_t x = 0; x < V; ++x) {
        if (remap[x] != x) continue;
        id[x] = static_cast<uint32_t>(kept);
        out.vertex_point[kept] = out.vertex_point[x];
        out.texcoord[2 * kept] = out.texcoord[2 * x];
        out.texcoord[2 * kept + 1] = out.texcoord[2 * x + 1];
        if (!out.vertex_normal.empty())
            for (size_t c = 0; c < 3; ++c) out.vertex_normal[3 * kept + c] = out.vertex_normal[3 * x + c];
        ++kept;
    }
    for (size_t x = 0; x < V; ++x) id[x] = id[remap[x]];
    out.vertex_point.resize(kept);
    out.texcoord.resize(2 * kept);
    if (!out.vertex_normal.empty()) out.vertex_normal.resize(3 * kept);
    for (uint32_t &i : out.indices) i = id[i];
}

// Every vertex's normal: its point's, except for the crease sides' vertices,
// which take N at their own face's sample.
bool evaluate_side_normals(const ccs_surface *surface, const std::vector<uint32_t> &vertices,
                           const std::vector<ccs_sample> &samples, TessMesh &out, std::string &err)
{
    const size_t V = out.vertex_point.size(), n = samples.size();
    out.vertex_normal.resize(3 * V);
    for (size_t x = 0; x < V; ++x)
        std::memcpy(&out.vertex_normal[3 * x], &out.normal[3 * static_cast<size_t>(out.vertex_point[x])],
                    3 * sizeof(float));
    std::vector<double> P(3 * n), N(3 * n);
    ccs_outputs o;
    std::memset(&o, 0, sizeof o);
    o.P = P.data();
    o.N = N.data();
    ccs_error e;
    std::memset(&e, 0, sizeof e);
    ccs_status st = ccs_surface_evaluate(surface, samples.data(), n, &o, &e);
    if (!CCS_SUCCEEDED(st)) {
        err = std::string("evaluating crease-side normals: ") + ccs_status_string(st);
        return false;
    }
    for (size_t k = 0; k < n; ++k)
        for (size_t c = 0; c < 3; ++c)
            out.vertex_normal[3 * static_cast<size_t>(vertices[k]) + c] = static_cast<float>(N[3 * k + c]);
    return true;
}

}  // namespace

ccs_sample TessMesh::sample(size_t i) const
{
    ccs_sample s;
    expand_samples(i, 1, &s);
    return s;
}

void TessMesh::expand_samples(size_t first, size_t count, ccs_sample *out) const
{
    expand_samples(first, count, out, blocks.size());
}

void TessMesh::expand_samples(size_t first, size_t count, ccs_sample *out, size_t nblocks) const
{
    if (count == 0) return;
    // The block holding `first`: the last one starting at or before it.
    const PointBlock *bl = blocks.data();
    const double *xuv = explicit_uv.data();
    size_t b = static_cast<size_t>(
        std::upper_bound(bl, bl + nblocks, first,
                         [](size_t x, const PointBlock &blk) { return x < blk.first; }) -
        bl) - 1;
    size_t k = first - bl[b].first;
    for (size_t done = 0; done < count;) {
        const PointBlock &blk = bl[b];
        const size_t inner = static_cast<size_t>(blk.nu - 1) * static_cast<size_t>(blk.nv - 1);
        const size_t size = blk.explicit_count + inner;
        for (; k < blk.explicit_count && done < count; ++k, ++done) {
            out[done].face = blk.face;
            out[done].u = xuv[2 * (blk.explicit_first + k)];
            out[done].v = xuv[2 * (blk.explicit_first + k) + 1];
        }
        if (k < size && done < count) {
            const size_t g = k - blk.explicit_count, w = static_cast<size_t>(blk.nu - 1);
            int i = static_cast<int>(g % w) + 1, j = static_cast<int>(g / w) + 1;
            for (; k < size && done < count; ++k, ++done) {
                out[done].face = blk.face;
                out[done].u = static_cast<double>(i) / blk.nu;
                out[done].v = static_cast<double>(j) / blk.nv;
                if (++i == blk.nu) {
                    i = 1;
                    ++j;
                }
            }
        }
        ++b;
        k = 0;
    }
}

std::vector<ccs_sample> TessMesh::samples() const
{
    std::vector<ccs_sample> s(point_count);
    expand_samples(0, point_count, s.data());
    return s;
}

double process_cpu_seconds()
{
    struct rusage ru;
    if (getrusage(RUSAGE_SELF, &ru) != 0) return 0;
    return static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

SurfaceFuture ready_surface(const ccs_surface *surface)
{
    std::promise<const ccs_surface *> p;
    p.set_value(surface);
    return p.get_future().share();
}

bool surface_usable(const ccs_surface *surface, int ptex_faces, std::string &err)
{
    if (!surface) {
        err = "the surface could not be built";
        return false;
    }
    if (ccs_surface_ptex_face_count(surface) != ptex_faces) {
        err = "the surface has " + std::to_string(ccs_surface_ptex_face_count(surface)) + " ptex faces, the mesh " +
              std::to_string(ptex_faces);
        return false;
    }
    return true;
}

bool tessellate(const ccs_obj &obj, const ccs_surface *surface, const TessOptions &opt,
                TessMesh &out, std::string &err)
{
    return tessellate(obj, ready_surface(surface), opt, out, err);
}

bool tessellate(const ccs_obj &obj, const SurfaceFuture &surface, const TessOptions &opt,
                TessMesh &out, std::string &err)
{
    out = TessMesh();
    using clock = std::chrono::steady_clock;
    auto since = [](clock::time_point t) { return std::chrono::duration<double>(clock::now() - t).count(); };
    clock::time_point t0 = clock::now();
    double c0 = process_cpu_seconds();
    // Face-varying UVs: the UV mesh's surface (bilinear needs none), built
    // meanwhile on a thread of its own.
    UvSurface uvs;
    std::string uv_warning;
    std::future<void> uv_build;
    struct Join {
        std::future<void> &f;
        ~Join() { if (f.valid()) f.wait(); }
    } join_uv_build{uv_build};
    if (opt.tex == TexMode::obj && obj.face_texcoords && opt.uv_interpolation != UvInterpolation::all) {
        auto build_uv = [&uvs, &uv_warning, &obj, &opt]() {
            static const std::vector<int> no_corners;
            // The UVs follow the mesh's creases as the positions do.
            UvCreases creases;
            if (opt.tags) creases = uv_creases(*opt.tags);
            uvs.build(obj, opt.uv_interpolation, opt.tags ? opt.tags->boundary : ccs_boundary_edge_and_corner,
                      opt.tags ? opt.tags->corners : no_corners, uv_warning, opt.tags ? &creases : nullptr);
        };
        if (opt.threads != 1) {
            try {
                uv_build = std::async(std::launch::async, build_uv);
            } catch (const std::system_error &) {
            }
        }
        if (!uv_build.valid()) build_uv();
    }
    PtexTopology topo;
    if (!topo.build(obj, err)) return false;
    out.ptex_faces = static_cast<int>(topo.faces.size());
    CreaseSides sides;
    // Only infinitely sharp creases make the surface C0 (semi-sharp ones
    // are smooth in the limit).
    const bool creased = opt.tags && sides.build(obj, topo, infinite_crease_vertices(*opt.tags));

    std::vector<InnerRate> inner;
    if (opt.tolerance > 0) {
        // Adaptive rates measure the surface.
        const ccs_surface *s = surface.get();
        if (!surface_usable(s, out.ptex_faces, err)) return false;
        if (!assign_adaptive_rates(topo, s, opt.tolerance, opt.max_rate, opt.threads, inner,
                                   &out.rate_capped_sides, opt.progress, err))
            return false;
    } else {
        if (!assign_uniform_rates(topo, opt.level, inner, err)) return false;
    }
    // Size check before allocating: points and indices must fit uint32.
    double approx_points = 0, tris = 0;
    for (size_t p = 0; p < topo.faces.size(); ++p) {
        double nu = std::max(inner[p].nu, 2), nv = std::max(inner[p].nv, 2);
        approx_points += (nu + 1) * (nv + 1);
        tris += 2 * nu * nv + 4 * (nu + nv);
    }
    if (approx_points > 4.0e9 || tris * 3 > 4.0e9) {
        err = "the tessellation would have about " + std::to_string(static_cast<long long>(approx_points)) +
              " vertices, too many for 32-bit indices (lower --level or raise --tolerance)";
        return false;
    }

    out.seconds_rates = since(t0);
    out.cpu_rates = process_cpu_seconds() - c0;
    t0 = clock::now();
    c0 = process_cpu_seconds();
    Builder b(obj, topo, opt, out);
    if (uv_build.valid()) uv_build.get();
    out.uv_warning = uv_warning;
    if (uvs.smooth()) b.uv_surface = &uvs;
    if (creased) b.crease_sides = &sides;
    size_t points = 0, indices = 0;
    b.count(inner, &points, &indices);
    // Creased meshes are not streamed: their vertices are not the points,
    // and the side copies are numbered only once every face is made.
    out.streamed = opt.sink && opt.tex == TexMode::none && !opt.curvature && !opt.record_triangle_uv &&
                   !creased && opt.sink->accept(points, indices);
    SampleRequest req;
    req.curvature = opt.curvature;
    req.threads = opt.threads;
    if (out.streamed) req.sink = opt.sink;
    // The points are evaluated while they are made.
    PointEvaluator ev(surface, out.ptex_faces, req, out, points, opt.progress);
    b.evaluator = &ev;
    ev.start();
    b.run(inner);
    out.seconds_build = since(t0);
    out.cpu_build = process_cpu_seconds() - c0;
    if (ev.failed()) return ev.finish(err);  // the builder stopped early
    if (out.point_count != points || out.index_count != indices) {
        err = "internal error: made " + std::to_string(out.point_count) + " points and " +
              std::to_string(out.index_count) + " indices, counted " + std::to_string(points) + " and " +
              std::to_string(indices);
        return false;
    }
    if (!b.stream_ok()) {
        err = "writing the output failed";
        return false;
    }
    if (b.too_many_vertices()) {
        err = "the tessellation has too many vertices along creases for 32-bit indices (lower --level or "
              "raise --tolerance)";
        return false;
    }
    t0 = clock::now();
    c0 = process_cpu_seconds();
    if (!ev.finish(err)) return false;
    if (creased && !evaluate_side_normals(surface.get(), b.sharp_vertices, b.sharp_samples, out, err)) return false;
    if (b.uv_surface) {
        if (!evaluate_texcoords(uvs, b.uv_samples, opt.threads, out, err)) return false;
        merge_equal_texcoords(out);
    }
    out.seconds_evaluate = since(t0);
    out.cpu_evaluate = process_cpu_seconds() - c0;
    return true;
}

}  // namespace ccs_cli
