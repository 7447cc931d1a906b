/* OBJ control-mesh reader; see obj_reader.h.
 *
 * The text is copied once into a NUL-terminated buffer, so every number is
 * parsed by strtod/strtol on a terminated line and nothing is ever read past
 * the end of the input. Every count is checked against INT_MAX and every
 * allocation size against SIZE_MAX before it is made, so junk (binary data,
 * absurd indices, megabyte-long lines) ends in an error message, never in a
 * crash. */
#include "obj_reader.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A growable array of fixed-size elements. */
typedef struct obj_vec {
    void *data;
    size_t count, capacity, elem;
} obj_vec;

static int vec_reserve(obj_vec *v, size_t extra)
{
    size_t need, cap;
    void *p;
    if (extra > (size_t)INT_MAX - v->count) return -1;
    need = v->count + extra;
    if (need <= v->capacity) return 0;
    cap = v->capacity ? v->capacity : 64;
    while (cap < need) cap = cap > (size_t)INT_MAX / 2 ? (size_t)INT_MAX : cap * 2;
    if (cap > SIZE_MAX / v->elem) return -1;
    p = realloc(v->data, cap * v->elem);
    if (!p) return -1;
    v->data = p;
    v->capacity = cap;
    return 0;
}

static int vec_push(obj_vec *v, const void *item)
{
    if (vec_reserve(v, 1) != 0) return -1;
    memcpy((char *)v->data + v->count * v->elem, item, v->elem);
    v->count++;
    return 0;
}

typedef struct obj_parser {
    const char *name;
    char *err;
    size_t errlen;
    int line;
    obj_vec positions;   /* double[3] */
    obj_vec vertex_lines;/* int */
    obj_vec texcoords;   /* double[2] */
    obj_vec face_sizes;  /* int */
    obj_vec face_verts;  /* int, raw (1-based or already resolved) */
    obj_vec face_tex;    /* int */
    obj_vec face_lines;  /* int */
    obj_vec corners;     /* int */
    obj_vec corner_sharp;/* double */
    obj_vec holes;       /* int */
    obj_vec creases;     /* int[2] */
    obj_vec crease_sharp;/* double */
    obj_vec crease_lines;/* int */
    obj_vec records;     /* ccs_obj_record, text as an offset into texts */
    obj_vec texts;       /* char */
    int any_tex;
    int interpolate_boundary, interpolate_boundary_line;
    int crease_method, crease_method_line;
    char ignored[256];
} obj_parser;

static int fail(obj_parser *p, const char *fmt, ...)
{
    va_list ap;
    int n;
    if (!p->err || p->errlen == 0) return -1;
    if (p->line > 0)
        n = snprintf(p->err, p->errlen, "%s:%d: ", p->name, p->line);
    else
        n = snprintf(p->err, p->errlen, "%s: ", p->name);
    if (n < 0) n = 0;
    if ((size_t)n < p->errlen) {
        va_start(ap, fmt);
        vsnprintf(p->err + n, p->errlen - (size_t)n, fmt, ap);
        va_end(ap);
    }
    p->err[p->errlen - 1] = '\0';
    return -1;
}

static int out_of_memory(obj_parser *p)
{
    return fail(p, "out of memory or too many elements");
}

