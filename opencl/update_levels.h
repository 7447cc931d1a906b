/* Kernels of the device update over points of type CCSK_T, named by
 * CCSK_NAME (opencl/ccs_update.cl includes this twice: float, double).
 * No include guard. */

/* Sparse rows, one per work-item: out[o + x] = sum over e of w[e]
 * in[3 col[e] + x], o = row_out[r] (an isolation step; as float also the
 * boundary grids and ring copies, in the surface's data). */
__kernel void CCSK_NAME(ccs_csr_level)(__global const int *row_out, __global const int *start,
                                       __global const int *col, __global const CCSK_T *w,
                                       __global const CCSK_T *in, __global CCSK_T *out, unsigned rows)
{
    size_t r = get_global_id(0);
    if (r >= rows) return;
    CCSK_T x = 0, y = 0, z = 0;
    for (int e = start[r]; e < start[r + 1]; ++e) {
        __global const CCSK_T *p = in + 3 * col[e];
        CCSK_T we = w[e];
        x += we * p[0]; y += we * p[1]; z += we * p[2];
    }
    int o = row_out[r];
    out[o] = x; out[o + 1] = y; out[o + 2] = z;
}

/* Jobs j0.. j0+njobs-1 sharing one rows x cols matrix (at mat + m,
 * row-major): job j's row r is data[jobs[2j] + 3r + x] = sum over c of
 * M[r][c] pos[3 ids[jobs[2j+1] + c] + x] (the patch level's points: the
 * start of data itself in float), ids -1 skipped. Work-item (r, j - j0). */
__kernel void CCSK_NAME(ccs_gemv)(__global const int *jobs, __global const int *ids, __global const CCSK_T *mat,
                                  int m, int rows, int cols, __global const CCSK_T *pos, __global float *data,
                                  unsigned j0, unsigned njobs)
{
    size_t r = get_global_id(0), j = get_global_id(1);
    if (r >= (size_t)rows || j >= njobs) return;
    j += j0;
    __global const int *id = ids + jobs[2 * j + 1];
    __global const CCSK_T *row = mat + m + r * (size_t)cols;
    CCSK_T x = 0, y = 0, z = 0;
    for (int c = 0; c < cols; ++c) {
        int q = id[c];
        if (q < 0) continue;
        __global const CCSK_T *p = pos + 3 * q;
        CCSK_T w = row[c];
        x += w * p[0]; y += w * p[1]; z += w * p[2];
    }
    size_t o = (size_t)jobs[2 * j] + 3 * r;
    data[o] = (float)x; data[o + 1] = (float)y; data[o + 2] = (float)z;
}

/* A fan record's normals (ccs__fill_fan): each sector's from its two
 * tangent rows (2i, 2i+1 of the fan's tangent matrix, CCSK_FAN_NET(k) wide,
 * over its net ids in pos) and their normalised average. The tangents are
 * summed in double where the device has it (CCSK_HAS_FP64): at a one-face
 * fan vertex they are nearly parallel. fans[4f..] = record, ids, tangent
 * rows, k. */
__kernel void CCSK_NAME(ccs_fan_normals)(__global const int *fans, __global const int *ids,
                                         __global const ccsk_acc *tan, __global const CCSK_T *pos,
                                         __global float *data, unsigned n)
{
    size_t f = get_global_id(0);
    if (f >= n) return;
    __global float *rec = data + fans[4 * f];
    __global const int *id = ids + fans[4 * f + 1];
    __global const ccsk_acc *t = tan + fans[4 * f + 2];
    int k = fans[4 * f + 3], cols = CCSK_FAN_NET(k);
    /* The rows sum to 0 only to their rounding, which at level L is 2^L
     * times larger against the tangents: take the points relative to one
     * of them, as the core's fill takes its net relative to the limit. */
    ccsk_acc o[3] = {0, 0, 0};
    for (int c = 0; c < cols; ++c)
        if (id[c] >= 0) { for (int x = 0; x < 3; ++x) o[x] = pos[3 * id[c] + x]; break; }
    float sum[3] = {0.0f, 0.0f, 0.0f};
    for (int i = 0; i < k; ++i) {
        ccsk_acc su[3] = {0, 0, 0}, sv[3] = {0, 0, 0};
        for (int c = 0; c < cols; ++c) {
            int q = id[c];
            if (q < 0) continue;
            __global const CCSK_T *p = pos + 3 * q;
            ccsk_acc wu = t[(2 * i) * cols + c], wv = t[(2 * i + 1) * cols + c];
            for (int x = 0; x < 3; ++x) { su[x] += wu * (p[x] - o[x]); sv[x] += wv * (p[x] - o[x]); }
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
