/* Suite 'hardening': the bad-input corpus tests/data/bad/. Every file
 * listed in tests/data/bad/EXPECTED goes through the OBJ reader and, when
 * it parses, ccs_surface_memory_bound + ccs_surface_build; the outcome must
 * be the expected one:
 *   obj <line> <text>     the reader fails with "<file>:<line>: ...<text>..."
 *   <status> <line> <text>  the build fails with that status (by its
 *                         ccs_status_string name), err.message contains
 *                         <text>, and the face or vertex it names comes from
 *                         source line <line> (0: no element named)
 *   ok                    the build succeeds
 * Files in the directory but not listed are an error too, so a new bad
 * input cannot be added without its expectation. One case is generated
 * here instead of stored: a single 100 000-vertex face ("@face_100k").
 * Every case also checks that a failed call leaves its outputs untouched
 * and runs under ASan/valgrind in the hardening CI stage. */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ccsmooth.h"
#include "obj_reader.h"
#include "testutil.h"

#ifndef CCS_SOURCE_DIR
#define CCS_SOURCE_DIR "."
#endif

typedef struct expect { char file[128], what[64], text[160]; int line; int seen; } expect;

static char *face_100k(size_t *len)
{
    enum { N = 100000 };
    size_t cap = (size_t)N * 40 + 64, n = 0;
    char *t = (char *)malloc(cap);
    if (!t) return NULL;
    n += (size_t)sprintf(t + n, "# one face of %d vertices\n", N);
    for (int i = 0; i < N; ++i) n += (size_t)sprintf(t + n, "v %d %d 0\n", i % 317, i / 317);
    n += (size_t)sprintf(t + n, "f");
    for (int i = 1; i <= N; ++i) n += (size_t)sprintf(t + n, " %d", i);
    n += (size_t)sprintf(t + n, "\n");
    *len = n;
    return t;
}

static char *read_all(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    size_t cap = 1 << 16, n = 0, got;
    char *buf = (char *)malloc(cap);
    while (buf && (got = fread(buf + n, 1, cap - n, f)) > 0) {
        n += got;
        if (n == cap) { char *nb = (char *)realloc(buf, cap *= 2); if (!nb) { free(buf); buf = NULL; } else buf = nb; }
    }
    fclose(f);
    *len = n;
    return buf;
}

