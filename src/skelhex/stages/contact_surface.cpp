// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/contact_surface.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <random>
#include <set>

#include "skelhex/core/assert.h"
#include "skelhex/stages/sphere_containment.h"

namespace skelhex {
namespace {

using Quad = std::array<int, 4>;

struct Layout {
    std::vector<Vec3> corners;
    std::vector<Quad> quads;
};

Vec3 any_perpendicular(const Vec3& t)
{
    const Vec3 a = t.cwiseAbs();
    const int axis = a.x() <= a.y() && a.x() <= a.z() ? 0 : (a.y() <= a.z() ? 1 : 2);
    return t.cross(Vec3::Unit(axis)).normalized();
}

// Unit normal of the plane through the origin that best fits the directions.
Vec3 best_fit_normal(const std::vector<Vec3>& dirs)
{
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    for (const Vec3& s : dirs) m += s * s.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(m);
    return solver.eigenvectors().col(0).normalized();
}

// Lunes between the poles +-axis, cut at the mid-azimuths between consecutive directions.
Layout orange(const std::vector<Vec3>& dirs, const Vec3& axis)
{
    const int n = static_cast<int>(dirs.size());
    const Vec3 ref = any_perpendicular(axis);
    const Vec3 other = axis.cross(ref);
    std::vector<std::pair<double, int>> by_azimuth;
    for (int i = 0; i < n; ++i) by_azimuth.emplace_back(std::atan2(dirs[i].dot(other), dirs[i].dot(ref)), i);
    std::sort(by_azimuth.begin(), by_azimuth.end());

    Layout layout;
    layout.corners = {axis, -axis};
    for (int k = 0; k < n; ++k) {
        const double next = k + 1 < n ? by_azimuth[k + 1].first : by_azimuth[0].first + 2 * std::numbers::pi;
        const double mid = (by_azimuth[k].first + next) / 2;
        layout.corners.push_back(std::cos(mid) * ref + std::sin(mid) * other);
    }
    layout.quads.resize(n);
    for (int k = 0; k < n; ++k) {
        const int before = 2 + (k + n - 1) % n, after = 2 + k;
        layout.quads[by_azimuth[k].second] = {before, 1, after, 0};
    }
    return layout;
}

// A cell decomposition of the sphere whose vertices are the directions, as half-edges
// (twin = h ^ 1); multi-edges and digons allowed. Every face carries the position of its dual
// contact vertex.
class SphereMap {
public:
    explicit SphereMap(const std::vector<Vec3>& dirs) : dirs_(dirs), degree_(dirs.size(), 0) {}

    // Faces counter-clockwise seen from outside; false unless they form a closed 2-manifold.
    bool add_triangles(const std::vector<std::array<int, 3>>& triangles)
    {
        std::map<std::pair<int, int>, int> edge_of;
        std::vector<bool> used;
        auto half_edge = [&](int a, int b) {
            const std::pair<int, int> key = std::minmax(a, b);
            auto [it, is_new] = edge_of.try_emplace(key, static_cast<int>(origin_.size()) / 2);
            if (is_new) {
                for (int end : {key.first, key.second}) {
                    origin_.push_back(end);
                    next_.push_back(no_index);
                    prev_.push_back(no_index);
                    face_.push_back(no_index);
                    used.push_back(false);
                }
                edge_alive_.push_back(true);
                ++degree_[a];
                ++degree_[b];
            }
            return 2 * it->second + (a == key.first ? 0 : 1);
        };
        for (const auto& t : triangles) {
            const int f = new_face(Vec3::Zero(), no_index);
            std::array<int, 3> h;
            for (int k = 0; k < 3; ++k) h[k] = half_edge(t[k], t[(k + 1) % 3]);
            for (int k = 0; k < 3; ++k) {
                if (used[h[k]]) return false;
                used[h[k]] = true;
                link(h[k], h[(k + 1) % 3]);
                face_[h[k]] = f;
            }
            face_half_[f] = h[0];
            const Vec3 normal = (dirs_[t[1]] - dirs_[t[0]]).cross(dirs_[t[2]] - dirs_[t[0]]);
            face_position_[f] = normal.normalized();
        }
        return std::all_of(used.begin(), used.end(), [](bool u) { return u; });
    }

