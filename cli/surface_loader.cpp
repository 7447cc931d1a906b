#include "surface_loader.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "huge_pages.h"
#include "mesh_boundary.h"

namespace ccs_cli {

std::string SchemeChoice::describe() const
{
    if (use_default) return "paper (default delta per valence)";
    if (scheme.rule == ccs_rule_catmull_clark) return "cc";
    if (scheme.rule == ccs_rule_tuned) return "tuned";
    if (scheme.delta == CCS_DELTA_DEFAULT) return "paper (default delta per valence)";
    char buf[64];
    std::snprintf(buf, sizeof buf, "paper (delta %.17g)", scheme.delta);
    return buf;
}

LoadedMesh::LoadedMesh() { std::memset(&obj_, 0, sizeof obj_); }

LoadedMesh::~LoadedMesh()
{
    ccs_obj_free(&obj_);
    std::free(memory_);
}

bool LoadedMesh::load(const std::string &path, std::string &err, const BoundaryChoice &boundary)
{
    char msg[512];
    path_ = path;
    if (ccs_obj_load(path.c_str(), &obj_, msg, sizeof msg) != 0) {
        err = msg;
        return false;
    }
    tags_ = plan_tags(obj_, path_, boundary, boundary_edge_count(obj_) > 0);
    return true;
}

std::string LoadedMesh::face_location(int face) const
{
    if (face >= 0 && face < obj_.face_count && obj_.face_lines)
        return path_ + ":" + std::to_string(obj_.face_lines[face]);
    return path_;
}

std::string LoadedMesh::vertex_location(int vertex) const
{
    if (vertex >= 0 && vertex < obj_.vertex_count && obj_.vertex_lines)
        return path_ + ":" + std::to_string(obj_.vertex_lines[vertex]);
    return path_;
}

// First face that has the directed or undirected edge (a, b), or -1.
static int face_with_edge(const ccs_obj &obj, int a, int b)
{
    const int *fv = obj.face_vertices;
    for (int f = 0, at = 0; f < obj.face_count; at += obj.face_sizes[f], ++f) {
        int n = obj.face_sizes[f];
        for (int k = 0; k < n; ++k) {
            int x = fv[at + k], y = fv[at + (k + 1) % n];
            if ((x == a && y == b) || (x == b && y == a)) return f;
        }
    }
    return -1;
}

std::string LoadedMesh::edge_location(int a, int b, bool crease) const
{
    const std::vector<int> &cv = tags_.crease_vertices;
    if (crease)
        for (size_t i = 0; i < tags_.crease_lines.size(); ++i)
            if ((cv[2 * i] == a && cv[2 * i + 1] == b) || (cv[2 * i] == b && cv[2 * i + 1] == a))
                return path_ + ":" + std::to_string(tags_.crease_lines[i]);
    return face_location(face_with_edge(obj_, a, b));
}

// Why a semi-sharp mesh is large: its largest value refines the whole mesh
// ceil(s) steps (docs/creases.md, "Cost"), 4 times the patches a step.
std::string LoadedMesh::semi_sharp_hint() const
{
    double top = 0;
    std::string where;
    for (size_t i = 0; i < tags_.crease_sharpness.size(); ++i) {
        double x = tags_.crease_sharpness[i];
        if (x < CCS_SHARPNESS_INFINITE && x > top) { top = x; where = path_ + ":" + std::to_string(tags_.crease_lines[i]); }
    }
    for (size_t i = 0; i < tags_.vertex_sharpness.size(); ++i) {
        double x = tags_.vertex_sharpness[i];
        if (x < CCS_SHARPNESS_INFINITE && x > top) {
            top = x;
            where = "vertex " + std::to_string(tags_.sharp_vertices[i] + 1) + " (" + vertex_location(tags_.sharp_vertices[i]) + ")";
        }
    }
    if (top <= 0) return "";
    int steps = 0;  // as the library counts them (in float)
    while (steps < 10 && static_cast<float>(steps) < static_cast<float>(top)) ++steps;
    char value[32];
    std::snprintf(value, sizeof value, "%g", top);
    return std::string("; the semi-sharp value ") + value + " at " + where + " refines the faces around it " +
           std::to_string(steps) + " steps (4^" + std::to_string(steps) + " patches a face): lower it, or mark the crease "
           "infinitely sharp (10)";
}

bool LoadedMesh::build(const SchemeChoice &scheme, std::string &err,
                       ccs_status *status_out)
{
    ccs_mesh mesh = {};
    std::memset(&mesh, 0, sizeof mesh);
    mesh.vertex_count = obj_.vertex_count;
    mesh.positions = obj_.positions;
    mesh.position_stride = 0;
    mesh.face_count = obj_.face_count;
    mesh.face_sizes = obj_.face_sizes;
    mesh.face_vertices = obj_.face_vertices;
    // The single place where the tags reach the library.
    if (!tags_.error.empty()) {
        if (status_out) *status_out = ccs_status_invalid_argument;
        err = tags_.error;
        return false;
    }
    mesh.boundary = tags_.boundary;
    mesh.corner_count = static_cast<int>(tags_.corners.size());
    mesh.corner_vertices = tags_.corners.empty() ? nullptr : tags_.corners.data();
    mesh.crease_count = static_cast<int>(tags_.crease_sharpness.size());
    mesh.crease_vertices = tags_.crease_vertices.empty() ? nullptr : tags_.crease_vertices.data();
    mesh.crease_sharpness = tags_.crease_sharpness.empty() ? nullptr : tags_.crease_sharpness.data();
    mesh.sharp_vertex_count = static_cast<int>(tags_.sharp_vertices.size());
    mesh.sharp_vertices = tags_.sharp_vertices.empty() ? nullptr : tags_.sharp_vertices.data();
    mesh.vertex_sharpness = tags_.vertex_sharpness.empty() ? nullptr : tags_.vertex_sharpness.data();
    mesh.crease_method = tags_.crease_method;

    ccs_error e;
    std::memset(&e, 0, sizeof e);
    // Sizing: a first build in the analysis bytes reads the topology and
    // says how many bytes this mesh needs (bytes_needed; a semi-sharp
    // value's region, not the whole mesh, refined deeply), and is run once
    // more with that. The bound from the counts caps it (and is reported).
    size_t bound = 0;
    ccs_status st = ccs_surface_memory_bound(&mesh, scheme.get(), &bound);
    if (!CCS_SUCCEEDED(st)) {
        if (status_out) *status_out = st;
        err = path_ + ": " + ccs_status_string(st) + ": cannot size the surface";
        return false;
    }
    bound_bytes_ = bound;
    size_t first = ccs_surface_analysis_bytes(&mesh);
    if (first == 0 || first > bound) first = bound;
    ccs_surface *surface = nullptr;
    for (size_t attempt = 0, size = first; attempt < 2; ++attempt) {
        bound = size;
        std::free(memory_);
        memory_ = std::malloc(bound ? bound : 1);
        if (!memory_) {
            if (status_out) *status_out = ccs_status_mesh_too_large;
            err = path_ + ": out of memory (" + std::to_string(bound) + " bytes)" + semi_sharp_hint();
            return false;
        }
        advise_huge_pages(memory_, bound);  // the build touches what it uses once
        surface = nullptr;
        std::memset(&e, 0, sizeof e);
        st = ccs_surface_build(&mesh, scheme.get(), memory_, bound, &surface, &e);
        if (st != ccs_status_workspace_too_small || attempt > 0 || e.bytes_needed <= bound) break;
        size = e.bytes_needed;
    }
    if (status_out) *status_out = st;
    if (!CCS_SUCCEEDED(st) || !surface) {
        std::string where = path_;
        if (e.face >= 0)
            where = face_location(e.face);
        else if (e.edge_v0 >= 0 && e.edge_v1 >= 0)
            where = edge_location(e.edge_v0, e.edge_v1,
                                  st == ccs_status_invalid_crease || st == ccs_status_semi_sharp_not_supported);
        else if (e.vertex >= 0)
            where = vertex_location(e.vertex);
        e.message[sizeof e.message - 1] = '\0';
        err = where + ": " + ccs_status_string(st);
        if (e.message[0]) err += std::string(": ") + e.message;
        std::free(memory_);
        memory_ = nullptr;
        return false;
    }
    surface_bytes_ = ccs_surface_bytes(surface);
    // The surface holds no pointers into the tail of the block: shrink it.
    if (surface_bytes_ > 0 && surface_bytes_ < bound &&
        static_cast<void *>(surface) == memory_) {
        void *smaller = std::realloc(memory_, surface_bytes_);
        if (smaller) {
            memory_ = smaller;
            surface = ccs_surface_at(memory_);
        }
    }
    surface_ = surface;
    if (!surface_) {
        err = path_ + ": surface lost after shrinking its memory block";
        return false;
    }
    return true;
}

}  // namespace ccs_cli
