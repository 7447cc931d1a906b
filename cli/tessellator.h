// Tessellation of a ccsmooth surface into a consistently oriented triangle
// mesh: every point on a shared edge or corner is evaluated once and shared
// through the index buffer, so shared edges are sampled identically from
// both sides (no cracks, no T-junctions). A closed control mesh gives a
// closed triangle mesh; on an open one the edges along its boundary are the
// only ones with a single triangle.
// Along infinitely sharp creases (TessOptions::tags) a point has a vertex
// per side, with that side's normal.
#ifndef CCS_CLI_TESSELLATOR_H
#define CCS_CLI_TESSELLATOR_H

#include <cstdint>
#include <cstddef>
#include <functional>
#include <future>
#include <string>
#include <vector>

#include "ccsmooth.h"
#include "obj_reader.h"
#include "obj_tags.h"
#include "uv_surface.h"

namespace ccs_cli {

enum class TexMode {
    none,      // no TEXCOORD_0
    obj,       // the OBJ's vt, interpolated as TessOptions::uv_interpolation
               // says (cli/uv_surface.h); `all`: bilinear in each control
               // face's vt, per ptex sub-face
    ptex       // the ptex face's own (u, v)
};

// Where a streamed tessellation goes instead of TessMesh's position, normal
// and index arrays (the output is then never held in memory whole).
class TessSink {
public:
    virtual ~TessSink() = default;
    // Asked once, before anything else, with the numbers of points and
    // indices there will be: whether to stream.
    virtual bool accept(size_t points, size_t indices) = 0;
    // Triangle indices [first, first + n), in order, from the building
    // thread.
    virtual bool indices(size_t first, const uint32_t *v, size_t n) = 0;
    // Positions and normals (xyz floats) of points [first, first + n); from
    // several threads at once, also while indices are still coming.
    virtual bool points(size_t first, size_t n, const float *P, const float *N) = 0;
};

struct TessOptions {
    int level = 3;             // uniform: each ptex face 2^level x 2^level
    double tolerance = 0.0;    // > 0: adaptive, chord error below this
    int max_rate = 512;        // adaptive: most segments per ptex side
    bool curvature = false;    // also mean and Gaussian curvature
    TexMode tex = TexMode::none;
    // With TexMode::obj: OpenSubdiv's face-varying interpolation
    // (Sdc::Options::FVarLinearInterpolation); the default is Blender's.
    UvInterpolation uv_interpolation = UvInterpolation::corners_only;
    // The boundary interpolation and corners the position surface was built
    // with (LoadedMesh::tags()); the UVs follow them. Null: edge-and-corner,
    // no corners.
    const TagPlan *tags = nullptr;
    int threads = 0;           // evaluation threads, 0: automatic
    // Streams through this sink when it accepts, which is only asked
    // without curvature, texture coordinates, record_triangle_uv or
    // interior crease edges in tags.
    TessSink *sink = nullptr;
    // Tests: also record each triangle's ptex face and its corners' (u,v)
    // in that face (TessMesh::triangle_face, triangle_uv).
    bool record_triangle_uv = false;
    // Also record which input face each ptex face's triangles come from
    // (TessMesh::ptex_base_face, ptex_index_end), e.g. to split them by
    // material; not when streamed.
    bool record_face_ranges = false;
    // Called now and then with (ptex faces done, total); may be empty.
    std::function<void(const char *, long long, long long)> progress;
};

// The points created by one ptex face, in creation order: first those it
// reached first on its sides (their (u,v) listed explicitly), then its inner
// grid, (nu-1) x (nv-1) points at (i/nu, j/nv), i fastest.
struct PointBlock {
    int face = 0;
    uint32_t first = 0;           // index of the block's first point
    uint32_t explicit_first = 0;  // into TessMesh::explicit_uv (pairs)
    uint32_t explicit_count = 0;
    int nu = 1, nv = 1;
};

struct TessMesh {
    // Where each distinct surface point is evaluated, compactly (8 bytes a
    // point on the sides, none inside): see sample() / expand_samples().
    std::vector<PointBlock> blocks;
    std::vector<double> explicit_uv;
    size_t point_count = 0;
    // One entry per distinct surface point.
    std::vector<float> position;       // xyz
    std::vector<float> normal;         // xyz, unit (the library's N)
    std::vector<float> mean_curvature, gaussian_curvature;  // with curvature
    // One entry per output vertex (a point, split at attribute seams and
    // by side along creases).
    std::vector<uint32_t> vertex_point;
    std::vector<float> texcoord;       // uv per vertex, when tex != none
    // Along infinitely sharp creases a point has a vertex per side, each
    // with its side's normal (N in a face on that side): then this holds
    // every vertex's normal (xyz); empty without creases, where a vertex's
    // normal is its point's.
    std::vector<float> vertex_normal;
    std::vector<uint32_t> indices;     // triangles, counter-clockwise
    std::vector<int> triangle_face;    // with record_triangle_uv
    std::vector<double> triangle_uv;   // 6 per triangle, with record_triangle_uv
    // With record_face_ranges, per ptex face in order: its input face and
    // the end of its triangles in indices (they start where the previous
    // face's end).
    std::vector<int> ptex_base_face;
    std::vector<size_t> ptex_index_end;
    // With TexMode::obj: why the UVs fell back to bilinear (or which faces
    // have no vt), "" when nothing to say.
    std::string uv_warning;
    bool streamed = false;             // went to opt.sink: no position,
                                       // normal, indices, vertex_point
    size_t index_count = 0;            // also when streamed
    int ptex_faces = 0;
    int rate_capped_sides = 0;         // adaptive: sides held at max_rate
    // Wall and CPU (process user + system, all threads) seconds of the
    // phases: topology and rates, points and triangles, evaluation.
    double seconds_rates = 0, seconds_build = 0, seconds_evaluate = 0;
    double cpu_rates = 0, cpu_build = 0, cpu_evaluate = 0;
    bool has_texcoord() const { return !texcoord.empty(); }
    const float *normal_of_vertex(size_t x) const
    {
        return vertex_normal.empty() ? &normal[3 * static_cast<size_t>(vertex_point[x])] : &vertex_normal[3 * x];
    }
    size_t vertex_count() const { return vertex_point.size(); }

