cmake_minimum_required(VERSION 3.25)
project(ContactAtlas VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Contact state graphs between 3D curved objects (Tang & Xiao 2008)")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(CATLAS_BUILD_TESTS "Build the test suite" ON)
option(CATLAS_BUILD_GUI "Build the Qt desktop application" ON)
option(CATLAS_BUILD_BENCH "Build the Google Benchmark targets" ON)
option(CATLAS_SANITIZE "Compile everything with AddressSanitizer + UBSan (CMakePresets.json: asan)" OFF)
option(CATLAS_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; implies the sanitizers)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
# assimp's CMake target lists the system minizip among its link libraries, although a program calls
# assimp, not minizip. QuaZip carries its own, incompatible copy of minizip's unz*/zip* functions. When
# libminizip.so becomes a direct dependency that the loader sees before libquazip (clang on Debian
# does not pass --as-needed; gcc does), minizip's unzGoToFirstFile replaces QuaZip's own and every bundle
# open crashes inside QuaZip::open (found by fuzz_bundle on a valid bundle). --as-needed drops the unused
# direct dependency for every compiler; test_hostile_bundles.cpp checks which copy a binary calls.
add_link_options(LINKER:--as-needed)
if(CATLAS_SANITIZE OR CATLAS_FUZZ)
  # One flag set for the whole tree, so that a bad read anywhere in core/ is caught where it happens.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# Tests with their own TIMEOUT multiply it by this: under the sanitizers everything runs 5-10x slower.
if(CATLAS_SANITIZE)
  set(CATLAS_TEST_TIMEOUT_SCALE 10)
else()
  set(CATLAS_TEST_TIMEOUT_SCALE 1)
endif()
if(CATLAS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CATLAS_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage instrumentation; the targets link libFuzzer
endif()

add_subdirectory(core)
add_subdirectory(app)
if(CATLAS_BUILD_GUI)
  add_subdirectory(ui)
endif()
if(CATLAS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CATLAS_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(CATLAS_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()

# ---- Packaging (CPack): `cmake --build build --target package` writes a Debian package of the CLI
# (catlas), the desktop tool (contact-atlas, with its .desktop entry, icon and AppStream metainfo) and
# the samples. installer/package.sh builds and installs it; installer/README.md says what is in it.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/samples/ DESTINATION share/contact-atlas/samples)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION share/doc/contact-atlas)
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME contact-atlas)
set(CPACK_PACKAGE_VENDOR "Contact Atlas")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_DESCRIPTION
    "Builds contact state graphs between two 3D curved objects after Tang & Xiao (IJRR 2008): the catlas\n command line (inspect, classify, realise, generate, verify, audit) and the contact-atlas desktop tool.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)  # the Release binaries without their symbol tables: a much smaller package
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "Contact Atlas maintainers <maintainers@users.noreply.contactatlas.example>")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # contact-atlas_0.1.0_amd64.deb
# Runtime dependencies from the binaries' shared libraries (dpkg-shlibdeps): Qt 6, QuaZip, Graphviz,
# yaml-cpp, muparser, FCL, assimp ... exactly the versions this machine built against.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Qt loads its platform plugin and Mesa's GL at run time: shlibdeps cannot see those.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins, libgl1")
include(CPack)
