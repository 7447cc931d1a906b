// Evaluation benchmark: ccsmooth (plain CC, the default paper scheme, tuned)
// against OpenSubdiv's adaptive patch evaluation.
//
// Meshes (generated here, closed, all quads, extraordinary vertices isolated
// by two plain Catmull-Clark steps of the cage, done by the small refiner
// below):
//   ev-dense: a triangulated torus, 28 x 15 x 2 = 840 triangles (valence 6
//             vertices), two CC steps -> 10080 quads with 1260 extraordinary
//             vertices (420 of valence 6, 840 of valence 3); half of all
//             patches touch one.
//   regular:  a 25 x 25 quad torus with 4 edges rotated (8 extraordinary
//             vertices of valence 3 and 5) -> two CC steps -> 10000 quads.
// Samples: 4M uniform random (ptex face, u, v); P + Su + Sv; single thread.
//   ccsmooth: ccs_surface_evaluate in batches of 4096. The two libraries'
//     passes alternate (5 each, best kept) so both see the same machine load.
//   ccsmooth sample set: the same 4M samples as one ccs_sample_set (built
//     once, its build time printed apart), ccs_sample_set_evaluate into
//     full output arrays, its passes alternating with the others; and
//     ccs_sample_set_evaluate_grouped (outputs in the set's order).
//     ccs_surface_evaluate writes P into a full array but Su and Sv into
//     one 4096-sample buffer reused (in cache), which favours it a little.
//   OpenSubdiv (when built with it): Far::TopologyRefiner::RefineAdaptive,
//     Far::PatchTableFactory (default end caps: Gregory basis), stencils for
//     the refined and local points, Far::PatchMap::FindPatch per sample and
//     Osd::CpuEvaluator::EvalPatches per batch (float32, as Osd's CPU
//     evaluator works). The timed OpenSubdiv loop includes FindPatch, since
//     ccsmooth's input is (face,u,v) too; EvalPatches alone is printed too.
// Memory: ccs_surface_bytes / bound against the heap held by the OpenSubdiv
// objects (glibc mallinfo2 deltas), and getrusage maxrss before/after each
// build.
// Usage: bench_eval [samples] [osd_isolation_level]
// The last line is: ratio_vs_opensubdiv=<ccs rate / osd rate> samples_per_s=<ccs rate>
// for the ev-dense mesh with the library's default scheme; the line before
// it set_ratio_vs_opensubdiv=<the smaller of the two meshes' set rate / osd
// rate> (default scheme). Each also gives fraction_of_memory_bound=<rate /
// this machine's memory bound for the same samples> (memory_bound_rate).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <utility>
#include <vector>
#include <sys/resource.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "ccsmooth.h"

#ifdef CCS_HAVE_OSD
#include <opensubdiv/far/patchMap.h>
#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/stencilTableFactory.h>
#include <opensubdiv/osd/cpuEvaluator.h>
#include <opensubdiv/osd/cpuPatchTable.h>
#include <opensubdiv/osd/cpuVertexBuffer.h>
#include "../osd/osd_common.h"
#endif

#include "bench_meshes.h"

static long heap_bytes() {
#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 33))
    struct mallinfo2 mi = mallinfo2();
    return (long)mi.uordblks + (long)mi.hblkhd;
#else
    return -1;
#endif
}

static long maxrss_kb() {
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return ru.ru_maxrss;
}

static double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Result { double ccs_rate, set_rate, osd_rate, osd_eval_only_rate, gap, diag, bound_rate, grouped_rate; bool have_osd; };

// This machine's memory bound for these samples: per sample, the 6 lines of
// a 384-byte block (a regular patch's data, the least a sample reads)
// picked by its ptex face and quadrant in an array of the surface's size,
// the blocks 16 samples ahead prefetched as the evaluators do, and its P,
// Su, Sv (72 bytes) written in the caller's order; no arithmetic. Best of
// 3 passes.
static double memory_bound_rate(const std::vector<ccs_sample> &smp, size_t surface_bytes) {
    size_t nblk = std::max<size_t>(surface_bytes / 384, 1), n = smp.size();
    std::vector<double> data(48 * nblk, 1.0), out(9 * n);
    auto block = [&](size_t i) {
        const ccs_sample &q = smp[i];
        size_t key = 4 * (size_t)q.face + (q.u >= 0.5) + 2 * (q.v >= 0.5);
        return (key * 2654435761u) % nblk;
    };
    double best = 1e300, sink = 0;
    for (int rep = 0; rep < 3; ++rep) {
        auto t0 = std::chrono::steady_clock::now();
        for (size_t i = 0; i < n; ++i) {
            if (i + 16 < n) {
                const double *f = &data[48 * block(i + 16)];
                for (int l = 0; l < 48; l += 8) __builtin_prefetch(f + l);
            }
            const double *b = &data[48 * block(i)];
            double a = b[0] + b[8] + b[16] + b[24] + b[32] + b[40];
            for (int k = 0; k < 9; ++k) out[9 * i + k] = a;
        }
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        sink += out[n / 2];
    }
    if (sink == 42.0) std::printf(" ");
    return n / best;
}

