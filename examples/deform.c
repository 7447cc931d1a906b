/* A frame loop for a deforming mesh: the topology is built once, then every
 * frame gets new positions and a new surface from ccs_surface_update().
 *
 * Double buffering: two surface blocks. While two worker threads evaluate
 * the front surface (last frame's), the main thread updates the back one
 * with this frame's positions; then they swap. No one writes a surface that
 * is being read, so no locks are needed, only a join per frame.
 *
 * Build: cc -std=c99 -Iinclude examples/deform.c libccsmooth.a -lm -lpthread
 * Prints frames, bytes and a checksum; exits 1 on any failed call. */
#include <ccsmooth.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>

#define N 8            /* cube-sphere: N x N quads per cube face */
#define FRAMES 100
#define WORKERS 2
#define MAXV (6 * (N + 1) * (N + 1))
#define MAXF (6 * N * N)

static double base[MAXV][3];   /* rest positions */
static double pos[MAXV][3];    /* this frame's positions */
static int sizes[MAXF], verts[4 * MAXF];
static int nv, nf;

/* A cube's surface, N x N quads per face, pushed onto the unit sphere: 8
 * extraordinary vertices (valence 3) at the cube's corners. Lattice points
 * (i,j,k) in [0,N]^3 shared by two faces get one vertex. */
static void make_cube_sphere(void)
{
    static int id[N + 1][N + 1][N + 1];
    int d, s, a, b, c, i, j, k;
    for (i = 0; i <= N; ++i)
        for (j = 0; j <= N; ++j)
            for (k = 0; k <= N; ++k) id[i][j][k] = -1;
    for (d = 0; d < 3; ++d)             /* face normal along axis d */
        for (s = 0; s < 2; ++s)         /* at 0 or at N */
            for (a = 0; a < N; ++a)
                for (b = 0; b < N; ++b) {
                    /* corners (a,b), (a+1,b), (a+1,b+1), (a,b+1) on the
                     * tangent axes d+1, d+2: counter-clockwise seen from
                     * outside on the far face, reversed on the near one */
                    static const int du[4] = {0, 1, 1, 0}, dv[4] = {0, 0, 1, 1};
                    for (c = 0; c < 4; ++c) {
                        int q = s ? c : 3 - c, l[3], *v;
                        l[d] = s * N;
                        l[(d + 1) % 3] = a + du[q];
                        l[(d + 2) % 3] = b + dv[q];
                        v = &id[l[0]][l[1]][l[2]];
                        if (*v < 0) {
                            double x = l[0] - 0.5 * N, y = l[1] - 0.5 * N, z = l[2] - 0.5 * N;
                            double r = sqrt(x * x + y * y + z * z);
                            base[nv][0] = x / r; base[nv][1] = y / r; base[nv][2] = z / r;
                            *v = nv++;
                        }
                        verts[4 * nf + c] = *v;
                    }
                    sizes[nf++] = 4;
                }
}

/* Frame f: a wave travelling down the sphere, radius 1 +- 0.1. */
static void deform(int f)
{
    int i;
    for (i = 0; i < nv; ++i) {
        double r = 1.0 + 0.1 * sin(6.0 * base[i][2] - 0.2 * f);
        pos[i][0] = r * base[i][0];
        pos[i][1] = r * base[i][1];
        pos[i][2] = r * base[i][2];
    }
}

/* One worker's share of the samples of one frame. */
typedef struct job {
    const ccs_surface *surface;
    const ccs_sample *samples;
    size_t count;
    double *P;
    ccs_status status;
} job;

static void *evaluate(void *arg)
{
    job *j = (job *)arg;
    ccs_outputs out = {0};
    out.P = j->P;
    j->status = ccs_surface_evaluate(j->surface, j->samples, j->count, &out, NULL);
    return NULL;
}

static int failed(const char *what, ccs_status st, const ccs_error *err)
{
    fprintf(stderr, "%s: %s: %s\n", what, ccs_status_string(st), err ? err->message : "");
    return 1;
}

