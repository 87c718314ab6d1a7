include(GoogleTest)

add_executable(skelhex_tests
  boundary_coverage_test.cpp
  boundary_layers_test.cpp
  choose_open_ends_test.cpp
  cone_templates_test.cpp
  contact_surface_test.cpp
  detect_cones_test.cpp
  extract_skeleton_test.cpp
  extraction_rule_test.cpp
  fixtures.cpp
  branch_levels_test.cpp
  grade_structure_test.cpp
  hex_mesh_fields_test.cpp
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
  progress_line_test.cpp
  ${PROJECT_SOURCE_DIR}/app/progress_line.cpp
  open_ends_test.cpp
  surface_repair_test.cpp
  tri_mesh_io_test.cpp
  triangle_bvh_test.cpp
  tubular_structure_test.cpp
  tube_surface_test.cpp
  swc_io_test.cpp
  vtk_polydata_io_test.cpp
  surface_index_test.cpp
  threads_test.cpp
  untangle_test.cpp
  vessel_tree.cpp
  vessel_tree_test.cpp
)
target_link_libraries(skelhex_tests PRIVATE skelhex::skelhex GTest::gtest_main)
target_include_directories(skelhex_tests PRIVATE ${PROJECT_SOURCE_DIR}/app)
target_compile_definitions(skelhex_tests PRIVATE
  SKELHEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SKELHEX_HEXCHECK="${PROJECT_SOURCE_DIR}/../shared/tools/hexcheck"
  SKELHEX_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
  SKELHEX_CLI="$<TARGET_FILE:skelhex_cli>")
target_link_libraries(skelhex_tests PRIVATE nlohmann_json::nlohmann_json ZLIB::ZLIB)
add_dependencies(skelhex_tests skelhex_cli)
skelhex_set_warnings(skelhex_tests)
gtest_discover_tests(skelhex_tests DISCOVERY_TIMEOUT 60)

add_executable(skelhex_make_vessel_tree make_vessel_tree.cpp vessel_tree.cpp)
target_link_libraries(skelhex_make_vessel_tree PRIVATE skelhex::skelhex)
skelhex_set_warnings(skelhex_make_vessel_tree)

# Dense vessel trees (100 to 140 leaves, branch points closer than their radii, trifurcations,
# radii that disagree with the surface): generated, meshed and checked, one test a seed.
foreach(seed RANGE 1 20)
  add_test(NAME models.vessel_tree_${seed}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_vessel_tree.py
            $<TARGET_FILE:skelhex_make_vessel_tree> $<TARGET_FILE:skelhex_cli>
            ${PROJECT_SOURCE_DIR}/../shared/tools/hexcheck ${CMAKE_CURRENT_BINARY_DIR}/vessel_trees ${seed})
  set_tests_properties(models.vessel_tree_${seed} PROPERTIES LABELS models TIMEOUT 900 SKIP_RETURN_CODE 77)
endforeach()

# The same trees' surfaces alone, their skeletons extracted (also label trees, to run them alone:
# 20 runs of about 40 s of CPU each).
foreach(seed RANGE 1 20)
  add_test(NAME models.vessel_tree_extracted_${seed}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_vessel_tree.py
            $<TARGET_FILE:skelhex_make_vessel_tree> $<TARGET_FILE:skelhex_cli>
            ${PROJECT_SOURCE_DIR}/../shared/tools/hexcheck ${CMAKE_CURRENT_BINARY_DIR}/vessel_trees ${seed}
            --extracted)
  set_tests_properties(models.vessel_tree_extracted_${seed} PROPERTIES LABELS "models;trees" TIMEOUT 900 SKIP_RETURN_CODE 77)
endforeach()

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

# The field's own readers on CACTUS in every format skelhex writes: meshio (every format, its
# counts, fields and sets), Gmsh's API (.msh physical groups), VTK (.vtu cell data, and
# vtkMeshQuality's scaled Jacobian against skelhex's on CACTUS and the shared reference meshes).
# Label python: the Release pass of scripts/test.sh runs them, not the sanitizer pass (they
# test the files, not the memory safety of the code that wrote them). A missing package skips.
set(readers_dir ${CMAKE_CURRENT_BINARY_DIR}/readers)
add_test(NAME readers.mesh_cactus
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/readers/mesh_cactus.py
          $<TARGET_FILE:skelhex_cli> ${PROJECT_SOURCE_DIR}/../shared/data ${readers_dir})
set_tests_properties(readers.mesh_cactus PROPERTIES FIXTURES_SETUP cactus_files LABELS "python;readers" TIMEOUT 300)
foreach(reader meshio gmsh vtk)
  add_test(NAME readers.${reader}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/readers/read_with_${reader}.py ${readers_dir}
            $<TARGET_FILE:skelhex_cli> ${PROJECT_SOURCE_DIR}/../shared/data)
  set_tests_properties(readers.${reader} PROPERTIES FIXTURES_REQUIRED cactus_files
                       LABELS "python;readers" SKIP_RETURN_CODE 77 TIMEOUT 300)
endforeach()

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

# The gallery script renders the example and writes a picture that is not blank.
add_test(NAME python.gallery
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_gallery.py $<TARGET_FILE:skelhex_cli>)
set_tests_properties(python.gallery PROPERTIES LABELS python TIMEOUT 300 SKIP_RETURN_CODE 77)

# From a centerline alone: the tubes of every skeleton of ../shared/data/vessels (labels models
# and vessels) and of the synthetic shapes (label models), meshed by the CLI with
# --from-skeleton and checked by hexcheck against the tube surface (tests/check_tube.py).
set(tube_skeletons
  "vessels/example_centerline_ICA.swc 0" "vessels/straight_tube.swc 0" "vessels/simple.swc 0"
  "vessels/Case_test_71_centerlines.vtp 0")
