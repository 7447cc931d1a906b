/* Prepared sample sets on the device (cl_set.c uploads them from a
 * ccs_sample_set, lib/sample_set.h). Appended after ccs_eval.cl.
 *
 * Device layout of a set, in the set's (grouped) order j:
 *   ent[j]   = (s, t as int bits, caller index, patch record)
 *   info[j]  = m | cell << 16 | depth << 24 (cell: cu | cv << 2 | kind << 4)
 *   lanes[c] = (first entry, count 1..8, 0, 0): up to 8 entries of one
 *              group whose samples share one 16-point patch (a regular
 *              patch, or one cell of an EV patch's stored level net)
 *   other[k] = an entry evaluated alone (the vertex itself, fan patches,
 *              deep EV levels, or every entry when second derivatives are
 *              asked for)
 * ccs_set_lanes evaluates a lane chunk in float8: PoCL does not vectorise
 * the scalar kernels across work-items (it emits scalar code), but it
 * compiles OpenCL vector types to SIMD, so the 8 samples of a chunk run as
 * one. Outputs land at the caller's index, or with `grouped` at j. */

/* A set entry's kinds (lib/sample_set.h). */
#define CCSK_SK_REGULAR 0
#define CCSK_SK_CORNER 1
#define CCSK_SK_FAN 2
#define CCSK_SK_NET 3
#define CCSK_SK_DEEP 4

/* o, nrm of entry j into the outputs at k (3 reals each). */
#define CCSK_SET_PUT(T)                                                                          \
    {                                                                                            \
        for (int x = 0; x < 3; ++x) {                                                            \
            if (P) P[k + x] = (T)o[x];                                                           \
            if (Su) Su[k + x] = (T)o[3 + x];                                                     \
            if (Sv) Sv[k + x] = (T)o[6 + x];                                                     \
            if (Suu) Suu[k + x] = (T)o[9 + x];                                                   \
            if (Suv) Suv[k + x] = (T)o[12 + x];                                                  \
            if (Svv) Svv[k + x] = (T)o[15 + x];                                                  \
            if (N) N[k + x] = (T)nrm[x];                                                         \
        }                                                                                        \
    }

#define CCSK_SET_ARGS(T)                                                                                      \
    __global const int4 *patches, __global const float *data, __global const float *tables,                  \
        __global const int *taboff, __global const int *grid, __global const int4 *ent,                     \
        __global const uint *info, __global const int4 *lanes, __global const uint *other, uint count,      \
        int want, int grouped, __global T *P, __global T *Su, __global T *Sv, __global T *Suu,              \
        __global T *Suv, __global T *Svv, __global T *N, __global uchar *flags

/* One entry alone: ccsk_eval_patch with its location hoisted into the set
 * (lib/sample_set.c, the loop over a group's other entries). */
#define CCSK_SET_OTHER_KERNEL(name, T)                                                                        \
    __kernel void name(CCSK_SET_ARGS(T))                                                                      \
    {                                                                                                         \
        size_t q = get_global_id(0);                                                                          \
        if (q >= count) return;                                                                               \
        uint j = other ? other[q] : (uint)q;                                                                  \
        int4 e = ent[j];                                                                                      \
        uint in = info[j];                                                                                    \
        int m = (int)(in & 0xffffu), cell = (int)((in >> 16) & 0xffu), d = (int)(in >> 24);                  \
        int kind = cell >> 4, cu = cell & 3, cv = (cell >> 2) & 3;                                            \
        float s = as_float(e.x), t = as_float(e.y);                                                           \
        int4 rec = patches[e.w];                                                                              \
        ccsk_patchv pv;                                                                                       \
        ccsk_patch_decode(rec.x, rec.y, rec.z, rec.w, data, grid, &pv);                                       \
        float o[18], nrm[3];                                                                                  \
        unsigned fl = 0;                                                                                      \
        if (kind == CCSK_SK_REGULAR) {                                                                        \
            float pts[48];                                                                                    \
            ccsk_regular_points(&pv, pts);                                                                    \
            ccsk_bspline16(pts, s, t, want, o);                                                               \
            ccsk_cross3(o + 3, o + 6, nrm);                                                                   \
        } else if (kind == CCSK_SK_CORNER) {                                                                  \
            for (int x = 0; x < 18; ++x) o[x] = 0.0f;                                                         \
            int no = pv.valence < 0 ? CCSK_FAN_NORMALS_AT(-pv.valence) + 3 * pv.sector : 3;                   \
            for (int x = 0; x < 3; ++x) { o[x] = pv.ring[x]; nrm[x] = pv.ring[no + x]; }                     \
            fl = 1u;                                                                                          \
        } else {                                                                                              \
            if (kind == CCSK_SK_FAN) {                                                                        \
                float work[2 * 3 * CCSK_FAN_NET(CCS_FAN_CAP)];                                                \
                ccsk_fan_eval(pv.ring, -pv.valence, pv.flags, pv.sector, s, t, want, work, o, nrm);           \
            } else if (kind == CCSK_SK_NET) {                                                                 \
                ccsk_ev_net45(pv.data + (m == 1 ? CCS_EV_NET1 : m == 2 ? CCS_EV_NET2 : CCS_EV_NET3), m, cu, cv, \
                              s, t, want, o, nrm);                                                            \
            } else {                                                                                          \
                __global const float *tb = tables + taboff[pv.valence];                                       \
                int K = CCS_NET_SIZE(pv.valence);                                                             \
                ccsk_ev_deep(K, tb[0], tb + 1, tb + 1 + K, pv.coef, m, cu, cv, s, t, want, o, nrm);           \
            }                                                                                                 \
            if (pv.rot) ccsk_from_patch(pv.rot, o);                                                           \
        }                                                                                                     \
        if (!fl) {                                                                                            \
            if (d) { float side = (float)(1 << d); ccsk_scale_out(o, side, side * side, want); }             \
            if (want & CCS_WANT_N) ccsk_normalize3(nrm);                                                      \
        }                                                                                                     \
        size_t k = 3 * (size_t)(grouped ? j : (uint)e.z);                                                     \
        CCSK_SET_PUT(T)                                                                                       \
        if (flags) flags[k / 3] = (uchar)fl;                                                                  \
    }

