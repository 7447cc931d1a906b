// Curvature along rays towards an extraordinary point of a surface, level
// band by level band (`ccsmooth curvature`).
//
// A target is an input vertex (normally of valence != 4; on the boundary of
// an open mesh of faces != 2; a corner of faces != 1 or inside) or the
// centre of an input n-gon (n != 4, which one Catmull-Clark step turns into
// a vertex of valence n). It sits at a corner of every ptex face around it:
// corner k of a quad that has it as vertex k, (0,0) of sub-face k of an
// n-gon at its corner k, (1,1) of every sub-face of the n-gon whose centre
// it is.
//
// Level band m (m = 1, 2, ...) is the set of points at parameter distance
// in [2^-m, 2^(1-m)) from the target's corner, the distance measured in the
// max norm of the ptex face's (u, v) (so band m is ring m of subpatches
// around a corner of a ptex face with no isolation steps). In each ptex face
// around the target, `rays` directions (angles (j + 1/2)/rays * 90 degrees
// from the face's first side at that corner) and `points` distances per band
// (2^-m * 2^(i/points), i = 0..points-1) are sampled; the points of band m
// are the points of band 1 scaled by 2^(1-m) exactly. Curvature comes from
// ccs_surface_curvature(), which stays accurate down to the deepest levels.
#ifndef CCS_CLI_RAY_CURVATURE_H
#define CCS_CLI_RAY_CURVATURE_H

#include <string>
#include <vector>

#include "ccsmooth.h"
#include "mesh_boundary.h"
#include "obj_reader.h"

namespace ccs_cli {

// Deepest level band accepted. Beyond it, at corners with u or v = 1 the
// sample distances would be rounded away (doubles just below 1 are spaced
// 2^-53; at level 45 a distance is still resolved to about 3e-3 relative).
constexpr int kMaxRayLevel = 50;

struct RayTarget {
    // vertex: an interior vertex (the scheme's rule); boundary_vertex,
    // corner_vertex: a boundary vertex, a corner (the plain boundary and
    // corner rules there, whatever the scheme).
    enum Kind { vertex, centre, boundary_vertex, corner_vertex };
    Kind kind = vertex;
    int index = 0;    // input vertex, or input face for a centre, 0-based
    int valence = 0;  // faces around it (the n-gon's size for a centre)
    // The ptex faces around it and which of their corners it is:
    // 0 (0,0), 1 (1,0), 2 (1,1), 3 (0,1).
    std::vector<int> ptex_face, corner;
};

// "vertex", "centre", "boundary" or "corner".
const char *target_kind_name(RayTarget::Kind kind);

// The ptex corners of input vertex v (any valence; its kind from `mb`) /
// of the centre of input face f (n-gons only; false for a quad or an
// out-of-range index).
bool vertex_target(const ccs_obj &obj, const ccs_surface *surface, const MeshBoundary &mb, int v,
                   RayTarget &out);
bool centre_target(const ccs_obj &obj, const ccs_surface *surface, int f, RayTarget &out);

// Every extraordinary point: the irregular vertices (MeshBoundary::
// irregular, in vertex order), then the centres of faces with size != 4 (in
// face order).
std::vector<RayTarget> extraordinary_targets(const ccs_obj &obj, const ccs_surface *surface,
                                             const MeshBoundary &mb);

struct RayOptions {
    int levels = 40;  // bands 1..levels
    int rays = 8;     // directions per ptex face
    int points = 4;   // distances per band and direction
};

struct BandCurvature {
    int level = 0;
    double max_abs_K = 0, max_abs_H = 0;
    long long samples = 0;
};

// The (u, v) samples of band `level` around `t`, in ptex-face order.
void band_samples(const RayTarget &t, const RayOptions &opt, int level, std::vector<ccs_sample> &out);

// max |K| and max |H| per band 1..opt.levels. A sample whose curvature is
// not finite fails the call (err names it).
bool ray_curvature(const ccs_surface *surface, const RayTarget &t, const RayOptions &opt,
                   std::vector<BandCurvature> &out, std::string &err);

}  // namespace ccs_cli

#endif
