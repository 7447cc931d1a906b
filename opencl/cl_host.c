/* OpenCL host side of the batch evaluator (include/ccsmooth_cl.h): device
 * selection, the program (built once per context, optionally cached as a
 * binary), the upload of a built surface (surface.h layout, converted to
 * float32, plus per-patch eigen coefficients computed here in double), and
 * batched evaluation split to respect the device's allocation limit. The
 * kernel is opencl/ccs_eval.cl on top of lib/eval_kernels.h. */
#define _POSIX_C_SOURCE 200809L
#include "ccsmooth_cl.h"
#include "ccs_internal.h"
#include "surface.h"
#include "eval_kernels.h"
#include "cl_internal.h"

#include <ctype.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

extern const char ccs__cl_source[];

/* Samples per batch when nothing smaller is forced: bounds the staging
 * memory (12 bytes in, up to 7 x 12 bytes out per sample). */
#define CCS_CL_BATCH_DEFAULT ((size_t)1 << 21)

static const char *const status_names[] = {
    "ok", "invalid_argument", "no_platform", "no_device", "build_failed", "out_of_device_memory",
    "out_of_host_memory", "invalid_sample", "surface_too_large", "runtime_error"};

const char *ccs_cl_status_string(ccs_cl_status s)
{
    return (unsigned)s < (unsigned)ccs_cl_status_count_ ? status_names[s] : "unknown";
}

ccs_cl_status ccs__cl_fail(ccs_cl_error *err, ccs_cl_status st, cl_int code, const char *fmt, ...)
{
    if (!err) return st;
    va_list ap;
    err->status = st;
    err->cl_error = code;
    va_start(ap, fmt);
    vsnprintf(err->message, sizeof err->message, fmt, ap);
    va_end(ap);
    return st;
}

/* Status of a failed OpenCL call: allocation failures are device memory. */
static ccs_cl_status cl_fail(ccs_cl_error *err, cl_int code, const char *what)
{
    ccs_cl_status st = (code == CL_MEM_OBJECT_ALLOCATION_FAILURE || code == CL_OUT_OF_RESOURCES ||
                        code == CL_INVALID_BUFFER_SIZE)
                           ? ccs_cl_status_out_of_device_memory
                           : code == CL_OUT_OF_HOST_MEMORY ? ccs_cl_status_out_of_host_memory
                                                           : ccs_cl_status_runtime_error;
    return ccs__cl_fail(err, st, code, "%s failed with OpenCL error %d", what, (int)code);
}

ccs_cl_status ccs__cl_call_fail(ccs_cl_error *err, cl_int code, const char *what) { return cl_fail(err, code, what); }

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

double ccs__cl_now(void) { return now_s(); }

void ccs__cl_clear_err(ccs_cl_error *err)
{
    if (err) { err->status = ccs_cl_status_ok; err->cl_error = 0; err->sample = -1; err->message[0] = 0; err->build_log[0] = 0; }
}

/* ---- device selection ---------------------------------------------------- */

typedef struct devinfo {
    cl_platform_id p;
    cl_device_id d;
    int pi, di;
    cl_device_type type;
    char name[512];     /* "platform name: device name", as listed */
    char match[1024];   /* name plus the platform's vendor and version and the
                           device's vendor: where "pocl" or "nvidia" appears */
} devinfo;

static const char *type_name(cl_device_type t)
{
    return (t & CL_DEVICE_TYPE_GPU) ? "gpu" : (t & CL_DEVICE_TYPE_CPU) ? "cpu"
         : (t & CL_DEVICE_TYPE_ACCELERATOR) ? "accelerator" : "other";
}

/* All devices of all platforms; *count = -1 when there is no platform. */
static devinfo *enumerate(int *count)
{
    cl_uint np = 0;
    *count = -1;
    if (clGetPlatformIDs(0, NULL, &np) != CL_SUCCESS || np == 0) return NULL;
    cl_platform_id *ps = malloc(sizeof *ps * np);
    if (!ps || clGetPlatformIDs(np, ps, NULL) != CL_SUCCESS) { free(ps); return NULL; }
    devinfo *list = NULL;
    int n = 0;
    for (cl_uint i = 0; i < np; ++i) {
        cl_uint nd = 0;
        if (clGetDeviceIDs(ps[i], CL_DEVICE_TYPE_ALL, 0, NULL, &nd) != CL_SUCCESS || nd == 0) continue;
        cl_device_id *ds = malloc(sizeof *ds * nd);
        devinfo *nl = realloc(list, sizeof *list * (size_t)(n + (int)nd));
        if (!ds || !nl) { free(ds); free(nl ? nl : list); free(ps); return NULL; }
        list = nl;
        if (clGetDeviceIDs(ps[i], CL_DEVICE_TYPE_ALL, nd, ds, NULL) != CL_SUCCESS) nd = 0;
        char pname[200] = "", pvendor[100] = "", pversion[100] = "", dname[200] = "", dvendor[100] = "";
        clGetPlatformInfo(ps[i], CL_PLATFORM_NAME, sizeof pname, pname, NULL);
        clGetPlatformInfo(ps[i], CL_PLATFORM_VENDOR, sizeof pvendor, pvendor, NULL);
        clGetPlatformInfo(ps[i], CL_PLATFORM_VERSION, sizeof pversion, pversion, NULL);
        for (cl_uint j = 0; j < nd; ++j) {
            devinfo *e = list + n++;
            e->p = ps[i]; e->d = ds[j]; e->pi = (int)i; e->di = (int)j;
            e->type = 0;
            clGetDeviceInfo(ds[j], CL_DEVICE_TYPE, sizeof e->type, &e->type, NULL);
            dname[0] = dvendor[0] = 0;
            clGetDeviceInfo(ds[j], CL_DEVICE_NAME, sizeof dname, dname, NULL);
            clGetDeviceInfo(ds[j], CL_DEVICE_VENDOR, sizeof dvendor, dvendor, NULL);
            snprintf(e->name, sizeof e->name, "%s: %s", pname, dname);
            snprintf(e->match, sizeof e->match, "%s %s %s %s %s", e->name, pvendor, pversion,
                     dvendor, type_name(e->type));
        }
        free(ds);
    }
    free(ps);
    *count = n;
    return list;
}