/* ccsk_basis1 (kernel_base.h) on 8 parameters at once. */
static inline void ccsk_basis1_8(float8 t, float8 *N, float8 *D)
{
    float8 t2 = t * t, t3 = t2 * t, s = 1.0f - t;
    N[0] = s * s * s * CCSK_SIXTH;
    N[1] = (3.0f * t3 - 6.0f * t2 + 4.0f) * CCSK_SIXTH;
    N[2] = (-3.0f * t3 + 3.0f * t2 + 3.0f * t + 1.0f) * CCSK_SIXTH;
    N[3] = t3 * CCSK_SIXTH;
    D[0] = -0.5f * s * s;
    D[1] = 1.5f * t2 - 2.0f * t;
    D[2] = -1.5f * t2 + t + 0.5f;
    D[3] = 0.5f * t2;
}

/* In the caller's order a chunk's outputs are 8 random lines an output
 * array: on CPU devices those of the chunk CCSK_SET_PF ahead are
 * prefetched for writing (the C core's sample set does the same). */
#define CCSK_SET_PF 4
#if defined(CCSK_CPU_DEVICE) && defined(__clang__)
#  define CCSK_PREFETCHW(p) __builtin_prefetch((p), 1)
#else
#  define CCSK_PREFETCHW(p) ((void)(p))
#endif
#define CCSK_SET_PF_FN(T)                                                                                     \
    static inline void ccsk_set_prefetch_outputs_##T(__global const int4 *lanes, __global const int4 *ent,    \
                                                     uint count, size_t c, __global T *P, __global T *Su,    \
                                                     __global T *Sv, __global T *N)                          \
    {                                                                                                         \
        if (c >= count) return;                                                                               \
        int4 ch = lanes[c];                                                                                   \
        for (int l = 0; l < ch.y; ++l) {                                                                      \
            size_t k = 3 * (size_t)(uint)ent[ch.x + l].z;                                                     \
            if (P) CCSK_PREFETCHW(P + k);                                                                     \
            if (Su) CCSK_PREFETCHW(Su + k);                                                                   \
            if (Sv) CCSK_PREFETCHW(Sv + k);                                                                   \
            if (N) CCSK_PREFETCHW(N + k);                                                                     \
        }                                                                                                     \
    }
CCSK_SET_PF_FN(float)
#ifdef CCSK_F64_OUTPUTS
#pragma OPENCL EXTENSION cl_khr_fp64 : enable
CCSK_SET_PF_FN(double)
#endif

/* Up to 8 entries of one 16-point patch (P, Su, Sv; no second
 * derivatives): the basis and both contractions in float8, the patch's
 * points uniform. */
