/* Private to the OpenCL host files (cl_host.c, cl_update.c, cl_set.c): the context
 * and device surface, and the helpers both use. */
#ifndef CCS_CL_INTERNAL_H
#define CCS_CL_INTERNAL_H

#define CL_TARGET_OPENCL_VERSION 120
#include <CL/cl.h>

#include "ccsmooth_cl.h"
#include "surface.h"

struct ccs_cl_context {
    cl_platform_id platform;
    cl_device_id device;
    cl_context ctx;
    cl_command_queue queue;
    cl_program program;
    cl_kernel kernel;
    cl_kernel kernel_f64; /* CPU devices with fp64: writes double outputs itself, else NULL */
    /* The device update (ccs_update.cl): [0] over float levels, [1] over
     * double ones (fp64 only, as k_widen and k_narrow). */
    cl_kernel k_ring, k_level[2], k_gemv[2], k_fan[2], k_widen, k_narrow;
    /* Prepared sample sets (ccs_set.cl): [0] float outputs, [1] double
     * (CPU devices with fp64, else NULL). */
    cl_kernel k_set_lanes[2], k_set_other[2];
    size_t max_alloc;     /* effective cap on one buffer */
    size_t local_size;    /* work-group size of the launches */
    cl_ulong global_mem;
    int from_cache;
    int is_cpu;           /* a CPU device (prefetching kernel) */
    int fp64;             /* the device has doubles (the update's levels and normals use them) */
    int direct;           /* CPU device: outputs go straight to the caller's arrays, unless
                             $CCSMOOTH_CL_COPY_OUTPUTS=1 (the GPU path: device buffers, host copy) */
    char name[512];
    char options[512];
};

struct ccs_cl_surface {
    ccs_cl_context *c;
    int ptex_count, patch_count;
    unsigned long long layout_id;  /* the surface's (a sample set's fingerprint) */
    cl_mem ptex, patches, data, tables, taboff, grid;
    const void *topology; /* the ccs_cl_topology a device update made it from, else NULL */
    size_t bytes;
    /* per-batch buffers, grown on demand */
    cl_mem in, outb[7], flags;
    size_t cap;           /* samples the batch buffers hold */
};

/* err filled with st and a formatted message; returns st. */
ccs_cl_status ccs__cl_fail(ccs_cl_error *err, ccs_cl_status st, cl_int code, const char *fmt, ...);
/* err (optional) reset to ok before an entry point's work. */
void ccs__cl_clear_err(ccs_cl_error *err);
/* A read-only device copy of `bytes` from host (a 4-byte buffer, nothing
 * read, when 0), added to *total; NULL with *st set when *st is already a
 * failure, the copy exceeds the allocation limit or the call fails. */
cl_mem ccs__cl_ro_buffer(ccs_cl_context *c, const void *host, size_t bytes, size_t *total, ccs_cl_status *st,
                         ccs_cl_error *err, const char *what);
/* Seconds on a monotonic clock (timings). */
double ccs__cl_now(void);
/* Status of a failed OpenCL call (allocation failures are device memory). */
ccs_cl_status ccs__cl_call_fail(ccs_cl_error *err, cl_int code, const char *what);
/* A device surface of surf's static part; its data array from fdata
 * (float, read-only) or, with fdata NULL, left to the device to write
 * (read-write, uninitialised). */
ccs_cl_status ccs__cl_surface_make(ccs_cl_context *c, const ccs_surface *surf, const float *fdata, ccs_cl_surface **out,
                                   ccs_cl_error *err);

#endif