long ccs_cl_list_devices(char *buf, size_t size)
{
    int n;
    devinfo *l = enumerate(&n);
    if (n < 0) { if (buf && size) buf[0] = 0; return -1; }
    size_t len = 0;
    if (buf && size) buf[0] = 0;
    for (int i = 0; i < n; ++i) {
        char line[600];
        int k = snprintf(line, sizeof line, "%d: %s (%s)\n", i, l[i].name, type_name(l[i].type));
        if (buf && len + (size_t)k < size) memcpy(buf + len, line, (size_t)k + 1);
        len += (size_t)k;
    }
    free(l);
    return (long)len;
}

static int contains_ci(const char *hay, const char *needle)
{
    size_t n = strlen(needle);
    for (; *hay; ++hay) {
        size_t k = 0;
        while (k < n && hay[k] && tolower((unsigned char)hay[k]) == tolower((unsigned char)needle[k])) ++k;
        if (k == n) return 1;
    }
    return n == 0;
}

static int equal_ci(const char *a, const char *b)
{
    for (; *a && *b; ++a, ++b)
        if (tolower((unsigned char)*a) != tolower((unsigned char)*b)) return 0;
    return *a == *b;
}

static int all_digits(const char *s)
{
    if (!*s) return 0;
    for (; *s; ++s) if (!isdigit((unsigned char)*s)) return 0;
    return 1;
}

static int pick(const devinfo *l, int n, const char *sel)
{
    if (!sel || !*sel) {
        for (int i = 0; i < n; ++i) if (l[i].type & CL_DEVICE_TYPE_GPU) return i;
        for (int i = 0; i < n; ++i) if (l[i].type & CL_DEVICE_TYPE_CPU) return i;
        return n > 0 ? 0 : -1;
    }
    cl_device_type want = 0;
    if (equal_ci(sel, "gpu")) want = CL_DEVICE_TYPE_GPU;
    else if (equal_ci(sel, "cpu")) want = CL_DEVICE_TYPE_CPU;
    else if (equal_ci(sel, "accelerator")) want = CL_DEVICE_TYPE_ACCELERATOR;
    if (want) {
        for (int i = 0; i < n; ++i) if (l[i].type & want) return i;
        return -1;
    }
    if (all_digits(sel)) {
        long k = strtol(sel, NULL, 10);
        return k < n ? (int)k : -1;
    }
    const char *colon = strchr(sel, ':');
    if (colon && colon > sel && all_digits(colon + 1)) {
        char pbuf[16];
        size_t pl = (size_t)(colon - sel);
        if (pl < sizeof pbuf) {
            memcpy(pbuf, sel, pl); pbuf[pl] = 0;
            if (all_digits(pbuf)) {
                int pi = atoi(pbuf), di = atoi(colon + 1);
                for (int i = 0; i < n; ++i) if (l[i].pi == pi && l[i].di == di) return i;
                return -1;
            }
        }
    }
    for (int i = 0; i < n; ++i) if (contains_ci(l[i].match, sel)) return i;
    return -1;
}

int ccs_cl_select_device(const char *selector, char *name, size_t size)
{
    int n;
    devinfo *l = enumerate(&n);
    if (name && size) name[0] = 0;
    if (n < 0) return -2;
    int k = pick(l, n, selector);
    if (k >= 0 && name && size) snprintf(name, size, "%s", l[k].name);
    free(l);
    return k;
}

/* ---- program and binary cache --------------------------------------------- */

static uint64_t fnv(uint64_t h, const void *p, size_t n)
{
    const unsigned char *c = p;
    for (size_t i = 0; i < n; ++i) { h ^= c[i]; h *= 1099511628211ull; }
    return h;
}

static const char base_options[] = "-cl-std=CL1.2";

static void cache_path(ccs_cl_context *c, const char *dir, char *path, size_t size)
{
    char buf[512];
    uint64_t h = 1469598103934665603ull;
    h = fnv(h, ccs__cl_source, strlen(ccs__cl_source));
    h = fnv(h, c->options, strlen(c->options));
    h = fnv(h, c->name, strlen(c->name));
    buf[0] = 0; clGetDeviceInfo(c->device, CL_DRIVER_VERSION, sizeof buf, buf, NULL);
    h = fnv(h, buf, strlen(buf));
    buf[0] = 0; clGetPlatformInfo(c->platform, CL_PLATFORM_VERSION, sizeof buf, buf, NULL);
    h = fnv(h, buf, strlen(buf));
    snprintf(path, size, "%s/ccsmooth-cl-%016llx.bin", dir, (unsigned long long)h);
}

