# A project outside skelhex's tree that uses the library as the README says: installed and
# found with find_package, or with SKELHEX_SOURCE_DIR set, added with add_subdirectory (which
# must bring the library alone, without the command line and its dependencies).
cmake_minimum_required(VERSION 3.21)
project(skelhex_consumer LANGUAGES CXX)

if(SKELHEX_SOURCE_DIR)
  add_subdirectory(${SKELHEX_SOURCE_DIR} skelhex)
  foreach(target skelhex_cli skelhex_tests skelhex_python skelhex_make_example)
    if(TARGET ${target})
      message(FATAL_ERROR "add_subdirectory(skelhex) defined ${target}: only the library is wanted")
    endif()
  endforeach()
else()
  find_package(skelhex CONFIG REQUIRED)
endif()

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE skelhex::skelhex)
