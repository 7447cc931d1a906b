/* libFuzzer target 1: the OBJ reader (cli/obj_reader.c, ccs_obj_parse) on
 * arbitrary text, then, when it parses, ccs_surface_build and evaluation of
 * the result (fuzz_mesh.h).
 *
 * The input is the OBJ text, passed without a terminating NUL (ASan
 * catches reads past `length`). Its size picks the error buffer length
 * (256, or 0..60 for one size in 7) so truncated messages are exercised.
 * Invariants: success => counts >= 0, every face size >= 1 and the sizes
 * sum to the index count, every index in range (crease ends too), lines
 * increasing;
 * error => *obj all empty, the message starts with "name:" and is
 * terminated inside errlen (a guard after it stays untouched). */
#include "obj_reader.h"
#include "fuzz_mesh.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static int obj_empty(const ccs_obj *o)
{
    return o->vertex_count == 0 && !o->positions && o->texcoord_count == 0 && !o->texcoords &&
           o->face_count == 0 && !o->face_sizes && !o->face_vertices && !o->face_texcoords &&
           !o->face_lines && o->corner_count == 0 && !o->corner_vertices && !o->corner_sharpness &&
           o->hole_count == 0 && !o->hole_faces && !o->vertex_lines && o->crease_count == 0 &&
           !o->crease_vertices && !o->crease_sharpness && !o->crease_lines;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    size_t errlen = size % 7u ? 256u : size % 61u;
    char err[256 + 16];
    ccs_obj o;
    memset(err, FZ_PAT, sizeof err);
    int rc = ccs_obj_parse((const char *)data, size, "fuzz.obj", &o, err, errlen);
    FUZZ_ASSERT(fz_untouched(err + errlen, sizeof err - errlen), "wrote past errlen %zu", errlen);
    if (rc != 0) {
        FUZZ_ASSERT(rc == -1, "rc %d", rc);
        FUZZ_ASSERT(obj_empty(&o), "error left data in *obj");
        if (errlen) {
            FUZZ_ASSERT(memchr(err, '\0', errlen) != NULL, "message not terminated");
            if (errlen > 9) FUZZ_ASSERT(strncmp(err, "fuzz.obj:", 9) == 0 || strlen(err) < 9,
                                        "message lacks the name: '%s'", err);
        }
        ccs_obj_free(&o);
        return 0;
    }
    if (errlen) FUZZ_ASSERT(err[0] == '\0', "success with message '%s'", err);
    FUZZ_ASSERT(o.vertex_count >= 0 && o.face_count >= 0 && o.texcoord_count >= 0, "negative count");
    long long total = 0;
    int tame = 1;
    for (int f = 0; f < o.face_count; ++f) {
        FUZZ_ASSERT(o.face_sizes[f] >= 1, "face %d size %d", f, o.face_sizes[f]);
        if (f) FUZZ_ASSERT(o.face_lines[f] > o.face_lines[f - 1], "face lines not increasing");
        total += o.face_sizes[f];
    }
    for (long long i = 0; i < total; ++i) {
        FUZZ_ASSERT(o.face_vertices[i] >= 0 && o.face_vertices[i] < o.vertex_count,
                    "index %d of %d vertices", o.face_vertices[i], o.vertex_count);
        if (o.face_texcoords)
            FUZZ_ASSERT(o.face_texcoords[i] >= -1 && o.face_texcoords[i] < o.texcoord_count,
                        "texcoord index %d of %d", o.face_texcoords[i], o.texcoord_count);
    }
    for (int v = 0; v < o.vertex_count; ++v) {
        if (v) FUZZ_ASSERT(o.vertex_lines[v] > o.vertex_lines[v - 1], "vertex lines not increasing");
        for (int c = 0; c < 3; ++c) {
            if (!(fabs(o.positions[3 * v + c]) <= 1e6)) tame = 0;
        }
    }
    for (int i = 0; i < o.corner_count; ++i) (void)o.corner_vertices[i], (void)o.corner_sharpness[i];
    for (int i = 0; i < o.hole_count; ++i) (void)o.hole_faces[i];
    for (int i = 0; i < o.crease_count; ++i) {
        FUZZ_ASSERT(o.crease_vertices[2 * i] >= 0 && o.crease_vertices[2 * i] < o.vertex_count &&
                    o.crease_vertices[2 * i + 1] >= 0 && o.crease_vertices[2 * i + 1] < o.vertex_count,
                    "crease %d (%d,%d) of %d vertices", i, o.crease_vertices[2 * i], o.crease_vertices[2 * i + 1],
                    o.vertex_count);
        FUZZ_ASSERT(isfinite(o.crease_sharpness[i]), "crease %d sharpness %g", i, o.crease_sharpness[i]);
        if (i) FUZZ_ASSERT(o.crease_lines[i] >= o.crease_lines[i - 1], "crease lines decreasing");
    }
    FUZZ_ASSERT(o.crease_method >= -1 && o.crease_method <= 1, "crease method %d", o.crease_method);
    FUZZ_ASSERT(memchr(o.ignored_tags, '\0', sizeof o.ignored_tags) != NULL, "ignored_tags");

    if (o.face_count > 0) {
        ccs_mesh m = {0};
        m.vertex_count = o.vertex_count;
        m.positions = o.positions;
        m.position_stride = 0;
        m.face_count = o.face_count;
        m.face_sizes = o.face_sizes;
        m.face_vertices = o.face_vertices;
        /* Creases and corners as parsed: semi-sharp, repeated and non-edge
         * ones reach the library's named errors. */
        m.crease_count = o.crease_count;
        m.crease_vertices = o.crease_vertices;
        m.crease_sharpness = o.crease_sharpness;
        m.sharp_vertex_count = o.corner_count;
        m.sharp_vertices = o.corner_vertices;
        m.vertex_sharpness = o.corner_sharpness;
        m.crease_method = o.crease_method < 0 ? ccs_crease_uniform : o.crease_method;
        fz_build_and_check(&m, NULL, tame, tame, (unsigned)(size * 37u) & 255u);
    }
    ccs_obj_free(&o);
    return 0;
}
