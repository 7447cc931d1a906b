/* libFuzzer target 3: ccs_surface_evaluate with arbitrary (face, u, v),
 * output selections and scheme parameters, on valid surfaces
 * (fuzz_meshes.h; built surfaces are cached per (mesh, scheme)).
 *
 * Input: [mesh byte] [scheme byte (+8 raw delta bytes)] [output mask]
 *        [sample count byte] then per sample: [face selector] ([face i32])
 *        [u] [v] (fuzz_common.h's fz_param).
 * Invariants: the build of a valid mesh succeeds for every valid scheme
 * and fails with invalid_scheme otherwise; evaluation succeeds iff every
 * sample is valid; an error names an invalid sample and writes nothing;
 * P and N finite, derivatives never NaN (finite away from the corner);
 * each sample alone gives bit-identical results to the batch. */
#include "fuzz_common.h"
#include "fuzz_meshes.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

enum { CACHE = 8, MAXS = 32 };
static struct { int used, kind, rule; uint64_t dbits; int null_scheme; void *mem; ccs_surface *s; } cache[CACHE];
static int cache_next;

static void free_cache(void)
{
    for (int i = 0; i < CACHE; ++i) if (cache[i].used) free(cache[i].mem);
}

static ccs_surface *get_surface(int kind, const ccs_scheme *sp)
{
    uint64_t db = 0;
    if (sp) memcpy(&db, &sp->delta, sizeof db);
    for (int i = 0; i < CACHE; ++i)
        if (cache[i].used && cache[i].kind == kind && cache[i].null_scheme == !sp &&
            (!sp || (cache[i].rule == (int)sp->rule && cache[i].dbits == db)))
            return cache[i].s;
    static int registered;
    if (!registered) { registered = 1; atexit(free_cache); }
    fz_mesh fm;
    fz_make_mesh(&fm, kind);
    ccs_mesh m = fz_ccs_mesh(&fm);
    size_t bound;
    ccs_error e;
    ccs_status st = ccs_surface_memory_bound(&m, sp, &bound);
    if (st != ccs_status_ok) {
        FUZZ_ASSERT(st == ccs_status_invalid_scheme, "memory_bound: %s", ccs_status_string(st));
        return NULL;
    }
    void *mem = malloc(bound);
    ccs_surface *s = NULL;
    st = ccs_surface_build(&m, sp, mem, bound, &s, &e);
    int valid = !sp || fz_scheme_valid((int)sp->rule, sp->delta);
    if (st != ccs_status_ok) {
        FUZZ_ASSERT(!valid, "mesh %d, valid scheme: %s (%s)", kind, ccs_status_string(st), e.message);
        FUZZ_ASSERT(st == ccs_status_invalid_scheme || st == ccs_status_table_failed,
                    "mesh %d: %s (%s)", kind, ccs_status_string(st), e.message);
        free(mem);
        return NULL;
    }
    FUZZ_ASSERT(valid, "mesh %d: accepted rule %d delta %g", kind, (int)sp->rule, sp->delta);
    int slot = cache_next++ % CACHE;
    if (cache_next == 1 << 30) cache_next = CACHE;
    if (cache[slot].used) free(cache[slot].mem);
    cache[slot].used = 1; cache[slot].kind = kind; cache[slot].null_scheme = !sp;
    cache[slot].rule = sp ? (int)sp->rule : 0; cache[slot].dbits = db;
    cache[slot].mem = mem; cache[slot].s = s;
    return s;
}