    // The sample point `i` was evaluated at; samples of points first ..
    // first+count-1 into out; all of them.
    ccs_sample sample(size_t i) const;
    void expand_samples(size_t first, size_t count, ccs_sample *out) const;
    // The same reading only the first nblocks blocks (while more are being
    // made).
    void expand_samples(size_t first, size_t count, ccs_sample *out, size_t nblocks) const;
    std::vector<ccs_sample> samples() const;
};

// CPU seconds used so far by the process (user + system, all threads).
double process_cpu_seconds();

// The surface, perhaps still being built on another thread: it yields the
// surface, or null when the build failed (whoever built it says why).
using SurfaceFuture = std::shared_future<const ccs_surface *>;

// A future already holding `surface`.
SurfaceFuture ready_surface(const ccs_surface *surface);

// Whether `surface` (from a SurfaceFuture) is there and has the mesh's
// ptex_faces; else false with err saying why.
bool surface_usable(const ccs_surface *surface, int ptex_faces, std::string &err);

// Tessellates. The mesh must be the one `surface` was built from. On
// failure `err` says why (evaluation errors name the ptex face).
bool tessellate(const ccs_obj &obj, const ccs_surface *surface,
                const TessOptions &opt, TessMesh &out, std::string &err);
// The same with the surface still being built: the topology, the uniform
// rates and the triangles (which need only the OBJ) are made meanwhile, and
// evaluation starts when it is ready. A failed build returns false
// (err: "the surface could not be built").
bool tessellate(const ccs_obj &obj, const SurfaceFuture &surface,
                const TessOptions &opt, TessMesh &out, std::string &err);

}  // namespace ccs_cli

#endif
