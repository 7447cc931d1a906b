#include "surface_sampler.h"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <mutex>
#include <system_error>
#include <thread>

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

int eval_threads(int requested, size_t count)
{
    int t = requested;
    if (t <= 0) {
        unsigned hw = std::thread::hardware_concurrency();
        t = hw == 0 ? 1 : static_cast<int>(std::min(hw, 8u));
        if (count < 65536) t = 1;
    }
    const size_t batches = (count + kBatch - 1) / kBatch;
    if (static_cast<size_t>(t) > batches) t = static_cast<int>(std::max<size_t>(batches, 1));
    return std::max(t, 1);
}

namespace {

// One batch: samples [at, at + n) evaluated into `out`; corners (where the
// curvature is taken nearby) appended to `corners`.
struct BatchBuffers {
    std::vector<ccs_sample> S;
    std::vector<double> P, N, D;
    std::vector<float> Pf, Nf;  // streaming
    std::vector<unsigned char> flags;
    BatchBuffers() : S(kBatch), P(3 * kBatch), N(3 * kBatch), D(15 * kBatch), flags(kBatch) {}
};

ccs_status eval_batch(const ccs_surface *surface, size_t at, size_t n, const SampleRequest &req, TessMesh &out,
                      BatchBuffers &b, std::vector<size_t> &corners, ccs_error &e)
{
    out.expand_samples(at, n, b.S.data());
    ccs_outputs o;
    std::memset(&o, 0, sizeof o);
    o.P = b.P.data();
    o.N = b.N.data();
    o.flags = b.flags.data();
    if (req.curvature) {
        o.Su = b.D.data();
        o.Sv = b.D.data() + 3 * kBatch;
        o.Suu = b.D.data() + 6 * kBatch;
        o.Suv = b.D.data() + 9 * kBatch;
        o.Svv = b.D.data() + 12 * kBatch;
    }
    std::memset(&e, 0, sizeof e);
    e.sample = -1;
    ccs_status st = ccs_surface_evaluate(surface, b.S.data(), n, &o, &e);
    if (!CCS_SUCCEEDED(st)) return st;
    if (req.sink) {
        b.Pf.resize(3 * kBatch);
        b.Nf.resize(3 * kBatch);
    }
    float *pos = req.sink ? b.Pf.data() : &out.position[3 * at], *nrm = req.sink ? b.Nf.data() : &out.normal[3 * at];
    for (size_t i = 0; i < 3 * n; ++i) {
        pos[i] = static_cast<float>(b.P[i]);
        nrm[i] = static_cast<float>(b.N[i]);
    }
    if (req.sink && !req.sink->points(at, n, pos, nrm)) {
        std::strncpy(e.message, "writing the output failed", sizeof e.message - 1);
        return ccs_status_invalid_argument;  // reported through e.message
    }
    if (req.curvature)
        for (size_t i = 0; i < n; ++i) {
            if (b.flags[i] & CCS_FLAG_CORNER) {
                corners.push_back(at + i);
                continue;
            }
            Curvature k = curvature_from_derivatives(&o.Su[3 * i], &o.Sv[3 * i], &o.Suu[3 * i], &o.Suv[3 * i],
                                                     &o.Svv[3 * i], &b.N[3 * i]);
            out.mean_curvature[at + i] = static_cast<float>(k.mean);
            out.gaussian_curvature[at + i] = static_cast<float>(k.gaussian);
        }
    return st;
}

}  // namespace

bool evaluate_points(const ccs_surface *surface, const SampleRequest &req, TessMesh &out,
                     const std::function<void(const char *, long long, long long)> &progress,
                     std::string &err)
{
    const size_t count = out.point_count;
    if (!req.sink) {
        out.position.resize(3 * count);
        out.normal.resize(3 * count);
    }
    if (req.curvature) {
        out.mean_curvature.resize(count);
        out.gaussian_curvature.resize(count);
    }
    const long long total_faces = ccs_surface_ptex_face_count(surface);
    const size_t batches = (count + kBatch - 1) / kBatch;
    const int T = eval_threads(req.threads, count);

    // Batches are handed out in order through an atomic counter; the
    // calling thread works too and reports progress.
    std::atomic<size_t> next(0);
    std::atomic<bool> failed(false);
    std::mutex fail_mutex;
    size_t fail_batch = batches;
    std::string fail_message;
    std::vector<std::vector<size_t>> corners(static_cast<size_t>(T));
    auto work = [&](int t, bool report) {
        BatchBuffers b;
        ccs_error e;
        for (;;) {
            if (failed.load(std::memory_order_relaxed)) return;
            size_t k = next.fetch_add(1);
            if (k >= batches) return;
            size_t at = k * kBatch, n = std::min(kBatch, count - at);
            ccs_status st = eval_batch(surface, at, n, req, out, b, corners[static_cast<size_t>(t)], e);
            if (!CCS_SUCCEEDED(st)) {
                std::lock_guard<std::mutex> lock(fail_mutex);
                if (k < fail_batch) {
                    fail_batch = k;
                    fail_message = std::strcmp(e.message, "writing the output failed") == 0
                                       ? std::string(e.message)
                                       : evaluation_error(surface, b.S.data(), st, e);
                }
                failed = true;
                return;
            }
            if (report && progress) progress("evaluating", b.S[n - 1].face + 1, total_faces);
        }
    };
    std::vector<std::thread> pool;
    try {
        for (int t = 1; t < T; ++t) pool.emplace_back(work, t, false);
    } catch (const std::system_error &) {
        // No more threads: the ones started and this one do the work.
    }
    work(0, true);
    for (std::thread &th : pool) th.join();
    if (failed) {
        err = fail_message;
        return false;
    }

    // Curvature is not defined at an extraordinary vertex: take it just
    // inside the owning face.
    std::vector<size_t> all;
    for (const std::vector<size_t> &c : corners) all.insert(all.end(), c.begin(), c.end());
    std::vector<double> N(3 * kBatch), D(15 * kBatch);
    for (size_t at = 0; at < all.size(); at += kBatch) {
        size_t n = std::min(kBatch, all.size() - at);
        std::vector<ccs_sample> near(n);
        for (size_t i = 0; i < n; ++i) {
            ccs_sample s = out.sample(all[at + i]);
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
            out.mean_curvature[all[at + i]] = static_cast<float>(k.mean);
            out.gaussian_curvature[all[at + i]] = static_cast<float>(k.gaussian);
        }
    }
    return true;
}

}  // namespace ccs_cli