static cl_program load_cached(ccs_cl_context *c, const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    unsigned char *bin = NULL;
    long n = -1;
    if (fseek(f, 0, SEEK_END) == 0) n = ftell(f);
    if (n > 0 && fseek(f, 0, SEEK_SET) == 0 && (bin = malloc((size_t)n)) && fread(bin, 1, (size_t)n, f) == (size_t)n) {
        size_t len = (size_t)n;
        const unsigned char *b = bin;
        cl_int st, bst;
        cl_program p = clCreateProgramWithBinary(c->ctx, 1, &c->device, &len, &b, &bst, &st);
        if (st == CL_SUCCESS && bst == CL_SUCCESS &&
            clBuildProgram(p, 1, &c->device, c->options, NULL, NULL) == CL_SUCCESS) {
            free(bin); fclose(f);
            return p;
        }
        if (st == CL_SUCCESS) clReleaseProgram(p);
    }
    free(bin);
    fclose(f);
    return NULL;
}

static void save_cached(ccs_cl_context *c, const char *path)
{
    size_t len = 0;
    if (clGetProgramInfo(c->program, CL_PROGRAM_BINARY_SIZES, sizeof len, &len, NULL) != CL_SUCCESS || !len) return;
    unsigned char *bin = malloc(len);
    if (!bin) return;
    if (clGetProgramInfo(c->program, CL_PROGRAM_BINARIES, sizeof bin, &bin, NULL) == CL_SUCCESS) {
        char tmp[1100];
        snprintf(tmp, sizeof tmp, "%s.tmp%ld", path, (long)clock());
        FILE *f = fopen(tmp, "wb");
        if (f) {
            int ok = fwrite(bin, 1, len, f) == len;
            ok = (fclose(f) == 0) && ok;
            if (!ok || rename(tmp, path) != 0) remove(tmp);
        }
    }
    free(bin);
}

static ccs_cl_status build_program(ccs_cl_context *c, const char *cache_dir, ccs_cl_error *err)
{
    char path[1024];
    if (cache_dir && *cache_dir) {
        cache_path(c, cache_dir, path, sizeof path);
        if ((c->program = load_cached(c, path)) != NULL) { c->from_cache = 1; return ccs_cl_status_ok; }
    }
    cl_int st;
    const char *src = ccs__cl_source;
    c->program = clCreateProgramWithSource(c->ctx, 1, &src, NULL, &st);
    if (st != CL_SUCCESS) return cl_fail(err, st, "clCreateProgramWithSource");
    st = clBuildProgram(c->program, 1, &c->device, c->options, NULL, NULL);
    if (st != CL_SUCCESS) {
        if (err) {
            size_t n = 0;
            err->build_log[0] = 0;
            clGetProgramBuildInfo(c->program, c->device, CL_PROGRAM_BUILD_LOG, sizeof err->build_log - 1,
                                  err->build_log, &n);
            err->build_log[sizeof err->build_log - 1] = 0;
        }
        return ccs__cl_fail(err, ccs_cl_status_build_failed, st, "clBuildProgram failed (error %d) on %s; see build_log",
                    (int)st, c->name);
    }
    if (cache_dir && *cache_dir) save_cached(c, path);
    return ccs_cl_status_ok;
}

/* ---- context -------------------------------------------------------------- */

static size_t env_size(const char *name)
{
    const char *s = getenv(name);
    if (!s || !*s) return 0;
    char *end;
    double v = strtod(s, &end);
    if (*end == 'k' || *end == 'K') v *= 1024.0;
    else if (*end == 'm' || *end == 'M') v *= 1048576.0;
    else if (*end == 'g' || *end == 'G') v *= 1073741824.0;
    return v > 0 ? (size_t)v : 0;
}

void ccs_cl_context_destroy(ccs_cl_context *c)
{
    if (!c) return;
    if (c->kernel) clReleaseKernel(c->kernel);
    if (c->kernel_f64) clReleaseKernel(c->kernel_f64);
    cl_kernel uk[9] = {c->k_ring, c->k_level[0], c->k_gemv[0], c->k_fan[0],
                       c->k_level[1], c->k_gemv[1], c->k_fan[1], c->k_widen, c->k_narrow};
    for (int u = 0; u < 9; ++u) if (uk[u]) clReleaseKernel(uk[u]);
    for (int u = 0; u < 2; ++u) {
        if (c->k_set_lanes[u]) clReleaseKernel(c->k_set_lanes[u]);
        if (c->k_set_other[u]) clReleaseKernel(c->k_set_other[u]);
    }
    if (c->program) clReleaseProgram(c->program);
    if (c->queue) clReleaseCommandQueue(c->queue);
    if (c->ctx) clReleaseContext(c->ctx);
    free(c);
}