    int n_half_edges() const { return static_cast<int>(origin_.size()); }
    int n_faces() const { return static_cast<int>(face_alive_.size()); }
    bool is_alive(int h) const { return edge_alive_[h / 2]; }
    bool face_is_alive(int f) const { return face_alive_[f]; }
    int origin(int h) const { return origin_[h]; }
    int target(int h) const { return origin_[h ^ 1]; }
    int face(int h) const { return face_[h]; }
    int degree(int v) const { return degree_[v]; }
    int n_vertices() const { return static_cast<int>(degree_.size()); }
    const Vec3& position(int f) const { return face_position_[f]; }
    void set_position(int f, const Vec3& p) { face_position_[f] = p.normalized(); }

    std::vector<int> face_loop(int f) const
    {
        std::vector<int> loop;
        int h = face_half_[f];
        do {
            loop.push_back(h);
            h = next_[h];
        } while (h != face_half_[f] && loop.size() <= origin_.size());
        return loop;
    }

    // Outgoing half-edges of v, counter-clockwise seen from outside.
    std::vector<int> rotation(int v) const
    {
        int start = no_index;
        for (int h = 0; h < n_half_edges() && start == no_index; ++h) {
            if (is_alive(h) && origin_[h] == v) start = h;
        }
        std::vector<int> around;
        if (start == no_index) return around;
        int h = start;
        do {
            around.push_back(h);
            h = prev_[h] ^ 1;
        } while (h != start && around.size() <= origin_.size());
        return around;
    }

    bool can_remove(int h) const { return is_alive(h) && face_[h] != face_[h ^ 1]; }

    // Merges the two faces of the edge of h; the merged face takes the given dual position.
    void remove_edge(int h, const Vec3& merged_position)
    {
        SKH_ASSERT(can_remove(h));
        const int t = h ^ 1;
        const int a = face_[h], b = face_[t];
        const int ph = prev_[h], nh = next_[h], pt = prev_[t], nt = next_[t];
        link(ph, nt);
        link(pt, nh);
        face_half_[a] = ph;
        for (int x : face_loop(a)) face_[x] = a;
        face_alive_[b] = false;
        edge_alive_[h / 2] = false;
        --degree_[origin_[h]];
        --degree_[origin_[t]];
        set_position(a, merged_position);
    }

    // Splits the face of ha and hb (same face, distinct origins) by a chord between their origins.
    void add_chord(int ha, int hb)
    {
        SKH_ASSERT(face_[ha] == face_[hb] && origin_[ha] != origin_[hb]);
        const int f = face_[ha];
        const Vec3 old_position = face_position_[f];
        const int pa = prev_[ha], pb = prev_[hb];
        const int x = new_edge(origin_[ha], origin_[hb]), y = x ^ 1;
        link(pa, x);
        link(x, hb);
        link(pb, y);
        link(y, ha);
        face_half_[f] = x;
        for (int h : face_loop(f)) face_[h] = f;
        const int g = new_face(old_position, y);
        for (int h : face_loop(g)) face_[h] = g;
        // A chord between neighbours makes a digon on the old edge: its contact vertex goes on
        // the dual edge, between the faces on both sides of the old edge.
        const int old_edge = next_[ha] == y ? ha : (next_[hb] == x ? hb : no_index);
        if (old_edge != no_index) {
            set_position(face_[old_edge], old_position + face_position_[face_[old_edge ^ 1]]);
            return;
        }
        for (int part : {f, g}) set_position(part, old_position + 0.3 * (barycentre(part) - old_position));
    }

    // Doubles the edge of h with a digon on the side of h's face.
    void add_parallel(int h)
    {
        const int a = face_[h], b = face_[h ^ 1];
        const int ph = prev_[h], nh = next_[h];
        const int x = new_edge(origin_[h], target(h)), y = x ^ 1;
        link(ph, x);
        link(x, nh);
        link(h, y);
        link(y, h);
        face_[x] = a;
        face_half_[a] = x;
        const Vec3 sum = face_position_[a] + face_position_[b];
        const int d = new_face(sum.norm() > 1e-9 ? sum : Vec3(dirs_[origin_[h]] + dirs_[target(h)]), h);
        face_[h] = face_[y] = d;
    }

private:
    void link(int a, int b)
    {
        next_[a] = b;
        prev_[b] = a;
    }

