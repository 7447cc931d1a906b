// Loading an OBJ control mesh and building its ccsmooth surface, with
// errors phrased as "file:line: reason".
#ifndef CCS_CLI_SURFACE_LOADER_H
#define CCS_CLI_SURFACE_LOADER_H

#include <string>

#include "ccsmooth.h"
#include "obj_reader.h"
#include "obj_tags.h"

namespace ccs_cli {

// Which scheme the user asked for. use_default: NULL scheme (the paper's rule
// at the per-valence default delta).
struct SchemeChoice {
    bool use_default = true;
    ccs_scheme scheme = {ccs_rule_paper, CCS_DELTA_DEFAULT};

    const ccs_scheme *get() const { return use_default ? nullptr : &scheme; }
    std::string describe() const;
};

// An OBJ file and, once built, its surface. Owns both.
class LoadedMesh {
public:
    LoadedMesh();
    ~LoadedMesh();
    LoadedMesh(const LoadedMesh &) = delete;
    LoadedMesh &operator=(const LoadedMesh &) = delete;

    // Reads the OBJ file and settles how its tags are honoured (boundary:
    // --boundary, else the file's tag, else edge-and-corner). On failure
    // `err` is "file:line: reason".
    bool load(const std::string &path, std::string &err,
              const BoundaryChoice &boundary = BoundaryChoice());
    // Builds the surface (memory bound, malloc, build, realloc down) with
    // the boundary interpolation, corners and creases of tags(). On failure `err`
    // names the element ("file:line: status: message") and `status` is the
    // library's answer (ccs_status_invalid_argument for tags().error).
    bool build(const SchemeChoice &scheme, std::string &err,
               ccs_status *status = nullptr);

    const ccs_obj &obj() const { return obj_; }
    const ccs_surface *surface() const { return surface_; }
    const std::string &path() const { return path_; }
    size_t surface_bytes() const { return surface_bytes_; }
    size_t bound_bytes() const { return bound_bytes_; }

    // "file:line" of an input face / vertex (just "file" when unknown).
    std::string face_location(int face) const;
    std::string vertex_location(int vertex) const;
    // An edge's: with `crease`, the line of its crease tag (the library
    // refused that crease), else of a face using it.
    std::string edge_location(int a, int b, bool crease) const;
    // For an out-of-memory message: the largest semi-sharp value, where it
    // is and the steps it costs ("" when there is none).
    std::string semi_sharp_hint() const;

    // Warnings about OBJ tags the tool does not honour (or overrides), one
    // per line, empty when none.
    std::string tag_warnings() const { return tags_.warnings; }
    const TagPlan &tags() const { return tags_; }

private:
    std::string path_;
    ccs_obj obj_;
    TagPlan tags_;
    void *memory_ = nullptr;
    ccs_surface *surface_ = nullptr;
    size_t surface_bytes_ = 0, bound_bytes_ = 0;
};

}  // namespace ccs_cli

#endif