static Result bench(const char *label, const Mesh &m, size_t nsamples, int osd_level, const ccs_scheme *scheme, const char *sname) {
    Result res = {0, 0, 0, 0, 0, 0, 0, 0, false};
    int nf = (int)m.sizes.size();
    ccs_mesh cm = {};
    cm.vertex_count = m.nv(); cm.positions = &m.pos[0]; cm.position_stride = 0;
    cm.face_count = nf; cm.face_sizes = &m.sizes[0]; cm.face_vertices = &m.verts[0];
    size_t bound = 0;
    ccs_error err;
    if (ccs_surface_memory_bound(&cm, scheme, &bound) != ccs_status_ok) { std::printf("%s: memory_bound failed\n", label); std::exit(1); }
    long rss0 = maxrss_kb(), heap0 = heap_bytes();
    double t0 = now();
    void *mem = std::malloc(bound);
    ccs_surface *s = 0;
    ccs_status st = ccs_surface_build(&cm, scheme, mem, bound, &s, &err);
    double tb = now() - t0;
    if (st != ccs_status_ok) { std::printf("%s: build: %s\n", label, err.message); std::exit(1); }
    long rss1 = maxrss_kb(), heap1 = heap_bytes();
    int np = ccs_surface_ptex_face_count(s);
    std::printf("[%s, %s] %d quads, %d vertices, %d ptex faces, isolation steps %d\n", label, sname, nf, m.nv(), np, ccs_surface_isolation_level(s));
    std::printf("  ccsmooth build %.3f s: surface %zu bytes (bound %zu), heap +%ld bytes, maxrss %ld -> %ld KiB\n",
                tb, ccs_surface_bytes(s), bound, heap1 - heap0, rss0, rss1);

    // samples (same sequence for both)
    std::vector<ccs_sample> smp(nsamples);
    unsigned long long x = 0x9E3779B97F4A7C15ull;
    for (size_t i = 0; i < nsamples; ++i) {
        x ^= x >> 12; x ^= x << 25; x ^= x >> 27; unsigned long long r1 = x * 2685821657736338717ull;
        x ^= x >> 12; x ^= x << 25; x ^= x >> 27; unsigned long long r2 = x * 2685821657736338717ull;
        x ^= x >> 12; x ^= x << 25; x ^= x >> 27; unsigned long long r3 = x * 2685821657736338717ull;
        smp[i].face = (int)((r1 >> 11) % (unsigned long long)np);
        smp[i].u = (double)(r2 >> 11) * (1.0 / 9007199254740992.0);
        smp[i].v = (double)(r3 >> 11) * (1.0 / 9007199254740992.0);
    }
    const size_t B = 4096;
    std::vector<double> P(3 * nsamples), Su(3 * B), Sv(3 * B);
    // one timed pass over all samples; passes of both libraries alternate
    // below so that they see the same machine load
    auto ccs_pass = [&]() {
        double t = now();
        for (size_t i = 0; i < nsamples; i += B) {
            size_t n = std::min(B, nsamples - i);
            ccs_outputs out;
            std::memset(&out, 0, sizeof out);
            out.P = &P[3 * i]; out.Su = &Su[0]; out.Sv = &Sv[0];
            if (!CCS_SUCCEEDED(ccs_surface_evaluate(s, &smp[i], n, &out, &err))) { std::printf("evaluate failed: %s\n", err.message); std::exit(1); }
        }
        return now() - t;
    };
    // The same samples as one prepared set (ccs_sample_set_build once,
    // timed apart), evaluated whole: outputs in the samples' order, so
    // every output is a full array here.
    size_t set_bytes = ccs_sample_set_bytes(s, nsamples);
    void *set_mem = std::malloc(set_bytes);
    ccs_sample_set *set = 0;
    double ts0 = now();
    if (ccs_sample_set_build(s, &smp[0], nsamples, set_mem, set_bytes, &set, &err) != ccs_status_ok) {
        std::printf("sample set build failed: %s\n", err.message); std::exit(1);
    }
    double tset = now() - ts0;
    std::printf("  ccsmooth sample set build %.3f s (%.3g samples/s): %zu bytes (%.2f per sample)\n", tset,
                nsamples / tset, set_bytes, (double)set_bytes / nsamples);
    std::vector<double> sP(3 * nsamples), sSu(3 * nsamples), sSv(3 * nsamples);
    auto set_pass = [&]() {
        double t = now();
        ccs_outputs out;
        std::memset(&out, 0, sizeof out);
        out.P = &sP[0]; out.Su = &sSu[0]; out.Sv = &sSv[0];
        if (ccs_sample_set_evaluate(s, set, &out, &err) != ccs_status_ok) { std::printf("set evaluate failed: %s\n", err.message); std::exit(1); }
        return now() - t;
    };
    // The same set with grouped outputs (the set's order, sequential
    // writes), into full arrays too.
    std::vector<double> gP(3 * nsamples), gSu(3 * nsamples), gSv(3 * nsamples);
    auto grouped_pass = [&]() {
        double t = now();
        ccs_outputs out;
        std::memset(&out, 0, sizeof out);
        out.P = &gP[0]; out.Su = &gSu[0]; out.Sv = &gSv[0];
        if (ccs_sample_set_evaluate_grouped(s, set, &out, &err) != ccs_status_ok) { std::printf("grouped evaluate failed: %s\n", err.message); std::exit(1); }
        return now() - t;
    };
    double bestgrp = 1e300;
    const int reps = 5;
    double best = 1e300, bestset = 1e300;
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (int i = 0; i < m.nv(); ++i) for (int c = 0; c < 3; ++c) { lo[c] = std::min(lo[c], m.pos[3*i+c]); hi[c] = std::max(hi[c], m.pos[3*i+c]); }
    res.diag = std::sqrt((hi[0]-lo[0])*(hi[0]-lo[0]) + (hi[1]-lo[1])*(hi[1]-lo[1]) + (hi[2]-lo[2])*(hi[2]-lo[2]));

#ifdef CCS_HAVE_OSD
    {
        using namespace OpenSubdiv;
        long rss2 = maxrss_kb(), heap2 = heap_bytes();
        double t1 = now();
        Far::TopologyRefiner *ref = ccs_osd::make_refiner(m.nv(), nf, &m.sizes[0], &m.verts[0]);
        Far::TopologyRefiner::AdaptiveOptions ao(osd_level);
        ref->RefineAdaptive(ao);
        Far::PatchTableFactory::Options po(osd_level);  // default end caps
        const Far::PatchTable *pt = Far::PatchTableFactory::Create(*ref, po);
        Far::StencilTableFactory::Options so;
        so.generateOffsets = true;
        so.generateIntermediateLevels = true;
        const Far::StencilTable *vst = Far::StencilTableFactory::Create(*ref, so);
        if (const Far::StencilTable *lst = pt->GetLocalPointStencilTable()) {
            const Far::StencilTable *comb = Far::StencilTableFactory::AppendLocalPointStencilTable(*ref, vst, lst);
            delete vst;
            vst = comb;
        }
        int ncoarse = ref->GetLevel(0).GetNumVertices();
        int ntotal = ncoarse + vst->GetNumStencils();
        Osd::CpuVertexBuffer *vb = Osd::CpuVertexBuffer::Create(3, ntotal);
        std::vector<float> fpos(m.pos.begin(), m.pos.end());
        vb->UpdateData(&fpos[0], 0, ncoarse);
        Osd::BufferDescriptor srcDesc(0, 3, 3), dstDesc(ncoarse * 3, 3, 3);
        Osd::CpuEvaluator::EvalStencils(vb, srcDesc, vb, dstDesc, vst);
        Osd::CpuPatchTable *cpt = Osd::CpuPatchTable::Create(pt);
        Far::PatchMap *pm = new Far::PatchMap(*pt);
        double tb2 = now() - t1;
        long rss3 = maxrss_kb(), heap3 = heap_bytes();
        std::printf("  OpenSubdiv adaptive level %d build %.3f s: %d patches, %d stencils; heap +%ld bytes "
                    "(refiner + patch table + stencils + vertex buffer + patch map), maxrss %ld -> %ld KiB\n",
                    osd_level, tb2, pt->GetNumPatchesTotal(), vst->GetNumStencils(), heap3 - heap2, rss2, rss3);
        std::vector<Osd::PatchCoord> pc(B);
        std::vector<float> oP(3 * nsamples), oDu(3 * B), oDv(3 * B);
        Osd::BufferDescriptor d3(0, 3, 3);
        double bestosd = 1e300, besteval = 1e300;
        const float *src = vb->BindCpuBuffer();
        for (int rep = 0; rep < reps; ++rep) {
            best = std::min(best, ccs_pass());
            bestset = std::min(bestset, set_pass());
            bestgrp = std::min(bestgrp, grouped_pass());
            double t = now(), te = 0;
            for (size_t i = 0; i < nsamples; i += B) {
                size_t n = std::min(B, nsamples - i);
                for (size_t k = 0; k < n; ++k) {
                    const ccs_sample &q = smp[i + k];
                    const Far::PatchTable::PatchHandle *h = pm->FindPatch(q.face, q.u, q.v);
                    pc[k] = Osd::PatchCoord(*h, (float)q.u, (float)q.v);
                }
                double te0 = now();
                Osd::CpuEvaluator::EvalPatches(src, d3, &oP[3 * i], d3, &oDu[0], d3, &oDv[0], d3, (int)n, &pc[0],
                                               cpt->GetPatchArrayBuffer(), cpt->GetPatchIndexBuffer(), cpt->GetPatchParamBuffer());
                te += now() - te0;
            }
            bestosd = std::min(bestosd, now() - t);
            besteval = std::min(besteval, te);
        }
        res.ccs_rate = nsamples / best;
        res.set_rate = nsamples / bestset;
        std::printf("  ccsmooth: %zu samples (P+Su+Sv) in %.3f s (best of %d): %.4g samples/s\n", nsamples, best, reps, res.ccs_rate);
        res.osd_rate = nsamples / bestosd;
        res.osd_eval_only_rate = nsamples / besteval;
        res.have_osd = true;
        // faces of the (all-quad) mesh touching an extraordinary vertex
        std::vector<int> fcount(m.nv(), 0);
        for (size_t k = 0; k < m.verts.size(); ++k) ++fcount[m.verts[k]];
        std::vector<char> ev_face(nf, 0);
        for (int f = 0; f < nf; ++f)
            for (int k = 0; k < 4; ++k) if (fcount[m.verts[4 * f + k]] != 4) ev_face[f] = 1;
        double gap = 0, gapreg = 0, gapev = 0;
        size_t nev = 0;
        for (size_t i = 0; i < nsamples; ++i) {
            double d[3] = {P[3*i] - oP[3*i], P[3*i+1] - oP[3*i+1], P[3*i+2] - oP[3*i+2]};
            double e = std::sqrt(d[0]*d[0] + d[1]*d[1] + d[2]*d[2]);
            gap = std::max(gap, e);
            if (ev_face[smp[i].face]) { gapev = std::max(gapev, e); ++nev; }
            else gapreg = std::max(gapreg, e);
        }
        res.gap = gap;
        std::printf("  OpenSubdiv: FindPatch + EvalPatches %.4g samples/s, EvalPatches alone %.4g samples/s (float32)\n",
                    res.osd_rate, res.osd_eval_only_rate);
        std::printf("  ratio ccsmooth/OpenSubdiv %.3f (vs EvalPatches alone %.3f)\n", res.ccs_rate / res.osd_rate,
                    res.ccs_rate / res.osd_eval_only_rate);
        std::printf("  ccsmooth sample set: %.4g samples/s (%.3f x the one-shot call), ratio set/OpenSubdiv %.3f "
                    "(vs EvalPatches alone %.3f)\n", res.set_rate, res.set_rate / res.ccs_rate,
                    res.set_rate / res.osd_rate, res.set_rate / res.osd_eval_only_rate);
        std::printf("  accuracy gap: max |P_osd - P_ccs| = %.3g (%.3g of the bbox diagonal %.4g); on faces touching an EV "
                    "(%zu samples) %.3g, elsewhere %.3g (float32 rounding)\n",
                    gap, gap / res.diag, res.diag, nev, gapev, gapreg);
        delete pm; delete cpt; delete vb; delete vst; delete pt; delete ref;
    }
#else
    (void)osd_level;
    for (int rep = 0; rep < reps; ++rep) {
        best = std::min(best, ccs_pass());
        bestset = std::min(bestset, set_pass());
        bestgrp = std::min(bestgrp, grouped_pass());
    }
    res.ccs_rate = nsamples / best;
    res.set_rate = nsamples / bestset;
    std::printf("  ccsmooth: %zu samples (P+Su+Sv) in %.3f s (best of %d): %.4g samples/s\n", nsamples, best, reps, res.ccs_rate);
    std::printf("  ccsmooth sample set: %.4g samples/s (%.3f x the one-shot call)\n", res.set_rate, res.set_rate / res.ccs_rate);
    std::printf("  OpenSubdiv: not built\n");
#endif
    res.grouped_rate = nsamples / bestgrp;
    std::printf("  ccsmooth sample set, grouped outputs: %.4g samples/s (%.3f x the set in the samples' order, %.3f x "
                "the one-shot call)", res.grouped_rate, res.grouped_rate / res.set_rate, res.grouped_rate / res.ccs_rate);
    if (res.have_osd) std::printf(", ratio grouped/OpenSubdiv %.3f", res.grouped_rate / res.osd_rate);
    std::printf("\n");
    {   // grouped position j holds sample order[j], bit for bit
        std::vector<size_t> order(nsamples);
        if (ccs_sample_set_order(set, &order[0], &err) != ccs_status_ok) { std::printf("set order failed\n"); std::exit(1); }
        for (size_t j = 0; j < nsamples; ++j)
            if (std::memcmp(&gP[3 * j], &P[3 * order[j]], sizeof(double) * 3) != 0) { std::printf("grouped P differs\n"); std::exit(1); }
    }
    res.bound_rate = memory_bound_rate(smp, ccs_surface_bytes(s));
    std::printf("  memory bound (6 random lines + 72 bytes written a sample, no arithmetic): %.4g samples/s; "
                "one-shot at %.3f of it, set at %.3f\n", res.bound_rate, res.ccs_rate / res.bound_rate,
                res.set_rate / res.bound_rate);
    // the set gives the one-shot call's values, bit for bit
    if (std::memcmp(&sP[0], &P[0], sizeof(double) * 3 * nsamples) != 0) { std::printf("sample set P differs\n"); std::exit(1); }
    std::free(set_mem);
    std::free(mem);
    return res;
}