#define CCSK_SET_LANES_KERNEL(name, T)                                                                        \
    __kernel void name(CCSK_SET_ARGS(T))                                                                      \
    {                                                                                                         \
        size_t c = get_global_id(0);                                                                          \
        if (c >= count) return;                                                                               \
        int4 ch = lanes[c];                                                                                   \
        int j0 = ch.x, n = ch.y;                                                                              \
        if (!grouped) ccsk_set_prefetch_outputs_##T(lanes, ent, count, c + CCSK_SET_PF, P, Su, Sv, N);            \
        int4 e0 = ent[j0];                                                                                    \
        uint in = info[j0];                                                                                   \
        int m = (int)(in & 0xffffu), cell = (int)((in >> 16) & 0xffu), d = (int)(in >> 24);                  \
        int4 rec = patches[e0.w];                                                                             \
        ccsk_patchv pv;                                                                                       \
        ccsk_patch_decode(rec.x, rec.y, rec.z, rec.w, data, grid, &pv);                                       \
        float p[48];                                                                                          \
        float d1 = (float)(1 << d);                                                                           \
        if ((cell >> 4) == CCSK_SK_NET) {                                                                     \
            __global const float *net = pv.data + (m == 1 ? CCS_EV_NET1 : m == 2 ? CCS_EV_NET2 : CCS_EV_NET3); \
            __constant const signed char *idx = ccsk_cell_points[(cell >> 2) & 3][cell & 3];                  \
            for (int k = 0; k < 16; ++k)                                                                      \
                for (int x = 0; x < 3; ++x) p[3 * k + x] = net[3 * idx[k] + x];                               \
            d1 *= ccsk_pow2(m + 1);                                                                           \
        } else {                                                                                              \
            ccsk_regular_points(&pv, p);                                                                      \
        }                                                                                                     \
        float sv[8], tv[8];                                                                                   \
        for (int l = 0; l < 8; ++l) {                                                                         \
            int4 e = ent[j0 + (l < n ? l : 0)];                                                               \
            sv[l] = as_float(e.x); tv[l] = as_float(e.y);                                                     \
        }                                                                                                     \
        float8 s = vload8(0, sv), t = vload8(0, tv);                                                          \
        float8 Ns[4], Ds[4], Nt[4], Dt[4];                                                                    \
        ccsk_basis1_8(s, Ns, Ds);                                                                             \
        ccsk_basis1_8(t, Nt, Dt);                                                                             \
        float8 O[9];                                                                                          \
        for (int x = 0; x < 3; ++x) {                                                                         \
            float8 q0[4], q1[4];                                                                              \
            for (int a = 0; a < 4; ++a) {                                                                     \
                float p0 = p[3 * a + x], p1 = p[12 + 3 * a + x], p2 = p[24 + 3 * a + x], p3 = p[36 + 3 * a + x]; \
                q0[a] = Nt[0] * p0 + Nt[1] * p1 + Nt[2] * p2 + Nt[3] * p3;                                    \
                q1[a] = Dt[0] * p0 + Dt[1] * p1 + Dt[2] * p2 + Dt[3] * p3;                                    \
            }                                                                                                 \
            O[x] = Ns[0] * q0[0] + Ns[1] * q0[1] + Ns[2] * q0[2] + Ns[3] * q0[3];                             \
            O[3 + x] = (Ds[0] * q0[0] + Ds[1] * q0[1] + Ds[2] * q0[2] + Ds[3] * q0[3]) * d1;                  \
            O[6 + x] = (Ns[0] * q1[0] + Ns[1] * q1[1] + Ns[2] * q1[2] + Ns[3] * q1[3]) * d1;                  \
        }                                                                                                     \
        /* The patch's rotation back to the cell frame (ccsk_from_patch on \
         * first derivatives), the normal, all 8 lanes at once. */             \
        for (int x = 0; x < 3 && pv.rot; ++x) {                                 \
            float8 Us = O[3 + x], Vs = O[6 + x];                               \
            O[3 + x] = pv.rot == 1 ? -Vs : pv.rot == 2 ? -Us : Vs;              \
            O[6 + x] = pv.rot == 1 ? Us : pv.rot == 2 ? -Vs : -Us;              \
        }                                                                       \
        float8 nx = O[4] * O[8] - O[5] * O[7], ny = O[5] * O[6] - O[3] * O[8]; \
        float8 nz = O[3] * O[7] - O[4] * O[6];                                 \
        float ob[12][8];                                                        \
        for (int k = 0; k < 9; ++k) vstore8(O[k], 0, ob[k]);                    \
        vstore8(nx, 0, ob[9]); vstore8(ny, 0, ob[10]); vstore8(nz, 0, ob[11]);  \
        for (int l = 0; l < n; ++l) {                                           \
            float o[18], nrm[3];                                                \
            for (int k = 0; k < 9; ++k) o[k] = ob[k][l];                        \
            for (int k = 9; k < 18; ++k) o[k] = 0.0f;                           \
            nrm[0] = ob[9][l]; nrm[1] = ob[10][l]; nrm[2] = ob[11][l];         \
            if (want & CCS_WANT_N) ccsk_normalize3(nrm);                        \
            size_t k = 3 * (size_t)(grouped ? (uint)(j0 + l) : (uint)ent[j0 + l].z); \
            CCSK_SET_PUT(T)                                                     \
            if (flags) flags[k / 3] = 0;                                        \
        }                                                                       \
    }

CCSK_SET_OTHER_KERNEL(ccs_set_other, float)
CCSK_SET_LANES_KERNEL(ccs_set_lanes, float)
#ifdef CCSK_F64_OUTPUTS
CCSK_SET_OTHER_KERNEL(ccs_set_other_f64, double)
CCSK_SET_LANES_KERNEL(ccs_set_lanes_f64, double)
#endif
