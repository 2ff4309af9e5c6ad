# Google Benchmark targets (not part of ctest): bench/run.sh builds Release and runs them.
add_executable(catlas_bench bench_contact.cpp bench_motion.cpp)
target_link_libraries(catlas_bench PRIVATE catlas_core benchmark::benchmark)
target_compile_definitions(catlas_bench PRIVATE CATLAS_FIXTURES_DIR="${PROJECT_SOURCE_DIR}/tests/fixtures")
