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
  skeleton_scale_test.cpp
  cli_contract_test.cpp
  perturbed_skeleton_test.cpp
  split_levels_test.cpp
  split_along_arcs_test.cpp
  size_target_test.cpp
  fidelity_target_test.cpp
  pillow_test.cpp
  pipeline_retry_test.cpp
  project_to_surface_test.cpp
  raise_worst_test.cpp
  refine_fitted_test.cpp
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

add_test(NAME cli.quality_threads_agree
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/quality_threads.sh $<TARGET_FILE:skelhex_cli>
          ${CMAKE_CURRENT_BINARY_DIR}/quality_threads
          ${PROJECT_SOURCE_DIR}/examples/bent_tube.obj ${PROJECT_SOURCE_DIR}/examples/bent_tube.skel)
add_test(NAME cli.version COMMAND skelhex_cli --version)
set_tests_properties(cli.version PROPERTIES PASS_REGULAR_EXPRESSION "skelhex [0-9]+\\.[0-9]+")
add_test(NAME cli.bad_usage_exits_1
  COMMAND sh -c "\"$<TARGET_FILE:skelhex_cli>\" quality --no-such-flag; test $? -eq 1")

# End to end on every model of tests/model_gates.tsv: meshed by the CLI, then checked by hexcheck
# against that model's gates (tests/check_model.py). Models of ../shared/data carry the label
# models; those marked asan also the label sanitized, which the sanitizer pass runs. The
# repository's own example is the README's main job: cli.mesh_of_example, in every pass.
file(STRINGS model_gates.tsv gate_rows REGEX "^[^#]")
list(POP_FRONT gate_rows)  # the header
foreach(row ${gate_rows})
  string(REPLACE "\t" ";" fields "${row}")
  list(GET fields 0 name)
  list(GET fields 2 surface)
  list(GET fields 10 asan)
  if(surface MATCHES "^\\.\\./shared/")
    set(test_name models.mesh_${name})
    set(labels models)
    if(asan STREQUAL "yes")
      list(APPEND labels sanitized)
    endif()
  else()
    set(test_name cli.mesh_of_example)
    set(labels "")
  endif()
  add_test(NAME ${test_name}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_model.py $<TARGET_FILE:skelhex_cli>
            ${PROJECT_SOURCE_DIR}/../shared/tools/hexcheck ${CMAKE_CURRENT_BINARY_DIR}/models/${name} ${name})
  set_tests_properties(${test_name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
  if(labels)
    set_tests_properties(${test_name} PROPERTIES LABELS "${labels}")
  endif()
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS model_gates.tsv)

# The README's table of guarantees is generated from the gates: the two must agree.
add_test(NAME readme.model_gates_match
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/model_gates.py --check-readme ${PROJECT_SOURCE_DIR}/README.md)

# The Python module (tests/python), with pytest. Label python: a module loaded into an
# interpreter that is not sanitized cannot run under the sanitizers.
if(TARGET skelhex_python)
  execute_process(COMMAND ${SKELHEX_PYTHON_EXECUTABLE} -c "import numpy, pytest" RESULT_VARIABLE no_pytest
                  OUTPUT_QUIET ERROR_QUIET)
  if(no_pytest AND DEFINED ENV{CI})
    message(FATAL_ERROR "${SKELHEX_PYTHON_EXECUTABLE} has no numpy or pytest (scripts/install-deps.sh installs them)")
  elseif(no_pytest)
    add_test(NAME python.module COMMAND sh -c "echo '${SKELHEX_PYTHON_EXECUTABLE} has no numpy or pytest: skipped'; exit 77")
  else()
    add_test(NAME python.module
      COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_BINARY_DIR}/python PYTHONDONTWRITEBYTECODE=1
              SKELHEX_CLI=$<TARGET_FILE:skelhex_cli> SKELHEX_SOURCE_DIR=${PROJECT_SOURCE_DIR}
              ${SKELHEX_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  endif()
  set_tests_properties(python.module PROPERTIES LABELS python TIMEOUT 600 SKIP_RETURN_CODE 77)
endif()

# cmake --install into a fresh prefix, then a project outside the tree that finds it with
# find_package(skelhex CONFIG) builds and runs the README's library example (tests/consumer);
# the installed command line runs, and so does the installed Python module when it is built.
if(TARGET skelhex_python)
  set(installed_python ${SKELHEX_PYTHON_EXECUTABLE} ${SKELHEX_PYTHON_INSTALL_DIR})
endif()
add_test(NAME install.find_package_consumer
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.sh ${CMAKE_COMMAND} ${CMAKE_GENERATOR}
          ${CMAKE_CXX_COMPILER} "${CMAKE_BUILD_TYPE}" $<IF:$<BOOL:${SKELHEX_SANITIZE}>,sanitize,plain>
          ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install_consumer
          ${installed_python})
set_tests_properties(install.find_package_consumer PROPERTIES TIMEOUT 600 LABELS install)

# The README's library example is the consumer's source, so that it compiles as written.
add_test(NAME readme.library_example_compiles
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/readme_example.py ${PROJECT_SOURCE_DIR}/README.md
          ${CMAKE_CURRENT_SOURCE_DIR}/consumer/main.cpp)
