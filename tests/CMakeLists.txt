include(GoogleTest)

add_executable(skelhex_tests
  boundary_coverage_test.cpp
  cone_templates_test.cpp
  contact_surface_test.cpp
  detect_cones_test.cpp
  extract_skeleton_test.cpp
  fixtures.cpp
  grade_structure_test.cpp
  hex_mesh_io_test.cpp
  hex_topology_test.cpp
  hex_quality_test.cpp
  hostile_input_test.cpp
  skeleton_io_test.cpp
  skeleton_check_test.cpp
  split_levels_test.cpp
  pillow_test.cpp
  pipeline_retry_test.cpp
  project_to_surface_test.cpp
  raise_worst_test.cpp
  resolution_scaling_test.cpp
  prepare_skeleton_test.cpp
  surface_repair_test.cpp
  tri_mesh_io_test.cpp
  triangle_bvh_test.cpp
  tubular_structure_test.cpp
  surface_index_test.cpp
  threads_test.cpp
  untangle_test.cpp
)
target_link_libraries(skelhex_tests PRIVATE skelhex::skelhex GTest::gtest_main)
target_compile_definitions(skelhex_tests PRIVATE
  SKELHEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SKELHEX_HEXCHECK="${PROJECT_SOURCE_DIR}/../shared/tools/hexcheck"
  SKELHEX_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
  SKELHEX_CLI="$<TARGET_FILE:skelhex_cli>")
target_link_libraries(skelhex_tests PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(skelhex_tests skelhex_cli)
skelhex_set_warnings(skelhex_tests)
gtest_discover_tests(skelhex_tests DISCOVERY_TIMEOUT 60)

# The README's main job, checked by hexcheck.
add_test(NAME cli.mesh_of_example
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mesh_and_check.sh $<TARGET_FILE:skelhex_cli>
          ${PROJECT_SOURCE_DIR}/../shared/tools/hexcheck ${CMAKE_CURRENT_BINARY_DIR}/example
          ${PROJECT_SOURCE_DIR}/examples/bent_tube.obj ${PROJECT_SOURCE_DIR}/examples/bent_tube.skel)
set_tests_properties(cli.mesh_of_example PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME cli.quality_threads_agree
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/quality_threads.sh $<TARGET_FILE:skelhex_cli>
          ${CMAKE_CURRENT_BINARY_DIR}/quality_threads
          ${PROJECT_SOURCE_DIR}/examples/bent_tube.obj ${PROJECT_SOURCE_DIR}/examples/bent_tube.skel)
add_test(NAME cli.version COMMAND skelhex_cli --version)
set_tests_properties(cli.version PROPERTIES PASS_REGULAR_EXPRESSION "skelhex [0-9]+\\.[0-9]+")
add_test(NAME cli.bad_usage_exits_1
  COMMAND sh -c "\"$<TARGET_FILE:skelhex_cli>\" quality --no-such-flag; test $? -eq 1")

# End-to-end runs on every model of ../shared/data, each output checked by hexcheck against its
# surface (label: models): the real (surface, skeleton) pairs, the synthetic shapes, and three
# surfaces through automatic skeleton extraction (DINOPET's first mesh misses the surface and its
# edge ratio reaches 194: the retry from smoothed paths must mend it).
set(SHARED_DATA ${PROJECT_SOURCE_DIR}/../shared/data)
set(MODEL_CASES
  "armadillo|surfaces/armadillo.obj|skeletons/armadillo.skel"
  "big_buddy|surfaces/big_buddy.obj|skeletons/big_buddy.skel"
  "block|surfaces/derived/block_hexboundary.obj|skeletons/block.skel"
  "cactus|surfaces/cactus.obj|skeletons/cactus.skel"
  "dinopet|surfaces/dinopet.obj|skeletons/dinopet.skel"
  "dinosaur|surfaces/dinosaur.obj|skeletons/dinosaur.skel"
  "santa|surfaces/derived/santa_in_skel_frame.obj|skeletons/santa_edited.skel"
  "rockerarm|surfaces/rockerarm.obj|"
  "clef|surfaces/derived/clef_hexboundary.obj|"
  "dinopet_extracted|surfaces/dinopet.obj|")
foreach(shape cone humanoid pretzel2 star3 star4 star6 torus tree3)
  list(APPEND MODEL_CASES "${shape}|synthetic/${shape}.obj|synthetic/${shape}.skel")
endforeach()
foreach(case ${MODEL_CASES})
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 name)
  list(GET fields 1 surface)
  list(GET fields 2 skeleton)
  set(skeleton_arg "")
  if(skeleton)
    set(skeleton_arg ${SHARED_DATA}/${skeleton})
  endif()
  add_test(NAME models.mesh_${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mesh_and_check.sh $<TARGET_FILE:skelhex_cli>
            ${PROJECT_SOURCE_DIR}/../shared/tools/hexcheck ${CMAKE_CURRENT_BINARY_DIR}/models/${name}
            ${SHARED_DATA}/${surface} ${skeleton_arg})
  set_tests_properties(models.mesh_${name} PROPERTIES LABELS models SKIP_RETURN_CODE 77 TIMEOUT 600)
endforeach()
