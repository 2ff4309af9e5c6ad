# libFuzzer targets (issue: robustness). Built only with -DCATLAS_FUZZ=ON and clang; the whole tree is
# then compiled with -fsanitize=fuzzer-no-link,address,undefined (top-level CMakeLists.txt) so that
# coverage and the sanitizers reach into catlas_core. tests/fuzz/run.sh configures, builds and runs them.
# In the normal build the same harnesses are linked with replay_main.cpp instead of libFuzzer and run
# as ctest cases over regressions/<target>/ (every input that ever crashed) and the sample files.
if(NOT CATLAS_FUZZ)
  function(catlas_fuzz_replay name)
    cmake_parse_arguments(R "" "" "LIBS;INPUTS" ${ARGN})
    add_executable(fuzz_replay_${name} fuzz_${name}.cpp replay_main.cpp)
    target_include_directories(fuzz_replay_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(fuzz_replay_${name} PRIVATE ${R_LIBS})
    add_test(NAME fuzz_regressions_${name}
             COMMAND fuzz_replay_${name} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name} ${R_INPUTS})
  endfunction()
  catlas_fuzz_replay(object_yaml LIBS catlas_core INPUTS ${PROJECT_SOURCE_DIR}/samples ${PROJECT_SOURCE_DIR}/tests/fixtures)
  catlas_fuzz_replay(scene_yaml LIBS catlas_core)
  catlas_fuzz_replay(formula LIBS catlas_core)
  catlas_fuzz_replay(cf_text LIBS catlas_core)
  catlas_fuzz_replay(graph_json LIBS catlas_core INPUTS ${PROJECT_SOURCE_DIR}/tests/ui/fixtures)
  catlas_fuzz_replay(mesh LIBS catlas_core)  # (its seeds need the format byte run.sh adds: not replayed)
  if(CATLAS_BUILD_GUI)
    catlas_fuzz_replay(bundle LIBS catlas_ui)
  endif()
  return()
endif()

set(CATLAS_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)

function(catlas_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_options(${name} PRIVATE ${CATLAS_FUZZ_FLAGS})
  target_link_options(${name} PRIVATE ${CATLAS_FUZZ_FLAGS})
endfunction()

catlas_fuzz_target(fuzz_object_yaml catlas_core)
catlas_fuzz_target(fuzz_scene_yaml catlas_core)
catlas_fuzz_target(fuzz_formula catlas_core)
catlas_fuzz_target(fuzz_cf_text catlas_core)
catlas_fuzz_target(fuzz_graph_json catlas_core)
catlas_fuzz_target(fuzz_mesh catlas_core)
if(CATLAS_BUILD_GUI)
  catlas_fuzz_target(fuzz_bundle catlas_ui)
  add_executable(make_bundle_seed make_bundle_seed.cpp)
  target_link_libraries(make_bundle_seed PRIVATE catlas_ui)
endif()