    int new_face(const Vec3& position, int half)
    {
        face_position_.push_back(position.norm() > 0 ? Vec3(position.normalized()) : position);
        face_half_.push_back(half);
        face_alive_.push_back(true);
        return static_cast<int>(face_alive_.size()) - 1;
    }

    int new_edge(int from, int to)
    {
        const int x = n_half_edges();
        for (int end : {from, to}) {
            origin_.push_back(end);
            next_.push_back(no_index);
            prev_.push_back(no_index);
            face_.push_back(no_index);
            ++degree_[end];
        }
        edge_alive_.push_back(true);
        return x;
    }

    Vec3 barycentre(int f) const
    {
        Vec3 sum = Vec3::Zero();
        for (int h : face_loop(f)) sum += dirs_[origin_[h]];
        return sum.norm() > 1e-12 ? Vec3(sum.normalized()) : face_position_[f];
    }

    const std::vector<Vec3>& dirs_;
    std::vector<int> origin_, next_, prev_, face_;
    std::vector<bool> edge_alive_;
    std::vector<int> face_half_;
    std::vector<bool> face_alive_;
    std::vector<Vec3> face_position_;
    std::vector<int> degree_;
};

// Convex hull of points on the unit sphere in general position, faces wound outward.
std::vector<std::array<int, 3>> convex_hull(const std::vector<Vec3>& p)
{
    const int n = static_cast<int>(p.size());
    std::vector<std::array<int, 3>> faces;
    for (int i = 0; i < n; ++i) {
        for (int j = i + 1; j < n; ++j) {
            for (int k = j + 1; k < n; ++k) {
                const Vec3 normal = (p[j] - p[i]).cross(p[k] - p[i]);
                int above = 0, below = 0;
                for (int l = 0; l < n; ++l) {
                    if (l == i || l == j || l == k) continue;
                    const double d = normal.dot(p[l] - p[i]);
                    above += d > 0;
                    below += d < 0;
                }
                if (above == 0) faces.push_back({i, j, k});
                if (below == 0) faces.push_back({i, k, j});
            }
        }
    }
    return faces;
}

class Normaliser {
public:
    Normaliser(SphereMap& map, const std::vector<Vec3>& dirs, std::mt19937_64& random, double jitter)
        : map_(map), dirs_(dirs), random_(random), jitter_(jitter)
    {
    }

    // Removes edges until no vertex has degree above 4, shortest dual edge first.
    void reduce_excess()
    {
        for (;;) {
            int best = no_index;
            std::pair<int, double> best_key{std::numeric_limits<int>::max(), 0};
            for (int h = 0; h < map_.n_half_edges(); h += 2) {
                if (!map_.can_remove(h)) continue;
                const int high = std::max(map_.degree(map_.origin(h)), map_.degree(map_.target(h)));
                const int low = std::min(map_.degree(map_.origin(h)), map_.degree(map_.target(h)));
                if (high <= 4 || low < 3) continue;
                const int category = low > 4 ? 0 : (low == 4 ? 1 : 2);
                const double length = noisy(1 - map_.position(map_.face(h)).dot(map_.position(map_.face(h ^ 1))));
                if (std::pair(category, length) < best_key) {
                    best_key = {category, length};
                    best = h;
                }
            }
            if (best == no_index) return;
            map_.remove_edge(best, map_.position(map_.face(best)) + map_.position(map_.face(best ^ 1)));
        }
    }

    // Raises every vertex to degree 4 by chords and alternating paths; false when stuck.
    bool fill_deficit()
    {
        for (int guard = 0; guard < 16 * map_.n_vertices(); ++guard) {
            int deficient = no_index;
            for (int v = 0; v < map_.n_vertices() && deficient == no_index; ++v) {
                if (map_.degree(v) < 4) deficient = v;
            }
            if (deficient == no_index) return true;
            if (!add_best_chord() && !add_alternating_path(deficient)) return false;
        }
        return false;
    }

private:
    double noisy(double score) { return score * (1 + jitter_ * std::uniform_real_distribution<double>(0, 1)(random_)); }

