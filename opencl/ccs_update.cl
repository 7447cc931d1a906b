/* OpenCL C kernels of the device update (opencl/cl_update.c): the linear
 * map from control positions to a surface's data array, as the host has
 * laid it out from a topology, and the normals, which are not linear.
 * Points are 3 floats; offsets are in floats. Appended to the program
 * after ccs_eval.cl, so the kernel headers' functions are in scope. */

/* out[o + x] = sum over e of w[e] in[3 col[e] + x], one row per work-item
 * (an isolation step's points; boundary patches' grids; ring copies). */
__kernel void ccs_csr(__global const int *row_out, __global const int *start, __global const int *col,
                      __global const float *w, __global const float *in, __global float *out, unsigned rows)
{
    size_t r = get_global_id(0);
    if (r >= rows) return;
    float x = 0.0f, y = 0.0f, z = 0.0f;
    for (int e = start[r]; e < start[r + 1]; ++e) {
        __global const float *p = in + 3 * col[e];
        float we = w[e];
        x += we * p[0]; y += we * p[1]; z += we * p[2];
    }
    int o = row_out[r];
    out[o] = x; out[o + 1] = y; out[o + 2] = z;
}

/* Jobs j0.. j0+njobs-1 sharing one rows x cols matrix (at mat + m,
 * row-major): job j's row r is data[jobs[2j] + 3r + x] = sum over c of
 * M[r][c] data[3 ids[jobs[2j+1] + c] + x] (the patch level's positions),
 * ids -1 skipped. Work-item (r, j - j0). */
__kernel void ccs_gemv(__global const int *jobs, __global const int *ids, __global const float *mat, int m,
                       int rows, int cols, __global float *data, unsigned j0, unsigned njobs)
{
    size_t r = get_global_id(0), j = get_global_id(1);
    if (r >= (size_t)rows || j >= njobs) return;
    j += j0;
    __global const int *id = ids + jobs[2 * j + 1];
    __global const float *row = mat + m + r * (size_t)cols;
    float x = 0.0f, y = 0.0f, z = 0.0f;
    for (int c = 0; c < cols; ++c) {
        int q = id[c];
        if (q < 0) continue;
        __global const float *p = data + 3 * q;
        float w = row[c];
        x += w * p[0]; y += w * p[1]; z += w * p[2];
    }
    size_t o = (size_t)jobs[2 * j] + 3 * r;
    data[o] = x; data[o + 1] = y; data[o + 2] = z;
}

/* An extraordinary vertex's ring record: the limit point c_0 and the unit
 * normal c_1 x c_2 from its first patch's coefficients (ccs__ev_corner).
 * rings[2i] = the record, rings[2i+1] = the coefficients. */
__kernel void ccs_ring_normals(__global const int *rings, __global float *data, unsigned n)
{
    size_t i = get_global_id(0);
    if (i >= n) return;
    __global float *r = data + rings[2 * i];
    __global const float *c = data + rings[2 * i + 1];
    float a[3] = {c[3], c[4], c[5]}, b[3] = {c[6], c[7], c[8]}, nrm[3];
    ccsk_cross3(a, b, nrm);
    ccsk_normalize3(nrm);
    for (int x = 0; x < 3; ++x) { r[x] = c[x]; r[3 + x] = nrm[x]; }
}

/* A fan record's normals (ccs__fill_fan): each sector's from its two
 * tangent rows (2i, 2i+1 of the fan's tangent matrix, CCSK_FAN_NET(k) wide,
 * over its net ids) and their normalised average. The tangents are summed
 * in double where the device has it (CCSK_HAS_FP64): at a one-face fan
 * vertex they are nearly parallel. fans[4f..] = record, ids, tangent
 * rows, k. */
#ifdef CCSK_HAS_FP64
#pragma OPENCL EXTENSION cl_khr_fp64 : enable
typedef double ccsk_acc;
#else
typedef float ccsk_acc;
#endif
__kernel void ccs_fan_normals(__global const int *fans, __global const int *ids, __global const ccsk_acc *tan,
                              __global float *data, unsigned n)
{
    size_t f = get_global_id(0);
    if (f >= n) return;
    __global float *rec = data + fans[4 * f];
    __global const int *id = ids + fans[4 * f + 1];
    __global const ccsk_acc *t = tan + fans[4 * f + 2];
    int k = fans[4 * f + 3], cols = CCSK_FAN_NET(k);
    float sum[3] = {0.0f, 0.0f, 0.0f};
    for (int i = 0; i < k; ++i) {
        ccsk_acc su[3] = {0, 0, 0}, sv[3] = {0, 0, 0};
        for (int c = 0; c < cols; ++c) {
            int q = id[c];
            if (q < 0) continue;
            __global const float *p = data + 3 * q;
            ccsk_acc wu = t[(2 * i) * cols + c], wv = t[(2 * i + 1) * cols + c];
            for (int x = 0; x < 3; ++x) { su[x] += wu * p[x]; sv[x] += wv * p[x]; }
        }
        ccsk_acc cr[3] = {su[1] * sv[2] - su[2] * sv[1], su[2] * sv[0] - su[0] * sv[2], su[0] * sv[1] - su[1] * sv[0]};
        ccsk_acc l = sqrt(cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2]);
        float nrm[3];
        for (int x = 0; x < 3; ++x) nrm[x] = (float)(l > 0 ? cr[x] / l : cr[x]);
        ccsk_normalize3(nrm);
        for (int x = 0; x < 3; ++x) { rec[CCSK_FAN_NORMALS_AT(k) + 3 * i + x] = nrm[x]; sum[x] += nrm[x]; }
    }
    ccsk_normalize3(sum);
    for (int x = 0; x < 3; ++x) rec[3 + x] = sum[x];
}
