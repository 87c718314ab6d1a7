// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "skelhex/stages/build_tubular_structure.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <limits>
#include <numbers>
#include <numeric>
#include <optional>

#include "skelhex/core/assert.h"
#include "skelhex/core/error.h"
#include "skelhex/stages/build_junction_block.h"
#include "skelhex/stages/contact_surface.h"
#include "skelhex/stages/refine_structure.h"
#include "skelhex/stages/terminal_cubes.h"

namespace skelhex {
namespace {

constexpr double quarter_turn = std::numbers::pi / 2;

// Angle in (-pi, pi].
double wrap(double angle)
{
    angle = std::fmod(angle + std::numbers::pi, 2 * std::numbers::pi);
    if (angle < 0) angle += 2 * std::numbers::pi;
    return angle - std::numbers::pi;
}

Vec3 rotate(const Vec3& r, const Vec3& axis, double angle)
{
    return std::cos(angle) * r + std::sin(angle) * axis.cross(r);
}

Vec3 any_perpendicular(const Vec3& t)
{
    const int axis = t.cwiseAbs().minCoeff() == std::abs(t.x()) ? 0 : (t.cwiseAbs().minCoeff() == std::abs(t.y()) ? 1 : 2);
    return t.cross(Vec3::Unit(axis)).normalized();
}

Vec3 perpendicular_part(const Vec3& v, const Vec3& t) { return v - v.dot(t) * t; }

// Signed angle of v about the axis t, measured from the reference direction r (both ⟂ t).
double azimuth(const Vec3& v, const Vec3& r, const Vec3& t)
{
    const Vec3 w = perpendicular_part(v, t);
    return std::atan2(r.cross(w).dot(t), r.dot(w));
}

// Where an arc meets a junction block: the block quad, wound outward from the junction.
using Quad = std::array<int, 4>;

struct ArcEnds {
    std::optional<Quad> start;
    std::optional<Quad> end;
    bool start_is_cone = false;  // the end quad stands for a contact quad coned to the centre
    bool end_is_cone = false;
};

// A junction built on its contact surface (docs/design.md): the arcs' cones meet at its centre.
struct ContactJunction {
    int node;
    double radius;  // of the sphere holding the contact vertices
    ContactSurface surface;
};

// An arc end on a contact junction. Until the structure is refined, the tube ends on temporary
// points at the contact-edge midpoints of its quad; refined, that end face is a 3 x 3 grid
// whose corners are these midpoints, whose side midpoints are the contact vertices and whose
// centre is the junction centre.
struct ContactEnd {
    int junction;  // into the contact junctions
    int quad;      // of the junction's contact surface
    int arc;
    bool is_start;
    Quad temporary;      // temporary[k] stands for the midpoint of contact edge (q[k], q[k + 1])
    int hex = no_index;  // the coarse tube hex that holds this end
};

class Builder {
public:
    Builder(const Skeleton& skeleton, const TubularStructureOptions& options)
        : s_(skeleton), options_(options), valence_(skeleton_valences(skeleton))
    {
        result_.arcs = skeleton_arcs(skeleton);
        ends_.resize(result_.arcs.size());
    }

    TubularStructure build()
    {
        for (int v = 0; v < static_cast<int>(s_.points.size()); ++v) {
            if (valence_[v] >= 3) add_junction(v);
        }
        for (int a = 0; a < static_cast<int>(result_.arcs.size()); ++a) add_tube(a);
        return std::move(result_);
    }

    const std::vector<ContactJunction>& contact_junctions() const { return contact_junctions_; }
    const std::vector<ContactEnd>& contact_ends() const { return contact_ends_; }

private:
    int add_point(const Vec3& p, const Vec3& origin)
    {
        result_.mesh.points.push_back(p);
        result_.point_origin.push_back(origin);
        return static_cast<int>(result_.mesh.points.size()) - 1;
    }

    void add_hex(const std::array<int, 8>& hex, const HexLabel& label)
    {
        result_.mesh.hexes.push_back(hex);
        result_.labels.push_back(label);
    }

    struct End {
        int arc;
        bool is_start;
    };

