/*
 * ccsmooth_cl — OpenCL batch evaluation of ccsmooth surfaces (millions of
 * (ptex face, u, v) samples per call). C99; a separate library
 * (libccsmooth_cl, linked with the OpenCL ICD loader) so that the core
 * never sees CL/cl.h. This header does not include CL/cl.h either.
 *
 * Entry points, in call order:
 *
 *   ccs_cl_context_create()    pick a platform/device, build the program
 *   ccs_cl_device_name()       which device runs it
 *   ccs_cl_surface_upload()    copy a built ccs_surface to the device
 *   ccs_cl_evaluate()          a batch of ccs_sample into P, Su, Sv, ...
 *   ccs_cl_surface_release(), ccs_cl_context_destroy()
 *
 * Device selection (ccs_cl_options.device, else the environment variable
 * CCSMOOTH_CL_DEVICE, else the default):
 *   NULL or ""     the first GPU, else the first CPU device, else the first
 *                  device of any type (platforms in ICD order)
 *   "gpu", "cpu", "accelerator"   the first device of that type (any case)
 *   "3"            the device of global index 3 (all platforms' devices in
 *                  order, as `clinfo -l` lists them)
 *   "1:0"          platform 1, its device 0
 *   anything else  the first device whose platform name, vendor or version,
 *                  or device name or vendor, contains it case-insensitively:
 *                  "pocl" (PoCL's version string), "nvidia", "intel",
 *                  "portable computing", "pthread"
 *
 * Precision: the device works in float32 (the tables, the control data,
 * the surface's stored eigen coefficients c = Proj G and the sample
 * parameters are rounded to float at upload). Host output
 * buffers may be float or double. Against the double CPU path
 * (ccs_surface_evaluate) the tests require |P| error <= 1e-5 of the
 * bounding-box diagonal; see tests/opencl for the derivative tolerance.
 *
 * Memory: contexts and device surfaces are allocated with malloc (they
 * hold OpenCL objects); everything else is the caller's.
 *
 * Thread safety: use one context per thread. A context, and the device
 * surfaces uploaded through it, must not be used by two threads at once;
 * different contexts are independent (each has its own queue and
 * buffers), also on the same device.
 */
#ifndef CCSMOOTH_CL_H
#define CCSMOOTH_CL_H

#include <stddef.h>

#include "ccsmooth.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Status codes. Values are stable and never renumbered. */
typedef enum ccs_cl_status {
    ccs_cl_status_ok = 0,
    ccs_cl_status_invalid_argument = 1,   /* NULL pointer, bad option, ... */
    ccs_cl_status_no_platform = 2,        /* no OpenCL platform (ICD) at all */
    ccs_cl_status_no_device = 3,          /* no device, or none matches */
    ccs_cl_status_build_failed = 4,       /* clBuildProgram failed: see build_log */
    ccs_cl_status_out_of_device_memory = 5,
    ccs_cl_status_out_of_host_memory = 6,
    ccs_cl_status_invalid_sample = 7,     /* face or (u,v) out of range: see sample */
    ccs_cl_status_surface_too_large = 8,  /* offsets exceed the device's 32-bit indices */
    ccs_cl_status_runtime_error = 9,      /* another OpenCL error: see cl_error */
    ccs_cl_status_count_
} ccs_cl_status;

/* Name of a status code, e.g. "build_failed"; "unknown" otherwise. */
CCS_API const char *ccs_cl_status_string(ccs_cl_status status);

/* Details of a failure (optional, caller-owned). */
typedef struct ccs_cl_error {
    ccs_cl_status status;
    int cl_error;           /* the OpenCL error code, 0 if none */
    long long sample;       /* offending sample for invalid_sample, else -1 */
    char message[512];      /* names the call, device or sample */
    char build_log[16384];  /* clBuildProgram's log (truncated), "" if none */
} ccs_cl_error;