ccs_cl_status ccs_cl_context_create(const ccs_cl_options *opt, ccs_cl_context **out, ccs_cl_error *err)
{
    ccs__cl_clear_err(err);
    if (!out) return ccs__cl_fail(err, ccs_cl_status_invalid_argument, 0, "NULL out_context");
    *out = NULL;
    ccs_cl_options o;
    if (opt) o = *opt; else memset(&o, 0, sizeof o);
    const char *sel = o.device ? o.device : getenv("CCSMOOTH_CL_DEVICE");
    const char *cache = o.cache_dir ? o.cache_dir : getenv("CCSMOOTH_CL_CACHE");
    int n;
    devinfo *l = enumerate(&n);
    if (n < 0) return ccs__cl_fail(err, ccs_cl_status_no_platform, 0, "no OpenCL platform found (is an ICD such as pocl-opencl-icd installed?)");
    if (!l && n > 0) return ccs__cl_fail(err, ccs_cl_status_out_of_host_memory, 0, "out of host memory");
    int k = pick(l, n, sel);
    if (k < 0) {
        ccs_cl_status st = n ? ccs__cl_fail(err, ccs_cl_status_no_device, 0,
                                    "no OpenCL device matches \"%s\" (%d devices; see ccs_cl_list_devices)", sel, n)
                             : ccs__cl_fail(err, ccs_cl_status_no_device, 0, "no OpenCL device on any platform");
        free(l);
        return st;
    }
    ccs_cl_context *c = calloc(1, sizeof *c);
    if (!c) { free(l); return ccs__cl_fail(err, ccs_cl_status_out_of_host_memory, 0, "out of host memory"); }
    c->platform = l[k].p;
    c->device = l[k].d;
    snprintf(c->name, sizeof c->name, "%s", l[k].name);
    free(l);
    cl_int st;
    cl_context_properties props[3] = {CL_CONTEXT_PLATFORM, (cl_context_properties)c->platform, 0};
    c->ctx = clCreateContext(props, 1, &c->device, NULL, NULL, &st);
    if (st != CL_SUCCESS) { ccs_cl_context_destroy(c); return cl_fail(err, st, "clCreateContext"); }
    c->queue = clCreateCommandQueue(c->ctx, c->device, CL_QUEUE_PROFILING_ENABLE, &st);
    if (st != CL_SUCCESS) { ccs_cl_context_destroy(c); return cl_fail(err, st, "clCreateCommandQueue"); }
    cl_ulong ma = 0;
    clGetDeviceInfo(c->device, CL_DEVICE_MAX_MEM_ALLOC_SIZE, sizeof ma, &ma, NULL);
    clGetDeviceInfo(c->device, CL_DEVICE_GLOBAL_MEM_SIZE, sizeof c->global_mem, &c->global_mem, NULL);
    c->max_alloc = ma ? (size_t)ma : (size_t)128 << 20;
    if (o.max_alloc_bytes && o.max_alloc_bytes < c->max_alloc) c->max_alloc = o.max_alloc_bytes;
    size_t env = env_size("CCSMOOTH_CL_MAX_ALLOC");
    if (env && env < c->max_alloc) c->max_alloc = env;
    /* CPU devices get software prefetching (the kernel's CCSK_CPU_DEVICE):
     * their work-items run one after another on a core, which then waits
     * on each sample's patch unless told ahead where the next ones are. */
    cl_device_type dt = 0;
    clGetDeviceInfo(c->device, CL_DEVICE_TYPE, sizeof dt, &dt, NULL);
    c->is_cpu = (dt & CL_DEVICE_TYPE_CPU) != 0;
    const char *copy = getenv("CCSMOOTH_CL_COPY_OUTPUTS");
    c->direct = c->is_cpu && !(copy && strcmp(copy, "1") == 0);
    /* ... and, with fp64, a second kernel that stores double outputs. */
    cl_device_fp_config dfp = 0;
    clGetDeviceInfo(c->device, CL_DEVICE_DOUBLE_FP_CONFIG, sizeof dfp, &dfp, NULL);
    /* $CCSMOOTH_CL_NO_FP64=1: as if the device had no doubles (the update's
     * float-only path, as on GPUs without fp64; tests). */
    const char *nofp64 = getenv("CCSMOOTH_CL_NO_FP64");
    c->fp64 = dfp != 0 && !(nofp64 && strcmp(nofp64, "1") == 0);
    cl_device_fp_config fp64 = c->is_cpu && c->fp64 ? dfp : 0;
    snprintf(c->options, sizeof c->options, "%s%s%s%s%s%s", base_options, c->is_cpu ? " -DCCSK_CPU_DEVICE" : "",
             fp64 ? " -DCCSK_F64_OUTPUTS" : "", c->fp64 ? " -DCCSK_HAS_FP64" : "", o.build_options ? " " : "",
             o.build_options ? o.build_options : "");
    ccs_cl_status bs = build_program(c, cache, err);
    if (bs != ccs_cl_status_ok) { ccs_cl_context_destroy(c); return bs; }
    c->kernel = clCreateKernel(c->program, "ccs_eval", &st);
    if (st != CL_SUCCESS) { ccs_cl_context_destroy(c); return cl_fail(err, st, "clCreateKernel"); }
    static const char *const upd[9] = {"ccs_ring_normals", "ccs_csr_level_f", "ccs_gemv_f", "ccs_fan_normals_f",
                                       "ccs_csr_level_d", "ccs_gemv_d", "ccs_fan_normals_d", "ccs_widen", "ccs_narrow"};
    cl_kernel *uk[9] = {&c->k_ring, &c->k_level[0], &c->k_gemv[0], &c->k_fan[0],
                        &c->k_level[1], &c->k_gemv[1], &c->k_fan[1], &c->k_widen, &c->k_narrow};
    for (int u = 0; u < (c->fp64 ? 9 : 4); ++u) {
        *uk[u] = clCreateKernel(c->program, upd[u], &st);
        if (st != CL_SUCCESS) { ccs_cl_context_destroy(c); return cl_fail(err, st, "clCreateKernel (update)"); }
    }
    c->k_set_lanes[0] = clCreateKernel(c->program, "ccs_set_lanes", &st);
    if (st == CL_SUCCESS) c->k_set_other[0] = clCreateKernel(c->program, "ccs_set_other", &st);
    if (st != CL_SUCCESS) { ccs_cl_context_destroy(c); return cl_fail(err, st, "clCreateKernel (sample sets)"); }
    if (fp64) {
        c->kernel_f64 = clCreateKernel(c->program, "ccs_eval_f64", &st);
        if (st != CL_SUCCESS) c->kernel_f64 = NULL;  /* f64 outputs then convert on the host */
        c->k_set_lanes[1] = clCreateKernel(c->program, "ccs_set_lanes_f64", &st);
        if (st == CL_SUCCESS) c->k_set_other[1] = clCreateKernel(c->program, "ccs_set_other_f64", &st);
        if (st != CL_SUCCESS) {
            if (c->k_set_lanes[1]) clReleaseKernel(c->k_set_lanes[1]);
            c->k_set_lanes[1] = c->k_set_other[1] = NULL;
        }
    }
    size_t wg = 0;
    clGetKernelWorkGroupInfo(c->kernel, c->device, CL_KERNEL_WORK_GROUP_SIZE, sizeof wg, &wg, NULL);
    c->local_size = wg >= 64 || wg == 0 ? 64 : wg;
    *out = c;
    return ccs_cl_status_ok;
}