static int is_space(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

static char *skip_space(char *s)
{
    while (is_space(*s)) ++s;
    return s;
}

/* Next whitespace-separated token, terminated in place; NULL at the end. */
static char *next_token(char **cursor)
{
    char *s = skip_space(*cursor), *t;
    if (*s == '\0') return NULL;
    t = s;
    while (*t && !is_space(*t)) ++t;
    if (*t) *t++ = '\0';
    *cursor = t;
    return s;
}

static int parse_double(const char *tok, double *out)
{
    char *end;
    double d;
    if (!tok) return -1;
    errno = 0;
    d = strtod(tok, &end);
    if (end == tok || *end != '\0') return -1;
    /* Overflow to +-HUGE_VAL is reported as non-finite by the caller;
     * underflow to 0 or a denormal is harmless. */
    *out = d;
    return 0;
}

/* A decimal integer, optionally signed, that fits in a long long. */
static int parse_ll(const char *s, char **end, long long *out)
{
    errno = 0;
    *out = strtoll(s, end, 10);
    if (*end == s || errno == ERANGE) return -1;
    return 0;
}

static int parse_int_token(const char *tok, int *out)
{
    char *end;
    long long v;
    if (!tok || parse_ll(tok, &end, &v) != 0 || *end != '\0') return -1;
    if (v < INT_MIN || v > INT_MAX) return -1;
    *out = (int)v;
    return 0;
}

/* Resolves a 1-based or negative OBJ index against the current count.
 * Returns the 0-based index, or a value >= count for a forward reference
 * (checked when the file is complete), or -1 when invalid. */
static long long resolve_index(long long raw, size_t count)
{
    if (raw > 0) return raw - 1;
    if (raw < 0 && (unsigned long long)(-(raw + 1)) < (unsigned long long)count)
        return (long long)count + raw;
    return -1;
}

static int parse_vertex(obj_parser *p, char *rest)
{
    double xyz[3];
    int k;
    char *tok;
    for (k = 0; k < 3; ++k) {
        tok = next_token(&rest);
        if (!tok) return fail(p, "vertex needs 3 coordinates, got %d", k);
        if (parse_double(tok, &xyz[k]) != 0)
            return fail(p, "bad vertex coordinate '%.40s'", tok);
        if (!isfinite(xyz[k]))
            return fail(p, "non-finite vertex coordinate '%.40s'", tok);
    }
    /* An optional w (and vertex colours) are ignored, but must be numbers. */
    while ((tok = next_token(&rest)) != NULL) {
        double ignored;
        if (parse_double(tok, &ignored) != 0)
            return fail(p, "bad vertex coordinate '%.40s'", tok);
    }
    if (vec_push(&p->positions, xyz) != 0) return out_of_memory(p);
    if (vec_push(&p->vertex_lines, &p->line) != 0) return out_of_memory(p);
    return 0;
}

static int parse_texcoord(obj_parser *p, char *rest)
{
    double uv[2] = {0.0, 0.0};
    int k = 0;
    char *tok;
    while ((tok = next_token(&rest)) != NULL) {
        double d;
        if (parse_double(tok, &d) != 0 || !isfinite(d))
            return fail(p, "bad texture coordinate '%.40s'", tok);
        if (k < 2) uv[k] = d;
        ++k;
    }
    if (k == 0) return fail(p, "texture coordinate needs at least 1 value");
    if (vec_push(&p->texcoords, uv) != 0) return out_of_memory(p);
    return 0;
}

static int parse_face(obj_parser *p, char *rest)
{
    int size = 0, line = p->line;
    char *tok;
    size_t first = p->face_verts.count;
    while ((tok = next_token(&rest)) != NULL) {
        char *s = tok, *end;
        long long raw, vi, ti = -1;
        int iv, it;
        if (parse_ll(s, &end, &raw) != 0)
            return fail(p, "bad face index '%.40s'", tok);
        vi = resolve_index(raw, p->positions.count);
        if (vi < 0 || vi >= INT_MAX)
            return fail(p, "invalid face index '%.40s' (%zu vertices so far)",
                        tok, p->positions.count);
        s = end;
        if (*s == '/') {
            ++s;
            if (*s != '/' && *s != '\0') {
                if (parse_ll(s, &end, &raw) != 0)
                    return fail(p, "bad texture index in '%.40s'", tok);
                ti = resolve_index(raw, p->texcoords.count);
                if (ti < 0 || ti >= INT_MAX)
                    return fail(p, "invalid texture index in '%.40s'", tok);
                s = end;
            }
            if (*s == '/') {
                /* Normal index: checked for syntax, otherwise ignored. */
                ++s;
                if (*s != '\0') {
                    if (parse_ll(s, &end, &raw) != 0 || raw == 0)
                        return fail(p, "bad normal index in '%.40s'", tok);
                    s = end;
                }
            }
        }
        if (*s != '\0') return fail(p, "bad face vertex '%.40s'", tok);
        if (size == INT_MAX) return out_of_memory(p);
        iv = (int)vi;
        it = (int)ti;
        if (vec_push(&p->face_verts, &iv) != 0) return out_of_memory(p);
        if (vec_push(&p->face_tex, &it) != 0) return out_of_memory(p);
        if (it >= 0) p->any_tex = 1;
        ++size;
    }
    if (size < 3) {
        p->face_verts.count = first;
        p->face_tex.count = first;
        return fail(p, "face with %d vertices (at least 3 needed)", size);
    }
    if (vec_push(&p->face_sizes, &size) != 0) return out_of_memory(p);
    if (vec_push(&p->face_lines, &line) != 0) return out_of_memory(p);
    return 0;
}

static void note_ignored_tag(obj_parser *p, const char *name)
{
    size_t len = strlen(p->ignored), nlen = strlen(name);
    const char *s = p->ignored;
    /* Already listed? */
    while (*s) {
        const char *e = strchr(s, ',');
        size_t l = e ? (size_t)(e - s) : strlen(s);
        if (l == nlen && strncmp(s, name, l) == 0) return;
        s += l;
        if (*s == ',') ++s;
    }
    if (len + (len ? 1 : 0) + nlen + 1 > sizeof p->ignored) return;
    if (len) p->ignored[len++] = ',';
    memcpy(p->ignored + len, name, nlen + 1);
}

/* `t crease 2n/1/0 a0 b0 ... an-1 bn-1 s` (one sharpness for every pair)
 * or `2n/n/0 ... s0 ... sn-1`: pairs, not a polyline, as OpenSubdiv's
 * regression harness reads them (far_utils.h). */
static int parse_crease(obj_parser *p, char *rest, long long ni, long long nf)
{
    long long k, pairs = ni / 2;
    double s = 0.0;
    char *tok;
    if (ni < 2 || ni % 2 != 0)
        return fail(p, "crease tag needs pairs of vertex indices, not %lld", ni);
    if (nf != 1 && nf != pairs)
        return fail(p, "crease tag needs 1 sharpness or 1 per pair (%lld), not %lld", pairs, nf);
    for (k = 0; k < ni; k += 2) {
        int e[2], j;
        for (j = 0; j < 2; ++j) {
            tok = next_token(&rest);
            if (!tok)
                return fail(p, "crease tag ends after %lld of %lld vertex indices", k + j, ni);
            if (parse_int_token(tok, &e[j]) != 0 || e[j] < 0)
                return fail(p, "bad vertex index '%.40s' in crease tag", tok);
        }
        if (vec_push(&p->creases, e) != 0) return out_of_memory(p);
        if (vec_push(&p->crease_lines, &p->line) != 0) return out_of_memory(p);
    }
    for (k = 0; k < nf; ++k) {
        tok = next_token(&rest);
        if (!tok) return fail(p, "crease tag ends after %lld of %lld sharpness values", k, nf);
        if (parse_double(tok, &s) != 0) return fail(p, "bad sharpness '%.40s' in crease tag", tok);
        if (!isfinite(s)) return fail(p, "non-finite sharpness '%.40s' in crease tag", tok);
        if (vec_push(&p->crease_sharp, &s) != 0) return out_of_memory(p);
    }
    while (p->crease_sharp.count < p->creases.count)
        if (vec_push(&p->crease_sharp, &s) != 0) return out_of_memory(p);
    return 0;
}

/* `t creasemethod 0/0/1 normal|chaikin` (the shapes' and far_utils.h's
 * form; "uniform" is Sdc's name for normal) or `1/0/0 0|1`. */
static int parse_crease_method(obj_parser *p, char *rest, long long ni, long long nf, long long ns)
{
    long long k;
    const char *value;
    int m = -1;
    if (ns >= 1) {
        for (k = 0; k < ni + nf && next_token(&rest) != NULL; ++k) continue;
        value = next_token(&rest);
        if (!value) return fail(p, "creasemethod tag without its value");
        if (strcmp(value, "normal") == 0 || strcmp(value, "uniform") == 0) m = 0;
        else if (strcmp(value, "chaikin") == 0) m = 1;
        else return fail(p, "unknown crease method '%.40s' (normal or chaikin)", value);
    } else if (ni >= 1) {
        if (parse_int_token(next_token(&rest), &m) != 0 || (m != 0 && m != 1))
            return fail(p, "bad creasemethod tag (0 normal or 1 chaikin)");
    } else {
        return fail(p, "creasemethod tag without its value");
    }
    p->crease_method = m;
    p->crease_method_line = p->line;
    return 0;
}

/* `t name nints/nfloats/nstrings ints... floats... strings...` */
static int parse_tag(obj_parser *p, char *rest)
{
    char *name = next_token(&rest), *counts, *s, *end;
    long long ni, nf, ns, k;
    char namebuf[64];
    if (!name) return fail(p, "tag without a name");
    if (strlen(name) >= sizeof namebuf) return fail(p, "tag name too long");
    strcpy(namebuf, name);
    counts = next_token(&rest);
    if (!counts) return fail(p, "tag '%s' without counts", namebuf);
    s = counts;
    if (parse_ll(s, &end, &ni) != 0 || *end != '/') goto bad_counts;
    s = end + 1;
    if (parse_ll(s, &end, &nf) != 0 || *end != '/') goto bad_counts;
    s = end + 1;
    if (parse_ll(s, &end, &ns) != 0 || *end != '\0') goto bad_counts;
    if (ni < 0 || nf < 0 || ns < 0 || ni > INT_MAX || nf > INT_MAX || ns > INT_MAX)
        goto bad_counts;

    if (strcmp(namebuf, "interpolateboundary") == 0) {
        int m;
        if (ni < 1 || parse_int_token(next_token(&rest), &m) != 0)
            return fail(p, "bad interpolateboundary tag");
        p->interpolate_boundary = m;
        p->interpolate_boundary_line = p->line;
    } else if (strcmp(namebuf, "smoothtriangles") == 0) {
        /* Its value is the first string, after the ints and floats;
         * "catmark" is the rule every face gets anyway. */
        const char *value = NULL;
        for (k = 0; k < ni + nf && next_token(&rest) != NULL; ++k) continue;
        if (ns >= 1) value = next_token(&rest);
        if (!value || strcmp(value, "catmark") != 0) note_ignored_tag(p, namebuf);
    } else if (strcmp(namebuf, "corner") == 0) {
        double sharp = 0.0;
        for (k = 0; k < ni; ++k) {
            int v;
            if (parse_int_token(next_token(&rest), &v) != 0 || v < 0)
                return fail(p, "bad vertex index in corner tag");
            if (vec_push(&p->corners, &v) != 0) return out_of_memory(p);
        }
        for (k = 0; k < nf; ++k) {
            if (parse_double(next_token(&rest), &sharp) != 0 || !isfinite(sharp))
                return fail(p, "bad sharpness in corner tag");
            if ((size_t)k < (size_t)ni) {
                if (vec_push(&p->corner_sharp, &sharp) != 0) return out_of_memory(p);
            }
        }
        /* One float applies to every vertex of the tag. */
        while (p->corner_sharp.count < p->corners.count) {
            if (nf == 0) sharp = 0.0;
            if (vec_push(&p->corner_sharp, &sharp) != 0) return out_of_memory(p);
        }
    } else if (strcmp(namebuf, "crease") == 0) {
        return parse_crease(p, rest, ni, nf);
    } else if (strcmp(namebuf, "creasemethod") == 0) {
        return parse_crease_method(p, rest, ni, nf, ns);
    } else if (strcmp(namebuf, "hole") == 0) {
        for (k = 0; k < ni; ++k) {
            int f;
            if (parse_int_token(next_token(&rest), &f) != 0 || f < 0)
                return fail(p, "bad face index in hole tag");
            if (vec_push(&p->holes, &f) != 0) return out_of_memory(p);
        }
    } else {
        note_ignored_tag(p, namebuf);
    }
    return 0;
bad_counts:
    return fail(p, "bad counts '%.40s' in tag '%s'", counts, namebuf);
}

static void parser_free(obj_parser *p)
{
    free(p->positions.data);
    free(p->vertex_lines.data);
    free(p->texcoords.data);
    free(p->face_sizes.data);
    free(p->face_verts.data);
    free(p->face_tex.data);
    free(p->face_lines.data);
    free(p->corners.data);
    free(p->corner_sharp.data);
    free(p->holes.data);
    free(p->creases.data);
    free(p->crease_sharp.data);
    free(p->crease_lines.data);
    free(p->records.data);
    free(p->texts.data);
}

/* Keeps a `mtllib`, `usemtl`, `g` or `o` record and its text (the rest of
 * the line, trimmed) for the caller. */
static int add_record(obj_parser *p, int kind, char *rest)
{
    ccs_obj_record r;
    size_t n;
    char *s = skip_space(rest);
    n = strlen(s);
    while (n > 0 && is_space(s[n - 1])) --n;
    r.kind = kind;
    r.line = p->line;
    r.face = (int)p->face_sizes.count;
    r.text = (const char *)(uintptr_t)p->texts.count;  /* an offset until the end */
    if (vec_reserve(&p->texts, n + 1) != 0) return out_of_memory(p);
    memcpy((char *)p->texts.data + p->texts.count, s, n);
    ((char *)p->texts.data)[p->texts.count + n] = '\0';
    p->texts.count += n + 1;
    if (vec_push(&p->records, &r) != 0) return out_of_memory(p);
    return 0;
}

static int parse_line(obj_parser *p, char *line)
{
    char *s = skip_space(line), *kw;
    if (*s == '#' || *s == '\0') return 0;
    kw = next_token(&s);
    if (strcmp(kw, "v") == 0) return parse_vertex(p, s);
    if (strcmp(kw, "vt") == 0) return parse_texcoord(p, s);
    if (strcmp(kw, "f") == 0) return parse_face(p, s);
    if (strcmp(kw, "t") == 0) return parse_tag(p, s);
    if (strcmp(kw, "mtllib") == 0) return add_record(p, CCS_OBJ_MTLLIB, s);
    if (strcmp(kw, "usemtl") == 0) return add_record(p, CCS_OBJ_USEMTL, s);
    if (strcmp(kw, "g") == 0) return add_record(p, CCS_OBJ_GROUP, s);
    if (strcmp(kw, "o") == 0) return add_record(p, CCS_OBJ_OBJECT, s);
    return 0;  /* vn, s, l, ...: ignored */
}

/* Checks the indices that could not be checked while reading (forward
 * references) and the tag indices. */
static int check_indices(obj_parser *p)
{
    const int *sizes = (const int *)p->face_sizes.data;
    const int *fv = (const int *)p->face_verts.data;
    const int *ft = (const int *)p->face_tex.data;
    const int *lines = (const int *)p->face_lines.data;
    size_t f, k, at = 0;
    int nv = (int)p->positions.count, nt = (int)p->texcoords.count;
    for (f = 0; f < p->face_sizes.count; ++f) {
        for (k = 0; k < (size_t)sizes[f]; ++k, ++at) {
            p->line = lines[f];
            if (fv[at] >= nv)
                return fail(p, "face index %d beyond %d vertices", fv[at] + 1, nv);
            if (ft[at] >= nt)
                return fail(p, "texture index %d beyond %d texture coordinates",
                            ft[at] + 1, nt);
        }
    }
    p->line = 0;
    for (k = 0; k < p->corners.count; ++k)
        if (((const int *)p->corners.data)[k] >= nv)
            return fail(p, "corner tag vertex %d beyond %d vertices",
                        ((const int *)p->corners.data)[k], nv);
    for (k = 0; k < 2 * p->creases.count; ++k) {
        int v = ((const int *)p->creases.data)[k];
        if (v >= nv) {
            p->line = ((const int *)p->crease_lines.data)[k / 2];
            return fail(p, "crease tag vertex %d beyond %d vertices", v, nv);
        }
    }
    p->line = 0;
    for (k = 0; k < p->holes.count; ++k)
        if (((const int *)p->holes.data)[k] >= (int)p->face_sizes.count)
            return fail(p, "hole tag face %d beyond %d faces",
                        ((const int *)p->holes.data)[k], (int)p->face_sizes.count);
    return 0;
}

int ccs_obj_parse(const char *text, size_t length, const char *name,
                  ccs_obj *obj, char *err, size_t errlen)
{
    obj_parser p;
    char *buf, *line, *end;
    int rc = 0;
    size_t i;

    if (err && errlen) err[0] = '\0';
    if (!obj) return -1;
    memset(obj, 0, sizeof *obj);
    obj->interpolate_boundary = -1;
    obj->crease_method = -1;
    memset(&p, 0, sizeof p);
    p.name = name ? name : "<obj>";
    p.err = err;
    p.errlen = errlen;
    p.interpolate_boundary = -1;
    p.crease_method = -1;
    p.positions.elem = 3 * sizeof(double);
    p.texcoords.elem = 2 * sizeof(double);
    p.face_sizes.elem = p.face_verts.elem = p.face_tex.elem = sizeof(int);
    p.face_lines.elem = p.corners.elem = p.holes.elem = sizeof(int);
    p.vertex_lines.elem = sizeof(int);
    p.corner_sharp.elem = p.crease_sharp.elem = sizeof(double);
    p.creases.elem = 2 * sizeof(int);
    p.crease_lines.elem = sizeof(int);
    p.records.elem = sizeof(ccs_obj_record);
    p.texts.elem = 1;

    if (!text && length) return fail(&p, "no text");
    if (length >= SIZE_MAX) return out_of_memory(&p);
    buf = (char *)malloc(length + 1);
    if (!buf) return out_of_memory(&p);
    if (length) memcpy(buf, text, length);
    buf[length] = '\0';

    line = buf;
    end = buf + length;
    while (line < end) {
        char *nl = (char *)memchr(line, '\n', (size_t)(end - line));
        if (!nl) nl = end;
        *nl = '\0';
        if (p.line == INT_MAX) { rc = fail(&p, "too many lines"); break; }
        ++p.line;
        if (memchr(line, '\0', (size_t)(nl - line)) != NULL) {
            rc = fail(&p, "NUL byte in text (not an OBJ file?)");
            break;
        }
        if ((rc = parse_line(&p, line)) != 0) break;
        line = nl + 1;
    }
    free(buf);
    if (rc == 0) rc = check_indices(&p);
    if (rc != 0) {
        parser_free(&p);
        return -1;
    }

    obj->vertex_count = (int)p.positions.count;
    obj->positions = (double *)p.positions.data;
    obj->vertex_lines = (int *)p.vertex_lines.data;
    obj->texcoord_count = (int)p.texcoords.count;
    obj->texcoords = (double *)p.texcoords.data;
    obj->face_count = (int)p.face_sizes.count;
    obj->face_sizes = (int *)p.face_sizes.data;
    obj->face_vertices = (int *)p.face_verts.data;
    obj->face_lines = (int *)p.face_lines.data;
    if (p.any_tex) {
        obj->face_texcoords = (int *)p.face_tex.data;
    } else {
        free(p.face_tex.data);
        obj->face_texcoords = NULL;
    }
    obj->interpolate_boundary = p.interpolate_boundary;
    obj->interpolate_boundary_line = p.interpolate_boundary_line;
    obj->corner_count = (int)p.corners.count;
    obj->corner_vertices = (int *)p.corners.data;
    obj->corner_sharpness = (double *)p.corner_sharp.data;
    obj->hole_count = (int)p.holes.count;
    obj->hole_faces = (int *)p.holes.data;
    obj->crease_count = (int)p.creases.count;
    obj->crease_vertices = (int *)p.creases.data;
    obj->crease_sharpness = (double *)p.crease_sharp.data;
    obj->crease_lines = (int *)p.crease_lines.data;
    obj->crease_method = p.crease_method;
    obj->crease_method_line = p.crease_method_line;
    for (i = 0; i < sizeof obj->ignored_tags && p.ignored[i]; ++i)
        obj->ignored_tags[i] = p.ignored[i];
    obj->ignored_tags[sizeof obj->ignored_tags - 1] = '\0';
    obj->record_count = (int)p.records.count;
    obj->records = (ccs_obj_record *)p.records.data;
    obj->record_text = (char *)p.texts.data;
    for (i = 0; i < p.records.count; ++i)
        obj->records[i].text = obj->record_text + (uintptr_t)obj->records[i].text;
    return 0;
}

int ccs_obj_load(const char *path, ccs_obj *obj, char *err, size_t errlen)
{
    FILE *f;
    char *text = NULL;
    size_t len = 0, cap = 0;
    int rc;

    if (err && errlen) err[0] = '\0';
    if (!obj) return -1;
    memset(obj, 0, sizeof *obj);
    obj->interpolate_boundary = -1;
    obj->crease_method = -1;
    if (!path) {
        if (err && errlen) snprintf(err, errlen, "(null): no path");
        return -1;
    }
    f = fopen(path, "rb");
    if (!f) {
        if (err && errlen) snprintf(err, errlen, "%s: %s", path, strerror(errno));
        return -1;
    }
    for (;;) {
        size_t got;
        if (len == cap) {
            size_t ncap = cap ? cap * 2 : 65536;
            char *t;
            if (ncap < cap || ncap > (size_t)INT_MAX * 8u) {
                if (err && errlen) snprintf(err, errlen, "%s: file too large", path);
                free(text);
                fclose(f);
                return -1;
            }
            t = (char *)realloc(text, ncap);
            if (!t) {
                if (err && errlen) snprintf(err, errlen, "%s: out of memory", path);
                free(text);
                fclose(f);
                return -1;
            }
            text = t;
            cap = ncap;
        }
        got = fread(text + len, 1, cap - len, f);
        len += got;
        if (got == 0) break;
    }
    if (ferror(f)) {
        int e = errno;
        if (err && errlen) snprintf(err, errlen, "%s: %s", path,
                                    e ? strerror(e) : "read error");
        free(text);
        fclose(f);
        return -1;
    }
    fclose(f);
    rc = ccs_obj_parse(text, len, path, obj, err, errlen);
    free(text);
    return rc;
}

void ccs_obj_free(ccs_obj *obj)
{
    if (!obj) return;
    free(obj->positions);
    free(obj->vertex_lines);
    free(obj->texcoords);
    free(obj->face_sizes);
    free(obj->face_vertices);
    free(obj->face_texcoords);
    free(obj->face_lines);
    free(obj->corner_vertices);
    free(obj->corner_sharpness);
    free(obj->hole_faces);
    free(obj->crease_vertices);
    free(obj->crease_sharpness);
    free(obj->crease_lines);
    free(obj->records);
    free(obj->record_text);
    memset(obj, 0, sizeof *obj);
    obj->interpolate_boundary = -1;
    obj->crease_method = -1;
}
