# Google Benchmark targets (not part of ctest): bench/run.sh builds Release and runs them.
add_executable(catlas_bench bench_contact.cpp bench_motion.cpp)
target_link_libraries(catlas_bench PRIVATE catlas_core benchmark::benchmark)
target_compile_definitions(catlas_bench PRIVATE CATLAS_FIXTURES_DIR="${PROJECT_SOURCE_DIR}/tests/fixtures")

# analyse() between callgrind's collection toggles (bench/instructions.sh); only where valgrind's
# header is installed (the script installs valgrind).
if(EXISTS /usr/include/valgrind/callgrind.h)
  add_executable(catlas_analyse_instructions analyse_instructions.cpp)
  target_link_libraries(catlas_analyse_instructions PRIVATE catlas_core)
endif()

# Every pose of a graph re-analysed, one CF per line and the time (A/B of analyse() builds).
add_executable(catlas_reanalyse reanalyse.cpp)
target_link_libraries(catlas_reanalyse PRIVATE catlas_core)