const char *ccs_cl_device_name(const ccs_cl_context *c) { return c ? c->name : ""; }
int ccs_cl_program_from_cache(const ccs_cl_context *c) { return c ? c->from_cache : 0; }

/* ---- upload --------------------------------------------------------------- */

cl_mem ccs__cl_ro_buffer(ccs_cl_context *c, const void *host, size_t bytes, size_t *total, ccs_cl_status *st,
                         ccs_cl_error *err, const char *what)
{
    cl_int e;
    if (*st != ccs_cl_status_ok) return NULL;
    if (bytes > c->max_alloc) {
        *st = ccs__cl_fail(err, ccs_cl_status_out_of_device_memory, 0,
                   "%s needs a buffer of %zu bytes, above the device's allocation limit %zu", what, bytes, c->max_alloc);
        return NULL;
    }
    /* An empty array still gets a (4-byte) buffer, but nothing is read
     * from host: there may be no byte there (a topology's template ends
     * where its empty grid-id array starts). */
    cl_mem m = clCreateBuffer(c->ctx, CL_MEM_READ_ONLY | (bytes ? CL_MEM_COPY_HOST_PTR : 0), bytes ? bytes : 4,
                              bytes ? (void *)host : NULL, &e);
    if (e != CL_SUCCESS) { *st = cl_fail(err, e, what); return NULL; }
    *total += bytes;
    return m;
}

static cl_mem make_buffer(ccs_cl_surface *s, const void *host, size_t bytes, ccs_cl_error *err, ccs_cl_status *st,
                          const char *what)
{
    return ccs__cl_ro_buffer(s->c, host, bytes, &s->bytes, st, err, what);
}

void ccs_cl_surface_release(ccs_cl_surface *s)
{
    if (!s) return;
    cl_mem all[] = {s->ptex, s->patches, s->data, s->tables, s->taboff, s->grid, s->in, s->outb[0], s->outb[1], s->outb[2],
                    s->outb[3], s->outb[4], s->outb[5], s->outb[6], s->flags};
    for (size_t i = 0; i < sizeof all / sizeof all[0]; ++i) if (all[i]) clReleaseMemObject(all[i]);
    free(s);
}

size_t ccs_cl_surface_bytes(const ccs_cl_surface *s) { return s ? s->bytes : 0; }

ccs_cl_status ccs_cl_surface_upload(ccs_cl_context *c, const ccs_surface *surf, ccs_cl_surface **out, ccs_cl_error *err)
{
    ccs__cl_clear_err(err);
    if (!c || !surf || !out || surf->magic != CCS_SURFACE_MAGIC)
        return ccs__cl_fail(err, ccs_cl_status_invalid_argument, 0, "NULL context, surface or out_surface, or not a surface");
    *out = NULL;
    size_t ndata = (surf->bytes - surf->off_data) / sizeof(double);
    if (ndata > (size_t)INT32_MAX)
        return ccs__cl_fail(err, ccs_cl_status_surface_too_large, 0, "surface data of %zu reals exceeds 32-bit device offsets", ndata);
    const double *data = CCS_CAT(surf, surf->off_data, double);
    float *fdata = malloc(sizeof(float) * (ndata ? ndata : 1));
    if (!fdata) return ccs__cl_fail(err, ccs_cl_status_out_of_host_memory, 0, "out of host memory for the upload");
    for (size_t i = 0; i < ndata; ++i) fdata[i] = (float)data[i];
    ccs_cl_status st = ccs__cl_surface_make(c, surf, fdata, out, err);
    free(fdata);
    return st;
}

