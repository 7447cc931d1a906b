/* OpenCL C kernels of the device update (opencl/cl_update.c): the linear
 * map from control positions to a surface's data array, as the host has
 * laid it out from a topology, and the normals, which are not linear.
 * Points are 3 floats; offsets are in floats. Appended to the program
 * after ccs_eval.cl, so the kernel headers' functions are in scope. */

/* Fan tangent rows are double where the device has it (at a one-face fan
 * vertex the two tangents are nearly parallel). */
#ifdef CCSK_HAS_FP64
#pragma OPENCL EXTENSION cl_khr_fp64 : enable
typedef double ccsk_acc;
#else
typedef float ccsk_acc;
#endif

#ifdef CCSK_HAS_FP64
/* out[i] = in[i] in the other precision (the level-0 points up, the patch
 * level's down into the surface's data). */
__kernel void ccs_widen(__global const float *in, __global double *out, unsigned n)
{
    size_t i = get_global_id(0);
    if (i < n) out[i] = in[i];
}
__kernel void ccs_narrow(__global const double *in, __global float *out, unsigned n)
{
    size_t i = get_global_id(0);
    if (i < n) out[i] = (float)in[i];
}
#endif

/* The isolation steps (and, as float, boundary patches' grids and ring
 * copies), the pieces' matrices and the fan normals, over the points of
 * the levels in CCSK_T: float, and double where the device has it, which
 * the host takes past CCS_CL_FLOAT_LEVELS steps (a level-L
 * point's neighbours are 2^-L apart, and the tangents and eigen
 * coefficients near fan and extraordinary points are their differences,
 * which float leaves with about 24 - L bits). */
#define CCSK_T float
#define CCSK_NAME(n) n##_f
#include "update_levels.h"
#undef CCSK_T
#undef CCSK_NAME
#ifdef CCSK_HAS_FP64
#define CCSK_T double
#define CCSK_NAME(n) n##_d
#include "update_levels.h"
#undef CCSK_T
#undef CCSK_NAME
#endif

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

