#include "ray_curvature.h"

#include <cmath>
#include <cstring>

#include "surface_sampler.h"

namespace ccs_cli {

namespace {

constexpr double kHalfPi = 1.57079632679489661923;

// (s, t) = distances from the corner along the face's two sides there ->
// the ptex face's (u, v).
void corner_uv(int corner, double s, double t, double *u, double *v)
{
    switch (corner) {
    case 0: *u = s; *v = t; break;
    case 1: *u = 1.0 - s; *v = t; break;
    case 2: *u = 1.0 - s; *v = 1.0 - t; break;
    default: *u = s; *v = 1.0 - t; break;
    }
}

}  // namespace

const char *target_kind_name(RayTarget::Kind kind)
{
    switch (kind) {
    case RayTarget::centre: return "centre";
    case RayTarget::boundary_vertex: return "boundary";
    case RayTarget::corner_vertex: return "corner";
    default: return "vertex";
    }
}

bool vertex_target(const ccs_obj &obj, const ccs_surface *surface, const MeshBoundary &mb, int v,
                   RayTarget &out)
{
    if (v < 0 || v >= obj.vertex_count) return false;
    out = RayTarget();
    const size_t x = static_cast<size_t>(v);
    out.kind = mb.corner[x]        ? RayTarget::corner_vertex
               : mb.on_boundary[x] ? RayTarget::boundary_vertex
                                   : RayTarget::vertex;
    out.index = v;
    for (int f = 0, at = 0; f < obj.face_count; at += obj.face_sizes[f], ++f) {
        const int n = obj.face_sizes[f];
        const int first = ccs_surface_ptex_first(surface, f);
        for (int k = 0; k < n; ++k) {
            if (obj.face_vertices[at + k] != v) continue;
            if (n == 4) {
                out.ptex_face.push_back(first);
                out.corner.push_back(k);
            } else {
                out.ptex_face.push_back(first + k);
                out.corner.push_back(0);
            }
        }
    }
    out.valence = static_cast<int>(out.ptex_face.size());
    return out.valence > 0;
}

bool centre_target(const ccs_obj &obj, const ccs_surface *surface, int f, RayTarget &out)
{
    if (f < 0 || f >= obj.face_count || obj.face_sizes[f] == 4) return false;
    out = RayTarget();
    out.kind = RayTarget::centre;
    out.index = f;
    out.valence = obj.face_sizes[f];
    const int first = ccs_surface_ptex_first(surface, f);
    for (int k = 0; k < out.valence; ++k) {
        out.ptex_face.push_back(first + k);
        out.corner.push_back(2);
    }
    return true;
}

std::vector<RayTarget> extraordinary_targets(const ccs_obj &obj, const ccs_surface *surface,
                                             const MeshBoundary &mb)
{
    std::vector<RayTarget> out;
    RayTarget t;
    for (int v = 0; v < obj.vertex_count; ++v)
        if (mb.irregular(v) && vertex_target(obj, surface, mb, v, t)) out.push_back(t);
    for (int f = 0; f < obj.face_count; ++f)
        if (obj.face_sizes[f] != 4 && centre_target(obj, surface, f, t)) out.push_back(t);
    return out;
}

void band_samples(const RayTarget &t, const RayOptions &opt, int level, std::vector<ccs_sample> &out)
{
    out.clear();
    // Directions scaled to max norm 1 and distances of band 1: computed
    // once, then scaled by 2^(1-level) exactly.
    for (size_t f = 0; f < t.ptex_face.size(); ++f)
        for (int j = 0; j < opt.rays; ++j) {
            const double a = kHalfPi * (j + 0.5) / opt.rays;
            const double c = std::cos(a), s = std::sin(a), m = std::fmax(c, s);
            const double dx = c / m, dy = s / m;
            for (int i = 0; i < opt.points; ++i) {
                const double r = 0.5 * std::exp2(static_cast<double>(i) / opt.points);
                ccs_sample q;
                q.face = t.ptex_face[f];
                corner_uv(t.corner[f], std::ldexp(r * dx, 1 - level), std::ldexp(r * dy, 1 - level), &q.u,
                          &q.v);
                out.push_back(q);
            }
        }
}

bool ray_curvature(const ccs_surface *surface, const RayTarget &t, const RayOptions &opt,
                   std::vector<BandCurvature> &out, std::string &err)
{
    out.clear();
    std::vector<ccs_sample> samples;
    std::vector<double> K, H;
    for (int m = 1; m <= opt.levels; ++m) {
        band_samples(t, opt, m, samples);
        K.resize(samples.size());
        H.resize(samples.size());
        ccs_error e;
        std::memset(&e, 0, sizeof e);
        e.sample = -1;
        ccs_status st = ccs_surface_curvature(surface, samples.data(), samples.size(), K.data(), H.data(), &e);
        if (!CCS_SUCCEEDED(st)) {
            err = evaluation_error(surface, samples.data(), st, e);
            return false;
        }
        BandCurvature b;
        b.level = m;
        b.samples = static_cast<long long>(samples.size());
        for (size_t i = 0; i < samples.size(); ++i) {
            if (!std::isfinite(K[i]) || !std::isfinite(H[i])) {
                char buf[200];
                std::snprintf(buf, sizeof buf,
                              "curvature not finite at ptex face %d (u, v) = (%.17g, %.17g), level %d",
                              samples[i].face, samples[i].u, samples[i].v, m);
                err = buf;
                return false;
            }
            b.max_abs_K = std::fmax(b.max_abs_K, std::fabs(K[i]));
            b.max_abs_H = std::fmax(b.max_abs_H, std::fabs(H[i]));
        }
        out.push_back(b);
    }
    return true;
}

}  // namespace ccs_cli
