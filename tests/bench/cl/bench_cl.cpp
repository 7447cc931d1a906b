// OpenCL batch evaluator benchmark (issue 7): 16M random samples, P+Su+Sv,
// on the two ~10k-quad meshes of tests/bench/bench_eval.cpp (generated the
// same way: the generator below is copied from it, so the meshes are the
// same; ev-dense = twice-refined triangulated torus, 1260 EVs; regular =
// 25x25 quad torus with 4 rotated edges, refined twice), with the library's
// default scheme (paper rule at delta*(n)).
//
// For each mesh, in one run, on the same samples:
//   cl:  ccs_cl_evaluate, f32 host buffers (and f64): end to end (sample
//        checks, conversion to the device format, transfers, kernel) and the
//        kernel alone (profiling events)
//   cpu: ccs_surface_evaluate, 1 thread (f64)
//   osd: OpenSubdiv Far adaptive level 3 + Osd::OmpEvaluator::EvalPatches
//        with 2 OpenMP threads (float32); PatchMap::FindPatch is done before
//        the timed call and reported separately, so the OpenSubdiv figure is
//        its evaluation alone (the most favourable reading for it). Falls back
//        to Osd::CpuEvaluator when built without OpenMP.
//   cl set: the same samples as a prepared set (ccs_sample_set_build, then
//        ccs_cl_sample_set_upload once): ccs_cl_sample_set_evaluate (caller's
//        order) and _grouped (the set's order), f32 host buffers
// Line before the last: cl_set_samples_per_s=<caller's order, ev-dense>
//            cl_set_grouped_samples_per_s=<set's order, ev-dense>
// Last line: cl_samples_per_s=<end-to-end f32 rate, ev-dense>
//            ratio_vs_omp=<that / OmpEvaluator rate, ev-dense>
// Usage: bench_cl [samples=16e6] [osd_level=3]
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

#include "ccsmooth.h"
#include "ccsmooth_cl.h"

#ifdef CCS_HAVE_OSD
#include <opensubdiv/far/patchMap.h>
#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/stencilTableFactory.h>
#include <opensubdiv/osd/cpuEvaluator.h>
#include <opensubdiv/osd/cpuPatchTable.h>
#include <opensubdiv/osd/cpuVertexBuffer.h>
#ifdef CCS_HAVE_OMP
#include <omp.h>
#include <opensubdiv/osd/ompEvaluator.h>
#endif
#include "../../osd/osd_common.h"
#endif

#include "../bench_meshes.h"


static double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Result { double cl_e2e, cl_kernel, cl_e2e64, cpu, osd, set, set_grouped; };

