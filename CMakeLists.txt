cmake_minimum_required(VERSION 3.21)
project(skelhex VERSION 0.1.0 LANGUAGES CXX)

option(SKELHEX_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(SKELHEX_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" OFF)
option(SKELHEX_BUILD_EXAMPLES "Build the program that generates examples/" ${PROJECT_IS_TOP_LEVEL})
option(SKELHEX_WERROR "Treat warnings as errors" OFF)
option(SKELHEX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SKELHEX_FUZZ "Build only the libFuzzer targets of the readers (clang)" OFF)

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(cmake/warnings.cmake)

if(SKELHEX_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CGAL 5.5 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(TBB REQUIRED)

if(SKELHEX_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

add_subdirectory(src)
add_subdirectory(app)

if(SKELHEX_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(SKELHEX_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(SKELHEX_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
