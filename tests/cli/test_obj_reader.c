/* Suite 'cli': the OBJ reader (cli/obj_reader.c). Valid forms, tags,
 * errors with file:line, and junk: random bytes and mutated files must end
 * in an error or a result, never a crash or an out-of-bounds read. */
#include <string.h>

#include "obj_reader.h"
#include "testutil.h"

static int parse(const char *text, ccs_obj *o, char *err)
{
    return ccs_obj_parse(text, strlen(text), "m.obj", o, err, 256);
}

static void expect_error(const char *text, const char *message)
{
    ccs_obj o;
    char err[256];
    int rc = parse(text, &o, err);
    CHECK_MSG(rc == -1, "accepted: %s", text);
    CHECK_MSG(strstr(err, message) != NULL, "message '%s' lacks '%s'", err, message);
    CHECK(o.vertex_count == 0 && o.positions == NULL && o.face_sizes == NULL);
    ccs_obj_free(&o);
}

static const char quad[] =
    "# a quad\n"
    "v 0 0 0\nv 1 0 0\nv 1 1 0\r\nv 0 1 0 1.0\n"
    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
    "vn 0 0 1\n"
    "g group\ns off\nusemtl x\n"
    "f 1/1/1 2/2/1 3/3/1 4/4/1\n"
    "f -1//1 -2//1 -3//1\n"
    "f 1 2 4\n";