int main(int argc, char **argv) {
    size_t ns = argc > 1 ? (size_t)std::atof(argv[1]) : 4000000;
    int osd_level = argc > 2 ? std::atoi(argv[2]) : 3;
    Mesh dense = cc_step(cc_step(torus_grid(28, 15, 3.0, 1.2, true)));
    Mesh reg0 = torus_grid(25, 25, 3.0, 1.0, false);
    rotate_edge(reg0, 3 * 25 + 5, 4 * 25 + 5);
    rotate_edge(reg0, 12 * 25 + 17, 12 * 25 + 18);
    rotate_edge(reg0, 20 * 25 + 3, 21 * 25 + 3);
    rotate_edge(reg0, 7 * 25 + 20, 7 * 25 + 21);
    Mesh regular = cc_step(cc_step(reg0));
    ccs_scheme cc = {ccs_rule_catmull_clark, 0}, tuned = {ccs_rule_tuned, 0};
    std::printf("bench_eval: %zu samples, OpenSubdiv isolation level %d\n", ns, osd_level);
    Result r1 = bench("regular", regular, ns, osd_level, &cc, "CC");
    Result r0 = bench("regular", regular, ns, osd_level, NULL, "paper default");
    bench("ev-dense", dense, ns, osd_level, &cc, "CC");
    Result r2 = bench("ev-dense", dense, ns, osd_level, NULL, "paper default");
    /* The tuned rule runs through the same evaluator: its row should match
     * the paper row (issue 5: within 5 %). */
    Result r3 = bench("ev-dense", dense, ns, osd_level, &tuned, "tuned");
    std::printf("tuned/paper rate on the ev-dense mesh: %.3f\n", r3.ccs_rate / r2.ccs_rate);
    (void)r1;
    /* Prepared sets (issue 17): the smaller ratio of the two meshes'
     * default-scheme rows. */
    double set_bound = std::min(r0.set_rate / r0.bound_rate, r2.set_rate / r2.bound_rate);
    if (r2.have_osd)
        std::printf("set_ratio_vs_opensubdiv=%.4g fraction_of_memory_bound=%.3f\n",
                    std::min(r0.set_rate / r0.osd_rate, r2.set_rate / r2.osd_rate), set_bound);
    else
        std::printf("set_ratio_vs_opensubdiv=nan fraction_of_memory_bound=%.3f\n", set_bound);
    if (r2.have_osd)
        std::printf("ratio_vs_opensubdiv=%.4g samples_per_s=%.4g fraction_of_memory_bound=%.3f\n",
                    r2.ccs_rate / r2.osd_rate, r2.ccs_rate, r2.ccs_rate / r2.bound_rate);
    else
        std::printf("ratio_vs_opensubdiv=nan samples_per_s=%.4g fraction_of_memory_bound=%.3f\n", r2.ccs_rate,
                    r2.ccs_rate / r2.bound_rate);
    return 0;
}
