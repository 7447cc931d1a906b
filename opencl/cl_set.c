/* Prepared sample sets on the device (include/ccsmooth_cl.h): a
 * ccs_sample_set's entries in its grouped order, cut into chunks of up to
 * 8 samples of one 16-point patch for the float8 kernel (ccs_set.cl), the
 * rest listed for the one-by-one kernel. The set is read through its
 * layout (lib/sample_set.h), no core function: the shared libccsmooth
 * serves this file as well as the static one. */
#include "cl_internal.h"
#include "sample_set.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define LANES 8

struct ccs_cl_sample_set {
    ccs_cl_context *c;
    size_t count, nlanes, nother;
    int ptex_count, patch_count;
    unsigned long long fingerprint;
    cl_mem ent, info, lanes, other;
    size_t bytes;
};

void ccs_cl_sample_set_release(ccs_cl_sample_set *t)
{
    if (!t) return;
    cl_mem all[4] = {t->ent, t->info, t->lanes, t->other};
    for (int k = 0; k < 4; ++k) if (all[k]) clReleaseMemObject(all[k]);
    free(t);
}

size_t ccs_cl_sample_set_bytes(const ccs_cl_sample_set *t) { return t ? t->bytes : 0; }

/* Whether group [first, end) shares one 16-point patch: a regular
 * patch's (its entries are all SK_REGULAR), or one stored-level cell of
 * an EV patch's (a bucket is one level and cell, lib/sample_set.c; a fan
 * patch's group is of fan and corner entries). */
static int lane_group(const ccs_set_entry *first, const ccs_set_entry *end)
{
    int kind = first->cell >> 4;
    if (kind == SK_REGULAR) return 1;
    return kind == SK_NET && (end - 1)->cell == first->cell && (end - 1)->m == first->m;
}

ccs_cl_status ccs_cl_sample_set_upload(ccs_cl_surface *s, const ccs_sample_set *set, ccs_cl_sample_set **out,
                                       ccs_cl_error *err)
{
    ccs__cl_clear_err(err);
    if (!s || !set || !out || set->magic != CCS_SET_MAGIC || set->version != CCS_SET_VERSION)
        return ccs__cl_fail(err, ccs_cl_status_invalid_argument, 0, "NULL device surface, out_set, or not a sample set");
    *out = NULL;
    if (set->ptex_count != s->ptex_count || set->patch_count != s->patch_count || set->fingerprint != s->layout_id)
        return ccs__cl_fail(err, ccs_cl_status_invalid_argument, 0,
                            "sample set made for another patch layout (%d ptex faces, %d patches; this surface: %d, %d)",
                            set->ptex_count, set->patch_count, s->ptex_count, s->patch_count);
    if (set->count > (size_t)UINT32_MAX)
        return ccs__cl_fail(err, ccs_cl_status_invalid_argument, 0, "a device sample set holds at most %u samples, not %zu",
                            (unsigned)UINT32_MAX, set->count);
    const ccs_set_entry *E = CCS_CAT(set, set->off_entries, ccs_set_entry);
    const size_t *gs = CCS_CAT(set, set->off_groups, size_t);
    size_t n = set->count, nl = 0, no = 0;
    ccs_cl_sample_set *t = calloc(1, sizeof *t);
    cl_int *ent = malloc(sizeof(cl_int) * 4 * (n ? n : 1));
    cl_uint *info = malloc(sizeof(cl_uint) * (n ? n : 1));
    cl_int *lanes = malloc(sizeof(cl_int) * 4 * (n ? n : 1));
    cl_uint *other = malloc(sizeof(cl_uint) * (n ? n : 1));
    ccs_cl_status st = ccs_cl_status_ok;
    if (!t || !ent || !info || !lanes || !other) {
        st = ccs__cl_fail(err, ccs_cl_status_out_of_host_memory, 0, "out of host memory for the sample set upload");
        goto done;
    }
    t->c = s->c;
    for (size_t j = 0; j < n; ++j) {
        float fs = (float)E[j].s, ft = (float)E[j].t;
        memcpy(ent + 4 * j, &fs, 4);
        memcpy(ent + 4 * j + 1, &ft, 4);
        ent[4 * j + 2] = (cl_int)(cl_uint)E[j].index;
        ent[4 * j + 3] = E[j].patch;
        info[j] = (cl_uint)E[j].m | (cl_uint)E[j].cell << 16 | (cl_uint)E[j].depth << 24;
    }
    for (size_t g = 0; g < set->group_count; ++g) {
        size_t a = gs[g], b = gs[g + 1];
        if (lane_group(E + a, E + b)) {
            for (size_t j = a; j < b; j += LANES) {
                lanes[4 * nl] = (cl_int)j;
                lanes[4 * nl + 1] = (cl_int)(b - j < LANES ? b - j : LANES);
                lanes[4 * nl + 2] = lanes[4 * nl + 3] = 0;
                ++nl;
            }
        } else {
            for (size_t j = a; j < b; ++j) other[no++] = (cl_uint)j;
        }
    }
    t->count = n;
    t->nlanes = nl;
    t->nother = no;
    t->ptex_count = set->ptex_count;
    t->patch_count = set->patch_count;
    t->fingerprint = set->fingerprint;
    t->ent = ccs__cl_ro_buffer(t->c, ent, sizeof(cl_int) * 4 * n, &t->bytes, &st, err, "sample set entries");
    t->info = ccs__cl_ro_buffer(t->c, info, sizeof(cl_uint) * n, &t->bytes, &st, err, "sample set entry kinds");
    t->lanes = ccs__cl_ro_buffer(t->c, lanes, sizeof(cl_int) * 4 * nl, &t->bytes, &st, err, "sample set chunks");
    t->other = ccs__cl_ro_buffer(t->c, other, sizeof(cl_uint) * no, &t->bytes, &st, err, "sample set single entries");
    if (st == ccs_cl_status_ok) {
        cl_int e = clFinish(s->c->queue);
        if (e != CL_SUCCESS) st = ccs__cl_call_fail(err, e, "clFinish (sample set upload)");
    }
done:
    free(ent); free(info); free(lanes); free(other);
    if (st != ccs_cl_status_ok) { ccs_cl_sample_set_release(t); return st; }
    *out = t;
    return ccs_cl_status_ok;
}