ccs_cl_status ccs__cl_surface_make(ccs_cl_context *c, const ccs_surface *surf, const float *fdata, ccs_cl_surface **out,
                                   ccs_cl_error *err)
{
    *out = NULL;
    const ccs_patch *pts = CCS_CAT(surf, surf->off_patches, ccs_patch);
    const int *ptex_patch = CCS_CAT(surf, surf->off_ptex_patch, int);
    const unsigned char *depth = CCS_CAT(surf, surf->off_ptex_depth, unsigned char);
    int np = surf->patch_count, nptex = surf->ptex_count;
    /* The data array runs to the end of the surface; the valences used. */
    size_t ndata = (surf->bytes - surf->off_data) / sizeof(double);
    int used[CCS_VALENCE_HARD_CAP + 1] = {0};
    for (int i = 0; i < np; ++i) {
        int w = pts[i].word, n = CCS_REC_N(w);
        if (!CCS_REC_FAN(w) && n != 4) used[n] = 1;
    }
    size_t nf = ndata;
    if (nf > (size_t)INT32_MAX || (size_t)np > (size_t)INT32_MAX)
        return ccs__cl_fail(err, ccs_cl_status_surface_too_large, 0, "surface data of %zu reals exceeds 32-bit device offsets", nf);
    size_t ntab = 0;
    for (int n = 3; n <= CCS_VALENCE_HARD_CAP; ++n)
        if (used[n]) ntab += 1u + 46u * (size_t)CCS_NET_SIZE(n);
    cl_int *pinfo = malloc(sizeof(cl_int) * 2 * (size_t)(nptex ? nptex : 1));
    float *ftab = malloc(sizeof(float) * (ntab ? ntab : 1));
    ccs_cl_surface *s = calloc(1, sizeof *s);
    ccs_cl_status st = ccs_cl_status_ok;
    if (!pinfo || !ftab || !s) {
        st = ccs__cl_fail(err, ccs_cl_status_out_of_host_memory, 0, "out of host memory for the upload");
        goto done;
    }
    s->c = c;
    s->ptex_count = nptex;
    s->patch_count = np;
    s->layout_id = surf->layout_id;
    for (int p = 0; p < nptex; ++p) { pinfo[2 * p] = ptex_patch[p]; pinfo[2 * p + 1] = depth[p]; }
    cl_int taboff[CCS_VALENCE_HARD_CAP + 1];
    size_t at = 0;
    for (int n = 0; n <= CCS_VALENCE_HARD_CAP; ++n) {
        taboff[n] = -1;
        if (n < 3 || !used[n]) continue;
        const ccs_table *t = ccs__surface_table(surf, n);
        if (!t) { st = ccs__cl_fail(err, ccs_cl_status_invalid_argument, 0, "surface has no table for valence %d", n); goto done; }
        int K = t->K;
        const double *td = ccs__table_data(t), *phi = td + K + (size_t)K * K;
        taboff[n] = (cl_int)at;
        ftab[at++] = (float)t->lambda_max;
        for (int j = 0; j < K; ++j) ftab[at++] = (float)td[j];
        for (size_t j = 0; j < 45u * (size_t)K; ++j) ftab[at++] = (float)phi[j];
    }
    s->ptex = make_buffer(s, pinfo, sizeof(cl_int) * 2 * (size_t)nptex, err, &st, "ptex records");
    /* The records as the surface holds them (patch_layout.h: four int32). */
    s->patches = make_buffer(s, pts, sizeof(ccs_patch) * (size_t)np, err, &st, "patch records");
    if (fdata) {
        s->data = make_buffer(s, fdata, sizeof(float) * nf, err, &st, "patch data");
    } else if (st == ccs_cl_status_ok) {
        /* Written by the device update (cl_update.c). */
        cl_int e;
        size_t b = sizeof(float) * (nf ? nf : 1);
        if (b > c->max_alloc)
            st = ccs__cl_fail(err, ccs_cl_status_out_of_device_memory, 0,
                      "patch data needs a buffer of %zu bytes, above the device's allocation limit %zu", b, c->max_alloc);
        else if (!(s->data = clCreateBuffer(c->ctx, CL_MEM_READ_WRITE, b, NULL, &e)))
            st = cl_fail(err, e, "clCreateBuffer (patch data)");
        else
            s->bytes += b;
    }
    s->grid = make_buffer(s, CCS_CAT(surf, surf->off_grid, int), sizeof(cl_int) * 16 * surf->grid_count, err, &st,
                          "grid ids");
    s->tables = make_buffer(s, ftab, sizeof(float) * ntab, err, &st, "tables");
    s->taboff = make_buffer(s, taboff, sizeof taboff, err, &st, "table offsets");
    if (st == ccs_cl_status_ok && s->bytes > c->global_mem && c->global_mem)
        st = ccs__cl_fail(err, ccs_cl_status_out_of_device_memory, 0, "surface needs %zu bytes, device has %llu", s->bytes,
                  (unsigned long long)c->global_mem);
    if (st == ccs_cl_status_ok) {
        /* Make the copies happen now, so allocation failures surface here. */
        cl_int e = clFinish(c->queue);
        if (e != CL_SUCCESS) st = cl_fail(err, e, "clFinish (upload)");
    }
done:
    free(pinfo); free(ftab);
    if (st != ccs_cl_status_ok) { ccs_cl_surface_release(s); return st; }
    *out = s;
    return ccs_cl_status_ok;
}

/* ---- evaluation ----------------------------------------------------------- */