/* Context options. All-zero means defaults. */
typedef struct ccs_cl_options {
    const char *device;        /* selector (see above); NULL: $CCSMOOTH_CL_DEVICE */
    size_t max_alloc_bytes;    /* cap on one device buffer; 0: the device's
                                  CL_DEVICE_MAX_MEM_ALLOC_SIZE (also capped by
                                  $CCSMOOTH_CL_MAX_ALLOC). Batches are split so
                                  no per-batch buffer exceeds it. */
    const char *cache_dir;     /* directory for the compiled program binary,
                                  keyed by device, driver and source; NULL:
                                  $CCSMOOTH_CL_CACHE, unset: no cache */
    const char *build_options; /* appended to clBuildProgram's options
                                  (e.g. "-cl-mad-enable"); NULL: none */
} ccs_cl_options;

typedef struct ccs_cl_context ccs_cl_context;
typedef struct ccs_cl_surface ccs_cl_surface;

/* Selects the device, creates its context and queue, and builds the
 * program (from the binary cache when one matches). On build failure the
 * compiler's log is in err->build_log. */
CCS_API ccs_cl_status ccs_cl_context_create(const ccs_cl_options *options,
                                            ccs_cl_context **out_context,
                                            ccs_cl_error *err);

/* Releases the context (NULL is allowed). Release its surfaces first. */
CCS_API void ccs_cl_context_destroy(ccs_cl_context *context);

/* "platform name: device name" of the context's device. */
CCS_API const char *ccs_cl_device_name(const ccs_cl_context *context);

/* Whether the program came from the binary cache (1) or was compiled (0). */
CCS_API int ccs_cl_program_from_cache(const ccs_cl_context *context);

/* The device a selector (as ccs_cl_options.device; NULL: the default, not
 * $CCSMOOTH_CL_DEVICE) picks, without creating a context: its global index
 * (as ccs_cl_list_devices numbers it), or -1 when none matches, -2 when no
 * platform exists. name (may be NULL) receives "platform: device". */
CCS_API int ccs_cl_select_device(const char *selector, char *name, size_t size);

/* Writes "index: platform: device (type)" lines for every device into buf
 * (always terminated; may be NULL with size 0) and returns the length of
 * the full text, or -1 when no platform exists. */
CCS_API long ccs_cl_list_devices(char *buf, size_t size);

/* Copies a built surface to the device: ptex and patch records, the data
 * (float32), including each extraordinary patch's eigen coefficients as the
 * surface stores them, and the tables of the valences used. The ccs_surface may be
 * freed afterwards. */
CCS_API ccs_cl_status ccs_cl_surface_upload(ccs_cl_context *context,
                                            const ccs_surface *surface,
                                            ccs_cl_surface **out_surface,
                                            ccs_cl_error *err);

/* Device bytes of an uploaded surface. */
CCS_API size_t ccs_cl_surface_bytes(const ccs_cl_surface *surface);

CCS_API void ccs_cl_surface_release(ccs_cl_surface *surface);

/* ---- Deforming meshes on the device ----
 * A frame sends only the control positions (float, 12 bytes a vertex) and
 * the device computes the surface itself from the topology's linear map
 * (the isolation steps, every patch's data, and the normals), as
 * OpenSubdiv's GPU evaluators run stencils. The map is written once, by
 * ccs_cl_topology_upload, on the host (the ccs_topology may be freed
 * afterwards). Float32 throughout, within the tolerances above of the CPU
 * update's surface. */
typedef struct ccs_cl_topology ccs_cl_topology;

CCS_API ccs_cl_status ccs_cl_topology_upload(ccs_cl_context *context,
                                             const ccs_topology *topology,
                                             ccs_cl_topology **out_topology,
                                             ccs_cl_error *err);

/* Device bytes of a device topology (its surfaces not included). */
CCS_API size_t ccs_cl_topology_bytes(const ccs_cl_topology *topology);

/* Release its surfaces first. NULL is allowed. */
CCS_API void ccs_cl_topology_release(ccs_cl_topology *topology);

/* The device surface for these positions (vertex i at positions + i*stride
 * bytes; stride 0 = 3 doubles, or 3 floats for _updatef): made when
 * *inout_surface is NULL, remade in place when it is one this device
 * topology made, ready for ccs_cl_evaluate when the call returns. Either
 * way 12 bytes a vertex are sent (double positions are rounded to float
 * on the host). A non-finite coordinate (also after the rounding) is
 * ccs_cl_status_invalid_argument naming the vertex, checked before
 * anything is sent (the surface keeps its previous frame). */