static void release7(cl_mem m[7])
{
    for (int k = 0; k < 7; ++k)
        if (m[k]) { clReleaseMemObject(m[k]); m[k] = NULL; }
}

/* One launch of kernel kr over `items` work-items; adds its device time. */
static ccs_cl_status launch(ccs_cl_context *c, cl_kernel kr, size_t items, double *kernel_s, ccs_cl_error *err)
{
    if (!items) return ccs_cl_status_ok;
    cl_uint cn = (cl_uint)items;
    cl_int e = clSetKernelArg(kr, 9, sizeof cn, &cn);
    size_t lsz = c->local_size, gsz = (items + lsz - 1) / lsz * lsz;
    cl_event ev;
    if (e == CL_SUCCESS) e = clEnqueueNDRangeKernel(c->queue, kr, 1, NULL, &gsz, &lsz, 0, NULL, &ev);
    if (e != CL_SUCCESS) return ccs__cl_call_fail(err, e, "clEnqueueNDRangeKernel (sample set)");
    e = clWaitForEvents(1, &ev);
    cl_ulong ts = 0, te = 0;
    if (e == CL_SUCCESS && clGetEventProfilingInfo(ev, CL_PROFILING_COMMAND_START, sizeof ts, &ts, NULL) == CL_SUCCESS &&
        clGetEventProfilingInfo(ev, CL_PROFILING_COMMAND_END, sizeof te, &te, NULL) == CL_SUCCESS && te >= ts)
        *kernel_s += 1e-9 * (double)(te - ts);
    clReleaseEvent(ev);
    return e == CL_SUCCESS ? ccs_cl_status_ok : ccs__cl_call_fail(err, e, "sample set kernel execution");
}