static ccs_cl_status ensure_batch(ccs_cl_surface *s, size_t cap, const void *const outs[7], int want_flags,
                                  ccs_cl_error *err)
{
    cl_int e;
    if (cap <= s->cap && s->in) {
        int ok = 1;
        for (int k = 0; k < 7; ++k) if (outs[k] && !s->outb[k]) ok = 0;
        if (want_flags && !s->flags) ok = 0;
        if (ok) return ccs_cl_status_ok;
    }
    if (cap < s->cap) cap = s->cap;
    if (s->in && cap > s->cap) {
        clReleaseMemObject(s->in); s->in = NULL;
        for (int k = 0; k < 7; ++k) if (s->outb[k]) { clReleaseMemObject(s->outb[k]); s->outb[k] = NULL; }
        if (s->flags) { clReleaseMemObject(s->flags); s->flags = NULL; }
    }
    s->cap = cap;
    if (!s->in) {
        s->in = clCreateBuffer(s->c->ctx, CL_MEM_READ_ONLY | CL_MEM_ALLOC_HOST_PTR, 12 * cap, NULL, &e);
        if (e != CL_SUCCESS) return cl_fail(err, e, "clCreateBuffer (samples)");
    }
    for (int k = 0; k < 7; ++k)
        if (outs[k] && !s->outb[k]) {
            s->outb[k] = clCreateBuffer(s->c->ctx, CL_MEM_WRITE_ONLY | CL_MEM_ALLOC_HOST_PTR, 12 * cap, NULL, &e);
            if (e != CL_SUCCESS) return cl_fail(err, e, "clCreateBuffer (outputs)");
        }
    if (want_flags && !s->flags) {
        s->flags = clCreateBuffer(s->c->ctx, CL_MEM_WRITE_ONLY | CL_MEM_ALLOC_HOST_PTR, cap, NULL, &e);
        if (e != CL_SUCCESS) return cl_fail(err, e, "clCreateBuffer (flags)");
    }
    return ccs_cl_status_ok;
}

static void release_all(cl_mem m[7])
{
    for (int k = 0; k < 7; ++k)
        if (m[k]) { clReleaseMemObject(m[k]); m[k] = NULL; }
}

