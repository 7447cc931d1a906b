// The benchmark meshes shared by bench_eval and bench_cl: a closed torus
// grid (optionally triangulated), plain Catmull-Clark steps of it, and edge
// rotations that plant a few extraordinary vertices in a regular grid.
#ifndef CCS_BENCH_MESHES_H
#define CCS_BENCH_MESHES_H

#include <cmath>
#include <algorithm>
#include <map>
#include <utility>
#include <vector>

struct Mesh {
    std::vector<double> pos;
    std::vector<int> sizes, verts;
    int nv() const { return (int)pos.size() / 3; }
};

// One plain Catmull-Clark step of a closed manifold polygon mesh.
static Mesh cc_step(const Mesh &m) {
    int nv = m.nv(), nf = (int)m.sizes.size();
    std::vector<int> off(nf + 1, 0);
    for (int f = 0; f < nf; ++f) off[f + 1] = off[f] + m.sizes[f];
    std::map<std::pair<int, int>, int> edge_id;
    std::vector<std::pair<int, int> > edges;
    std::vector<std::vector<int> > edge_faces;
    std::vector<int> fe(off[nf]);
    for (int f = 0; f < nf; ++f)
        for (int k = 0; k < m.sizes[f]; ++k) {
            int a = m.verts[off[f] + k], b = m.verts[off[f] + (k + 1) % m.sizes[f]];
            std::pair<int, int> key(std::min(a, b), std::max(a, b));
            std::map<std::pair<int, int>, int>::iterator it = edge_id.find(key);
            int e;
            if (it == edge_id.end()) { e = (int)edges.size(); edge_id[key] = e; edges.push_back(key); edge_faces.push_back(std::vector<int>()); }
            else e = it->second;
            edge_faces[e].push_back(f);
            fe[off[f] + k] = e;
        }
    int ne = (int)edges.size();
    Mesh r;
    r.pos.assign(3 * (nv + ne + nf), 0.0);
    // face points at nv + ne + f
    std::vector<double> fp(3 * nf, 0.0);
    for (int f = 0; f < nf; ++f) {
        for (int k = 0; k < m.sizes[f]; ++k)
            for (int c = 0; c < 3; ++c) fp[3 * f + c] += m.pos[3 * m.verts[off[f] + k] + c] / m.sizes[f];
        for (int c = 0; c < 3; ++c) r.pos[3 * (nv + ne + f) + c] = fp[3 * f + c];
    }
    // edge points at nv + e
    for (int e = 0; e < ne; ++e)
        for (int c = 0; c < 3; ++c)
            r.pos[3 * (nv + e) + c] = (m.pos[3 * edges[e].first + c] + m.pos[3 * edges[e].second + c] +
                                       fp[3 * edge_faces[e][0] + c] + fp[3 * edge_faces[e][1] + c]) / 4;
    // vertex points: V' = (Favg + 2 Ravg + (n-3) V) / n
    std::vector<double> fsum(3 * nv, 0.0), rsum(3 * nv, 0.0);
    std::vector<int> val(nv, 0), fcount(nv, 0);
    for (int f = 0; f < nf; ++f)
        for (int k = 0; k < m.sizes[f]; ++k) {
            int v = m.verts[off[f] + k];
            ++fcount[v];
            for (int c = 0; c < 3; ++c) fsum[3 * v + c] += fp[3 * f + c];
        }
    for (int e = 0; e < ne; ++e) {
        int a = edges[e].first, b = edges[e].second;
        ++val[a]; ++val[b];
        for (int c = 0; c < 3; ++c) {
            double mid = 0.5 * (m.pos[3 * a + c] + m.pos[3 * b + c]);
            rsum[3 * a + c] += mid; rsum[3 * b + c] += mid;
        }
    }
    for (int v = 0; v < nv; ++v) {
        int n = val[v];
        for (int c = 0; c < 3; ++c)
            r.pos[3 * v + c] = n ? (fsum[3 * v + c] / fcount[v] + 2 * rsum[3 * v + c] / n + (n - 3) * m.pos[3 * v + c]) / n
                                 : m.pos[3 * v + c];
    }
    for (int f = 0; f < nf; ++f) {
        int n = m.sizes[f];
        for (int k = 0; k < n; ++k) {
            r.sizes.push_back(4);
            r.verts.push_back(m.verts[off[f] + k]);
            r.verts.push_back(nv + fe[off[f] + k]);
            r.verts.push_back(nv + ne + f);
            r.verts.push_back(nv + fe[off[f] + (k + n - 1) % n]);
        }
    }
    return r;
}

static Mesh torus_grid(int a, int b, double R, double rr, bool triangles) {
    Mesh m;
    for (int i = 0; i < a; ++i)
        for (int j = 0; j < b; ++j) {
            double t = 2 * M_PI * i / a, s = 2 * M_PI * j / b;
            m.pos.push_back((R + rr * std::cos(s)) * std::cos(t));
            m.pos.push_back((R + rr * std::cos(s)) * std::sin(t));
            m.pos.push_back(rr * std::sin(s));
        }
    for (int i = 0; i < a; ++i)
        for (int j = 0; j < b; ++j) {
            int v00 = i * b + j, v10 = ((i + 1) % a) * b + j, v11 = ((i + 1) % a) * b + (j + 1) % b, v01 = i * b + (j + 1) % b;
            if (triangles) {
                int t1[3] = {v00, v10, v11}, t2[3] = {v00, v11, v01};
                m.sizes.push_back(3); m.verts.insert(m.verts.end(), t1, t1 + 3);
                m.sizes.push_back(3); m.verts.insert(m.verts.end(), t2, t2 + 3);
            } else {
                int q[4] = {v00, v10, v11, v01};
                m.sizes.push_back(4); m.verts.insert(m.verts.end(), q, q + 4);
            }
        }
    return m;
}

// Rotates the edge shared by quads q0 and q1: the hexagon they form is split
// along the other diagonal, so the shared edge's ends drop to valence 3 and the
// new diagonal's ends rise to valence 5.
static void rotate_edge(Mesh &m, int q0, int q1) {
    int *A = &m.verts[4 * q0], *B = &m.verts[4 * q1];
    // find the shared edge: A has (x,y) with B having (y,x)
    for (int k = 0; k < 4; ++k)
        for (int l = 0; l < 4; ++l)
            if (A[k] == B[(l + 1) % 4] && A[(k + 1) % 4] == B[l]) {
                // A = (p, s0, s1, q) rotated so the shared edge is A[1]->A[2]
                int a[4], b[4];
                for (int i = 0; i < 4; ++i) { a[i] = A[(k + 3 + i) % 4]; b[i] = B[(l + 3 + i) % 4]; }
                // a = (a0, s0, s1, a3), b = (b0, s1, s0, b3); hexagon a0 s0 b3 b0 s1 a3
                int na[4] = {a[0], a[1], b[3], a[3]}; // a0, s0, b3, a3
                int nb[4] = {a[3], b[3], b[0], b[1]}; // a3, b3, b0, s1
                for (int i = 0; i < 4; ++i) { A[i] = na[i]; B[i] = nb[i]; }
                return;
            }
}

#endif