int main(void)
{
    ccs_scheme scheme = {ccs_rule_tuned, 0.0};
    ccs_mesh mesh = {0};
    ccs_topology *topo;
    ccs_surface *surf[2];           /* front = surf[cur], back = surf[1 - cur] */
    void *block[2], *scratch, *tmem;
    size_t scratch_bytes, tbytes, sbytes;
    ccs_sample *samples;
    double *P, checksum = 0.0;
    ccs_error err;
    ccs_status st;
    int cur = 0, f, i, w, np;

    make_cube_sphere();
    mesh.vertex_count = nv;
    mesh.face_count = nf;
    mesh.face_sizes = sizes;
    mesh.face_vertices = verts;     /* positions are not needed yet */

    /* Topology, once: exact sizes, then the scratch is free again. */
    scratch_bytes = ccs_topology_scratch_bytes(&mesh);
    scratch = malloc(scratch_bytes);
    if (!scratch) return 1;
    st = ccs_topology_measure(&mesh, &scheme, scratch, scratch_bytes, &tbytes, &sbytes, &err);
    if (st != ccs_status_ok) return failed("measure", st, &err);
    tmem = malloc(tbytes);
    block[0] = malloc(sbytes);
    block[1] = malloc(sbytes);
    if (!tmem || !block[0] || !block[1]) return 1;
    st = ccs_topology_build(&mesh, &scheme, tmem, tbytes, scratch, scratch_bytes, &topo, &err);
    free(scratch);
    if (st != ccs_status_ok) return failed("topology", st, &err);

    /* The samples: every ptex face's centre. */
    np = ccs_topology_ptex_face_count(topo);
    samples = malloc((size_t)np * sizeof *samples);
    P = malloc((size_t)np * 3 * sizeof *P);
    if (!samples || !P) return 1;
    for (i = 0; i < np; ++i) {
        samples[i].face = i;
        samples[i].u = samples[i].v = 0.5;
    }

    /* Prime the front surface with frame 0. */
    deform(0);
    st = ccs_surface_update(topo, &pos[0][0], 0, block[cur], sbytes, &surf[cur], &err);
    if (st != ccs_status_ok) return failed("update", st, &err);

    for (f = 0; f < FRAMES; ++f) {
        pthread_t th[WORKERS];
        job jobs[WORKERS];
        /* Workers evaluate frame f (front)... */
        for (w = 0; w < WORKERS; ++w) {
            size_t lo = (size_t)np * w / WORKERS, hi = (size_t)np * (w + 1) / WORKERS;
            jobs[w].surface = surf[cur];
            jobs[w].samples = samples + lo;
            jobs[w].count = hi - lo;
            jobs[w].P = P + 3 * lo;
            if (pthread_create(&th[w], NULL, evaluate, &jobs[w]) != 0) return 1;
        }
        /* ...while this thread makes frame f + 1 (back). */
        st = ccs_status_ok;
        if (f + 1 < FRAMES) {
            deform(f + 1);
            st = ccs_surface_update(topo, &pos[0][0], 0, block[1 - cur], sbytes, &surf[1 - cur], &err);
        }
        for (w = 0; w < WORKERS; ++w) pthread_join(th[w], NULL);
        if (st != ccs_status_ok) return failed("update", st, &err);
        for (w = 0; w < WORKERS; ++w)
            if (!CCS_SUCCEEDED(jobs[w].status)) return failed("evaluate", jobs[w].status, NULL);
        for (i = 0; i < 3 * np; ++i) checksum += P[i] * (1 + i % 7);
        cur = 1 - cur;              /* swap: the new frame is the front */
    }

    printf("frames %d, %d vertices, %d quads, %d ptex faces\n", FRAMES, nv, nf, np);
    printf("bytes: topology %zu, surface %zu x 2\n", tbytes, sbytes);
    printf("checksum %.12g\n", checksum);
    free(P);
    free(samples);
    free(block[0]);
    free(block[1]);
    free(tmem);
    return isfinite(checksum) ? 0 : 1;
}
