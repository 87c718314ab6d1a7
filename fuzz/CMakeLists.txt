# libFuzzer targets of the readers, one executable per input format, built by clang with
# AddressSanitizer and UndefinedBehaviorSanitizer. Only the reader sources are compiled.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SKELHEX_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++-14)")
endif()

set(sanitizers address,undefined)
add_library(skelhex_fuzz_readers STATIC
  ${PROJECT_SOURCE_DIR}/src/skelhex/io/abaqus_io.cpp
  ${PROJECT_SOURCE_DIR}/src/skelhex/io/atomic_file.cpp
  ${PROJECT_SOURCE_DIR}/src/skelhex/io/gmsh_io.cpp
  ${PROJECT_SOURCE_DIR}/src/skelhex/io/hex_mesh_check.cpp
  ${PROJECT_SOURCE_DIR}/src/skelhex/io/hex_mesh_io.cpp
  ${PROJECT_SOURCE_DIR}/src/skelhex/io/input_file.cpp
  ${PROJECT_SOURCE_DIR}/src/skelhex/io/medit_io.cpp
  ${PROJECT_SOURCE_DIR}/src/skelhex/io/mesh_data.cpp
  ${PROJECT_SOURCE_DIR}/src/skelhex/io/obj_io.cpp
  ${PROJECT_SOURCE_DIR}/src/skelhex/io/off_io.cpp
  ${PROJECT_SOURCE_DIR}/src/skelhex/io/ply_io.cpp
  ${PROJECT_SOURCE_DIR}/src/skelhex/io/skeleton_io.cpp
  ${PROJECT_SOURCE_DIR}/src/skelhex/io/stl_io.cpp
  ${PROJECT_SOURCE_DIR}/src/skelhex/io/surface_text.cpp
  ${PROJECT_SOURCE_DIR}/src/skelhex/io/swc_io.cpp
  ${PROJECT_SOURCE_DIR}/src/skelhex/io/text_scanner.cpp
  ${PROJECT_SOURCE_DIR}/src/skelhex/io/tri_mesh_io.cpp
  ${PROJECT_SOURCE_DIR}/src/skelhex/io/vtk_centerlines.cpp
  ${PROJECT_SOURCE_DIR}/src/skelhex/io/vtk_legacy_io.cpp
  ${PROJECT_SOURCE_DIR}/src/skelhex/io/vtk_legacy_polydata.cpp
  ${PROJECT_SOURCE_DIR}/src/skelhex/io/vtk_surface.cpp
  ${PROJECT_SOURCE_DIR}/src/skelhex/io/vtk_xml_polydata.cpp
  ${PROJECT_SOURCE_DIR}/src/skelhex/io/vtu_binary.cpp
  ${PROJECT_SOURCE_DIR}/src/skelhex/io/vtu_io.cpp
)
target_include_directories(skelhex_fuzz_readers PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_features(skelhex_fuzz_readers PUBLIC cxx_std_20)
target_link_libraries(skelhex_fuzz_readers PUBLIC Eigen3::Eigen ZLIB::ZLIB)
target_compile_options(skelhex_fuzz_readers PUBLIC
  -fsanitize=fuzzer-no-link,${sanitizers} -fno-sanitize-recover=all -fno-omit-frame-pointer)
skelhex_set_warnings(skelhex_fuzz_readers)

add_custom_target(skelhex_fuzzers)

# fuzz_<name>: the reader of `source` on files with `extension`.
function(skelhex_add_fuzzer name source extension)
  add_executable(fuzz_${name} ${source})
  target_compile_definitions(fuzz_${name} PRIVATE SKELHEX_FUZZ_EXTENSION="${extension}")
  target_link_libraries(fuzz_${name} PRIVATE skelhex_fuzz_readers)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,${sanitizers})
  skelhex_set_warnings(fuzz_${name})
  add_dependencies(skelhex_fuzzers fuzz_${name})
endfunction()

foreach(format obj off ply stl vtp vtk)
  skelhex_add_fuzzer(surface_${format} surface_fuzzer.cpp .${format})
endforeach()
foreach(format skel cg cgr obj swc vtp)
  skelhex_add_fuzzer(skeleton_${format} skeleton_fuzzer.cpp .${format})
endforeach()
foreach(format mesh vtk vtu msh inp)
  skelhex_add_fuzzer(hex_${format} hex_mesh_fuzzer.cpp .${format})
endforeach()

# The surface repair on every surface the OBJ reader accepts (CGAL's polygon mesh processing).
add_library(skelhex_fuzz_repair STATIC
  ${PROJECT_SOURCE_DIR}/src/skelhex/core/assert.cpp
  ${PROJECT_SOURCE_DIR}/src/skelhex/mesh/surface_repair.cpp
)
target_link_libraries(skelhex_fuzz_repair PUBLIC skelhex_fuzz_readers CGAL::CGAL)
skelhex_set_warnings(skelhex_fuzz_repair)
skelhex_add_fuzzer(surface_repair surface_repair_fuzzer.cpp .obj)
target_link_libraries(fuzz_surface_repair PRIVATE skelhex_fuzz_repair)
