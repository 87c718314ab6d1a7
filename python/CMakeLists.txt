# The Python module `skelhex` (pybind11). It is built into build/python (PYTHONPATH=build/python)
# and `cmake --install` puts it in the interpreter's site-packages under the install prefix.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  # Debian's interpreter, whose NumPy and pytest scripts/install-deps.sh installs.
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
# In CI a missing pybind11 fails the configuration instead of leaving the module out.
if(DEFINED ENV{CI})
  set(python_required REQUIRED)
endif()
find_package(Python 3 COMPONENTS Interpreter Development.Module ${python_required})
if(Python_FOUND)
  find_package(pybind11 2.6 CONFIG ${python_required})
endif()
if(NOT pybind11_FOUND)
  message(STATUS "pybind11 or the Python headers not found: the Python module is not built")
  return()
endif()

pybind11_add_module(skelhex_python MODULE
  skelhex_module.cpp
  arrays.cpp
  inputs.cpp
  options.cpp
  reports.cpp
)
set_target_properties(skelhex_python PROPERTIES
  OUTPUT_NAME skelhex
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(skelhex_python PRIVATE skelhex::skelhex)
target_compile_definitions(skelhex_python PRIVATE SKELHEX_VERSION="${PROJECT_VERSION}")
skelhex_set_warnings(skelhex_python)

# The interpreter's own site-packages, relative to the install prefix when it lies under it
# (lib/python3.X/dist-packages on Debian with the default prefix /usr/local).
execute_process(COMMAND ${Python_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
cmake_path(IS_PREFIX CMAKE_INSTALL_PREFIX "${platlib}" NORMALIZE site_under_prefix)
if(site_under_prefix)
  cmake_path(RELATIVE_PATH platlib BASE_DIRECTORY "${CMAKE_INSTALL_PREFIX}" OUTPUT_VARIABLE site_dir)
else()
  set(site_dir ${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages)
endif()
set(SKELHEX_PYTHON_INSTALL_DIR ${site_dir} CACHE STRING
    "Folder, relative to the install prefix, where cmake --install puts the Python module")
install(TARGETS skelhex_python LIBRARY DESTINATION ${SKELHEX_PYTHON_INSTALL_DIR})
# For the tests of tests/python.
set(SKELHEX_PYTHON_EXECUTABLE ${Python_EXECUTABLE} PARENT_SCOPE)
