# catlas_ui_tests: Qt Test GUI tests of the desktop tool. ctest runs them under `xvfb-run -a` (a real
# X server with Mesa's llvmpipe OpenGL); without xvfb-run, on Qt's offscreen platform.
set(CMAKE_AUTOMOC ON)
find_package(Qt6 REQUIRED COMPONENTS Test)
add_executable(catlas_ui_tests test_main.cpp test_main_window.cpp test_project.cpp test_state_tools.cpp)
target_link_libraries(catlas_ui_tests PRIVATE catlas_ui Qt6::Test)
if(CATLAS_SANITIZE)
  target_sources(catlas_ui_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/sanitize/keep_modules_loaded.cpp)
  target_link_options(catlas_ui_tests PRIVATE LINKER:--export-dynamic-symbol=dlclose)
endif()
target_compile_definitions(catlas_ui_tests PRIVATE
  CATLAS_FIXTURES_DIR="${CMAKE_SOURCE_DIR}/tests/fixtures"
  CATLAS_UI_FIXTURES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fixtures")

find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME catlas_ui_tests
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:catlas_ui_tests>)
else()
  add_test(NAME catlas_ui_tests COMMAND catlas_ui_tests)
  # Qt 6.4's offscreen platform has no OpenGL, so the suite skips itself there (reported as skipped).
  set_tests_properties(catlas_ui_tests PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
                       SKIP_REGULAR_EXPRESSION "SKIP   : MainWindowTests::initTestCase")
endif()
# The whole Qt suite (three test classes, several real generations) takes about 110 s alone on the
# 2-core reference machine of 2026-12-17 (a 2.0 GHz EPYC) and more beside ctest's other job; 120 s
# timed out there. The limit only catches a hung suite.
math(EXPR ui_timeout "360 * ${CATLAS_TEST_TIMEOUT_SCALE}")
set_tests_properties(catlas_ui_tests PROPERTIES TIMEOUT ${ui_timeout})

# Hostile bundles: no window needed (readBundle only), so a plain gtest without a display. QuaZip::QuaZip
# is global once ui/ has found it (its config sets IMPORTED_GLOBAL; finding it again here would fail).
find_package(GTest REQUIRED)
add_executable(catlas_hostile_bundle_tests test_hostile_bundles.cpp test_zip_structure.cpp)
target_link_libraries(catlas_hostile_bundle_tests PRIVATE catlas_ui QuaZip::QuaZip GTest::gtest GTest::gtest_main)
gtest_discover_tests(catlas_hostile_bundle_tests DISCOVERY_TIMEOUT 60)

# Kill-during-save robustness: bundle_save_stress saves a project in a loop; the test SIGKILLs it 100
# times at random moments and opens what is left (no display needed: QtCore only).
add_executable(bundle_save_stress bundle_save_stress.cpp)
target_link_libraries(bundle_save_stress PRIVATE catlas_ui)

add_executable(catlas_kill_save_tests test_kill_during_save.cpp)
target_link_libraries(catlas_kill_save_tests PRIVATE catlas_ui Qt6::Test)
target_compile_definitions(catlas_kill_save_tests PRIVATE
  CATLAS_UI_FIXTURES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
  CATLAS_STRESS_HELPER="$<TARGET_FILE:bundle_save_stress>")
add_dependencies(catlas_kill_save_tests bundle_save_stress)
add_test(NAME catlas_kill_save_tests COMMAND catlas_kill_save_tests)
math(EXPR kill_save_timeout "600 * ${CATLAS_TEST_TIMEOUT_SCALE}")
# Qt Test ends any test function after QTEST_FUNCTION_TIMEOUT ms (default 300 s); ctest's limit is the one meant.
math(EXPR kill_save_function_ms "${kill_save_timeout} * 1000")
set_tests_properties(catlas_kill_save_tests PROPERTIES TIMEOUT ${kill_save_timeout}
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QTEST_FUNCTION_TIMEOUT=${kill_save_function_ms}")
# Loads only the libraries it uses (not all of Qt Widgets and OpenGL): it is started 100 times.
target_link_options(bundle_save_stress PRIVATE -Wl,--as-needed)
