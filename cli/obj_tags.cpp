#include "obj_tags.h"

#include <algorithm>
#include <cstdint>
#include <unordered_map>

namespace ccs_cli {

const char *boundary_name(int mode)
{
    return mode == ccs_boundary_edge_only ? "edge-only" : "edge-and-corner";
}

namespace {

// OpenSubdiv's values of `t interpolateboundary` (regression shapes,
// far_utils.h): 0 none, 1 edge-and-corner, 2 edge-only.
std::string tag_value_name(int v)
{
    if (v == 1) return "1 (edge-and-corner)";
    if (v == 2) return "2 (edge-only)";
    if (v == 0) return "0 (none, not supported)";
    return std::to_string(v) + " (not a boundary interpolation)";
}

// "1 corner tag vertex has" / "3 corner tag vertices have".
std::string corner_count_phrase(int n)
{
    return std::to_string(n) + (n == 1 ? " corner tag vertex has" : " corner tag vertices have");
}

uint64_t edge_key(int a, int b)
{
    const uint32_t lo = static_cast<uint32_t>(std::min(a, b)), hi = static_cast<uint32_t>(std::max(a, b));
    return (static_cast<uint64_t>(hi) << 32) | lo;
}

// `t crease` as OpenSubdiv reads it (Far's TopologyDescriptor and the
// regression harness).
void plan_creases(const ccs_obj &obj, const std::string &path, TagPlan &p)
{
    p.crease_method = obj.crease_method == 1 ? ccs_crease_chaikin : ccs_crease_uniform;
    p.crease_method_source =
        obj.crease_method >= 0 ? "t creasemethod at " + path + ":" + std::to_string(obj.crease_method_line) : "default";
    if (obj.crease_count == 0) return;

    // Edge -> its entry (-1: not an edge of the mesh).
    std::unordered_map<uint64_t, int> entry;
    for (int f = 0, at = 0; f < obj.face_count; at += obj.face_sizes[f], ++f)
        for (int k = 0, n = obj.face_sizes[f]; k < n; ++k)
            entry.emplace(edge_key(obj.face_vertices[at + k], obj.face_vertices[at + (k + 1) % n]), -1);
    std::vector<double> sharp;  // per entry, as the last tag says
    int first_not_edge = -1;
    p.crease_pairs = obj.crease_count;
    for (int i = 0; i < obj.crease_count; ++i) {
        const int a = obj.crease_vertices[2 * i], b = obj.crease_vertices[2 * i + 1];
        auto it = a == b ? entry.end() : entry.find(edge_key(a, b));
        if (it == entry.end()) {
            if (p.crease_not_edges++ == 0) first_not_edge = i;
            continue;
        }
        const double s = std::max(0.0, obj.crease_sharpness[i]);
        if (it->second >= 0) {
            ++p.crease_repeated;
            sharp[static_cast<size_t>(it->second)] = s;
            p.crease_lines[static_cast<size_t>(it->second)] = obj.crease_lines[i];
            continue;
        }
        it->second = static_cast<int>(sharp.size());
        sharp.push_back(s);
        p.crease_vertices.push_back(a);
        p.crease_vertices.push_back(b);
        p.crease_lines.push_back(obj.crease_lines[i]);
    }
    if (first_not_edge >= 0) {
        const int i = first_not_edge;
        std::string w = path + ":" + std::to_string(obj.crease_lines[i]) + ": warning: crease tag pair (" +
                        std::to_string(obj.crease_vertices[2 * i]) + ", " +
                        std::to_string(obj.crease_vertices[2 * i + 1]) + ") is not an edge of the mesh: ignored";
        if (p.crease_not_edges > 1)
            w += " (and " + std::to_string(p.crease_not_edges - 1) + " more such pairs)";
        p.warnings += w + "\n";
    }

    // Sharpness 0 is smooth: dropped. The rest go to the library as in the
    // file: semi-sharp (0 < s < 10) or infinitely sharp (read as the
    // library does, in float: 9.99999999 is 10).
    size_t kept = 0;
    for (size_t e = 0; e < sharp.size(); ++e) {
        if (!(sharp[e] > 0)) {
            ++p.crease_smooth;
            continue;
        }
        if (static_cast<float>(sharp[e]) >= 10.0f) sharp[e] = CCS_SHARPNESS_INFINITE;
        if (sharp[e] < CCS_SHARPNESS_INFINITE) {
            ++p.crease_semi_sharp;
            p.crease_semi_sharp_max = std::max(p.crease_semi_sharp_max, sharp[e]);
        }
        p.crease_vertices[2 * kept] = p.crease_vertices[2 * e];
        p.crease_vertices[2 * kept + 1] = p.crease_vertices[2 * e + 1];
        p.crease_lines[kept] = p.crease_lines[e];
        sharp[kept++] = sharp[e];
    }
    p.crease_vertices.resize(2 * kept);
    p.crease_lines.resize(kept);
    sharp.resize(kept);
    p.crease_sharpness = sharp;
}

// `t corner` as OpenSubdiv reads it: each tag sets its vertices' sharpness
// (a later tag replaces an earlier one), negative read as 0; 0 is smooth
// (no effect), 10 or more infinitely sharp (a corner), in between
// semi-sharp.
void plan_corners(const ccs_obj &obj, const std::string &path, TagPlan &p)
{
    std::unordered_map<int, size_t> entry;  // vertex -> its entry
    std::vector<int> vertex;
    std::vector<double> sharp;
    for (int i = 0; i < obj.corner_count; ++i) {
        const int v = obj.corner_vertices[i];
        const double s = std::max(0.0, obj.corner_sharpness ? obj.corner_sharpness[i] : CCS_SHARPNESS_INFINITE);
        auto it = entry.emplace(v, vertex.size());
        if (!it.second) {
            ++p.corner_repeated;
            sharp[it.first->second] = s;
            continue;
        }
        vertex.push_back(v);
        sharp.push_back(s);
    }
    for (size_t k = 0; k < vertex.size(); ++k) {
        if (static_cast<float>(sharp[k]) >= 10.0f) sharp[k] = CCS_SHARPNESS_INFINITE;  // as the library reads it
        if (!(sharp[k] > 0)) {
            ++p.smooth;
        } else if (sharp[k] >= CCS_SHARPNESS_INFINITE) {
            p.corners.push_back(vertex[k]);
        } else {
            p.sharp_vertices.push_back(vertex[k]);
            p.vertex_sharpness.push_back(sharp[k]);
            p.semi_sharp_max = std::max(p.semi_sharp_max, sharp[k]);
        }
    }
    p.semi_sharp = static_cast<int>(p.sharp_vertices.size());
    if (p.smooth)
        p.warnings += path + ": warning: " + corner_count_phrase(p.smooth) + " sharpness 0: ignored (smooth)\n";
}

}  // namespace

TagPlan plan_tags(const ccs_obj &obj, const std::string &path, const BoundaryChoice &flag, bool open)
{
    TagPlan p;
    const int tag = obj.interpolate_boundary;
    const std::string tag_at = path + ":" + std::to_string(obj.interpolate_boundary_line);
    const int tag_mode = tag == 1 ? ccs_boundary_edge_and_corner : tag == 2 ? ccs_boundary_edge_only : -1;
    if (flag.given) {
        p.boundary = flag.mode;
        p.boundary_source = "--boundary";
        if (open && tag >= 0 && tag_mode != flag.mode)
            p.warnings += tag_at + ": warning: --boundary " + boundary_name(flag.mode) +
                          " overrides t interpolateboundary " + tag_value_name(tag) + "\n";
    } else if (tag >= 0 && tag_mode >= 0) {
        p.boundary = tag_mode;
        p.boundary_source = "t interpolateboundary " + std::to_string(tag) + " at " + tag_at;
    } else if (tag >= 0 && open) {
        p.boundary_source = "t interpolateboundary " + std::to_string(tag) + " at " + tag_at;
        p.error = tag_at + ": t interpolateboundary " +
                  (tag == 0 ? std::string("0 (none) is not supported")
                            : std::to_string(tag) + " is not a boundary interpolation") +
                  ": open meshes are interpolated as 1 (edge-and-corner) or 2 (edge-only); choose one with "
                  "--boundary edge-and-corner|edge-only";
    } else if (tag >= 0) {
        p.boundary_source = "default (t interpolateboundary " + std::to_string(tag) + " at " + tag_at +
                            ": no boundary, no effect)";
    } else {
        p.boundary_source = "default";
    }

    plan_corners(obj, path, p);
    plan_creases(obj, path, p);

    // Everything else the reader met and nothing honours.
    std::string &ignored = p.ignored;
    for (const char *s = obj.ignored_tags; *s; ++s) ignored += *s == ',' ? std::string(", ") : std::string(1, *s);
    if (obj.hole_count > 0) ignored += (ignored.empty() ? "" : ", ") + std::string("hole");
    if (!ignored.empty())
        p.warnings += path + ": warning: tags ignored (not supported yet): " + ignored + "\n";
    return p;
}

std::vector<int> infinite_crease_vertices(const TagPlan &p)
{
    std::vector<int> out;
    const size_t n = std::min(p.crease_vertices.size() / 2, p.crease_sharpness.size());
    for (size_t i = 0; i < n; ++i)
        if (p.crease_sharpness[i] >= CCS_SHARPNESS_INFINITE) {
            out.push_back(p.crease_vertices[2 * i]);
            out.push_back(p.crease_vertices[2 * i + 1]);
        }
    return out;
}

UvCreases uv_creases(const TagPlan &p)
{
    UvCreases c;
    c.crease_count = static_cast<int>(std::min(p.crease_vertices.size() / 2, p.crease_sharpness.size()));
    c.crease_vertices = p.crease_vertices.empty() ? nullptr : p.crease_vertices.data();
    c.crease_sharpness = p.crease_sharpness.empty() ? nullptr : p.crease_sharpness.data();
    c.sharp_vertex_count = static_cast<int>(std::min(p.sharp_vertices.size(), p.vertex_sharpness.size()));
    c.sharp_vertices = p.sharp_vertices.empty() ? nullptr : p.sharp_vertices.data();
    c.vertex_sharpness = p.vertex_sharpness.empty() ? nullptr : p.vertex_sharpness.data();
    c.crease_method = p.crease_method;
    return c;
}

}  // namespace ccs_cli
