/* OpenCL C batch kernel: one work-item per sample (ptex face, u, v). The
 * evaluation itself is eval_kernels.h, prepended to this file at build time
 * (opencl/cl_embed.c) together with the configuration #defines, so the
 * device computes exactly what the C99 core computes, in float32.
 *
 * Device layout (uploaded by cl_host.c from a built surface, surface.h):
 *   ptex[p]     = (first patch, depth) of ptex face p
 *   patches[i]  = the surface's patch records as they are (int4: word,
 *                 data, ring, coef; lib/patch_layout.h), offsets in reals
 *                 into `data`
 *   data        = the surface's data array in float (the patch level's
 *                 positions first; an EV patch's c included)
 *   grid        = the surface's grid ids (16 per interior regular patch)
 *   tables      = per used valence n at taboff[n]: lambda_max, lambda[K],
 *                 Phi[45 x K]; taboff[n] < 0 where unused
 *   samples     = (face as int bits, u, v) per sample
 * Outputs: 3 reals per sample into each non-NULL buffer; flags: 1 byte. */

/* Software prefetch, on CPU devices only (the host defines CCSK_CPU_DEVICE
 * there): OpenCL's own prefetch() is a no-op in PoCL, clang's builtin
 * becomes prefetcht0. On a 64 MB patch set it takes a bicubic kernel from
 * 11 to 47 M samples/s on 2 cores. */
#if defined(CCSK_CPU_DEVICE) && defined(__clang__)
#  define CCSK_PREFETCH(p) __builtin_prefetch(p)
#else
#  define CCSK_PREFETCH(p) ((void)(p))
#endif

/* Where sample i's patch record is (a ptex lookup and the cell). */
static inline size_t ccsk_record_of(__global const int2 *ptex, __global const float *samples, size_t i)
{
    int face = as_int(samples[3 * i]);
    int2 pi = ptex[face];
    int ci, cj;
    float a, b;
    ccsk_ptex_cell(pi.y, samples[3 * i + 1], samples[3 * i + 2], &ci, &cj, &a, &b);
    return (size_t)(pi.x + (cj << pi.y) + ci);
}

#ifdef CCS_CL_TEST_BUILD_ERROR
#error "build failure requested by CCS_CL_TEST_BUILD_ERROR (tests/opencl)"
#endif

/* Sample i into o[18] and nrm[3]; returns its flags. */
__attribute__((always_inline)) static inline unsigned ccsk_sample(
    __global const int2 *ptex, __global const int4 *patches, __global const float *data,
    __global const float *tables, __global const int *taboff, __global const int *grid,
    __global const float *samples, unsigned count, int want, size_t i, float *o, float *nrm)
{
#ifdef CCSK_CPU_DEVICE
    /* Stages ahead, as the C core's batch loop: the record of sample
     * i + 24; at i + 16 a grid patch's ids, or the first 256 bytes of the
     * data (a boundary regular patch's 192, or the start of an EV patch's
     * level-1 net, where 3/4 of its samples fall; all of its 540 bytes
     * measured slower); at i + 8 a grid patch's 16 points. */
    if (i + 24 < count) CCSK_PREFETCH(patches + ccsk_record_of(ptex, samples, i + 24));
    if (i + 16 < count) {
        int4 r = patches[ccsk_record_of(ptex, samples, i + 16)];
        if (CCS_REC_IS_GRID(r.x)) {
            CCSK_PREFETCH(grid + r.z);
        } else {
            __global const float *p = data + r.y;
            for (int l = 0; l < 4; ++l) CCSK_PREFETCH(p + 16 * l);
        }
    }
    if (i + 8 < count) {
        int4 r = patches[ccsk_record_of(ptex, samples, i + 8)];
        if (CCS_REC_IS_GRID(r.x))
            for (int k = 0; k < 16; ++k) CCSK_PREFETCH(data + 3 * grid[r.z + k]);
    }
#endif
    int face = as_int(samples[3 * i]);
    float u = samples[3 * i + 1], v = samples[3 * i + 2];
    int2 pi = ptex[face];
    int d = pi.y, ci, cj;
    float a, b;
    ccsk_ptex_cell(d, u, v, &ci, &cj, &a, &b);
    int4 rec = patches[pi.x + (cj << d) + ci];
    ccsk_patchv pv;
    ccsk_tablev tv;
    ccsk_patch_decode(rec.x, rec.y, rec.z, rec.w, data, grid, &pv);
    tv.K = CCS_NET_SIZE(CCS_REC_N(rec.x));
    tv.L = 1.0f;
    tv.lambda = tables;
    tv.phi = tables;
    if (pv.valence > 0 && pv.valence != 4) {
        __global const float *t = tables + taboff[pv.valence];
        tv.L = t[0];
        tv.lambda = t + 1;
        tv.phi = t + 1 + tv.K;
    }
    return ccsk_eval_patch(&pv, &tv, d, a, b, want, o, nrm);
}

/* The kernel for output type T (float; double where the host asks for it):
 * 3 reals per sample into each non-NULL output. */
#define CCSK_EVAL_KERNEL(name, T)                                                                                   \
    __kernel void name(__global const int2 *ptex, __global const int4 *patches, __global const float *data,         \
                       __global const float *tables, __global const int *taboff, __global const float *samples,     \
                       unsigned count, int want, __global T *P, __global T *Su, __global T *Sv, __global T *Suu,    \
                       __global T *Suv, __global T *Svv, __global T *N, __global uchar *flags,                      \
                       __global const int *grid)                                                                    \
    {                                                                                                               \
        size_t i = get_global_id(0);                                                                                \
        if (i >= count) return;                                                                                     \
        float o[18], nrm[3];                                                                                        \
        unsigned fl = ccsk_sample(ptex, patches, data, tables, taboff, grid, samples, count, want, i, o, nrm);     \
        size_t k = 3 * i;                                                                                           \
        for (int x = 0; x < 3; ++x) {                                                                               \
            if (P) P[k + x] = o[x];                                                                                 \
            if (Su) Su[k + x] = o[3 + x];                                                                           \
            if (Sv) Sv[k + x] = o[6 + x];                                                                           \
            if (Suu) Suu[k + x] = o[9 + x];                                                                         \
            if (Suv) Suv[k + x] = o[12 + x];                                                                        \
            if (Svv) Svv[k + x] = o[15 + x];                                                                        \
            if (N) N[k + x] = nrm[x];                                                                               \
        }                                                                                                           \
        if (flags) flags[i] = (uchar)fl;                                                                            \
    }

CCSK_EVAL_KERNEL(ccs_eval, float)

/* f64 outputs written by the device itself (CPU devices with cl_khr_fp64:
 * the results go straight into the caller's double arrays, no host
 * conversion pass). The computation is the same float32 one. */
#ifdef CCSK_F64_OUTPUTS
#pragma OPENCL EXTENSION cl_khr_fp64 : enable
CCSK_EVAL_KERNEL(ccs_eval_f64, double)
#endif
