#include "uv_surface.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <numeric>
#include <unordered_map>

namespace ccs_cli {

namespace {

const char *const kNames[] = {"none", "corners-only", "corners-plus1", "corners-plus2", "boundaries", "all"};

int find_root(std::vector<int> &parent, int x)
{
    while (parent[static_cast<size_t>(x)] != x) {
        int &p = parent[static_cast<size_t>(x)];
        p = parent[static_cast<size_t>(p)];
        x = p;
    }
    return x;
}

void unite(std::vector<int> &parent, int a, int b)
{
    a = find_root(parent, a);
    b = find_root(parent, b);
    if (a != b) parent[static_cast<size_t>(std::max(a, b))] = std::min(a, b);
}

// Sharpness as Sdc reads it (float): semi-sharp, infinitely sharp.
bool semi_sharp(float s) { return s > 0.0f && s < static_cast<float>(CCS_SHARPNESS_INFINITE); }
bool inf_sharp(float s) { return s >= static_cast<float>(CCS_SHARPNESS_INFINITE); }

// One subdivision step of the sharpness of the edges around one vertex
// (their halves at it), by Sdc's rules (docs/creases.md, "Child sharpness"):
// uniform s - 1; Chaikin 3/4 s + 1/4 the mean of the vertex's other
// semi-sharp edges, - 1 (uniform with one of them or fewer than 2 edges).
void subdivide_sharpness(std::vector<float> &s, bool chaikin)
{
    auto decrement = [](float x) { return x > 1.0f ? x - 1.0f : 0.0f; };
    int count = 0;
    float sum = 0.0f;
    for (float x : s)
        if (semi_sharp(x)) {
            ++count;
            sum += x;
        }
    for (float &x : s) {
        if (x <= 0.0f) x = 0.0f;
        else if (inf_sharp(x)) x = static_cast<float>(CCS_SHARPNESS_INFINITE);
        else if (!chaikin || s.size() < 2 || count == 1) x = decrement(x);
        else x = decrement(0.75f * x + 0.25f * ((sum - x) / static_cast<float>(count - 1)));
    }
}

}  // namespace

bool parse_uv_interpolation(const std::string &name, UvInterpolation *out)
{
    for (int i = 0; i < 6; ++i)
        if (name == kNames[i]) {
            *out = static_cast<UvInterpolation>(i);
            return true;
        }
    return false;
}

const char *uv_interpolation_name(UvInterpolation mode) { return kNames[static_cast<int>(mode)]; }

UvSurface::~UvSurface() { std::free(memory_); }

void UvSurface::build(const ccs_obj &obj, UvInterpolation mode, int boundary, const std::vector<int> &corners,
                      std::string &warning, const UvCreases *creases)
{
    obj_ = &obj;
    mode_ = mode;
    std::free(memory_);
    memory_ = nullptr;
    surface_ = nullptr;
    corner_uv_.clear();
    uv_pos_.clear();
    uv_corners_.clear();
    uv_crease_vertices_.clear();
    uv_crease_sharpness_.clear();
    uv_sharp_vertices_.clear();
    uv_vertex_sharpness_.clear();
    const int F = obj.face_count, V = obj.vertex_count;
    const int *fv = obj.face_vertices, *ft = obj.face_texcoords;
    face_at_.assign(static_cast<size_t>(F) + 1, 0);
    ptex_first_.assign(static_cast<size_t>(F), 0);
    ptex_face_.clear();
    for (int f = 0; f < F; ++f) {
        face_at_[static_cast<size_t>(f) + 1] = face_at_[static_cast<size_t>(f)] + obj.face_sizes[f];
        ptex_first_[static_cast<size_t>(f)] = static_cast<int>(ptex_face_.size());
        for (int k = 0; k < (obj.face_sizes[f] == 4 ? 1 : obj.face_sizes[f]); ++k) ptex_face_.push_back(f);
    }
    if (mode == UvInterpolation::all || !ft || F == 0) return;
    const int C = face_at_[static_cast<size_t>(F)];
    auto fail = [&](const std::string &why) {
        warning = "--uv-interpolation " + std::string(uv_interpolation_name(mode)) + ": " + why +
                  "; TEXCOORD_0 is bilinear in each face instead (as --uv-interpolation all)";
        corner_uv_.clear();
        uv_pos_.clear();
        uv_corners_.clear();
        uv_crease_vertices_.clear();
        uv_crease_sharpness_.clear();
        uv_sharp_vertices_.clear();
        uv_vertex_sharpness_.clear();
        std::free(memory_);
        memory_ = nullptr;
        surface_ = nullptr;
    };

    // Faces with a vt at every corner; corner -> face; next corner.
    std::vector<char> has_vt(static_cast<size_t>(F), 1);
    std::vector<int> corner_face(static_cast<size_t>(C));
    int no_vt = 0;
    for (int f = 0; f < F; ++f) {
        for (int c = face_at_[static_cast<size_t>(f)]; c < face_at_[static_cast<size_t>(f) + 1]; ++c) {
            corner_face[static_cast<size_t>(c)] = f;
            if (ft[c] < 0) has_vt[static_cast<size_t>(f)] = 0;
        }
        no_vt += !has_vt[static_cast<size_t>(f)];
    }
    auto next = [&](int c) {
        int f = corner_face[static_cast<size_t>(c)];
        return c + 1 == face_at_[static_cast<size_t>(f) + 1] ? face_at_[static_cast<size_t>(f)] : c + 1;
    };
    // Directed edges a -> b: the corner at a, found among a's corners.
    for (int c = 0; c < C; ++c)
        if (fv[c] < 0 || fv[c] >= V) return fail("face index out of range");
    std::vector<int> out_start(static_cast<size_t>(V) + 1, 0), out_corner(static_cast<size_t>(C));
    for (int c = 0; c < C; ++c) ++out_start[static_cast<size_t>(fv[c]) + 1];
    for (int v = 0; v < V; ++v) out_start[static_cast<size_t>(v) + 1] += out_start[static_cast<size_t>(v)];
    {
        std::vector<int> fill(out_start.begin(), out_start.end() - 1);
        for (int c = 0; c < C; ++c) out_corner[static_cast<size_t>(fill[static_cast<size_t>(fv[c])]++)] = c;
    }
    auto find_edge = [&](int a, int b) {
        for (int i = out_start[static_cast<size_t>(a)]; i < out_start[static_cast<size_t>(a) + 1]; ++i) {
            const int c = out_corner[static_cast<size_t>(i)];
            if (fv[next(c)] == b) return c;
        }
        return -1;
    };
    for (int c = 0; c < C; ++c)
        if (find_edge(fv[c], fv[next(c)]) != c)
            return fail("control edge " + std::to_string(fv[c] + 1) + "-" + std::to_string(fv[next(c)] + 1) +
                        " is used twice in one direction");
    // Corners at one control vertex are one UV vertex when an edge joins
    // them whose ends carry the same vt on both sides.
    std::vector<int> parent(static_cast<size_t>(C));
    std::iota(parent.begin(), parent.end(), 0);
    std::vector<char> seam(static_cast<size_t>(V), 0), open(static_cast<size_t>(V), 0);
    for (int c = 0; c < C; ++c) {
        const int a = fv[c], n = next(c), b = fv[n];
        const int t = find_edge(b, a);  // t at b, next(t) at a (other face)
        if (t < 0) {
            open[static_cast<size_t>(a)] = open[static_cast<size_t>(b)] = 1;
            continue;
        }
        const int tn = next(t);
        const bool same = has_vt[static_cast<size_t>(corner_face[static_cast<size_t>(c)])] &&
                          has_vt[static_cast<size_t>(corner_face[static_cast<size_t>(t)])] && ft[c] == ft[tn] &&
                          ft[n] == ft[t];
        if (same) {
            unite(parent, c, tn);
            unite(parent, n, t);
        } else {
            seam[static_cast<size_t>(a)] = seam[static_cast<size_t>(b)] = 1;
        }
    }
    // UV vertices, numbered by their first corner.
    std::vector<int> root_id(static_cast<size_t>(C), -1), uv_vertex_of;  // uv vertex -> control vertex
    std::vector<int> uv_vt;
    corner_uv_.assign(static_cast<size_t>(C), -1);
    for (int c = 0; c < C; ++c) {
        int r = find_root(parent, c);
        int &id = root_id[static_cast<size_t>(r)];
        if (id < 0) {
            id = static_cast<int>(uv_vertex_of.size());
            uv_vertex_of.push_back(fv[c]);
            const bool hv = has_vt[static_cast<size_t>(corner_face[static_cast<size_t>(c)])] != 0;
            uv_vt.push_back(hv ? ft[c] : -1 - c);  // corners without vt: a value of their own
            uv_pos_.push_back(hv ? obj.texcoords[2 * ft[c]] : 0.0);
            uv_pos_.push_back(hv ? obj.texcoords[2 * ft[c] + 1] : 0.0);
            uv_pos_.push_back(0.0);
        }
        corner_uv_[static_cast<size_t>(c)] = id;
    }
    const int U = static_cast<int>(uv_vertex_of.size());

    // The control mesh's sharpness: edges by vertex pair, vertices (float,
    // as Sdc reads them; a later entry replaces an earlier one).
    std::unordered_map<uint64_t, float> edge_sharpness;
    std::vector<float> vertex_sharp(static_cast<size_t>(V), 0.0f);
    auto edge_key = [](int a, int b) {
        return (static_cast<uint64_t>(static_cast<uint32_t>(std::min(a, b))) << 32) |
               static_cast<uint32_t>(std::max(a, b));
    };
    const bool chaikin = creases && creases->crease_method == ccs_crease_chaikin;
    if (creases) {
        for (int k = 0; k < creases->crease_count; ++k) {
            const int a = creases->crease_vertices[2 * k], b = creases->crease_vertices[2 * k + 1];
            const float x = static_cast<float>(creases->crease_sharpness[k]);
            if (a < 0 || a >= V || b < 0 || b >= V || a == b) continue;
            if (x > 0.0f) edge_sharpness[edge_key(a, b)] = x;
            else edge_sharpness.erase(edge_key(a, b));
        }
        for (int k = 0; k < creases->sharp_vertex_count; ++k) {
            const int v = creases->sharp_vertices[k];
            if (v >= 0 && v < V) vertex_sharp[static_cast<size_t>(v)] = std::max(0.0f, static_cast<float>(creases->vertex_sharpness[k]));
        }
    }
    auto sharpness_of = [&](int a, int b) {
        if (edge_sharpness.empty()) return 0.0f;
        auto it = edge_sharpness.find(edge_key(a, b));
        return it == edge_sharpness.end() ? 0.0f : it->second;
    };
    // The UV mesh's creases: each crease edge's UV edges (both directions
    // of an interior UV edge are one edge).
    uv_crease_vertices_.clear();
    uv_crease_sharpness_.clear();
    uv_sharp_vertices_.clear();
    uv_vertex_sharpness_.clear();
    if (!edge_sharpness.empty()) {
        std::unordered_map<uint64_t, char> seen;
        for (int c = 0; c < C; ++c) {
            const int n = next(c);
            const float x = sharpness_of(fv[c], fv[n]);
            if (!(x > 0.0f)) continue;
            const int p = corner_uv_[static_cast<size_t>(c)], q = corner_uv_[static_cast<size_t>(n)];
            if (p == q || !seen.emplace(edge_key(p, q), 1).second) continue;
            uv_crease_vertices_.push_back(p);
            uv_crease_vertices_.push_back(q);
            uv_crease_sharpness_.push_back(static_cast<double>(x));
        }
    }
    std::vector<float> uv_vertex_sharp(static_cast<size_t>(U), 0.0f);
    for (int u = 0; u < U; ++u) uv_vertex_sharp[static_cast<size_t>(u)] = vertex_sharp[static_cast<size_t>(uv_vertex_of[static_cast<size_t>(u)])];
    int chaikin_apart = 0, chaikin_first = -1;

    // Which UV vertices are sharp: OpenSubdiv's tagging of face-varying
    // values (Vtr::FVarLevel::completeTopologyFromFaceValues; 3.5's results
    // are checked by tests/osd/test_osd_fvar), in terms of the UV mesh. Per control vertex, its corners in OpenSubdiv's order:
    // from the face whose leading edge (v -> next) is a boundary edge, else
    // from the lowest-numbered face, each next face across the trailing
    // edge (prev -> v).
    std::vector<int> ring_start(static_cast<size_t>(V), -1);
    for (int c = 0; c < C; ++c) {
        const int v = fv[c];
        if (ring_start[static_cast<size_t>(v)] < 0) ring_start[static_cast<size_t>(v)] = c;
        if (find_edge(fv[next(c)], v) < 0) ring_start[static_cast<size_t>(v)] = c;
    }
    auto prev = [&](int c) {
        int f = corner_face[static_cast<size_t>(c)];
        return c == face_at_[static_cast<size_t>(f)] ? face_at_[static_cast<size_t>(f) + 1] - 1 : c - 1;
    };
    auto corner_value = [&](int c) {
        return has_vt[static_cast<size_t>(corner_face[static_cast<size_t>(c)])] ? ft[c] : -1 - c;
    };
    std::vector<char> tagged(static_cast<size_t>(V), 0);
    for (int v : corners)
        if (v >= 0 && v < V) tagged[static_cast<size_t>(v)] = 1;
    for (int v = 0; v < V; ++v)
        if (inf_sharp(vertex_sharp[static_cast<size_t>(v)])) tagged[static_cast<size_t>(v)] = 1;
    std::vector<char> uv_sharp(static_cast<size_t>(U), 0);
    const bool plus = mode == UvInterpolation::corners_plus1 || mode == UvInterpolation::corners_plus2;
    const bool plus2 = mode == UvInterpolation::corners_plus2;
    std::vector<int> ring, sib, uniq, size, disjoint, semi;
    std::vector<float> around;
    for (int v = 0; v < V; ++v) {
        if (ring_start[static_cast<size_t>(v)] < 0) continue;
        ring.clear();
        for (int c = ring_start[static_cast<size_t>(v)];;) {
            ring.push_back(c);
            const int e = find_edge(v, fv[prev(c)]);
            if (e < 0 || e == ring[0] || ring.size() > static_cast<size_t>(C)) break;
            c = e;
        }
        const int n = static_cast<int>(ring.size());
        // Sharpness of ring corner i's leading edge (between corner i-1's
        // face and corner i's).
        auto edge_sharp = [&](int i) { return sharpness_of(v, fv[next(ring[static_cast<size_t>(i)])]); };
        const bool is_open = open[static_cast<size_t>(v)] != 0, mismatch = seam[static_cast<size_t>(v)] != 0;
        // The control mesh's corners, and (but for none) its boundary
        // vertices of one face; with `boundaries` every UV boundary vertex.
        bool all_sharp = tagged[static_cast<size_t>(v)] ||
                         (is_open && n == 1 && (boundary == ccs_boundary_edge_and_corner || mode != UvInterpolation::none)) ||
                         (mode == UvInterpolation::boundaries && (is_open || mismatch));
        std::vector<char> sharp_at(static_cast<size_t>(n), 0);
        if (mismatch && !all_sharp) {
            // Siblings: OpenSubdiv's distinct values around the vertex,
            // assigned as it does (a value seen again while two are known
            // is matched against the first only, so it may count twice).
            sib.assign(static_cast<size_t>(n), 0);
            uniq.assign(1, corner_value(ring[0]));
            for (int i = 1; i < n; ++i) {
                const int val = corner_value(ring[static_cast<size_t>(i)]);
                if (val == corner_value(ring[static_cast<size_t>(i - 1)])) {
                    sib[static_cast<size_t>(i)] = sib[static_cast<size_t>(i - 1)];
                    continue;
                }
                sib[static_cast<size_t>(i)] = static_cast<int>(uniq.size());
                if (uniq.size() == 1 || (uniq.size() == 2 && uniq[0] != val)) {
                    uniq.push_back(val);
                } else {
                    auto f = std::find(uniq.begin(), uniq.end(), val);
                    if (f == uniq.end()) uniq.push_back(val);
                    else sib[static_cast<size_t>(i)] = static_cast<int>(f - uniq.begin());
                }
            }
            const int values = static_cast<int>(uniq.size());
            // The leading edge of ring corner i (between corner i-1's face
            // and corner i's) is continuous: one UV edge.
            auto continuous = [&](int i) {
                const int c = ring[static_cast<size_t>(i)];
                const int t = find_edge(fv[next(c)], v);
                return t >= 0 && corner_uv_[static_cast<size_t>(c)] == corner_uv_[static_cast<size_t>(next(t))] &&
                       corner_uv_[static_cast<size_t>(next(c))] == corner_uv_[static_cast<size_t>(t)];
            };
            size.assign(static_cast<size_t>(values), 0);
            disjoint.assign(static_cast<size_t>(values), 0);
            semi.assign(static_cast<size_t>(values), 0);  // semi-sharp edges inside each
            if (values == 1) {
                // One value: a dart (one seam ends here, inside), else it
                // is cut into separate fans (or meets the boundary): sharp.
                // An infinitely sharp edge inside it cuts it too.
                int cuts = 0;
                bool inf_inside = false;
                for (int i = 0; i < n; ++i) {
                    cuts += !continuous(i) && !(is_open && i == 0);
                    inf_inside |= continuous(i) && inf_sharp(edge_sharp(i));
                }
                size[0] = n;
                disjoint[0] = is_open || cuts > 1 || inf_inside;
                if (plus2 && !is_open) all_sharp = true;  // darts
            } else {
                // Edges inside a value's span: a cut (a seam, or an
                // infinitely sharp edge) makes it disjoint; semi-sharp ones
                // are counted.
                size[0] = 1;
                if (!is_open && sib[static_cast<size_t>(n - 1)] == 0) {
                    if (!continuous(0) || inf_sharp(edge_sharp(0))) disjoint[0] = 1;
                    else if (semi_sharp(edge_sharp(0))) ++semi[0];
                }
                for (int i = 1; i < n; ++i) {
                    const int s2 = sib[static_cast<size_t>(i)];
                    if (s2 == sib[static_cast<size_t>(i - 1)]) {
                        if (!continuous(i) || inf_sharp(edge_sharp(i))) ++disjoint[static_cast<size_t>(s2)];
                        else if (semi_sharp(edge_sharp(i))) ++semi[static_cast<size_t>(s2)];
                    } else if (size[static_cast<size_t>(s2)] > 0) {
                        ++disjoint[static_cast<size_t>(s2)];
                    }
                    ++size[static_cast<size_t>(s2)];
                }
                if (!is_open && sib[static_cast<size_t>(n - 1)] == 0) --disjoint[0];
                if (plus && values > 2) all_sharp = true;
                if (plus && values == 2) {
                    if (disjoint[0] || disjoint[1]) all_sharp = true;
                    if (plus2 && (size[0] == 1 || size[1] == 1)) all_sharp = true;
                }
                if (plus && values == 2 && !all_sharp && !semi_sharp(vertex_sharp[static_cast<size_t>(v)]) &&
                    (semi[0] > 0) != (semi[1] > 0)) {
                    // Dependent sharpness: the value without semi-sharp
                    // edges is sharp while the other is, and turns smooth
                    // in the same step with its fractional weight; one step
                    // later when an edge at the vertex (a seam) is still
                    // semi-sharp then. Its UV vertex gets a vertex
                    // sharpness that does the same: corner while it
                    // exceeds 1, its fraction the weight in the last step.
                    const int a = semi[0] > 0 ? 0 : 1, b = 1 - a;
                    // Every edge at the vertex (Chaikin averages them all),
                    // and which lie inside a's span.
                    around.clear();
                    std::vector<char> inside;
                    for (int i = 0; i < n; ++i) {
                        const bool boundary_edge = is_open && i == 0;
                        around.push_back(boundary_edge ? static_cast<float>(CCS_SHARPNESS_INFINITE) : edge_sharp(i));
                        const bool in = !boundary_edge && continuous(i) && sib[static_cast<size_t>(i)] == a &&
                                        sib[static_cast<size_t>((i + n - 1) % n)] == a;
                        inside.push_back(in ? 1 : 0);
                    }
                    if (is_open) {
                        around.push_back(static_cast<float>(CCS_SHARPNESS_INFINITE));
                        inside.push_back(0);
                    }
                    double dep = 0;
                    for (int step = 1; step <= 16; ++step) {
                        std::vector<float> child = around;
                        subdivide_sharpness(child, chaikin);
                        bool still = false, left = false;
                        float sum = 0.0f;
                        int count = 0;
                        for (size_t e = 0; e < child.size(); ++e) {
                            if (inside[e] && semi_sharp(child[e])) still = true;
                            if (semi_sharp(child[e])) left = true;
                            if (inside[e] && around[e] > 0.0f && child[e] <= 0.0f) {
                                sum += around[e];
                                ++count;
                            }
                        }
                        if (!still) {
                            const float w = count ? std::min(1.0f, sum / static_cast<float>(count)) : 0.0f;
                            dep = left ? step : static_cast<double>(static_cast<float>(step - 1) + w);
                            break;
                        }
                        around.swap(child);
                    }
                    for (int i = 0; i < n; ++i)
                        if (sib[static_cast<size_t>(i)] == b) {
                            float &x = uv_vertex_sharp[static_cast<size_t>(corner_uv_[static_cast<size_t>(ring[static_cast<size_t>(i)])])];
                            x = std::max(x, static_cast<float>(dep));
                        }
                }
            }
            for (int i = 0; i < n; ++i) {
                const size_t s2 = static_cast<size_t>(sib[static_cast<size_t>(i)]);
                sharp_at[static_cast<size_t>(i)] =
                    disjoint[s2] != 0 || (size[s2] == 1 && mode != UvInterpolation::none);
            }
        }
        if (chaikin && mismatch) {
            // Chaikin over a UV vertex's own edges against OpenSubdiv's
            // over all the vertex's: where they part, warn.
            std::vector<float> all_edges, own;
            std::vector<int> own_index;
            bool any = false;
            for (int i = 0; i < n; ++i) {
                const bool boundary_edge = is_open && i == 0;
                all_edges.push_back(boundary_edge ? static_cast<float>(CCS_SHARPNESS_INFINITE) : edge_sharp(i));
                any |= semi_sharp(all_edges.back());
            }
            if (is_open) all_edges.push_back(static_cast<float>(CCS_SHARPNESS_INFINITE));
            std::vector<int> done;
            for (int j = 0; any && j < n; ++j) {
                const int x = corner_uv_[static_cast<size_t>(ring[static_cast<size_t>(j)])];
                if (std::find(done.begin(), done.end(), x) != done.end()) continue;
                done.push_back(x);
                own.clear();
                own_index.clear();
                for (int i = 0; i < n; ++i) {
                    const int c = ring[static_cast<size_t>(i)];
                    const int t = find_edge(fv[next(c)], v);
                    if ((is_open && i == 0) || t < 0 || corner_uv_[static_cast<size_t>(c)] != x ||
                        corner_uv_[static_cast<size_t>(next(t))] != x ||
                        corner_uv_[static_cast<size_t>(next(c))] != corner_uv_[static_cast<size_t>(t)])
                        continue;
                    own.push_back(all_edges[static_cast<size_t>(i)]);
                    own_index.push_back(i);
                }
                bool semi_inside = false;
                for (float e : own) semi_inside |= semi_sharp(e);
                if (!semi_inside) continue;
                own.push_back(static_cast<float>(CCS_SHARPNESS_INFINITE));  // its UV boundary edges
                own.push_back(static_cast<float>(CCS_SHARPNESS_INFINITE));
                std::vector<float> osd = all_edges;
                bool apart = false;
                for (int step = 0; step < 16 && !apart; ++step) {
                    subdivide_sharpness(osd, true);
                    subdivide_sharpness(own, true);
                    for (size_t k = 0; k < own_index.size(); ++k)
                        apart |= own[k] != osd[static_cast<size_t>(own_index[k])];
                }
                if (apart) {
                    if (chaikin_apart++ == 0) chaikin_first = x;
                    break;
                }
            }
        }
        for (int i = 0; i < n; ++i)
            if (all_sharp || sharp_at[static_cast<size_t>(i)])
                uv_sharp[static_cast<size_t>(corner_uv_[static_cast<size_t>(ring[static_cast<size_t>(i)])])] = 1;
    }
    for (int u = 0; u < U; ++u) {
        if (uv_sharp[static_cast<size_t>(u)]) uv_corners_.push_back(u);
        else if (uv_vertex_sharp[static_cast<size_t>(u)] > 0.0f) {
            uv_sharp_vertices_.push_back(u);
            uv_vertex_sharpness_.push_back(static_cast<double>(uv_vertex_sharp[static_cast<size_t>(u)]));
        }
    }

    ccs_mesh m;
    std::memset(&m, 0, sizeof m);
    m.vertex_count = U;
    m.positions = uv_pos_.data();
    m.face_count = F;
    m.face_sizes = obj.face_sizes;
    m.face_vertices = corner_uv_.data();
    m.boundary = ccs_boundary_edge_only;
    m.corner_count = static_cast<int>(uv_corners_.size());
    m.corner_vertices = uv_corners_.empty() ? nullptr : uv_corners_.data();
    m.crease_count = static_cast<int>(uv_crease_sharpness_.size());
    m.crease_vertices = uv_crease_vertices_.empty() ? nullptr : uv_crease_vertices_.data();
    m.crease_sharpness = uv_crease_sharpness_.empty() ? nullptr : uv_crease_sharpness_.data();
    m.sharp_vertex_count = static_cast<int>(uv_sharp_vertices_.size());
    m.sharp_vertices = uv_sharp_vertices_.empty() ? nullptr : uv_sharp_vertices_.data();
    m.vertex_sharpness = uv_vertex_sharpness_.empty() ? nullptr : uv_vertex_sharpness_.data();
    m.crease_method = creases ? creases->crease_method : ccs_crease_uniform;
    const ccs_scheme cc = {ccs_rule_catmull_clark, 1.0};
    size_t bound = 0;
    ccs_status st = ccs_surface_memory_bound(&m, &cc, &bound);
    if (!CCS_SUCCEEDED(st)) return fail(std::string("the UV mesh cannot be sized (") + ccs_status_string(st) + ")");
    ccs_error e;
    // As the position surface (surface_loader.cpp): the exact figure from a
    // first build in the analysis bytes, the bound as the cap.
    size_t first = ccs_surface_analysis_bytes(&m);
    if (first != 0 && first < bound) bound = first;
    for (int attempt = 0; attempt < 2; ++attempt) {
        std::free(memory_);
        memory_ = std::malloc(bound ? bound : 1);
        if (!memory_) return fail("out of memory for the UV surface");
        std::memset(&e, 0, sizeof e);
        st = ccs_surface_build(&m, &cc, memory_, bound, &surface_, &e);
        if (st != ccs_status_workspace_too_small || attempt > 0 || e.bytes_needed <= bound) break;
        bound = e.bytes_needed;
    }
    if (!CCS_SUCCEEDED(st) || !surface_) {
        std::string where;
        if (e.vertex >= 0 && e.vertex < U)
            where = " at control vertex " + std::to_string(uv_vertex_of[static_cast<size_t>(e.vertex)] + 1) +
                    (uv_vt[static_cast<size_t>(e.vertex)] >= 0
                         ? " (vt " + std::to_string(uv_vt[static_cast<size_t>(e.vertex)] + 1) + ")"
                         : std::string(" (no vt)"));
        else if (e.face >= 0 && e.face < F)
            where = " at face " + std::to_string(e.face + 1) +
                    (obj.face_lines ? " (line " + std::to_string(obj.face_lines[e.face]) + ")" : std::string());
        e.message[sizeof e.message - 1] = '\0';
        surface_ = nullptr;
        return fail(std::string("the UV mesh is not supported") + where + ": " + ccs_status_string(st) +
                    (e.message[0] ? std::string(": ") + e.message : std::string()));
    }
    if (chaikin_apart > 0) {
        const int cv = uv_vertex_of[static_cast<size_t>(chaikin_first)];
        warning = "--uv-interpolation " + std::string(uv_interpolation_name(mode)) + ": Chaikin creases at " +
                  std::to_string(chaikin_apart) + (chaikin_apart == 1 ? " seam vertex" : " seam vertices") +
                  " (first: vertex " + std::to_string(cv + 1) +
                  ") are averaged over each UV region's own edges, OpenSubdiv's over all the vertex's: the UVs "
                  "there differ from OpenSubdiv's";
    }
    if (no_vt > 0)
        warning += std::string(warning.empty() ? "" : "; ") + std::to_string(no_vt) + (no_vt == 1 ? " face has" : " faces have") +
                  " corners without vt: TEXCOORD_0 is (0,0) there, split from the neighbouring faces";
}

bool UvSurface::evaluate(const ccs_sample *samples, size_t count, double *uv, std::string &err) const
{
    if (surface_) {
        const size_t chunk = 16384;
        std::vector<double> P(3 * std::min(count, chunk));
        for (size_t first = 0; first < count; first += chunk) {
            const size_t n = std::min(chunk, count - first);
            ccs_outputs o;
            std::memset(&o, 0, sizeof o);
            o.P = P.data();
            ccs_error e;
            std::memset(&e, 0, sizeof e);
            ccs_status st = ccs_surface_evaluate(surface_, samples + first, n, &o, &e);
            if (!CCS_SUCCEEDED(st)) {
                e.message[sizeof e.message - 1] = '\0';
                err = std::string("UV surface: ") + ccs_status_string(st) + ": " + e.message;
                return false;
            }
            for (size_t i = 0; i < n; ++i) {
                uv[2 * (first + i)] = P[3 * i];
                uv[2 * (first + i) + 1] = P[3 * i + 1];
            }
        }
        return true;
    }
    // Bilinear in the face's vt over each ptex (sub-)face.
    const ccs_obj &obj = *obj_;
    auto tex = [&](int c, double *t) {
        int i = obj.face_texcoords ? obj.face_texcoords[c] : -1;
        t[0] = i < 0 ? 0.0 : obj.texcoords[2 * i];
        t[1] = i < 0 ? 0.0 : obj.texcoords[2 * i + 1];
    };
    for (size_t s = 0; s < count; ++s) {
        const ccs_sample &x = samples[s];
        if (x.face < 0 || x.face >= static_cast<int>(ptex_face_.size()) || !(x.u >= 0 && x.u <= 1) ||
            !(x.v >= 0 && x.v <= 1)) {
            err = "UV: invalid sample " + std::to_string(s);
            return false;
        }
        const int f = ptex_face_[static_cast<size_t>(x.face)], n = obj.face_sizes[f];
        const int at = face_at_[static_cast<size_t>(f)];
        double c[4][2];
        if (n == 4) {
            for (int k = 0; k < 4; ++k) tex(at + k, c[k]);
        } else {
            const int k = x.face - ptex_first_[static_cast<size_t>(f)];
            double a[2], b[2], p[2], m[2] = {0, 0};
            tex(at + k, a);
            tex(at + (k + 1) % n, b);
            tex(at + (k + n - 1) % n, p);
            for (int j = 0; j < n; ++j) {
                double t[2];
                tex(at + j, t);
                m[0] += t[0];
                m[1] += t[1];
            }
            for (int d = 0; d < 2; ++d) {
                c[0][d] = a[d];
                c[1][d] = 0.5 * (a[d] + b[d]);
                c[2][d] = m[d] / n;
                c[3][d] = 0.5 * (a[d] + p[d]);
            }
        }
        const double u = x.u, v = x.v;
        const double w00 = (1 - u) * (1 - v), w10 = u * (1 - v), w11 = u * v, w01 = (1 - u) * v;
        for (int d = 0; d < 2; ++d) uv[2 * s + d] = w00 * c[0][d] + w10 * c[1][d] + w11 * c[2][d] + w01 * c[3][d];
    }
    return true;
}

}  // namespace ccs_cli
