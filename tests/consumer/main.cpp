#include <iostream>
#include <optional>

#include "skelhex/core/error.h"
#include "skelhex/io/hex_mesh_io.h"
#include "skelhex/io/skeleton_io.h"
#include "skelhex/io/tri_mesh_io.h"
#include "skelhex/mesh/surface_repair.h"
#include "skelhex/pipeline.h"

int main()
{
    try {
        const skelhex::TriMesh surface = skelhex::repair_surface(skelhex::read_tri_mesh("shape.obj").mesh).mesh;
        // std::nullopt instead: a skeleton is extracted from the surface
        const std::optional<skelhex::Skeleton> skeleton = skelhex::read_skeleton("shape.skel").skeleton;
        const skelhex::PipelineResult result = skelhex::run_pipeline(surface, skeleton);
        skelhex::write_hex_mesh("shape.vtu", result.mesh());
        // result.quality: .min_sj, .mean_sj, .n_inverted, .distance; result.stages: seconds per stage
        std::cout << result.mesh().hexes.size() << " hexes, min SJ " << result.quality.min_sj << "\n";
    } catch (const skelhex::SolverError& e) {  // the pipeline found no solution
        std::cerr << e.what() << "\n";
        return 3;
    } catch (const std::runtime_error& e) {  // InputError: bad surface or skeleton; IoError: a file
        std::cerr << e.what() << "\n";
        return 2;
    }
}