    // The block by default; the contact surface when the block misses an arc and the surface
    // does not, or when forced (unless the surface cannot even tile the sphere).
    void add_junction(int v)
    {
        std::vector<End> incident;
        std::vector<Vec3> directions;
        for (int a = 0; a < static_cast<int>(result_.arcs.size()); ++a) {
            const auto& nodes = result_.arcs[a].nodes;
            if (nodes.front() == v) {
                incident.push_back({a, true});
                directions.push_back((s_.points[nodes[1]] - s_.points[v]).normalized());
            }
            if (nodes.back() == v) {
                incident.push_back({a, false});
                directions.push_back((s_.points[nodes[nodes.size() - 2]] - s_.points[v]).normalized());
            }
        }
        ++result_.stats.n_junctions;
        const double radius = options_.block_scale * s_.radii[v];
        std::optional<JunctionBlock> block;
        if (!options_.force_contact_surface) {
            block = build_junction_block(s_.points[v], radius, directions);
            if (block->is_valid()) return add_block(v, *block, incident);
        }
        ContactSurface surface = build_contact_surface(directions);
        const bool tiles = surface.quads.size() == directions.size();
        if (tiles && (surface.contains_all() || options_.force_contact_surface)) {
            result_.stats.n_uncontained_junctions += !surface.contains_all();
            return add_contact_junction(v, radius, std::move(surface), incident);
        }
        if (!block) block = build_junction_block(s_.points[v], radius, directions);
        result_.stats.n_uncontained_junctions += block->containment <= 0;
        add_block(v, *block, incident);
    }

    void add_block(int v, const JunctionBlock& block, const std::vector<End>& incident)
    {
        std::vector<int> global(block.points.size());
        for (size_t i = 0; i < block.points.size(); ++i) global[i] = add_point(block.points[i], s_.points[v]);
        for (const auto& hex : block.hexes) {
            std::array<int, 8> g;
            for (int i = 0; i < 8; ++i) g[i] = global[hex[i]];
            add_hex(g, {.block = v});
        }
        for (size_t i = 0; i < incident.size(); ++i) {
            Quad quad;
            for (int k = 0; k < 4; ++k) quad[k] = global[block.arc_quads[i][k]];
            (incident[i].is_start ? ends_[incident[i].arc].start : ends_[incident[i].arc].end) = quad;
        }
        auto& stats = result_.stats;
        stats.n_block_hexes += static_cast<int>(block.hexes.size());
        stats.n_refined_blocks += block.hexes.size() > 1;
    }

    void add_contact_junction(int v, double radius, ContactSurface surface, const std::vector<End>& incident)
    {
        const int junction = static_cast<int>(contact_junctions_.size());
        for (size_t i = 0; i < incident.size(); ++i) {
            const Quad& q = surface.quads[i];
            ContactEnd end{junction, static_cast<int>(i), incident[i].arc, incident[i].is_start, {}};
            for (int k = 0; k < 4; ++k) {
                const Vec3 mid = (surface.corners[q[k]] + surface.corners[q[(k + 1) % 4]]).normalized();
                end.temporary[k] = add_point(s_.points[v] + radius * mid, s_.points[v]);
            }
            (end.is_start ? ends_[end.arc].start : ends_[end.arc].end) = end.temporary;
            (end.is_start ? ends_[end.arc].start_is_cone : ends_[end.arc].end_is_cone) = true;
            contact_ends_.push_back(end);
        }
        contact_junctions_.push_back({v, radius, std::move(surface)});
        ++result_.stats.n_fallback_junctions;
    }

