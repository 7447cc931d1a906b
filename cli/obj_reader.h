/* OBJ control-mesh reader (C99; allocates with malloc — it is not part of
 * the core library). Reads `v`, `vt` and `f` records (v, v/vt, v//vn,
 * v/vt/vn forms; negative indices count back from the last record),
 * OpenSubdiv's `t` tags (`t crease 2n/1/0 a0 b0 ... s`, or 2n/n/0 with a
 * sharpness per pair, as OpenSubdiv's regression harness reads them;
 * `t creasemethod 0/0/1 normal|chaikin`, or 1/0/0 0|1), and lists
 * `mtllib`, `usemtl`, `g` and `o` records with their text (interpreted by
 * the caller); other records are ignored.
 * Errors name the file, the line and the reason:
 * "mesh.obj:12: face index 9 beyond 8 vertices". */
#ifndef CCS_OBJ_READER_H
#define CCS_OBJ_READER_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Kinds of ccs_obj_record. */
enum { CCS_OBJ_MTLLIB = 1, CCS_OBJ_USEMTL = 2, CCS_OBJ_GROUP = 3, CCS_OBJ_OBJECT = 4 };

/* A `mtllib`, `usemtl`, `g` or `o` record: it applies to the faces from
 * `face` on (the number of faces before it). */
typedef struct ccs_obj_record {
    int kind;                 /* CCS_OBJ_* */
    int line;
    int face;
    const char *text;         /* the rest of the line, surrounding blanks
                                 removed (inner ones kept: a name or path
                                 may hold spaces); into record_text */
} ccs_obj_record;

typedef struct ccs_obj {
    int vertex_count;
    double *positions;        /* 3 * vertex_count */
    int texcoord_count;
    double *texcoords;        /* 2 * texcoord_count */
    int face_count;
    int *face_sizes;          /* face_count */
    int *face_vertices;       /* sum(face_sizes), 0-based */
    int *face_texcoords;      /* like face_vertices, -1 where a corner has no
                                 vt; NULL when no face uses vt */
    int *face_lines;          /* source line of each face (for messages) */
    /* OpenSubdiv tags (0-based indices, as in the files). */
    int interpolate_boundary; /* `t interpolateboundary`: -1 when absent */
    int interpolate_boundary_line;  /* its source line (the last one), 0 */
    int corner_count;
    int *corner_vertices;     /* `t corner` vertices */
    double *corner_sharpness;
    int hole_count;
    int *hole_faces;          /* `t hole` faces */
    /* `t crease` edges in file order, as written: repeats, pairs that are
     * no edge and negative sharpness are left to the caller. */
    int crease_count;
    int *crease_vertices;     /* 2 per crease */
    double *crease_sharpness; /* 1 per crease (finite) */
    int *crease_lines;        /* source line of each crease's tag */
    int crease_method;        /* `t creasemethod`: -1 absent, else
                                 ccs_crease_method (0 normal, 1 chaikin) */
    int crease_method_line;   /* its source line (the last one), 0 */
    char ignored_tags[256];   /* comma-separated names of tags not honoured
                                 (e.g. "vertexedit,faceedit"), "" when none;
                                 `smoothtriangles catmark` (the default rule)
                                 is not listed */
    int *vertex_lines;        /* source line of each `v` record */
    int record_count;
    ccs_obj_record *records;  /* in file order; NULL when none */
    char *record_text;        /* the records' texts */
} ccs_obj;

/* Parses OBJ text. `name` is used in messages. Returns 0, or -1 with a
 * message "name:line: reason" in err (errlen bytes, always terminated); on
 * error *obj is left empty (nothing to free). */
int ccs_obj_parse(const char *text, size_t length, const char *name,
                  ccs_obj *obj, char *err, size_t errlen);

/* Reads and parses a file; a missing or unreadable file is an error
 * "path: No such file or directory". */
int ccs_obj_load(const char *path, ccs_obj *obj, char *err, size_t errlen);

void ccs_obj_free(ccs_obj *obj);

#ifdef __cplusplus
}
#endif

#endif