static void run_case(const char *dir, expect *x)
{
    char path[700], err[256], want[300];
    size_t len = 0;
    char *text;
    ccs_obj o;
    if (strcmp(x->file, "@face_100k") == 0) text = face_100k(&len);
    else { snprintf(path, sizeof path, "%s/%s", dir, x->file); text = read_all(path, &len); }
    CHECK_MSG(text != NULL, "%s: cannot read", x->file);
    if (!text) return;
    const char *name = x->file[0] == '@' ? x->file + 1 : x->file;
    int rc = ccs_obj_parse(text, len, name, &o, err, sizeof err);
    free(text);
    if (rc != 0) {
        printf("  %-28s obj   %s\n", x->file, err);
        CHECK_MSG(strcmp(x->what, "obj") == 0, "%s: reader failed (%s), want %s", x->file, err, x->what);
        snprintf(want, sizeof want, "%s:%d: ", name, x->line);
        CHECK_MSG(strncmp(err, want, strlen(want)) == 0, "%s: message '%s' does not start with '%s'", x->file, err, want);
        CHECK_MSG(strstr(err, x->text) != NULL, "%s: message '%s' lacks '%s'", x->file, err, x->text);
        CHECK(o.vertex_count == 0 && o.positions == NULL && o.face_count == 0 && o.face_sizes == NULL);
        ccs_obj_free(&o);
        return;
    }
    ccs_mesh m = {0};
    m.vertex_count = o.vertex_count; m.positions = o.positions; m.position_stride = 0;
    m.face_count = o.face_count; m.face_sizes = o.face_sizes; m.face_vertices = o.face_vertices;
    size_t bound = 0;
    ccs_error e;
    memset(&e, 0, sizeof e);
    ccs_status st = ccs_surface_memory_bound(&m, NULL, &bound);
    void *mem = NULL;
    ccs_surface *s = NULL, *const sentinel = (ccs_surface *)&e;
    if (st == ccs_status_ok) {
        CHECK_MSG(bound > 0 && (unsigned long long)bound < (1ull << 32), "%s: bound %zu", x->file, bound);
        mem = malloc(bound);
        s = sentinel;
        st = ccs_surface_build(&m, NULL, mem, bound, &s, &e);
        if (st != ccs_status_ok) CHECK_MSG(s == sentinel || s == NULL, "%s: failed build set *out_surface", x->file);
    } else {
        snprintf(e.message, sizeof e.message, "(from ccs_surface_memory_bound)");
        e.face = e.vertex = -1;
    }
    const char *sn = ccs_status_string(st);
    int line = 0;
    if (st != ccs_status_ok) {
        if (e.face >= 0 && e.face < o.face_count) line = o.face_lines[e.face];
        else if (e.vertex >= 0 && e.vertex < o.vertex_count) line = o.vertex_lines[e.vertex];
    }
    printf("  %-28s %-5s %s%s line %d: %s\n", x->file, "build", sn, "", line, st == ccs_status_ok ? "" : e.message);
    if (strcmp(x->what, "ok") == 0) {
        CHECK_MSG(st == ccs_status_ok, "%s: %s (%s), want ok", x->file, sn, e.message);
    } else {
        CHECK_MSG(strcmp(x->what, sn) == 0, "%s: %s (%s), want %s", x->file, sn, e.message, x->what);
        CHECK_MSG(x->line == line, "%s: the element named is on line %d, want %d (%s)", x->file, line, x->line, e.message);
        CHECK_MSG(strstr(e.message, x->text) != NULL, "%s: message '%s' lacks '%s'", x->file, e.message, x->text);
    }
    free(mem);
    ccs_obj_free(&o);
}

int main(int argc, char **argv)
{
    char dir[512], path[600], line[512];
    snprintf(dir, sizeof dir, "%s", argc > 1 ? argv[1] : CCS_SOURCE_DIR "/tests/data/bad");
    snprintf(path, sizeof path, "%s/EXPECTED", dir);
    FILE *f = fopen(path, "r");
    expect *xs = NULL;
    int nx = 0, cap = 0;
    CHECK_MSG(f != NULL, "%s: cannot open", path);
    if (!f) return TEST_RESULT();
    while (fgets(line, sizeof line, f)) {
        expect x;
        memset(&x, 0, sizeof x);
        if (line[0] == '#' || line[0] == '\n') continue;
        int got = sscanf(line, "%127s %63s %d %159[^\n]", x.file, x.what, &x.line, x.text);
        CHECK_MSG(got >= 2, "EXPECTED: bad line '%s'", line);
        if (got < 2) continue;
        if (nx == cap) xs = (expect *)realloc(xs, sizeof *xs * (size_t)(cap = cap ? 2 * cap : 32));
        xs[nx++] = x;
    }
    fclose(f);
    printf("bad-input corpus %s: %d case(s)\n", dir, nx);
    for (int i = 0; i < nx; ++i) run_case(dir, &xs[i]);

    DIR *d = opendir(dir);
    struct dirent *de;
    while (d && (de = readdir(d)) != NULL) {
        if (de->d_name[0] == '.' || strcmp(de->d_name, "EXPECTED") == 0 || strcmp(de->d_name, "README.md") == 0) continue;
        int listed = 0;
        for (int i = 0; i < nx; ++i) if (strcmp(xs[i].file, de->d_name) == 0) listed = 1;
        CHECK_MSG(listed, "%s/%s has no line in EXPECTED", dir, de->d_name);
    }
    if (d) closedir(d);
    free(xs);
    return TEST_RESULT();
}
