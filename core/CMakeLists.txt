# catlas_core: the geometry, topology, contact and graph library. No Qt here (ui/ calls into it).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)
pkg_check_modules(FCL REQUIRED IMPORTED_TARGET fcl)
find_package(assimp REQUIRED)  # io/mesh_reader.cpp (mesh import), io/scene_export.cpp (glTF / OBJ export)

file(GLOB_RECURSE CATLAS_CORE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
add_library(catlas_core STATIC ${CATLAS_CORE_SOURCES})
target_include_directories(catlas_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(catlas_core
  PUBLIC Eigen3::Eigen
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::MUPARSER PkgConfig::FCL yaml-cpp assimp::assimp)
target_compile_definitions(catlas_core PUBLIC CATLAS_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples")
# io/assimp_assert.cpp replaces assimp's aborting assertion handler. Nothing calls it by name from our
# code, so the linker would leave that member of the static library out; --undefined pulls it into every
# program that links catlas_core, ahead of libassimp's own definition.
target_link_options(catlas_core INTERFACE "LINKER:--undefined=_ZN6Assimp17aiAssertViolationEPKcS1_i")