    bool add_best_chord()
    {
        std::pair<int, int> best{no_index, no_index};
        double best_score = std::numeric_limits<double>::infinity();
        for (int f = 0; f < map_.n_faces(); ++f) {
            if (!map_.face_is_alive(f)) continue;
            const std::vector<int> loop = map_.face_loop(f);
            for (size_t a = 0; a < loop.size(); ++a) {
                for (size_t b = a + 1; b < loop.size(); ++b) {
                    const int u = map_.origin(loop[a]), w = map_.origin(loop[b]);
                    if (u == w || map_.degree(u) >= 4 || map_.degree(w) >= 4) continue;
                    const double score = noisy(2 - dirs_[u].dot(dirs_[w]));
                    if (score < best_score) {
                        best_score = score;
                        best = {loop[a], loop[b]};
                    }
                }
            }
        }
        if (best.first == no_index) return false;
        map_.add_chord(best.first, best.second);
        return true;
    }

    // Shortest odd walk from v to a deficient vertex; doubles its even edges and removes its odd
    // ones, which raises only the two ends.
    bool add_alternating_path(int v)
    {
        const int n = map_.n_vertices();
        std::vector<int> parent(2 * n, no_index);  // state 2 * vertex + parity -> half-edge in
        std::vector<bool> seen(2 * n, false);
        std::deque<int> queue{2 * v};
        seen[2 * v] = true;
        std::vector<std::vector<int>> outgoing(n);
        for (int h = 0; h < map_.n_half_edges(); ++h) {
            if (map_.is_alive(h)) outgoing[map_.origin(h)].push_back(h);
        }
        for (auto& list : outgoing) std::shuffle(list.begin(), list.end(), random_);
        int found = no_index;
        while (!queue.empty() && found == no_index) {
            const int state = queue.front();
            queue.pop_front();
            for (int h : outgoing[state / 2]) {
                const int next = 2 * map_.target(h) + (1 - state % 2);
                if (seen[next]) continue;
                seen[next] = true;
                parent[next] = h;
                const int w = next / 2;
                if (next % 2 == 1 && map_.degree(w) < 4 && (w != v || map_.degree(v) <= 2)) {
                    found = next;
                    break;
                }
                queue.push_back(next);
            }
        }
        if (found == no_index) return false;
        std::vector<int> walk;
        for (int state = found; state != 2 * v || walk.empty();) {
            const int h = parent[state];
            walk.push_back(h);
            state = 2 * map_.origin(h) + (1 - state % 2);
            if (walk.size() > 2 * static_cast<size_t>(n)) return false;
        }
        std::reverse(walk.begin(), walk.end());
        for (size_t k = 0; k < walk.size(); k += 2) map_.add_parallel(walk[k]);
        for (size_t k = 1; k < walk.size(); k += 2) {
            if (!map_.can_remove(walk[k])) return false;
            map_.remove_edge(walk[k], map_.position(map_.face(walk[k])) + map_.position(map_.face(walk[k] ^ 1)));
        }
        return true;
    }

