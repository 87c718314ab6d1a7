// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <climits>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "skelhex/io/surface_text.h"
#include "skelhex/io/tri_mesh_io.h"
#include "skelhex/mesh/tri_mesh.h"

namespace skelhex::surface_io {

/// Collects points and polygons, fan-triangulates, and checks indices once all is read.
class MeshBuilder {
public:
    /// Origins are line numbers for text formats; for binary ones they are record numbers of
    /// the elements named `point_record` and `polygon_record`.
    MeshBuilder(std::string file,
                bool origin_is_line,
                std::string point_record,
                std::string polygon_record,
                int index_base)
        : file_(std::move(file)),
          origin_is_line_(origin_is_line),
          point_record_(std::move(point_record)),
          polygon_record_(std::move(polygon_record)),
          index_base_(index_base)
    {}

    std::string where(int origin, const std::string& record) const
    {
        if (origin_is_line_) return at_line(file_, origin);
        return file_ + ": " + record + " " + std::to_string(origin);
    }

    void add_point(const Vec3& p, int origin)
    {
        if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) {
            fail(where(origin, point_record_), "non-finite vertex coordinate");
        }
        mesh_.points.push_back(p);
    }

    int n_points() const { return static_cast<int>(mesh_.points.size()); }

    /// Takes a polygon of (0-based, unchecked) indices.
    void add_polygon(const std::vector<long long>& corners, int origin)
    {
        if (corners.size() < 3) {
            fail(where(origin, polygon_record_),
                 "face with " + std::to_string(corners.size()) + " vertices (at least 3 needed)");
        }
        for (long long c : corners) {
            if (c < 0 || c > INT_MAX) fail(where(origin, polygon_record_), out_of_range_message(c));
        }
        if (corners.size() > 3) ++n_split_polygons_;
        for (std::size_t i = 1; i + 1 < corners.size(); ++i) {
            mesh_.triangles.push_back({static_cast<int>(corners[0]), static_cast<int>(corners[i]),
                                       static_cast<int>(corners[i + 1])});
            triangle_origin_.push_back(origin);
        }
    }

    TriMeshRead finish()
    {
        const int n = n_points();
        for (std::size_t t = 0; t < mesh_.triangles.size(); ++t) {
            for (int c : mesh_.triangles[t]) {
                if (c >= n)
                    fail(where(triangle_origin_[t], polygon_record_), out_of_range_message(c));
            }
        }
        if (mesh_.triangles.empty()) fail(file_, "no triangles");
        TriMeshRead result;
        result.mesh = std::move(mesh_);
        if (n_split_polygons_ > 0) {
            result.warnings.push_back(file_ + ": " + std::to_string(n_split_polygons_) +
                                      " polygons with more than 3 vertices split into triangles");
        }
        return result;
    }

private:
    std::string out_of_range_message(long long c) const
    {
        return "face index " + std::to_string(c + index_base_) + " out of range (" +
               std::to_string(n_points()) + " vertices)";
    }

    std::string file_;
    bool origin_is_line_;
    std::string point_record_;
    std::string polygon_record_;
    int index_base_;
    TriMesh mesh_;
    std::vector<int> triangle_origin_;
    int n_split_polygons_ = 0;
};

}  // namespace skelhex::surface_io