static Result bench(ccs_cl_context *ctx, const char *label, const Mesh &m, size_t ns, int osd_level) {
    Result res = {0, 0, 0, 0, 0, 0, 0};
    int nf = (int)m.sizes.size();
    ccs_mesh cm = {};
    cm.vertex_count = m.nv(); cm.positions = &m.pos[0]; cm.position_stride = 0;
    cm.face_count = nf; cm.face_sizes = &m.sizes[0]; cm.face_vertices = &m.verts[0];
    size_t bound = 0;
    ccs_error err;
    ccs_surface_memory_bound(&cm, NULL, &bound);
    void *mem = std::malloc(bound);
    ccs_surface *s = 0;
    if (ccs_surface_build(&cm, NULL, mem, bound, &s, &err) != ccs_status_ok) { std::printf("%s: build: %s\n", label, err.message); std::exit(1); }
    int np = ccs_surface_ptex_face_count(s);
    ccs_cl_surface *cs = 0;
    ccs_cl_error ce;
    double t0 = now();
    if (ccs_cl_surface_upload(ctx, s, &cs, &ce) != ccs_cl_status_ok) { std::printf("upload: %s\n", ce.message); std::exit(1); }
    double tup = now() - t0;
    std::printf("[%s] %d quads, %d ptex faces; surface %zu bytes, device copy %zu bytes (upload %.3f s)\n", label, nf, np,
                ccs_surface_bytes(s), ccs_cl_surface_bytes(cs), tup);
    std::vector<ccs_sample> smp(ns);
    unsigned long long x = 0x9E3779B97F4A7C15ull;
    for (size_t i = 0; i < ns; ++i) {
        x ^= x >> 12; x ^= x << 25; x ^= x >> 27; unsigned long long r1 = x * 2685821657736338717ull;
        x ^= x >> 12; x ^= x << 25; x ^= x >> 27; unsigned long long r2 = x * 2685821657736338717ull;
        x ^= x >> 12; x ^= x << 25; x ^= x >> 27; unsigned long long r3 = x * 2685821657736338717ull;
        smp[i].face = (int)((r1 >> 11) % (unsigned long long)np);
        smp[i].u = (double)(r2 >> 11) * (1.0 / 9007199254740992.0);
        smp[i].v = (double)(r3 >> 11) * (1.0 / 9007199254740992.0);
    }
    std::vector<float> f(9 * ns);
    ccs_cl_outputs o;
    std::memset(&o, 0, sizeof o);
    o.precision = ccs_cl_f32;
    o.P = &f[0]; o.Su = &f[3 * ns]; o.Sv = &f[6 * ns];
    ccs_cl_timing tm;
    ccs_cl_evaluate(cs, &smp[0], std::min(ns, (size_t)100000), &o, &tm, &ce);  // warm-up
    double best = 1e300, bestk = 1e300;
    size_t batches = 0;
    for (int rep = 0; rep < 2; ++rep) {
        double t = now();
        if (ccs_cl_evaluate(cs, &smp[0], ns, &o, &tm, &ce) != ccs_cl_status_ok) { std::printf("cl: %s\n", ce.message); std::exit(1); }
        best = std::min(best, now() - t);
        bestk = std::min(bestk, tm.kernel_s);
        batches = tm.batches;
    }
    res.cl_e2e = ns / best; res.cl_kernel = ns / bestk;
    std::printf("  cl  (%s): end to end %.3f s = %.4g samples/s; kernel %.3f s = %.4g samples/s; %zu device batches; f32 buffers\n",
                ccs_cl_device_name(ctx), best, res.cl_e2e, bestk, res.cl_kernel, batches);
    std::vector<double> d(9 * ns);
    ccs_cl_outputs o64 = o;
    o64.precision = ccs_cl_f64;
    o64.P = &d[0]; o64.Su = &d[3 * ns]; o64.Sv = &d[6 * ns];
    double t = now();
    ccs_cl_evaluate(cs, &smp[0], ns, &o64, &tm, &ce);
    res.cl_e2e64 = ns / (now() - t);
    std::printf("  cl  f64 host buffers: end to end %.4g samples/s\n", res.cl_e2e64);
    // CPU core path, 1 thread, f64 (into d).
    ccs_outputs co;
    std::memset(&co, 0, sizeof co);
    co.P = &d[0]; co.Su = &d[3 * ns]; co.Sv = &d[6 * ns];
    t = now();
    if (!CCS_SUCCEEDED(ccs_surface_evaluate(s, &smp[0], ns, &co, &err))) { std::printf("cpu: %s\n", err.message); std::exit(1); }
    double tc = now() - t;
    res.cpu = ns / tc;
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (int i = 0; i < m.nv(); ++i) for (int c = 0; c < 3; ++c) { lo[c] = std::min(lo[c], m.pos[3*i+c]); hi[c] = std::max(hi[c], m.pos[3*i+c]); }
    double diag = std::sqrt((hi[0]-lo[0])*(hi[0]-lo[0]) + (hi[1]-lo[1])*(hi[1]-lo[1]) + (hi[2]-lo[2])*(hi[2]-lo[2]));
    double gap = 0;
    for (size_t i = 0; i < 3 * ns; i += 3) {
        double e = std::sqrt((f[i]-d[i])*(f[i]-d[i]) + (f[i+1]-d[i+1])*(f[i+1]-d[i+1]) + (f[i+2]-d[i+2])*(f[i+2]-d[i+2]));
        gap = std::max(gap, e);
    }
    std::printf("  cpu (ccs_surface_evaluate, 1 thread, f64): %.3f s = %.4g samples/s; max |P_cl - P_cpu| = %.3g of the diagonal\n",
                tc, res.cpu, gap / diag);
    // The same samples as a prepared set (built on the CPU, uploaded once):
    // outputs in the caller's order, and in the set's order.
    {
        size_t sb = ccs_sample_set_bytes(s, ns);
        void *smem = std::malloc(sb);
        ccs_sample_set *set = 0;
        ccs_cl_sample_set *dset = 0;
        t0 = now();
        if (ccs_sample_set_build(s, &smp[0], ns, smem, sb, &set, &err) != ccs_status_ok) { std::printf("set: %s\n", err.message); std::exit(1); }
        double tb = now() - t0;
        t0 = now();
        if (ccs_cl_sample_set_upload(cs, set, &dset, &ce) != ccs_cl_status_ok) { std::printf("set upload: %s\n", ce.message); std::exit(1); }
        double tu = now() - t0;
        double bs = 1e300, bg = 1e300, bks = 1e300, bkg = 1e300;
        for (int rep = 0; rep < 2; ++rep) {
            double t1 = now();
            if (ccs_cl_sample_set_evaluate(cs, dset, &o, &tm, &ce) != ccs_cl_status_ok) { std::printf("cl set: %s\n", ce.message); std::exit(1); }
            bs = std::min(bs, now() - t1);
            bks = std::min(bks, tm.kernel_s);
            t1 = now();
            if (ccs_cl_sample_set_evaluate_grouped(cs, dset, &o, &tm, &ce) != ccs_cl_status_ok) { std::printf("cl set: %s\n", ce.message); std::exit(1); }
            bg = std::min(bg, now() - t1);
            bkg = std::min(bkg, tm.kernel_s);
        }
        res.set = ns / bs; res.set_grouped = ns / bg;
        std::printf("  cl  prepared set (CPU build %.3f s, upload %.3f s, %zu device bytes): caller's order %.4g samples/s "
                    "(kernels %.4g), set's order %.4g samples/s (kernels %.4g); f32 buffers\n", tb, tu,
                    ccs_cl_sample_set_bytes(dset), res.set, ns / bks, res.set_grouped, ns / bkg);
        ccs_cl_sample_set_release(dset);
        std::free(smem);
    }
#ifdef CCS_HAVE_OSD
    {
        using namespace OpenSubdiv;
        Far::TopologyRefiner *ref = ccs_osd::make_refiner(m.nv(), nf, &m.sizes[0], &m.verts[0]);
        Far::TopologyRefiner::AdaptiveOptions ao(osd_level);
        ref->RefineAdaptive(ao);
        Far::PatchTableFactory::Options po(osd_level);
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
        std::vector<Osd::PatchCoord> pc(ns);
        t = now();
        for (size_t k = 0; k < ns; ++k) {
            const Far::PatchTable::PatchHandle *h = pm->FindPatch(smp[k].face, smp[k].u, smp[k].v);
            pc[k] = Osd::PatchCoord(*h, (float)smp[k].u, (float)smp[k].v);
        }
        double tfind = now() - t;
        Osd::BufferDescriptor d3(0, 3, 3);
        const float *src = vb->BindCpuBuffer();
        const char *which = "CpuEvaluator (1 thread; libosdCPU without OpenMP)";
        double besto = 1e300;
        for (int rep = 0; rep < 2; ++rep) {
            t = now();
#ifdef CCS_HAVE_OMP
            Osd::OmpEvaluator::EvalPatches(src, d3, &f[0], d3, &f[3 * ns], d3, &f[6 * ns], d3, (int)ns, &pc[0],
                                           cpt->GetPatchArrayBuffer(), cpt->GetPatchIndexBuffer(), cpt->GetPatchParamBuffer());
            which = "OmpEvaluator";
#else
            Osd::CpuEvaluator::EvalPatches(src, d3, &f[0], d3, &f[3 * ns], d3, &f[6 * ns], d3, (int)ns, &pc[0],
                                           cpt->GetPatchArrayBuffer(), cpt->GetPatchIndexBuffer(), cpt->GetPatchParamBuffer());
#endif
            besto = std::min(besto, now() - t);
        }
        res.osd = ns / besto;
#ifdef CCS_HAVE_OMP
        std::printf("  osd Osd::OmpEvaluator::EvalPatches, %d OpenMP threads, float32: %.3f s = %.4g samples/s "
                    "(FindPatch beforehand, 1 thread: %.3f s)\n", omp_get_max_threads(), besto, res.osd, tfind);
#else
        std::printf("  osd %s: %.3f s = %.4g samples/s (FindPatch beforehand: %.3f s)\n", which, besto, res.osd, tfind);
#endif
        (void)which;
        delete pm; delete cpt; delete vb; delete vst; delete pt; delete ref;
    }
#else
    (void)osd_level;
    std::printf("  osd: OpenSubdiv not built\n");
#endif
    std::printf("  ratios: cl end-to-end / cpu 1 thread = %.3g; cl / osd = %.3g; cl kernel / osd = %.3g\n",
                res.cl_e2e / res.cpu, res.osd > 0 ? res.cl_e2e / res.osd : NAN, res.osd > 0 ? res.cl_kernel / res.osd : NAN);
    ccs_cl_surface_release(cs);
    std::free(mem);
    return res;
}