    void add_tube(int a)
    {
        const auto& nodes = result_.arcs[a].nodes;
        const int m = static_cast<int>(nodes.size()) - 1;
        SKH_ASSERT(m >= 1);
        const bool is_ring = nodes.front() == nodes.back() && valence_[nodes.front()] == 2;
        const std::optional<Quad>& start_quad = ends_[a].start;
        const std::optional<Quad>& end_quad = ends_[a].end;
        auto p = [&](int k) -> const Vec3& { return s_.points[nodes[k]]; };
        auto r = [&](int k) { return s_.radii[nodes[k]]; };

        std::vector<double> length(m + 1, 0);
        for (int k = 1; k <= m; ++k) length[k] = length[k - 1] + (p(k) - p(k - 1)).norm();
        std::vector<Vec3> tangent(m + 1);
        for (int k = 0; k <= m; ++k) {
            const Vec3 back = k > 0 ? Vec3((p(k) - p(k - 1)).normalized())
                                    : (is_ring ? Vec3((p(m) - p(m - 1)).normalized()) : Vec3::Zero());
            const Vec3 ahead = k < m ? Vec3((p(k + 1) - p(k)).normalized())
                                     : (is_ring ? Vec3((p(1) - p(0)).normalized()) : Vec3::Zero());
            tangent[k] = (back + ahead).normalized();
        }

        // Rotation-minimising frame by double reflection (Wang et al. 2008).
        std::vector<Vec3> frame(m + 1);
        frame[0] = start_quad ? perpendicular_part(point(start_quad->at(0)) - p(0), tangent[0]).normalized()
                              : any_perpendicular(tangent[0]);
        for (int k = 1; k <= m; ++k) {
            const Vec3 v1 = p(k) - p(k - 1);
            const double c1 = v1.squaredNorm();
            const Vec3 rl = frame[k - 1] - (2 / c1) * v1.dot(frame[k - 1]) * v1;
            const Vec3 tl = tangent[k - 1] - (2 / c1) * v1.dot(tangent[k - 1]) * v1;
            const Vec3 v2 = tangent[k] - tl;
            const double c2 = v2.squaredNorm();
            const Vec3 rk = c2 < 1e-20 ? rl : Vec3(rl - (2 / c2) * v2.dot(rl) * v2);
            frame[k] = perpendicular_part(rk, tangent[k]).normalized();
        }

        // The far end: the cyclic shift of its 4 corners closest to the transported frame.
        std::array<Vec3, 4> target;  // corner directions at the far end, increasing azimuth
        bool has_target = false;
        std::array<int, 4> end_ids{};
        if (end_quad) {
            for (int j = 0; j < 4; ++j) end_ids[j] = end_quad->at((4 - j) % 4);
            for (int j = 0; j < 4; ++j) target[j] = point(end_ids[j]) - p(m);
            has_target = true;
        } else if (is_ring) {
            for (int j = 0; j < 4; ++j) target[j] = rotate(frame[0], tangent[0], j * quarter_turn);
            has_target = true;
        }
        int shift = 0;
        double twist = 0;
        if (has_target) {
            double best = std::numeric_limits<double>::infinity();
            for (int k = 0; k < 4; ++k) {
                const double alpha = azimuth(target[k], frame[m], tangent[m]);
                if (std::abs(alpha) < best - 1e-12) {
                    best = std::abs(alpha);
                    shift = k;
                    twist = alpha;
                }
            }
            for (int k = 0; k <= m; ++k) frame[k] = rotate(frame[k], tangent[k], twist * length[k] / length[m]);
            result_.stats.max_twist_deg = std::max(result_.stats.max_twist_deg, std::abs(twist) * 180 / std::numbers::pi);
        }

        // Section shapes of the two ends, as azimuth offsets and radial factors per corner, and
        // for a coned end the slope of the cone through each corner: the sections near a coned
        // junction stay inside the cone over its contact quad, else the cone hexes fold.
        constexpr double unlimited = std::numeric_limits<double>::infinity();
        struct Shape {
            std::array<double, 4> azimuth_offset{};
            std::array<double, 4> radial{1, 1, 1, 1};
            std::array<double, 4> cone_slope{unlimited, unlimited, unlimited, unlimited};
        };
        auto shape_of = [&](const std::array<Vec3, 4>& corners, int k, bool is_cone) {
            Shape shape;
            std::array<double, 4> sine;
            // Unwrapped: a skewed contact quad seen from its arc can put three corners within a
            // quarter turn, where wrapping the offsets would fold the section.
            double unwrapped = wrap(azimuth(corners[0], frame[k], tangent[k]));
            for (int j = 0; j < 4; ++j) {
                if (j > 0) {
                    const double step = azimuth(corners[j], frame[k], tangent[k]) - azimuth(corners[j - 1], frame[k], tangent[k]);
                    unwrapped += wrap(step - std::numbers::pi) + std::numbers::pi;
                }
                shape.azimuth_offset[j] = unwrapped - j * quarter_turn;
                sine[j] = corners[j].normalized().cross(tangent[k]).norm();
                const double cosine = corners[j].normalized().dot(k == 0 ? tangent[k] : Vec3(-tangent[k]));
                if (is_cone && cosine > 0.1) shape.cone_slope[j] = sine[j] / cosine;
            }
            const double largest = *std::max_element(sine.begin(), sine.end());
            for (int j = 0; j < 4; ++j) shape.radial[j] = sine[j] / largest;
            return shape;
        };
        Shape start_shape, end_shape;
        if (start_quad) {
            std::array<Vec3, 4> corners;
            for (int j = 0; j < 4; ++j) corners[j] = point(start_quad->at(j)) - p(0);
            start_shape = shape_of(corners, 0, ends_[a].start_is_cone);
        }
        if (end_quad) {
            std::array<Vec3, 4> corners;
            for (int j = 0; j < 4; ++j) corners[j] = point(end_ids[(shift + j) % 4]) - p(m);
            end_shape = shape_of(corners, m, ends_[a].end_is_cone);
        }
        const double blend_length = std::min(length[m] / 2, 2.5 * std::max(r(0), r(m)));
        constexpr double cone_fill = 0.75;  // fraction of the cone a section next to it may fill

        auto section = [&](int k) {
            double w0 = 1, w1 = 1;
            if (start_quad && m > 1) w0 = std::min(1.0, (length[k] - length[1]) / blend_length);
            if (end_quad && m > 1) w1 = std::min(1.0, (length[m - 1] - length[k]) / blend_length);
            // On an arc shorter than two blends a section takes both ends' shapes, and the
            // radial factors of two skewed end quads can add up to a corner on or past the axis
            // (a section inside out): there, the two shapes are mixed convexly instead.
            auto radial = [&](int j) {
                return 1 + (1 - w0) * (start_shape.radial[j] - 1) + (1 - w1) * (end_shape.radial[j] - 1);
            };
            if (radial(0) <= 0 || radial(1) <= 0 || radial(2) <= 0 || radial(3) <= 0) {
                const double sum = (1 - w0) + (1 - w1);
                w0 = 1 - (1 - w0) / sum;
                w1 = 1 - (1 - w1) / sum;
            }
            std::array<double, 4> angle, rho;
            double shrink = 1;  // the same for all corners, to keep the shape
            for (int j = 0; j < 4; ++j) {
                angle[j] = j * quarter_turn + (1 - w0) * start_shape.azimuth_offset[j] +
                           (1 - w1) * end_shape.azimuth_offset[j];
                rho[j] = options_.section_scale * r(k) * radial(j);
                const double in_cone = cone_fill * std::min(length[k] * start_shape.cone_slope[j],
                                                            (length[m] - length[k]) * end_shape.cone_slope[j]);
                shrink = std::min(shrink, in_cone / rho[j]);
            }
            Quad ids;
            for (int j = 0; j < 4; ++j) ids[j] = add_point(p(k) + shrink * rho[j] * rotate(frame[k], tangent[k], angle[j]), p(k));
            return ids;
        };

        std::vector<Quad> sections(m + 1);
        sections[0] = start_quad ? *start_quad : section(0);
        for (int k = 1; k < m; ++k) sections[k] = section(k);
        if (end_quad) {
            for (int j = 0; j < 4; ++j) sections[m][j] = end_ids[(shift + j) % 4];
        } else if (is_ring) {
            for (int j = 0; j < 4; ++j) sections[m][j] = sections[0][(shift + j) % 4];
        } else {
            sections[m] = section(m);
        }
        const int first_hex = static_cast<int>(result_.mesh.hexes.size());
        for (ContactEnd& end : contact_ends_) {
            if (end.arc == a) end.hex = end.is_start ? first_hex : first_hex + m - 1;
        }
        for (int k = 0; k < m; ++k) {
            const Quad& b = sections[k];
            const Quad& t = sections[k + 1];
            add_hex({b[0], b[1], b[2], b[3], t[0], t[1], t[2], t[3]}, {.arc = a, .slab = k});
            ++result_.stats.n_tube_hexes;
        }
    }

