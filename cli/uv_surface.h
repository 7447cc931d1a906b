// Face-varying texture coordinates as OpenSubdiv interpolates them
// (Sdc::Options::FVarLinearInterpolation, Far::PrimvarRefiner::
// LimitFaceVarying): a second ccsmooth surface over the "UV mesh".
//
// The UV mesh has the control mesh's faces, in the same order and with the
// same corner order (so its ptex faces are the control mesh's, 1:1), and a
// vertex per face-varying value as OpenSubdiv sees it: the corners around
// one control vertex that carry the same vt and are joined by edges whose
// two ends carry the same vt on both sides. Seams (edges whose vt differ
// at either end) are boundaries of the UV mesh. Its points are (u, v, 0);
// it is subdivided with plain Catmull-Clark whatever rule the positions
// use (UVs follow OpenSubdiv and the DCCs), boundaries smooth (edge-only)
// and the vertices each mode sharpens made corners:
//   none           only the control mesh's corners (corner tags, and with
//                  edge-and-corner its boundary vertices of one face)
//   corners-only   also UV corners: a UV vertex of one face (Blender's
//                  default, "keep corners")
//   corners-plus1  also every UV vertex at a control vertex where 3 or more
//                  UV regions meet
//   corners-plus2  also darts (a seam ending inside) and both regions of a
//                  2-region vertex when one of them is a corner
//   boundaries     every UV boundary vertex: seams and boundaries linear
//   all            bilinear in each control face (no UV surface)
// Creases (UvCreases: the control mesh's edge and vertex sharpness, as the
// position surface takes them) shape the UVs as they shape the positions,
// as OpenSubdiv's face-varying refinement follows the vertex topology's
// sharpness: a crease edge a-b is the UV edge between the UV vertices of a
// and b in each face that uses it (on a seam that is a UV boundary, where
// it changes nothing), a sharp vertex every UV vertex at it, the crease
// method the mesh's. Where a UV vertex's own region holds an infinitely
// sharp edge, OpenSubdiv sharpens it as a disjoint value (so corners-plus1
// and -plus2 sharpen the other value of a 2-value vertex too); where a
// semi-sharp edge holds one of two values sharp in those modes, the other
// is sharpened with it ("dependent" sharpness), which the UV mesh states as
// a vertex sharpness that decays in the same step with the same fractional
// weight. Not reproducible over a UV mesh: Chaikin averages a vertex's
// semi-sharp edges in OpenSubdiv, seams and other UV regions included; a UV
// vertex sees only its own region's (build() warns where that changes a
// value).
// A vt used by two separate fans around one control vertex (regions that
// touch at a point) is kept as two UV vertices, both sharp, as OpenSubdiv
// treats such "disjoint" values; but values are numbered as OpenSubdiv
// numbers them around the vertex, where the second value met again while
// two are known counts as a third (then each fan is a value of its own,
// smooth with `none`). Faces without vt (or with some corners without) get
// (0,0), split from their neighbours.
#ifndef CCS_CLI_UV_SURFACE_H
#define CCS_CLI_UV_SURFACE_H

#include <string>
#include <vector>

#include "ccsmooth.h"
#include "obj_reader.h"

namespace ccs_cli {

enum class UvInterpolation { none, corners_only, corners_plus1, corners_plus2, boundaries, all };

// "none", "corners-only", ...; false for an unknown name.
bool parse_uv_interpolation(const std::string &name, UvInterpolation *out);
const char *uv_interpolation_name(UvInterpolation mode);

// Edge and vertex sharpness of the control mesh (ccs_mesh's fields, control
// vertex indices); sharpness >= CCS_SHARPNESS_INFINITE is infinitely sharp.
struct UvCreases {
    int crease_count = 0;
    const int *crease_vertices = nullptr;      // 2 per crease
    const double *crease_sharpness = nullptr;  // 1 per crease
    int sharp_vertex_count = 0;
    const int *sharp_vertices = nullptr;
    const double *vertex_sharpness = nullptr;
    int crease_method = ccs_crease_uniform;
};

class UvSurface {
public:
    UvSurface() = default;
    ~UvSurface();
    UvSurface(const UvSurface &) = delete;
    UvSurface &operator=(const UvSurface &) = delete;

    // Builds the UV mesh of obj's vt (which must exist) for `mode`, with the
    // control mesh's boundary interpolation (ccs_boundary) and corner
    // vertices as the position surface honours them. For `all`, or when the
    // UV mesh cannot be built (then `warning` says why, naming the element),
    // evaluate() is bilinear. Never fails otherwise. creases: the mesh's
    // edge and vertex sharpness (null: none), as the positions take them.
    void build(const ccs_obj &obj, UvInterpolation mode, int boundary, const std::vector<int> &corners,
               std::string &warning, const UvCreases *creases = nullptr);

    // Whether the UV surface is used (else bilinear).
    bool smooth() const { return surface_ != nullptr; }
    UvInterpolation mode() const { return mode_; }
    // UV-mesh vertex of each face corner (like obj.face_vertices).
    const std::vector<int> &corner_uv_vertex() const { return corner_uv_; }
    int uv_vertex_count() const { return static_cast<int>(uv_pos_.size() / 3); }
    // The UV-mesh vertices made corners.
    const std::vector<int> &uv_corners() const { return uv_corners_; }
    // The UV mesh's creases (2 UV vertices each) and sharpness, and its
    // semi-sharp vertices (the mesh's, and dependent sharpness).
    const std::vector<int> &uv_crease_vertices() const { return uv_crease_vertices_; }
    const std::vector<double> &uv_crease_sharpness() const { return uv_crease_sharpness_; }
    const std::vector<int> &uv_sharp_vertices() const { return uv_sharp_vertices_; }
    const std::vector<double> &uv_vertex_sharpness() const { return uv_vertex_sharpness_; }

    // (u, v) at `count` ptex samples of the control mesh, into uv (2 per
    // sample): the UV surface there, or the bilinear interpolation of the
    // face's vt. False (err says why) on an invalid sample.
    bool evaluate(const ccs_sample *samples, size_t count, double *uv, std::string &err) const;

private:
    const ccs_obj *obj_ = nullptr;
    UvInterpolation mode_ = UvInterpolation::all;
    std::vector<int> corner_uv_;
    std::vector<double> uv_pos_;
    std::vector<int> uv_corners_;
    std::vector<int> uv_crease_vertices_, uv_sharp_vertices_;
    std::vector<double> uv_crease_sharpness_, uv_vertex_sharpness_;
    std::vector<int> ptex_first_, ptex_face_, face_at_;
    void *memory_ = nullptr;
    ccs_surface *surface_ = nullptr;
};

}  // namespace ccs_cli

#endif
