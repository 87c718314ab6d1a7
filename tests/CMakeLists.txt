include(GoogleTest)

add_executable(skelhex_tests
  contact_surface_test.cpp
  extract_skeleton_test.cpp
  fixtures.cpp
  hex_mesh_io_test.cpp
  hex_quality_test.cpp
  hostile_input_test.cpp
  skeleton_io_test.cpp
  skeleton_check_test.cpp
  pillow_test.cpp
  prepare_skeleton_test.cpp
  surface_repair_test.cpp
  tri_mesh_io_test.cpp
  tubular_structure_test.cpp
  surface_index_test.cpp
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
add_test(NAME cli.version COMMAND skelhex_cli --version)
set_tests_properties(cli.version PROPERTIES PASS_REGULAR_EXPRESSION "skelhex [0-9]+\\.[0-9]+")
add_test(NAME cli.bad_usage_exits_1
  COMMAND sh -c "\"$<TARGET_FILE:skelhex_cli>\" quality --no-such-flag; test $? -eq 1")

# End-to-end runs on the real models of ../shared/data, checked by hexcheck (label: models).
set(SHARED_DATA ${PROJECT_SOURCE_DIR}/../shared/data)
foreach(model cactus dinopet big_buddy)
  add_test(NAME models.mesh_${model}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mesh_and_check.sh $<TARGET_FILE:skelhex_cli>
            ${PROJECT_SOURCE_DIR}/../shared/tools/hexcheck ${CMAKE_CURRENT_BINARY_DIR}/models
            ${SHARED_DATA}/surfaces/${model}.obj ${SHARED_DATA}/skeletons/${model}.skel)
  set_tests_properties(models.mesh_${model} PROPERTIES LABELS models SKIP_RETURN_CODE 77 TIMEOUT 300)
endforeach()