    const Vec3& point(int id) const { return result_.mesh.points[id]; }

    const Skeleton& s_;
    const TubularStructureOptions& options_;
    std::vector<int> valence_;
    std::vector<ArcEnds> ends_;
    std::vector<ContactJunction> contact_junctions_;
    std::vector<ContactEnd> contact_ends_;
    TubularStructure result_;
};

// VTK corner i of the reference hex at parametric position (u, v, w) in {0, 1}^3.
constexpr std::array<std::array<int, 3>, 8> corner_uvw = {
    {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};

// The points of a coarse hex after one refinement: cell i + 3 j + 9 k at parametric position
// (i, j, k) / 2.
std::array<int, 27> refined_grid(const HexMesh& refined, int coarse_hex)
{
    std::array<int, 27> grid;
    for (int child = 0; child < 8; ++child) {
        const int a = child & 1, b = (child >> 1) & 1, c = (child >> 2) & 1;
        const auto& hex = refined.hexes[8 * coarse_hex + child];
        for (int corner = 0; corner < 8; ++corner) {
            const auto& [u, v, w] = corner_uvw[corner];
            grid[(a + u) + 3 * (b + v) + 9 * (c + w)] = hex[corner];
        }
    }
    return grid;
}

// Its bottom (k = 0) or top (k = 2) face, cell i + 3 j.
std::array<int, 9> refined_face(const HexMesh& refined, int coarse_hex, bool top)
{
    const std::array<int, 27> grid = refined_grid(refined, coarse_hex);
    std::array<int, 9> face;
    for (int cell = 0; cell < 9; ++cell) face[cell] = grid[cell + (top ? 18 : 0)];
    return face;
}

void remove_unused_points(TubularStructure& t)
{
    std::vector<int> new_id(t.mesh.points.size(), no_index);
    for (const auto& hex : t.mesh.hexes) {
        for (int id : hex) new_id[id] = 0;
    }
    std::vector<Vec3> points, origins;
    for (size_t id = 0; id < new_id.size(); ++id) {
        if (new_id[id] == no_index) continue;
        new_id[id] = static_cast<int>(points.size());
        points.push_back(t.mesh.points[id]);
        origins.push_back(t.point_origin[id]);
    }
    for (auto& hex : t.mesh.hexes) {
        for (int& id : hex) id = new_id[id];
    }
    t.mesh.points = std::move(points);
    t.point_origin = std::move(origins);
}

// Refines the structure once and glues the tube ends of every contact junction onto its cones:
// the end face's corners become the contact-edge midpoints, its side midpoints the contact
// vertices and its centre the junction centre. The hexes of those faces belong to the junction.
TubularStructure glue_contact_junctions(const TubularStructure& coarse,
                                        const Skeleton& skeleton,
                                        const std::vector<ContactJunction>& junctions,
                                        const std::vector<ContactEnd>& ends)
{
    TubularStructure fine = refine_structure(coarse, 1);
    std::vector<int> replacement(fine.mesh.points.size());
    std::iota(replacement.begin(), replacement.end(), 0);
    auto add_point = [&](const Vec3& p, const Vec3& origin) {
        fine.mesh.points.push_back(p);
        fine.point_origin.push_back(origin);
        return static_cast<int>(fine.mesh.points.size()) - 1;
    };
    std::vector<int> centre_id;
    std::vector<std::vector<int>> corner_ids(junctions.size());
    std::vector<std::map<std::pair<int, int>, int>> mid_ids(junctions.size());
    for (size_t j = 0; j < junctions.size(); ++j) {
        const Vec3& p = skeleton.points[junctions[j].node];
        centre_id.push_back(add_point(p, p));
        for (const Vec3& c : junctions[j].surface.corners) corner_ids[j].push_back(add_point(p + junctions[j].radius * c, p));
    }
    auto mid_id = [&](int j, int a, int b) {
        const auto [it, is_new] = mid_ids[j].try_emplace(std::minmax(a, b), no_index);
        if (is_new) {
            const Vec3& p = skeleton.points[junctions[j].node];
            const auto& c = junctions[j].surface.corners;
            it->second = add_point(p + junctions[j].radius * (c[a] + c[b]).normalized(), p);
        }
        return it->second;
    };
    constexpr std::array<int, 4> corner_cells{0, 2, 8, 6}, side_cells{1, 5, 7, 3};
    for (const ContactEnd& end : ends) {
        const Quad& q = junctions[end.junction].surface.quads[end.quad];
        const std::array<int, 9> grid = refined_face(fine.mesh, end.hex, !end.is_start);
        auto slot = [&](int id) {
            const auto it = std::find(end.temporary.begin(), end.temporary.end(), id);
            SKH_ASSERT(it != end.temporary.end());
            return static_cast<int>(it - end.temporary.begin());
        };
        for (int side = 0; side < 4; ++side) {
            const int ka = slot(grid[corner_cells[side]]), kb = slot(grid[corner_cells[(side + 1) % 4]]);
            SKH_ASSERT((ka + 1) % 4 == kb || (kb + 1) % 4 == ka);
            const int shared = (ka + 1) % 4 == kb ? kb : ka;  // temporary points ka, kb share contact vertex q[shared]
            replacement[grid[corner_cells[side]]] = mid_id(end.junction, q[ka], q[(ka + 1) % 4]);
            replacement[grid[side_cells[side]]] = corner_ids[end.junction][q[shared]];
        }
        replacement[grid[4]] = centre_id[end.junction];
        for (int child = 0; child < 8; ++child) {
            if (((child >> 2) & 1) == static_cast<int>(!end.is_start)) {
                fine.labels[8 * end.hex + child].block = junctions[end.junction].node;
            }
        }
    }
    for (auto& hex : fine.mesh.hexes) {
        for (int& id : hex) {
            if (id < static_cast<int>(replacement.size())) id = replacement[id];
        }
    }
    // Shape the glued hexes after the cone rather than the temporary points. The far face, when
    // it is the section of a tube node (corners kept), becomes a similar image of the cone face
    // seen along the arc direction s, centre on the axis; the middle section is the cone face
    // pushed along s onto a plane across s between the two. Then every corner of the cone hexes
    // has the sign of det(c_j, c_j+1, s) > 0, the containment of the arc, and the hexes above
    // are tapered prisms between nearly parallel faces.
    for (const ContactEnd& end : ends) {
        const std::array<int, 27> grid = refined_grid(fine.mesh, end.hex);
        const auto& nodes = fine.arcs[end.arc].nodes;
        const int junction = end.is_start ? nodes.front() : nodes.back();
        const int next = end.is_start ? nodes[1] : nodes[nodes.size() - 2];
        const Vec3 arc_direction = (skeleton.points[next] - skeleton.points[junction]).normalized();
        auto cone = [&](int cell) { return grid[end.is_start ? cell : cell + 18]; };
        auto far = [&](int cell) { return grid[end.is_start ? cell + 18 : cell]; };
        const Vec3& centre = skeleton.points[junction];
        auto lateral = [&](const Vec3& x, const Vec3& origin) {
            const Vec3 d = x - origin;
            return Vec3(d - d.dot(arc_direction) * arc_direction);
        };
        if (nodes.size() > 2) {
            const Vec3& axis = skeleton.points[next];
            auto along = [&](int cell) {
                return Vec3((fine.mesh.points[far(cell)] - axis).dot(arc_direction) * arc_direction);
            };
            for (int side = 0; side < 4; ++side) {
                // The similarity of the plane across s that takes the cone face's side to the far
                // face's side, applied to the contact vertex between them.
                const int a = corner_cells[side], b = corner_cells[(side + 1) % 4], mid = side_cells[side];
                const Vec3 cone_a = lateral(fine.mesh.points[cone(a)], centre);
                const Vec3 cone_side = lateral(fine.mesh.points[cone(b)], centre) - cone_a;
                const Vec3 offset = lateral(fine.mesh.points[cone(mid)], centre) - cone_a;
                const double length2 = std::max(1e-24, cone_side.squaredNorm());
                const double along_side = offset.dot(cone_side) / length2;
                const double across_side = offset.dot(arc_direction.cross(cone_side)) / length2;
                const Vec3 far_a = lateral(fine.mesh.points[far(a)], axis);
                const Vec3 far_side = lateral(fine.mesh.points[far(b)], axis) - far_a;
                fine.mesh.points[far(mid)] = axis + along(mid) + far_a + along_side * far_side +
                                             across_side * arc_direction.cross(far_side);
            }
            fine.mesh.points[far(4)] = axis + along(4);
        }
        double cone_top = -std::numeric_limits<double>::infinity(), far_bottom = -cone_top;
        for (int cell = 0; cell < 9; ++cell) {
            cone_top = std::max(cone_top, (fine.mesh.points[cone(cell)] - centre).dot(arc_direction));
            far_bottom = std::min(far_bottom, (fine.mesh.points[far(cell)] - centre).dot(arc_direction));
        }
        const double height = (cone_top + far_bottom) / 2;
        for (int cell = 0; cell < 9; ++cell) {
            const int middle = grid[cell + 9];
            const Vec3& x = fine.mesh.points[cone(cell)];
            fine.mesh.points[middle] = height > cone_top
                                           ? Vec3(centre + lateral(x, centre) + height * arc_direction)
                                           : Vec3(x + 0.5 * (fine.mesh.points[far(cell)] - x).dot(arc_direction) * arc_direction);
            fine.point_origin[middle] = (fine.point_origin[cone(cell)] + fine.point_origin[far(cell)]) / 2;
        }
    }
    remove_unused_points(fine);

    fine.stats.n_block_hexes = fine.stats.n_tube_hexes = 0;
    for (const HexLabel& label : fine.labels) {
        if (label.block != no_index) {
            ++fine.stats.n_block_hexes;
        } else if (label.arc != no_index && label.slab >= 0 &&
                   label.slab < static_cast<int>(fine.arcs[label.arc].nodes.size()) - 1) {
            ++fine.stats.n_tube_hexes;
        }
    }
    return fine;
}

}  // namespace

TubularStructure build_tubular_structure(const Skeleton& skeleton,
                                         const TubularStructureOptions& options,
                                         const std::vector<FlatEnd>& flat_ends)
{
    if (skeleton.points.size() < 2 || skeleton.edges.empty()) {
        throw InputError("the skeleton needs at least one edge to build a tubular structure");
    }
    for (size_t v = 0; v < skeleton.points.size(); ++v) {
        if (!(skeleton.radii[v] > 0)) {
            throw InputError("skeleton node " + std::to_string(v) + " has no positive radius");
        }
    }
    Builder builder(skeleton, options);
    TubularStructure structure = add_terminal_cubes(builder.build(), skeleton, flat_ends);
    if (!builder.contact_ends().empty()) {
        structure = glue_contact_junctions(structure, skeleton, builder.contact_junctions(), builder.contact_ends());
    }
    // Degenerate skeletons (coincident nodes, parallel arcs) can leave a frame undefined: stop
    // here with the place named rather than carry a non-finite point into the later stages.
    for (size_t h = 0; h < structure.mesh.hexes.size(); ++h) {
        for (int v : structure.mesh.hexes[h]) {
            if (structure.mesh.points[v].allFinite()) continue;
            const HexLabel& label = structure.labels[h];
            const std::string where =
                label.arc != no_index ? "the tube of arc " + std::to_string(label.arc) + " (from node " +
                                            std::to_string(structure.arcs[label.arc].nodes.front()) + ")"
                                      : "the block of node " + std::to_string(label.block);
            throw SolverError("the tubular structure is degenerate in " + where +
                              ": the skeleton has coincident nodes or overlapping arcs there");
        }
    }
    return structure;
}

}  // namespace skelhex