static ccs_cl_status set_evaluate(ccs_cl_surface *s, const ccs_cl_sample_set *t, const ccs_cl_outputs *out,
                                  int grouped, ccs_cl_timing *timing, ccs_cl_error *err)
{
    double t0 = ccs__cl_now();
    ccs__cl_clear_err(err);
    if (timing) memset(timing, 0, sizeof *timing);
    if (!s || !t || !out || (out->precision != ccs_cl_f32 && out->precision != ccs_cl_f64))
        return ccs__cl_fail(err, ccs_cl_status_invalid_argument, 0, "NULL device surface, set or outputs, or bad precision");
    if (t->c != s->c || t->ptex_count != s->ptex_count || t->patch_count != s->patch_count ||
        t->fingerprint != s->layout_id)
        return ccs__cl_fail(err, ccs_cl_status_invalid_argument, 0,
                            "device sample set made for another patch layout or context");
    void *const outs[7] = {out->P, out->Su, out->Sv, out->Suu, out->Suv, out->Svv, out->N};
    int d2 = out->Suu || out->Suv || out->Svv;
    int want = ((out->P || out->N) ? CCS_WANT_P : 0) | CCS_WANT_D1 | (d2 ? CCS_WANT_D2 : 0) | (out->N ? CCS_WANT_N : 0);
    if (t->count == 0) { if (timing) timing->total_s = ccs__cl_now() - t0; return ccs_cl_status_ok; }
    ccs_cl_context *c = s->c;
    const int f64 = out->precision == ccs_cl_f64;
    /* On a CPU device the kernels write the caller's arrays (buffers over
     * them); elsewhere device buffers, copied back. f64 outputs through
     * the f64 kernels, or converted from float on the host. */
    const int dev64 = f64 && c->direct && c->k_set_lanes[1];
    const int direct = c->direct && (!f64 || dev64);
    const size_t esz = dev64 ? sizeof(double) : sizeof(float), n = t->count;
    cl_kernel kl = c->k_set_lanes[dev64], ko = c->k_set_other[dev64];
    cl_mem ob[7] = {NULL, NULL, NULL, NULL, NULL, NULL, NULL}, fb = NULL;
    ccs_cl_status st = ccs_cl_status_ok;
    cl_int e = CL_SUCCESS;
    for (int k = 0; k < 7 && st == ccs_cl_status_ok; ++k) {
        if (!outs[k]) continue;
        if (3 * esz * n > c->max_alloc) {
            st = ccs__cl_fail(err, ccs_cl_status_out_of_device_memory, 0,
                              "an output of %zu samples needs %zu bytes, above the device's allocation limit %zu", n,
                              3 * esz * n, c->max_alloc);
            break;
        }
        ob[k] = direct ? clCreateBuffer(c->ctx, CL_MEM_WRITE_ONLY | CL_MEM_USE_HOST_PTR, 3 * esz * n, outs[k], &e)
                       : clCreateBuffer(c->ctx, CL_MEM_WRITE_ONLY | CL_MEM_ALLOC_HOST_PTR, 3 * esz * n, NULL, &e);
        if (e != CL_SUCCESS) st = ccs__cl_call_fail(err, e, "clCreateBuffer (sample set outputs)");
    }
    if (st == ccs_cl_status_ok && out->flags) {
        fb = clCreateBuffer(c->ctx, CL_MEM_WRITE_ONLY | (direct ? CL_MEM_USE_HOST_PTR : CL_MEM_ALLOC_HOST_PTR), n,
                            direct ? out->flags : NULL, &e);
        if (e != CL_SUCCESS) st = ccs__cl_call_fail(err, e, "clCreateBuffer (sample set flags)");
    }
    cl_int cwant = want, cgrouped = grouped;
    cl_mem none = NULL;
    cl_kernel ks[2] = {kl, ko};
    for (int q = 0; q < 2 && st == ccs_cl_status_ok; ++q) {
        cl_kernel kr = ks[q];
        e = clSetKernelArg(kr, 0, sizeof(cl_mem), &s->patches);
        e |= clSetKernelArg(kr, 1, sizeof(cl_mem), &s->data);
        e |= clSetKernelArg(kr, 2, sizeof(cl_mem), &s->tables);
        e |= clSetKernelArg(kr, 3, sizeof(cl_mem), &s->taboff);
        e |= clSetKernelArg(kr, 4, sizeof(cl_mem), &s->grid);
        e |= clSetKernelArg(kr, 5, sizeof(cl_mem), &t->ent);
        e |= clSetKernelArg(kr, 6, sizeof(cl_mem), &t->info);
        e |= clSetKernelArg(kr, 7, sizeof(cl_mem), &t->lanes);
        /* With second derivatives every entry goes one by one (other =
         * NULL: entry q). */
        e |= clSetKernelArg(kr, 8, sizeof(cl_mem), d2 ? &none : (cl_mem *)&t->other);
        e |= clSetKernelArg(kr, 10, sizeof cwant, &cwant);
        e |= clSetKernelArg(kr, 11, sizeof cgrouped, &cgrouped);
        for (int k = 0; k < 7; ++k) e |= clSetKernelArg(kr, 12 + (cl_uint)k, sizeof(cl_mem), ob[k] ? &ob[k] : &none);
        e |= clSetKernelArg(kr, 19, sizeof(cl_mem), fb ? &fb : &none);
        if (e != CL_SUCCESS) st = ccs__cl_call_fail(err, e, "clSetKernelArg (sample set)");
    }
    double kernel_s = 0;
    size_t launches = 0;
    if (st == ccs_cl_status_ok && !d2) { st = launch(c, kl, t->nlanes, &kernel_s, err); launches += t->nlanes > 0; }
    if (st == ccs_cl_status_ok) {
        size_t items = d2 ? n : t->nother;
        st = launch(c, ko, items, &kernel_s, err);
        launches += items > 0;
    }
    /* Results into the caller's arrays: mapping makes a direct buffer's
     * visible; device buffers are copied (and widened for f64). */
    for (int k = 0; k < 7 && st == ccs_cl_status_ok; ++k) {
        if (!ob[k]) continue;
        void *m = clEnqueueMapBuffer(c->queue, ob[k], CL_TRUE, CL_MAP_READ, 0, 3 * esz * n, 0, NULL, NULL, &e);
        if (e != CL_SUCCESS) { st = ccs__cl_call_fail(err, e, "clEnqueueMapBuffer (sample set outputs)"); break; }
        if (!direct && !f64) memcpy(outs[k], m, 3 * esz * n);
        else if (!direct) {
            const float *src = m;
            double *dst = outs[k];
            for (size_t i = 0; i < 3 * n; ++i) dst[i] = src[i];
        }
        e = clEnqueueUnmapMemObject(c->queue, ob[k], m, 0, NULL, NULL);
        if (e != CL_SUCCESS) st = ccs__cl_call_fail(err, e, "clEnqueueUnmapMemObject (sample set outputs)");
    }
    if (st == ccs_cl_status_ok && fb) {
        void *m = clEnqueueMapBuffer(c->queue, fb, CL_TRUE, CL_MAP_READ, 0, n, 0, NULL, NULL, &e);
        if (e != CL_SUCCESS) st = ccs__cl_call_fail(err, e, "clEnqueueMapBuffer (sample set flags)");
        else {
            if (!direct) memcpy(out->flags, m, n);
            e = clEnqueueUnmapMemObject(c->queue, fb, m, 0, NULL, NULL);
            if (e != CL_SUCCESS) st = ccs__cl_call_fail(err, e, "clEnqueueUnmapMemObject (sample set flags)");
        }
    }
    if (st == ccs_cl_status_ok) {
        e = clFinish(c->queue);
        if (e != CL_SUCCESS) st = ccs__cl_call_fail(err, e, "clFinish (sample set)");
    }
    release7(ob);
    if (fb) clReleaseMemObject(fb);
    if (st == ccs_cl_status_ok && timing) {
        timing->kernel_s = kernel_s;
        timing->total_s = ccs__cl_now() - t0;
        timing->batches = launches;
    }
    return st;
}

ccs_cl_status ccs_cl_sample_set_evaluate(ccs_cl_surface *s, const ccs_cl_sample_set *t, const ccs_cl_outputs *out,
                                         ccs_cl_timing *timing, ccs_cl_error *err)
{
    return set_evaluate(s, t, out, 0, timing, err);
}

ccs_cl_status ccs_cl_sample_set_evaluate_grouped(ccs_cl_surface *s, const ccs_cl_sample_set *t, const ccs_cl_outputs *out,
                                                 ccs_cl_timing *timing, ccs_cl_error *err)
{
    return set_evaluate(s, t, out, 1, timing, err);
}