ccs_cl_status ccs_cl_evaluate(ccs_cl_surface *s, const ccs_sample *samples, size_t count, const ccs_cl_outputs *out,
                              ccs_cl_timing *timing, ccs_cl_error *err)
{
    double t0 = now_s();
    ccs__cl_clear_err(err);
    if (timing) memset(timing, 0, sizeof *timing);
    if (!s || !out || (count && !samples) || (out->precision != ccs_cl_f32 && out->precision != ccs_cl_f64))
        return ccs__cl_fail(err, ccs_cl_status_invalid_argument, 0, "NULL surface, outputs or samples, or bad precision");
    for (size_t i = 0; i < count; ++i) {
        const ccs_sample *q = samples + i;
        if (q->face < 0 || q->face >= s->ptex_count || !(q->u >= 0.0 && q->u <= 1.0 && q->v >= 0.0 && q->v <= 1.0)) {
            if (err) err->sample = (long long)i;
            return ccs__cl_fail(err, ccs_cl_status_invalid_sample, 0,
                        q->face < 0 || q->face >= s->ptex_count ? "sample %zu: face %d outside [0,%d)"
                                                                : "sample %zu: (u,v) outside [0,1]^2 (face %d)",
                        i, q->face, s->ptex_count);
        }
    }
    void *const outs[7] = {out->P, out->Su, out->Sv, out->Suu, out->Suv, out->Svv, out->N};
    int want = ((out->P || out->N) ? CCS_WANT_P : 0) | CCS_WANT_D1 |
               ((out->Suu || out->Suv || out->Svv) ? CCS_WANT_D2 : 0) | (out->N ? CCS_WANT_N : 0);
    if (count == 0) { if (timing) timing->total_s = now_s() - t0; return ccs_cl_status_ok; }
    /* On a CPU device the kernel writes into the caller's arrays (buffers
     * over them, CL_MEM_USE_HOST_PTR): f32, and f64 through ccs_eval_f64;
     * no copy or conversion after it. */
    const int f64 = out->precision == ccs_cl_f64;
    const int direct = s->c->direct && (!f64 || s->c->kernel_f64);
    const size_t esz = f64 ? sizeof(double) : sizeof(float);
    /* Bytes per sample of the largest per-batch buffer. */
    const size_t per = direct ? 3 * esz : 12;
    size_t batch = s->c->max_alloc / per / s->c->local_size * s->c->local_size;
    if (batch == 0) batch = s->c->max_alloc / per;
    if (batch > CCS_CL_BATCH_DEFAULT) batch = CCS_CL_BATCH_DEFAULT;
    if (batch > (size_t)UINT32_MAX) batch = UINT32_MAX;
    if (batch < 1) return ccs__cl_fail(err, ccs_cl_status_out_of_device_memory, 0, "allocation limit below one sample");
    if (batch > count) batch = count;
    const void *const no_outs[7] = {NULL, NULL, NULL, NULL, NULL, NULL, NULL};
    ccs_cl_status st = ensure_batch(s, batch, direct ? no_outs : (const void *const *)outs, out->flags != NULL, err);
    if (st != ccs_cl_status_ok) return st;
    cl_command_queue q = s->c->queue;
    cl_kernel kr = direct && f64 ? s->c->kernel_f64 : s->c->kernel;
    cl_int e = CL_SUCCESS;
    cl_mem none = NULL;
    e |= clSetKernelArg(kr, 0, sizeof(cl_mem), &s->ptex);
    e |= clSetKernelArg(kr, 1, sizeof(cl_mem), &s->patches);
    e |= clSetKernelArg(kr, 2, sizeof(cl_mem), &s->data);
    e |= clSetKernelArg(kr, 3, sizeof(cl_mem), &s->tables);
    e |= clSetKernelArg(kr, 4, sizeof(cl_mem), &s->taboff);
    e |= clSetKernelArg(kr, 5, sizeof(cl_mem), &s->in);
    cl_int cwant = want;
    e |= clSetKernelArg(kr, 7, sizeof cwant, &cwant);
    for (int k = 0; k < 7; ++k)
        e |= clSetKernelArg(kr, 8 + (cl_uint)k, sizeof(cl_mem), outs[k] && !direct ? &s->outb[k] : &none);
    e |= clSetKernelArg(kr, 15, sizeof(cl_mem), out->flags ? &s->flags : &none);
    e |= clSetKernelArg(kr, 16, sizeof(cl_mem), &s->grid);
    if (e != CL_SUCCESS) return cl_fail(err, e, "clSetKernelArg");
    double kernel_s = 0;
    size_t nb = 0;
    for (size_t base = 0; base < count; base += batch, ++nb) {
        size_t n = count - base < batch ? count - base : batch;
        float *in = clEnqueueMapBuffer(q, s->in, CL_TRUE, CL_MAP_WRITE_INVALIDATE_REGION, 0, 12 * n, 0, NULL, NULL, &e);
        if (e != CL_SUCCESS) return cl_fail(err, e, "clEnqueueMapBuffer (samples)");
        for (size_t i = 0; i < n; ++i) {
            const ccs_sample *sm = samples + base + i;
            cl_int f = sm->face;
            memcpy(in + 3 * i, &f, 4);
            in[3 * i + 1] = (float)sm->u;
            in[3 * i + 2] = (float)sm->v;
        }
        e = clEnqueueUnmapMemObject(q, s->in, in, 0, NULL, NULL);
        if (e != CL_SUCCESS) return cl_fail(err, e, "clEnqueueUnmapMemObject (samples)");
        cl_uint cn = (cl_uint)n;
        clSetKernelArg(kr, 6, sizeof cn, &cn);
        cl_mem dout[7] = {NULL, NULL, NULL, NULL, NULL, NULL, NULL};
        for (int k = 0; k < 7 && direct; ++k) {
            if (!outs[k]) continue;
            dout[k] = clCreateBuffer(s->c->ctx, CL_MEM_WRITE_ONLY | CL_MEM_USE_HOST_PTR, 3 * esz * n,
                                     (char *)outs[k] + 3 * esz * base, &e);
            if (e == CL_SUCCESS) e = clSetKernelArg(kr, 8 + (cl_uint)k, sizeof(cl_mem), &dout[k]);
            if (e != CL_SUCCESS) {
                release_all(dout);
                return cl_fail(err, e, "clCreateBuffer (outputs over the caller's arrays)");
            }
        }
        /* An explicit work-group size with the range rounded up (the kernel
         * checks the count): left to itself a runtime may pick a tiny group
         * for an odd count (PoCL takes a divisor of the range). */
        size_t lsz = s->c->local_size, gsz = (n + lsz - 1) / lsz * lsz;
        cl_event ev;
        e = clEnqueueNDRangeKernel(q, kr, 1, NULL, &gsz, &lsz, 0, NULL, &ev);
        if (e != CL_SUCCESS) { release_all(dout); return cl_fail(err, e, "clEnqueueNDRangeKernel"); }
        e = clWaitForEvents(1, &ev);
        if (e != CL_SUCCESS) { clReleaseEvent(ev); release_all(dout); return cl_fail(err, e, "kernel execution"); }
        cl_ulong ts = 0, te = 0;
        if (clGetEventProfilingInfo(ev, CL_PROFILING_COMMAND_START, sizeof ts, &ts, NULL) == CL_SUCCESS &&
            clGetEventProfilingInfo(ev, CL_PROFILING_COMMAND_END, sizeof te, &te, NULL) == CL_SUCCESS && te >= ts)
            kernel_s += 1e-9 * (double)(te - ts);
        clReleaseEvent(ev);
        for (int k = 0; k < 7 && direct; ++k) {
            if (!dout[k]) continue;
            /* Mapping makes the results visible in the caller's array. */
            void *m = clEnqueueMapBuffer(q, dout[k], CL_TRUE, CL_MAP_READ, 0, 3 * esz * n, 0, NULL, NULL, &e);
            if (e == CL_SUCCESS) e = clEnqueueUnmapMemObject(q, dout[k], m, 0, NULL, NULL);
            if (e != CL_SUCCESS) { release_all(dout); return cl_fail(err, e, "clEnqueueMapBuffer (outputs)"); }
        }
        release_all(dout);
        for (int k = 0; k < 7 && !direct; ++k) {
            if (!outs[k]) continue;
            float *src = clEnqueueMapBuffer(q, s->outb[k], CL_TRUE, CL_MAP_READ, 0, 12 * n, 0, NULL, NULL, &e);
            if (e != CL_SUCCESS) return cl_fail(err, e, "clEnqueueMapBuffer (outputs)");
            if (out->precision == ccs_cl_f32) memcpy((float *)outs[k] + 3 * base, src, 12 * n);
            else {
                double *dst = (double *)outs[k] + 3 * base;
                for (size_t i = 0; i < 3 * n; ++i) dst[i] = src[i];
            }
            e = clEnqueueUnmapMemObject(q, s->outb[k], src, 0, NULL, NULL);
            if (e != CL_SUCCESS) return cl_fail(err, e, "clEnqueueUnmapMemObject (outputs)");
        }
        if (out->flags) {
            e = clEnqueueReadBuffer(q, s->flags, CL_TRUE, 0, n, out->flags + base, 0, NULL, NULL);
            if (e != CL_SUCCESS) return cl_fail(err, e, "clEnqueueReadBuffer (flags)");
        }
    }
    e = clFinish(q);
    if (e != CL_SUCCESS) return cl_fail(err, e, "clFinish");
    if (timing) { timing->kernel_s = kernel_s; timing->total_s = now_s() - t0; timing->batches = nb; }
    return ccs_cl_status_ok;
}