CCS_API ccs_cl_status ccs_cl_surface_update(ccs_cl_topology *topology,
                                            const double *positions, size_t stride,
                                            ccs_cl_surface **inout_surface,
                                            ccs_cl_error *err);
CCS_API ccs_cl_status ccs_cl_surface_updatef(ccs_cl_topology *topology,
                                             const float *positions, size_t stride,
                                             ccs_cl_surface **inout_surface,
                                             ccs_cl_error *err);

/* Element type of the host output buffers. */
typedef enum ccs_cl_precision {
    ccs_cl_f32 = 0,
    ccs_cl_f64 = 1
} ccs_cl_precision;

/* Output arrays; each NULL (skipped) or count*3 floats or doubles (xyz per
 * sample, per `precision`), flags count bytes (CCS_FLAG_CORNER). N is the
 * unit normal (the limit normal at an extraordinary vertex). */
typedef struct ccs_cl_outputs {
    ccs_cl_precision precision;
    void *P, *Su, *Sv, *Suu, *Suv, *Svv, *N;
    unsigned char *flags;
} ccs_cl_outputs;

/* Timing of the last call (seconds). */
typedef struct ccs_cl_timing {
    double kernel_s;    /* device time of the kernels (profiling events) */
    double total_s;     /* the whole call: checks, conversions, transfers */
    size_t batches;     /* device batches the call was split into */
} ccs_cl_timing;

/* Evaluates `count` samples (count 0 is a no-op) with the same meaning
 * as ccs_surface_evaluate(). All samples are checked first: on an invalid
 * one nothing is written and err->sample names it. Large counts run as
 * several device batches (see max_alloc_bytes). timing may be NULL. */
CCS_API ccs_cl_status ccs_cl_evaluate(ccs_cl_surface *surface,
                                      const ccs_sample *samples, size_t count,
                                      const ccs_cl_outputs *out,
                                      ccs_cl_timing *timing, ccs_cl_error *err);

/* ---- Prepared sample sets on the device ----
 * A ccs_sample_set (ccsmooth.h) uploaded once and evaluated on any device
 * surface of the same patch layout (every frame of a deforming mesh).
 * The device keeps the set's order: each group's samples that share one
 * 16-point patch (a regular patch, or a cell of an extraordinary patch's
 * stored levels) run 8 at a time in float8 vectors, the rest one by one. */
typedef struct ccs_cl_sample_set ccs_cl_sample_set;

/* Copies `set` (built by ccs_sample_set_build on a surface of the same
 * layout as `surface`'s) to the device: 20 bytes a sample plus 16 per
 * chunk of 8. The ccs_sample_set may be freed afterwards. Sets of more
 * than 2^32 - 1 samples are refused. */
CCS_API ccs_cl_status ccs_cl_sample_set_upload(ccs_cl_surface *surface,
                                               const ccs_sample_set *set,
                                               ccs_cl_sample_set **out_set,
                                               ccs_cl_error *err);

/* Device bytes of an uploaded set. */
CCS_API size_t ccs_cl_sample_set_bytes(const ccs_cl_sample_set *set);

CCS_API void ccs_cl_sample_set_release(ccs_cl_sample_set *set);

/* Evaluates every sample of the set, outputs as ccs_cl_evaluate's (count
 * = the set's samples), in the caller's order: output i is the i-th
 * sample given to ccs_sample_set_build. The whole set runs as one launch:
 * each output must fit one device buffer (ccs_cl_status_out_of_device_memory
 * otherwise). timing may be NULL. */
CCS_API ccs_cl_status ccs_cl_sample_set_evaluate(ccs_cl_surface *surface,
                                                 const ccs_cl_sample_set *set,
                                                 const ccs_cl_outputs *out,
                                                 ccs_cl_timing *timing,
                                                 ccs_cl_error *err);

/* The same, outputs in the set's order (ccs_sample_set_order gives the
 * caller index of each position): written in sequence, no scatter. */
CCS_API ccs_cl_status ccs_cl_sample_set_evaluate_grouped(ccs_cl_surface *surface,
                                                         const ccs_cl_sample_set *set,
                                                         const ccs_cl_outputs *out,
                                                         ccs_cl_timing *timing,
                                                         ccs_cl_error *err);

#ifdef __cplusplus
}
#endif

#endif /* CCSMOOTH_CL_H */
