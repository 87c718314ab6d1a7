add_library(skelhex
  skelhex/core/assert.cpp
  skelhex/core/assignment.cpp
  skelhex/core/memory.cpp
  skelhex/core/parallel.cpp
  skelhex/io/abaqus_io.cpp
  skelhex/io/atomic_file.cpp
  skelhex/io/boundary_io.cpp
  skelhex/io/debug_io.cpp
  skelhex/io/gmsh_io.cpp
  skelhex/io/hex_mesh_check.cpp
  skelhex/io/hex_mesh_io.cpp
  skelhex/io/input_file.cpp
  skelhex/io/medit_io.cpp
  skelhex/io/mesh_data.cpp
  skelhex/io/report_io.cpp
  skelhex/io/skeleton_io.cpp
  skelhex/io/swc_io.cpp
  skelhex/io/text_scanner.cpp
  skelhex/io/tri_mesh_io.cpp
  skelhex/io/vtk_centerlines.cpp
  skelhex/io/vtk_legacy_io.cpp
  skelhex/io/vtk_legacy_polydata.cpp
  skelhex/io/vtk_surface.cpp
  skelhex/io/vtk_xml_polydata.cpp
  skelhex/io/vtu_binary.cpp
  skelhex/io/vtu_io.cpp
  skelhex/mesh/hex_topology.cpp
  skelhex/pipeline.cpp
  skelhex/mesh/skeleton.cpp
  skelhex/mesh/skeleton_arcs.cpp
  skelhex/mesh/skeleton_check.cpp
  skelhex/mesh/skeleton_scale.cpp
  skelhex/mesh/surface_distance.cpp
  skelhex/mesh/surface_index.cpp
  skelhex/mesh/surface_repair.cpp
  skelhex/mesh/triangle_bvh.cpp
  skelhex/mesh/tube_surface.cpp
  skelhex/quality/describe_hex_mesh.cpp
  skelhex/quality/hex_quality.cpp
  skelhex/quality/quality_report.cpp
  skelhex/stages/boundary_coverage.cpp
  skelhex/stages/build_junction_block.cpp
  skelhex/stages/build_tubular_structure.cpp
  skelhex/stages/choose_size.cpp
  skelhex/stages/clean_skeleton.cpp
  skelhex/stages/cone_templates.cpp
  skelhex/stages/contact_surface.cpp
  skelhex/stages/sphere_containment.cpp
  skelhex/stages/detect_cones.cpp
  skelhex/stages/extract_skeleton.cpp
  skelhex/stages/grade_structure.cpp
  skelhex/stages/hex_origins.cpp
  skelhex/stages/move_nodes_inside.cpp
  skelhex/stages/pillow.cpp
  skelhex/stages/prepare_skeleton.cpp
  skelhex/stages/project_to_surface.cpp
  skelhex/stages/refine_fitted.cpp
  skelhex/stages/refine_structure.cpp
  skelhex/stages/resample_skeleton.cpp
  skelhex/stages/smooth_interior.cpp
  skelhex/stages/split_along_arcs.cpp
  skelhex/stages/split_levels.cpp
  skelhex/stages/terminal_cubes.cpp
  skelhex/stages/raise_worst.cpp
  skelhex/stages/untangle.cpp
)
add_library(skelhex::skelhex ALIAS skelhex)
target_include_directories(skelhex PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                          $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Position-independent, so that the Python module (a shared object) can link it.
set_target_properties(skelhex PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_features(skelhex PUBLIC cxx_std_20)
target_link_libraries(skelhex PUBLIC Eigen3::Eigen PRIVATE CGAL::CGAL nlohmann_json::nlohmann_json TBB::tbb ZLIB::ZLIB)
target_compile_definitions(skelhex PRIVATE SKELHEX_VERSION="${PROJECT_VERSION}")
skelhex_set_warnings(skelhex)