static int sample_valid(const ccs_sample *s, int np)
{
    return s->face >= 0 && s->face < np && s->u >= 0.0 && s->u <= 1.0 && s->v >= 0.0 && s->v <= 1.0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_reader r = {data, size, 0};
    int kind = (int)(fz_u8(&r) % FZ_MESH_KINDS), rule;
    double delta;
    fz_scheme(&r, &rule, &delta);
    unsigned mask = fz_u8(&r);
    size_t count = fz_u8(&r) % (MAXS + 1);
    ccs_scheme sch;
    sch.rule = (ccs_rule)rule;
    sch.delta = delta;
    ccs_surface *s = get_surface(kind, (mask & 0x80u) ? NULL : &sch);
    if (!s) return 0;
    int np = ccs_surface_ptex_face_count(s);
    FUZZ_ASSERT(np > 0, "ptex count %d", np);

    ccs_sample smp[MAXS];
    int all_valid = 1;
    for (size_t i = 0; i < count; ++i) {
        unsigned fs = fz_u8(&r);
        smp[i].face = fs < 224 ? (int)(fs % (unsigned)np) : (int)fz_u32(&r);
        smp[i].u = fz_param(&r);
        smp[i].v = fz_param(&r);
        if (!sample_valid(&smp[i], np)) all_valid = 0;
    }

    static double buf[7][3 * MAXS], one[7][3];
    static unsigned char flags[MAXS], oneflag;
    ccs_outputs o;
    double *p[7];
    for (int k = 0; k < 7; ++k) p[k] = (mask & (1u << k)) ? NULL : buf[k];
    o.P = p[0]; o.Su = p[1]; o.Sv = p[2]; o.Suu = p[3]; o.Suv = p[4]; o.Svv = p[5]; o.N = p[6];
    o.flags = (mask & 0x40u) && (mask & 1u) ? NULL : flags;
    memset(buf, FZ_PAT, sizeof buf);
    memset(flags, FZ_PAT, sizeof flags);
    ccs_error e;
    memset(&e, 0, sizeof e);
    ccs_status st = ccs_surface_evaluate(s, smp, count, &o, &e);
    if (!CCS_SUCCEEDED(st)) {
        FUZZ_ASSERT(!all_valid, "valid batch of %zu: %s (%s)", count, ccs_status_string(st), e.message);
        FUZZ_ASSERT(fz_untouched(buf, sizeof buf) && fz_untouched(flags, sizeof flags), "%s wrote outputs",
                    ccs_status_string(st));
        FUZZ_ASSERT(e.sample >= 0 && (size_t)e.sample < count, "err.sample %lld of %zu", e.sample, count);
        const ccs_sample *b = &smp[e.sample];
        FUZZ_ASSERT(!sample_valid(b, np), "err.sample %lld is valid", e.sample);
        FUZZ_ASSERT(st == ((b->face < 0 || b->face >= np) ? ccs_status_face_out_of_range : ccs_status_uv_out_of_range),
                    "sample %lld (%d,%g,%g): %s", e.sample, b->face, b->u, b->v, ccs_status_string(st));
        return 0;
    }
    FUZZ_ASSERT(all_valid, "accepted an invalid sample");
    for (size_t i = 0; i < count; ++i) {
        double mx = smp[i].u > smp[i].v ? smp[i].u : smp[i].v;
        if (p[0]) FUZZ_ASSERT(fz_all_finite(p[0] + 3 * i, 3), "P not finite at %d (%g,%g)", smp[i].face, smp[i].u, smp[i].v);
        if (p[6]) FUZZ_ASSERT(fz_all_finite(p[6] + 3 * i, 3), "N not finite at %d (%g,%g)", smp[i].face, smp[i].u, smp[i].v);
        for (int k = 1; k < 6; ++k) {
            if (!p[k]) continue;
            if (fz_check_nan_at(mx)) FUZZ_ASSERT(!fz_any_nan(p[k] + 3 * i, 3), "NaN in output %d at %d (%g,%g)", k, smp[i].face, smp[i].u, smp[i].v);
            if (mx >= ldexp(1.0, -200))
                FUZZ_ASSERT(fz_all_finite(p[k] + 3 * i, 3), "output %d not finite at %d (%g,%g)", k, smp[i].face, smp[i].u, smp[i].v);
        }
        /* The extraordinary vertex may be any corner of a ptex quad. */
        if (o.flags && (flags[i] & CCS_FLAG_CORNER)) {
            FUZZ_ASSERT((smp[i].u == 0.0 || smp[i].u == 1.0) && (smp[i].v == 0.0 || smp[i].v == 1.0),
                        "corner flag at (%g,%g)", smp[i].u, smp[i].v);
            for (int k = 1; k < 6; ++k)
                if (p[k]) FUZZ_ASSERT(fz_maxabs(p[k] + 3 * i, 3) == 0.0, "corner with non-zero output %d", k);
        }
        /* One sample alone, all outputs: identical bits. */
        ccs_outputs o1 = {one[0], one[1], one[2], one[3], one[4], one[5], one[6], &oneflag};
        ccs_status s1 = ccs_surface_evaluate(s, &smp[i], 1, &o1, &e);
        FUZZ_ASSERT(CCS_SUCCEEDED(s1), "single sample: %s", ccs_status_string(s1));
        for (int k = 0; k < 7; ++k)
            if (p[k]) FUZZ_ASSERT(memcmp(p[k] + 3 * i, one[k], sizeof one[k]) == 0,
                                  "output %d of sample %zu differs alone vs in the batch", k, i);
        if (o.flags) FUZZ_ASSERT(flags[i] == oneflag, "flags differ");
    }
    return 0;
}