static void test_valid(void)
{
    ccs_obj o;
    char err[256];
    CHECK(parse(quad, &o, err) == 0);
    CHECK(o.vertex_count == 4 && o.texcoord_count == 4 && o.face_count == 3);
    CHECK(o.face_sizes[0] == 4 && o.face_sizes[1] == 3 && o.face_sizes[2] == 3);
    CHECK(o.face_vertices[0] == 0 && o.face_vertices[3] == 3);
    CHECK(o.face_vertices[4] == 3 && o.face_vertices[5] == 2 && o.face_vertices[6] == 1);
    CHECK(o.face_texcoords != NULL);
    if (o.face_texcoords) {
        CHECK(o.face_texcoords[2] == 2);
        CHECK(o.face_texcoords[4] == -1 && o.face_texcoords[7] == -1);
    }
    CHECK(o.face_lines[0] == 14 && o.face_lines[2] == 16);
    CHECK(o.vertex_lines[0] == 2 && o.vertex_lines[3] == 5);
    CHECK(o.positions[3 * 2 + 1] == 1.0);
    CHECK(o.interpolate_boundary == -1 && o.ignored_tags[0] == '\0');
    ccs_obj_free(&o);

    CHECK(parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", &o, err) == 0);
    CHECK(o.face_texcoords == NULL);
    ccs_obj_free(&o);

    /* No trailing newline, forward references resolved at the end. */
    CHECK(parse("f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0", &o, err) == 0);
    CHECK(o.face_count == 1 && o.vertex_count == 3);
    ccs_obj_free(&o);

    CHECK(parse("", &o, err) == 0 && o.vertex_count == 0 && o.face_count == 0);
    ccs_obj_free(&o);
}

static void test_tags(void)
{
    ccs_obj o;
    char err[256];
    const char *t =
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"
        "t interpolateboundary 1/0/0 2\n"
        "t corner 2/1/0 0 2 3.5\n"
        "t hole 1/0/0 0\n"
        "t crease 2/1/0 0 1 2.0\n"
        "t vertexedit 0/0/0\n"
        "t crease 2/1/0 1 2 1.0\n";
    CHECK(parse(t, &o, err) == 0);
    CHECK(o.interpolate_boundary == 2 && o.interpolate_boundary_line == 5);
    CHECK(o.corner_count == 2 && o.corner_vertices[1] == 2 && o.corner_sharpness[1] == 3.5);
    CHECK(o.hole_count == 1 && o.hole_faces[0] == 0);
    CHECK_MSG(strcmp(o.ignored_tags, "vertexedit") == 0, "ignored '%s'", o.ignored_tags);
    CHECK(o.crease_count == 2 && o.crease_vertices[0] == 0 && o.crease_vertices[1] == 1 &&
          o.crease_vertices[2] == 1 && o.crease_vertices[3] == 2);
    CHECK(o.crease_sharpness[0] == 2.0 && o.crease_sharpness[1] == 1.0);
    CHECK(o.crease_lines[0] == 8 && o.crease_lines[1] == 10);
    CHECK(o.crease_method == -1 && o.crease_method_line == 0);
    ccs_obj_free(&o);
    CHECK(o.crease_count == 0 && o.crease_vertices == NULL && o.crease_method == -1);

    /* smoothtriangles: "catmark" is the default rule, not an ignored tag;
     * the last interpolateboundary wins, with its line. */
    CHECK(parse("t smoothtriangles 0/0/1 catmark\nt interpolateboundary 1/0/0 1\n"
                "t interpolateboundary 1/0/0 0\n", &o, err) == 0);
    CHECK_MSG(o.ignored_tags[0] == '\0', "ignored '%s'", o.ignored_tags);
    CHECK(o.interpolate_boundary == 0 && o.interpolate_boundary_line == 3);
    ccs_obj_free(&o);
    CHECK(parse("t smoothtriangles 1/1/1 9 0.5 catmark\n", &o, err) == 0);  /* the string after ints, floats */
    CHECK_MSG(o.ignored_tags[0] == '\0', "ignored '%s'", o.ignored_tags);
    ccs_obj_free(&o);
    CHECK(parse("t smoothtriangles 0/0/1 smooth\n", &o, err) == 0);
    CHECK_MSG(strcmp(o.ignored_tags, "smoothtriangles") == 0, "ignored '%s'", o.ignored_tags);
    ccs_obj_free(&o);
    CHECK(parse("t smoothtriangles 0/0/0\n", &o, err) == 0);
    CHECK_MSG(strcmp(o.ignored_tags, "smoothtriangles") == 0, "ignored '%s'", o.ignored_tags);
    ccs_obj_free(&o);
    CHECK(parse("v 0 0 0\n", &o, err) == 0 && o.interpolate_boundary == -1 && o.interpolate_boundary_line == 0);
    ccs_obj_free(&o);
}

/* `t crease`: pairs (not a polyline) with one sharpness for all or one per
 * pair, kept as written (repeats, non-edges and negative values are the
 * caller's); `t creasemethod` by name or number, the last one wins. */
static void test_creases(void)
{
    ccs_obj o;
    char err[256];
    const char *t =
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n"
        "t crease 4/1/0 0 1 2 3 10\n"
        "t crease 6/3/0 1 2 3 0 0 2 -1 4.5 0\n"
        "t crease 2/1/1 1 0 2.5 extra\n"
        "t creasemethod 0/0/1 chaikin\n";
    CHECK_MSG(parse(t, &o, err) == 0, "%s", err);
    CHECK(o.crease_count == 6);
    {
        const int v[12] = {0, 1, 2, 3, 1, 2, 3, 0, 0, 2, 1, 0};
        const double s[6] = {10, 10, -1, 4.5, 0, 2.5};
        const int l[6] = {6, 6, 7, 7, 7, 8};
        int k;
        for (k = 0; k < 12; ++k) CHECK_MSG(o.crease_vertices[k] == v[k], "vertex %d", k);
        for (k = 0; k < 6; ++k) CHECK_MSG(o.crease_sharpness[k] == s[k] && o.crease_lines[k] == l[k], "crease %d", k);
    }
    CHECK(o.crease_method == 1 && o.crease_method_line == 9 && o.ignored_tags[0] == '\0');
    ccs_obj_free(&o);
    CHECK(parse("t creasemethod 0/0/1 normal\nt creasemethod 0/0/1 uniform\n", &o, err) == 0);
    CHECK(o.crease_method == 0 && o.crease_method_line == 2);
    ccs_obj_free(&o);
    CHECK(parse("t creasemethod 1/0/0 1\n", &o, err) == 0 && o.crease_method == 1);
    ccs_obj_free(&o);
    /* The shapes' own forms. */
    CHECK(ccs_obj_load(CCS_DATA_DIR "/meshes/catmark_chaikin0.obj", &o, err, sizeof err) == 0);
    CHECK(o.crease_count == 28 && o.crease_method == 0);
    ccs_obj_free(&o);
    CHECK(ccs_obj_load(CCS_DATA_DIR "/meshes/catmark_cube_creases0.obj", &o, err, sizeof err) == 0);
    CHECK(o.crease_count > 0 && o.crease_method == -1);
    ccs_obj_free(&o);

    expect_error("v 0 0 0\nt crease 3/1/0 0 1 2 1\n", "m.obj:2: crease tag needs pairs of vertex indices, not 3");
    expect_error("t crease 0/1/0 1\n", "m.obj:1: crease tag needs pairs of vertex indices, not 0");
    expect_error("t crease 4/0/0 0 1 1 2\n", "m.obj:1: crease tag needs 1 sharpness or 1 per pair (2), not 0");
    expect_error("t crease 4/3/0 0 1 1 2 1 1 1\n", "m.obj:1: crease tag needs 1 sharpness or 1 per pair (2), not 3");
    expect_error("t crease 2/1/0 0\n", "m.obj:1: crease tag ends after 1 of 2 vertex indices");
    expect_error("t crease 2/1/0 0 1\n", "m.obj:1: crease tag ends after 0 of 1 sharpness values");
    expect_error("t crease 2/1/0 0 x 1\n", "m.obj:1: bad vertex index 'x' in crease tag");
    expect_error("t crease 2/1/0 0 -1 1\n", "m.obj:1: bad vertex index '-1' in crease tag");
    expect_error("t crease 2/1/0 0 1.5 1\n", "m.obj:1: bad vertex index '1.5' in crease tag");
    expect_error("t crease 2/1/0 0 1 hard\n", "m.obj:1: bad sharpness 'hard' in crease tag");
    expect_error("t crease 2/1/0 0 1 inf\n", "m.obj:1: non-finite sharpness 'inf' in crease tag");
    expect_error("t crease 2/1/0 0 1 nan\n", "m.obj:1: non-finite sharpness 'nan' in crease tag");
    expect_error("t crease 2/1 0 1 1\n", "m.obj:1: bad counts '2/1' in tag 'crease'");
    expect_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n\nt crease 2/1/0 0 1 10\nt crease 2/1/0 2 3 10\n",
                 "m.obj:7: crease tag vertex 3 beyond 3 vertices");
    expect_error("t creasemethod 0/0/1 smooth\n", "m.obj:1: unknown crease method 'smooth' (normal or chaikin)");
    expect_error("t creasemethod 0/0/0\n", "m.obj:1: creasemethod tag without its value");
    expect_error("t creasemethod 1/0/0 2\n", "m.obj:1: bad creasemethod tag (0 normal or 1 chaikin)");
}