    SphereMap& map_;
    const std::vector<Vec3>& dirs_;
    std::mt19937_64& random_;
    double jitter_;
};

// Contact vertices at the faces of the map, one quad per vertex; nothing unless every vertex
// has four distinct faces around it.
std::optional<Layout> dual(const SphereMap& map)
{
    Layout layout;
    std::vector<int> corner_of_face(map.n_faces(), no_index);
    for (int f = 0; f < map.n_faces(); ++f) {
        if (!map.face_is_alive(f)) continue;
        corner_of_face[f] = static_cast<int>(layout.corners.size());
        layout.corners.push_back(map.position(f));
    }
    for (int v = 0; v < map.n_vertices(); ++v) {
        const std::vector<int> around = map.rotation(v);
        if (around.size() != 4) return std::nullopt;
        Quad quad;
        for (int k = 0; k < 4; ++k) quad[k] = corner_of_face[map.face(around[k])];
        for (int a = 0; a < 4; ++a) {
            for (int b = a + 1; b < 4; ++b) {
                if (quad[a] == quad[b]) return std::nullopt;
            }
        }
        layout.quads.push_back(quad);
    }
    std::set<std::pair<int, int>> sides;
    for (const Quad& q : layout.quads) {
        for (int k = 0; k < 4; ++k) {
            if (!sides.emplace(q[k], q[(k + 1) % 4]).second) return std::nullopt;
        }
    }
    return layout;
}

// Hull, valence 4 and dual (docs/design.md, contact surface steps 2-4) with one tie-breaking seed.
// The hull faces facing the origin (all directions in an open hemisphere) are merged into one back
// face only when asked: their own outward normals are the exact spherical Voronoi vertices and
// contain as well, and the two variants fail on different junctions (random sets: 0.5 % with the
// merge, 0.17 % without, 0.06 % alternating).
std::optional<Layout> hull_dual(const std::vector<Vec3>& dirs, std::mt19937_64& random, double jitter, bool merge_back_faces)
{
    std::normal_distribution<double> gauss;
    std::vector<Vec3> perturbed;
    for (const Vec3& s : dirs) perturbed.push_back((s + 1e-7 * Vec3(gauss(random), gauss(random), gauss(random))).normalized());
    const std::vector<std::array<int, 3>> triangles = convex_hull(perturbed);
    if (static_cast<int>(triangles.size()) != 2 * static_cast<int>(dirs.size()) - 4) return std::nullopt;

    SphereMap map(dirs);
    if (!map.add_triangles(triangles)) return std::nullopt;

    std::vector<bool> is_back(map.n_faces());
    for (int f = 0; f < map.n_faces(); ++f) {
        is_back[f] = merge_back_faces && map.position(f).dot(dirs[triangles[f][0]]) <= 0;
    }
    Vec3 sum = Vec3::Zero();
    for (const Vec3& s : dirs) sum += s;
    const Vec3 back_position = sum.norm() > 1e-9 ? Vec3(-sum.normalized()) : Vec3::UnitZ();
    for (bool merged = true; merged;) {
        merged = false;
        for (int h = 0; h < map.n_half_edges(); h += 2) {
            if (map.can_remove(h) && is_back[map.face(h)] && is_back[map.face(h ^ 1)]) {
                map.remove_edge(h, back_position);
                merged = true;
            }
        }
    }
    for (int f = 0; f < map.n_faces(); ++f) {
        if (map.face_is_alive(f) && is_back[f]) map.set_position(f, back_position);
    }
    for (int v = 0; v < map.n_vertices(); ++v) {
        if (map.degree(v) < 2) return std::nullopt;
    }

    Normaliser normaliser(map, dirs, random, jitter);
    normaliser.reduce_excess();
    if (!normaliser.fill_deficit()) return std::nullopt;
    return dual(map);
}

ContactSurface finish(Layout layout, const std::vector<Vec3>& dirs, bool is_orange, const ContactSurfaceOptions& options)
{
    relax_containment(layout.corners, layout.quads, dirs,
                      quad_neighbours(static_cast<int>(layout.corners.size()), layout.quads),
                      std::vector<bool>(layout.corners.size(), true),
                      {.margin = options.margin, .max_iterations = options.max_iterations, .patience = 500});
    ContactSurface surface;
    surface.containment = containment(layout.corners, layout.quads, dirs);
    surface.corners = std::move(layout.corners);
    surface.quads = std::move(layout.quads);
    surface.is_orange = is_orange;
    return surface;
}

}  // namespace

ContactSurface build_contact_surface(const std::vector<Vec3>& directions, const ContactSurfaceOptions& options)
{
    SKH_ASSERT(directions.size() >= 3);
    constexpr double great_circle_tolerance = 0.15;
    const Vec3 normal = best_fit_normal(directions);
    double off_plane = 0;
    for (const Vec3& s : directions) off_plane = std::max(off_plane, std::abs(s.dot(normal)));

    ContactSurface best;
    best.containment = -std::numeric_limits<double>::infinity();
    if (directions.size() == 3 || off_plane < great_circle_tolerance) {
        best = finish(orange(directions, normal), directions, true, options);
        if (best.contains_all() || directions.size() == 3) return best;
    }
    for (int attempt = 0; attempt < options.n_attempts; ++attempt) {
        std::mt19937_64 random(options.seed + 7919 * static_cast<std::uint64_t>(attempt));
        // Attempts alternate between keeping and merging the back faces, then add jitter.
        std::optional<Layout> layout = hull_dual(directions, random, attempt < 2 ? 0.0 : 0.3, attempt % 2 == 1);
        if (!layout) continue;
        ContactSurface surface = finish(std::move(*layout), directions, false, options);
        if (surface.containment > best.containment) best = std::move(surface);
        if (best.containment > options.good_enough) break;
    }
    return best;
}

}  // namespace skelhex
