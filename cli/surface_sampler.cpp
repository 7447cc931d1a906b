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

PointEvaluator::PointEvaluator(const ccs_surface *surface, const SampleRequest &req, TessMesh &out, size_t total,
                               const std::function<void(const char *, long long, long long)> &progress)
    : surface_(surface), req_(req), out_(out), total_(total), progress_(progress)
{
    if (!req.sink) {
        out.position.resize(3 * total);
        out.normal.resize(3 * total);
    }
    if (req.curvature) {
        out.mean_curvature.resize(total);
        out.gaussian_curvature.resize(total);
    }
    batches_ = (total + kBatch - 1) / kBatch;
    threads_ = eval_threads(req.threads, total);
    fail_batch_ = batches_;
    corners_.resize(static_cast<size_t>(threads_));
}

PointEvaluator::~PointEvaluator()
{
    if (!pool_.empty()) {
        failed_ = true;
        publish(total_, out_.blocks.size());
        for (std::thread &th : pool_) th.join();
    }
}

void PointEvaluator::start()
{
    try {
        for (int t = 1; t < threads_; ++t) pool_.emplace_back(&PointEvaluator::work, this, t, false);
    } catch (const std::system_error &) {
        // No more threads: the ones started and the caller do the work.
    }
}

void PointEvaluator::publish(size_t points_ready, size_t blocks_ready)
{
    {
        std::lock_guard<std::mutex> lock(ready_mutex_);
        blocks_ready_ = blocks_ready;
        ready_.store(points_ready, std::memory_order_release);
    }
    ready_cv_.notify_all();
}

void PointEvaluator::work(int t, bool report)
{
    BatchBuffers b;
    ccs_error e;
    const long long total_faces = ccs_surface_ptex_face_count(surface_);
    for (;;) {
        if (failed_.load(std::memory_order_relaxed)) return;
        size_t k = next_.fetch_add(1);
        if (k >= batches_) return;
        size_t at = k * kBatch, n = std::min(kBatch, total_ - at);
        // Wait for the builder to have made these points.
        size_t nblocks;
        {
            std::unique_lock<std::mutex> lock(ready_mutex_);
            ready_cv_.wait(lock, [&] { return ready_.load(std::memory_order_acquire) >= at + n || failed_; });
            nblocks = blocks_ready_;
        }
        if (failed_) return;
        out_.expand_samples(at, n, b.S.data(), nblocks);
        ccs_status st = eval_batch(surface_, at, n, req_, out_, b, corners_[static_cast<size_t>(t)], e);
        if (!CCS_SUCCEEDED(st)) {
            std::lock_guard<std::mutex> lock(fail_mutex_);
            if (k < fail_batch_) {
                fail_batch_ = k;
                fail_message_ = std::strcmp(e.message, "writing the output failed") == 0
                                    ? std::string(e.message)
                                    : evaluation_error(surface_, b.S.data(), st, e);
            }
            failed_ = true;
            ready_cv_.notify_all();
            return;
        }
        if (report && progress_) progress_("evaluating", b.S[n - 1].face + 1, total_faces);
    }
}

bool PointEvaluator::finish(std::string &err)
{
    publish(total_, out_.blocks.size());
    work(0, true);
    for (std::thread &th : pool_) th.join();
    pool_.clear();
    if (failed_) {
        err = fail_message_.empty() ? "evaluation stopped" : fail_message_;
        return false;
    }
    return fix_corners(err);
}

bool evaluate_points(const ccs_surface *surface, const SampleRequest &req, TessMesh &out,
                     const std::function<void(const char *, long long, long long)> &progress,
                     std::string &err)
{
    PointEvaluator ev(surface, req, out, out.point_count, progress);
    ev.start();
    return ev.finish(err);
}

bool PointEvaluator::fix_corners(std::string &err)
{
    TessMesh &out = out_;
    const ccs_surface *surface = surface_;
    const std::vector<std::vector<size_t>> &corners = corners_;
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