set(tube_models
  "synthetic/star3.skel 0" "synthetic/star4.skel 0" "synthetic/star6.skel 0" "synthetic/torus.skel 1"
  "synthetic/pretzel2.skel 2" "synthetic/tree3.skel 0" "synthetic/humanoid.skel 0" "synthetic/cone.skel 0")
foreach(entry ${tube_skeletons} ${tube_models})
  string(REPLACE " " ";" fields "${entry}")
  list(GET fields 0 skeleton)
  list(GET fields 1 genus)
  get_filename_component(name ${skeleton} NAME_WE)
  if(skeleton MATCHES "^vessels/")
    set(test_name vessels.from_skeleton_${name})
    set(labels models vessels)
  else()
    set(test_name models.from_skeleton_${name})
    set(labels models)
  endif()
  add_test(NAME ${test_name}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_tube.py $<TARGET_FILE:skelhex_cli>
            ${PROJECT_SOURCE_DIR}/../shared/tools/hexcheck ${CMAKE_CURRENT_BINARY_DIR}/tubes
            ${PROJECT_SOURCE_DIR}/../shared/data/${skeleton} ${genus})
  set_tests_properties(${test_name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 LABELS "${labels}")
endforeach()
# The VMTK surface (open at its inlet and outlets: the repair closes them) with its centerlines.
add_test(NAME vessels.vmtk_surface_with_centerlines
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_tube.py $<TARGET_FILE:skelhex_cli>
          ${PROJECT_SOURCE_DIR}/../shared/tools/hexcheck ${CMAKE_CURRENT_BINARY_DIR}/tubes
          ${PROJECT_SOURCE_DIR}/../shared/data/vessels/Case_test_71_centerlines.vtp 0
          ${PROJECT_SOURCE_DIR}/../shared/data/vessels/Case_test_71.vtp)
set_tests_properties(vessels.vmtk_surface_with_centerlines PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 LABELS "models;vessels")

# Graded boundary layers end to end (tests/check_layers.py): the VMTK artery with its
# centerlines and 5 layers from 2 % of the local radius, and CACTUS with 3 of the default's.
add_test(NAME vessels.layers_Case_test_71
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py $<TARGET_FILE:skelhex_cli>
          ${PROJECT_SOURCE_DIR}/../shared/tools/hexcheck ${CMAKE_CURRENT_BINARY_DIR}/layers
          ${PROJECT_SOURCE_DIR}/../shared/data/vessels/Case_test_71.vtp
          ${PROJECT_SOURCE_DIR}/../shared/data/vessels/Case_test_71_centerlines.vtp 5 2%)
set_tests_properties(vessels.layers_Case_test_71 PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 LABELS "models;vessels")
add_test(NAME models.layers_cactus
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py $<TARGET_FILE:skelhex_cli>
          ${PROJECT_SOURCE_DIR}/../shared/tools/hexcheck ${CMAKE_CURRENT_BINARY_DIR}/layers
          ${PROJECT_SOURCE_DIR}/../shared/data/surfaces/cactus.obj
          ${PROJECT_SOURCE_DIR}/../shared/data/skeletons/cactus.skel 3 2%)
set_tests_properties(models.layers_cactus PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 LABELS models)
# Open ends: the VMTK surface's inlet and outlets, and an SWC tree's tubes cut open at its
# leaves, end in flat caps in their loops' planes, named groups of the .msh (check_open_ends.py).
add_test(NAME vessels.open_ends_vmtk
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_open_ends.py $<TARGET_FILE:skelhex_cli>
          ${PROJECT_SOURCE_DIR}/../shared/tools/hexcheck ${CMAKE_CURRENT_BINARY_DIR}/open_ends
          ${PROJECT_SOURCE_DIR}/../shared/data/vessels/Case_test_71.vtp
          ${PROJECT_SOURCE_DIR}/../shared/data/vessels/Case_test_71_centerlines.vtp)
set_tests_properties(vessels.open_ends_vmtk PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS "python;vessels")
# The same surface without its centerlines: the extracted skeleton's leaves end the three loops.
add_test(NAME vessels.open_ends_vmtk_extracted
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_open_ends.py $<TARGET_FILE:skelhex_cli>
          ${PROJECT_SOURCE_DIR}/../shared/tools/hexcheck ${CMAKE_CURRENT_BINARY_DIR}/open_ends
          ${PROJECT_SOURCE_DIR}/../shared/data/vessels/Case_test_71.vtp --extracted)
set_tests_properties(vessels.open_ends_vmtk_extracted PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS "python;vessels")
# The skeleton that `skelhex skeleton` writes for it reaches the three loops, and meshes so.
add_test(NAME vessels.open_ends_vmtk_skeleton_command
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_open_ends.py $<TARGET_FILE:skelhex_cli>
          ${PROJECT_SOURCE_DIR}/../shared/tools/hexcheck ${CMAKE_CURRENT_BINARY_DIR}/open_ends
          ${PROJECT_SOURCE_DIR}/../shared/data/vessels/Case_test_71.vtp --skeleton-command)
set_tests_properties(vessels.open_ends_vmtk_skeleton_command PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS "python;vessels")
add_test(NAME vessels.open_ends_from_skeleton_ICA
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_open_ends.py $<TARGET_FILE:skelhex_cli>
          ${PROJECT_SOURCE_DIR}/../shared/tools/hexcheck ${CMAKE_CURRENT_BINARY_DIR}/open_ends
          --from-skeleton ${PROJECT_SOURCE_DIR}/../shared/data/vessels/example_centerline_ICA.swc)
set_tests_properties(vessels.open_ends_from_skeleton_ICA PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 LABELS "models;vessels")
