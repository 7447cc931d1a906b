#include "surface_sampler.h"

#include <cstring>

#include "curvature.h"

namespace ccs_cli {

namespace {
constexpr size_t kBatch = 4096;
}

std::string evaluation_error(const ccs_surface *surface, const ccs_sample *samples,
                             ccs_status st, const ccs_error &e)
{
    std::string s = std::string("evaluation failed: ") + ccs_status_string(st);
    if (e.sample >= 0) {
        const ccs_sample &x = samples[e.sample];
        s += " at ptex face " + std::to_string(x.face) + " (input face " +
             std::to_string(ccs_surface_ptex_base_face(surface, x.face)) + ")";
    }
    if (e.message[0]) s += std::string(": ") + std::string(e.message, strnlen(e.message, sizeof e.message));
    return s;
}

bool evaluate_positions(const ccs_surface *surface, const ccs_sample *samples, size_t count,
                        double *P, std::string &err)
{
    for (size_t at = 0; at < count; at += kBatch) {
        size_t n = std::min(kBatch, count - at);
        ccs_outputs o;
        std::memset(&o, 0, sizeof o);
        o.P = P + 3 * at;
        ccs_error e;
        std::memset(&e, 0, sizeof e);
        e.sample = -1;
        ccs_status st = ccs_surface_evaluate(surface, samples + at, n, &o, &e);
        if (!CCS_SUCCEEDED(st)) {
            err = evaluation_error(surface, samples + at, st, e);
            return false;
        }
    }
    return true;
}

bool evaluate_points(const ccs_surface *surface, const std::vector<ccs_sample> &samples,
                     const SampleRequest &req, TessMesh &out,
                     const std::function<void(const char *, long long, long long)> &progress,
                     std::string &err)
{
    const size_t count = samples.size();
    out.position.resize(3 * count);
    out.normal.resize(3 * count);
    if (req.curvature) {
        out.mean_curvature.resize(count);
        out.gaussian_curvature.resize(count);
    }
    std::vector<double> P(3 * kBatch), N(3 * kBatch), D(15 * kBatch);
    std::vector<unsigned char> flags(kBatch);
    std::vector<size_t> corners;  // samples whose curvature is taken nearby
    const long long total_faces = ccs_surface_ptex_face_count(surface);

    for (size_t at = 0; at < count; at += kBatch) {
        size_t n = std::min(kBatch, count - at);
        ccs_outputs o;
        std::memset(&o, 0, sizeof o);
        o.P = P.data();
        o.N = N.data();
        o.flags = flags.data();
        if (req.curvature) {
            o.Su = D.data();
            o.Sv = D.data() + 3 * kBatch;
            o.Suu = D.data() + 6 * kBatch;
            o.Suv = D.data() + 9 * kBatch;
            o.Svv = D.data() + 12 * kBatch;
        }
        ccs_error e;
        std::memset(&e, 0, sizeof e);
        e.sample = -1;
        ccs_status st = ccs_surface_evaluate(surface, samples.data() + at, n, &o, &e);
        if (!CCS_SUCCEEDED(st)) {
            err = evaluation_error(surface, samples.data() + at, st, e);
            return false;
        }
        for (size_t i = 0; i < n; ++i) {
            for (int c = 0; c < 3; ++c) {
                out.position[3 * (at + i) + static_cast<size_t>(c)] = static_cast<float>(P[3 * i + static_cast<size_t>(c)]);
                out.normal[3 * (at + i) + static_cast<size_t>(c)] = static_cast<float>(N[3 * i + static_cast<size_t>(c)]);
            }
            if (req.curvature) {
                if (flags[i] & CCS_FLAG_CORNER) {
                    corners.push_back(at + i);
                    continue;
                }
                Curvature k = curvature_from_derivatives(&o.Su[3 * i], &o.Sv[3 * i], &o.Suu[3 * i],
                                                         &o.Suv[3 * i], &o.Svv[3 * i], &N[3 * i]);
                out.mean_curvature[at + i] = static_cast<float>(k.mean);
                out.gaussian_curvature[at + i] = static_cast<float>(k.gaussian);
            }
        }
        if (progress) progress("evaluating", samples[at + n - 1].face + 1, total_faces);
    }

    // Curvature is not defined at an extraordinary vertex: take it just
    // inside the owning face.
    for (size_t at = 0; at < corners.size(); at += kBatch) {
        size_t n = std::min(kBatch, corners.size() - at);
        std::vector<ccs_sample> near(n);
        for (size_t i = 0; i < n; ++i) {
            ccs_sample s = samples[corners[at + i]];
            s.u = s.u < 0.5 ? s.u + kCornerOffset : s.u - kCornerOffset;
            s.v = s.v < 0.5 ? s.v + kCornerOffset : s.v - kCornerOffset;
            near[i] = s;
        }
        ccs_outputs o;
        std::memset(&o, 0, sizeof o);
        o.N = N.data();
        o.Su = D.data();
        o.Sv = D.data() + 3 * kBatch;
        o.Suu = D.data() + 6 * kBatch;
        o.Suv = D.data() + 9 * kBatch;
        o.Svv = D.data() + 12 * kBatch;
        ccs_error e;
        std::memset(&e, 0, sizeof e);
        e.sample = -1;
        ccs_status st = ccs_surface_evaluate(surface, near.data(), n, &o, &e);
        if (!CCS_SUCCEEDED(st)) {
            err = evaluation_error(surface, near.data(), st, e);
            return false;
        }
        for (size_t i = 0; i < n; ++i) {
            Curvature k = curvature_from_derivatives(&o.Su[3 * i], &o.Sv[3 * i], &o.Suu[3 * i],
                                                     &o.Suv[3 * i], &o.Svv[3 * i], &N[3 * i]);
            out.mean_curvature[corners[at + i]] = static_cast<float>(k.mean);
            out.gaussian_curvature[corners[at + i]] = static_cast<float>(k.gaussian);
        }
    }
    return true;
}

}  // namespace ccs_cli