static void test_errors(void)
{
    expect_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n\nf 1 2 9\n", "m.obj:6: face index 9 beyond 4 vertices");
    expect_error("v 0 0 0\nv 1 0 0\nf 1 2\n", "m.obj:3: face with 2 vertices");
    expect_error("v 0 0 0\nv 1 x 0\n", "m.obj:2: bad vertex coordinate");
    expect_error("v 0 0\n", "m.obj:1: vertex needs 3 coordinates");
    expect_error("v 1e999 0 0\n", "m.obj:1: non-finite");
    expect_error("v nan 0 0\n", "m.obj:1: non-finite");
    expect_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "m.obj:4: invalid face index");
    expect_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -4 1 2\n", "m.obj:4: invalid face index");
    expect_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999\n", "m.obj:4: bad face index");
    expect_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 2147483648\n", "m.obj:4:");
    expect_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3x\n", "m.obj:4: bad face vertex");
    expect_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/2 3/1\n", "m.obj:5: texture index 2 beyond 1");
    expect_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1/0 2 3\n", "m.obj:4: bad normal index");
    expect_error("t corner 1/1/0 5 1.0\n", "corner tag vertex 5 beyond 0 vertices");
    expect_error("t crease 2/1\n", "m.obj:1: bad counts");
    expect_error("t\n", "m.obj:1: tag without a name");
    expect_error("vt\n", "m.obj:1: texture coordinate needs");
    {
        const char text[] = "v 0 0 0\nv 1 0\0 0\n";
        ccs_obj o;
        char err[256];
        CHECK(ccs_obj_parse(text, sizeof text - 1, "m.obj", &o, err, sizeof err) == -1);
        CHECK_MSG(strstr(err, "m.obj:2: NUL byte") != NULL, "%s", err);
        ccs_obj_free(&o);
    }
    /* Tiny error buffers are always terminated. */
    {
        ccs_obj o;
        char err[8];
        memset(err, 'x', sizeof err);
        CHECK(ccs_obj_parse("v 0 0\n", 6, "m.obj", &o, err, sizeof err) == -1);
        CHECK(err[7] == '\0');
        CHECK(ccs_obj_parse("v 0 0\n", 6, "m.obj", &o, NULL, 0) == -1);
    }
}