int main(int argc, char **argv) {
    size_t ns = argc > 1 ? (size_t)std::atof(argv[1]) : 16000000;
    int osd_level = argc > 2 ? std::atoi(argv[2]) : 3;
#ifdef CCS_HAVE_OMP
    omp_set_num_threads(2);
#endif
    ccs_cl_context *ctx = 0;
    ccs_cl_error ce;
    double t0 = now();
    ccs_cl_status st = ccs_cl_context_create(NULL, &ctx, &ce);
    if (st != ccs_cl_status_ok) { std::printf("no OpenCL context: %s: %s\n", ccs_cl_status_string(st), ce.message); return 1; }
    std::printf("bench_cl: %zu samples, P+Su+Sv, default scheme; device %s (program %s in %.2f s)\n", ns,
                ccs_cl_device_name(ctx), ccs_cl_program_from_cache(ctx) ? "from cache" : "compiled", now() - t0);
    Mesh dense = cc_step(cc_step(torus_grid(28, 15, 3.0, 1.2, true)));
    Mesh reg0 = torus_grid(25, 25, 3.0, 1.0, false);
    rotate_edge(reg0, 3 * 25 + 5, 4 * 25 + 5);
    rotate_edge(reg0, 12 * 25 + 17, 12 * 25 + 18);
    rotate_edge(reg0, 20 * 25 + 3, 21 * 25 + 3);
    rotate_edge(reg0, 7 * 25 + 20, 7 * 25 + 21);
    Mesh regular = cc_step(cc_step(reg0));
    bench(ctx, "regular", regular, ns, osd_level);
    Result r = bench(ctx, "ev-dense", dense, ns, osd_level);
    ccs_cl_context_destroy(ctx);
    std::printf("cl_set_samples_per_s=%.4g cl_set_grouped_samples_per_s=%.4g\n", r.set, r.set_grouped);
    std::printf("cl_samples_per_s=%.4g ratio_vs_omp=%.4g\n", r.cl_e2e, r.osd > 0 ? r.cl_e2e / r.osd : NAN);
    return 0;
}
