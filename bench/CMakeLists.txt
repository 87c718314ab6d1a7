add_executable(skelhex_bench extract_skeleton_bench.cpp stages_bench.cpp)
target_link_libraries(skelhex_bench PRIVATE skelhex::skelhex benchmark::benchmark_main)
target_compile_definitions(skelhex_bench PRIVATE
  SKELHEX_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
skelhex_set_warnings(skelhex_bench)
