find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB CATLAS_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_executable(catlas_core_tests ${CATLAS_CORE_TESTS})
find_package(assimp REQUIRED)  # re-imports the exported state scenes
target_link_libraries(catlas_core_tests PRIVATE catlas_core assimp::assimp GTest::gtest GTest::gtest_main)
target_compile_definitions(catlas_core_tests PRIVATE
  CATLAS_FIXTURES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
  CATLAS_CLI="$<TARGET_FILE:catlas>")
add_dependencies(catlas_core_tests catlas)
gtest_discover_tests(catlas_core_tests DISCOVERY_TIMEOUT 60)

# Qt Test GUI tests (the desktop tool), run under xvfb-run when it is installed.
if(CATLAS_BUILD_GUI)
  add_subdirectory(ui)
endif()

# The fuzz harnesses replayed over their regression inputs (libFuzzer builds add them from the top).
if(NOT CATLAS_FUZZ)
  add_subdirectory(fuzz)
endif()