static void test_load(void)
{
    ccs_obj o;
    char err[256];
    CHECK(ccs_obj_load("/nonexistent/x.obj", &o, err, sizeof err) == -1);
    CHECK_MSG(strcmp(err, "/nonexistent/x.obj: No such file or directory") == 0, "%s", err);
    CHECK(ccs_obj_load("/", &o, err, sizeof err) == -1);
    CHECK_MSG(strstr(err, "/: ") == err, "%s", err);
    CHECK(ccs_obj_load(CCS_DATA_DIR "/meshes/catmark_righthanded.obj", &o, err, sizeof err) == 0);
    CHECK(o.vertex_count == 436 && o.face_count == 434 && o.face_texcoords != NULL);
    ccs_obj_free(&o);
    CHECK(ccs_obj_load(CCS_DATA_DIR "/meshes/catmark_pyramid.obj", &o, err, sizeof err) == 0);
    CHECK(o.vertex_count == 5 && o.face_count == 5);
    ccs_obj_free(&o);
    ccs_obj_free(&o); /* twice: harmless */
    ccs_obj_free(NULL);
}

/* Random bytes and random mutations of a valid file: no crash, and on
 * error a "m.obj:" message. */
static void test_junk(void)
{
    tu_rng rng = {0x1234567u};
    static const char alphabet[] = "vtf/ -0123456789.e\n#\t\rx+";
    char buf[512], err[256];
    int i, k, errors = 0;
    for (i = 0; i < 20000; ++i) {
        size_t len;
        ccs_obj o;
        if (i % 2) {
            len = (size_t)(tu_next(&rng) % sizeof buf);
            for (k = 0; k < (int)len; ++k)
                buf[k] = (i % 4 == 1) ? (char)(tu_next(&rng) & 0xff)
                                      : alphabet[tu_next(&rng) % (sizeof alphabet - 1)];
        } else {
            len = sizeof quad - 1;
            memcpy(buf, quad, len);
            for (k = 0; k < 4; ++k)
                buf[tu_next(&rng) % len] = alphabet[tu_next(&rng) % (sizeof alphabet - 1)];
        }
        if (ccs_obj_parse(buf, len, "m.obj", &o, err, sizeof err) != 0) {
            ++errors;
            CHECK_MSG(strncmp(err, "m.obj:", 6) == 0, "message '%s'", err);
        } else {
            /* Every index valid. */
            int f, at = 0;
            for (f = 0; f < o.face_count; at += o.face_sizes[f], ++f)
                for (k = 0; k < o.face_sizes[f]; ++k) {
                    CHECK(o.face_vertices[at + k] >= 0 && o.face_vertices[at + k] < o.vertex_count);
                    if (o.face_texcoords)
                        CHECK(o.face_texcoords[at + k] >= -1 && o.face_texcoords[at + k] < o.texcoord_count);
                }
        }
        ccs_obj_free(&o);
    }
    CHECK(errors > 0);
}

/* mtllib, usemtl, g and o: listed in order with their line, the faces
 * before them and the rest of the line (inner spaces kept). */
static void test_records(void)
{
    static const char text[] =
        "mtllib my mats.mtl  \r\n"
        "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
        "usemtl red\n"
        "f 1 2 3\n"
        "o thing\n"
        "g\n"
        "\tusemtl \t\n"
        "f 1 2 3\nf 1 3 2\n";
    ccs_obj o;
    char err[256];
    CHECK(parse(text, &o, err) == 0);
    CHECK(o.record_count == 5 && o.records != NULL);
    if (o.record_count == 5) {
        CHECK(o.records[0].kind == CCS_OBJ_MTLLIB && o.records[0].line == 1 && o.records[0].face == 0);
        CHECK_MSG(strcmp(o.records[0].text, "my mats.mtl") == 0, "'%s'", o.records[0].text);
        CHECK(o.records[1].kind == CCS_OBJ_USEMTL && o.records[1].line == 5 && strcmp(o.records[1].text, "red") == 0);
        CHECK(o.records[2].kind == CCS_OBJ_OBJECT && o.records[2].face == 1 && strcmp(o.records[2].text, "thing") == 0);
        CHECK(o.records[3].kind == CCS_OBJ_GROUP && o.records[3].text[0] == '\0');
        CHECK(o.records[4].kind == CCS_OBJ_USEMTL && o.records[4].line == 9 && o.records[4].face == 1 &&
              o.records[4].text[0] == '\0');
    }
    ccs_obj_free(&o);
    CHECK(o.record_count == 0 && o.records == NULL && o.record_text == NULL);
    CHECK(parse("v 0 0 0\n", &o, err) == 0 && o.record_count == 0 && o.records == NULL);
    ccs_obj_free(&o);
    expect_error("usemtl a\nf 1 2\n", "m.obj:2:");  /* nothing leaks on an error */
}

int main(void)
{
    test_valid();
    test_tags();
    test_creases();
    test_records();
    test_errors();
    test_load();
    test_junk();
    return TEST_RESULT();
}
