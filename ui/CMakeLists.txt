# catlas_ui: the Qt desktop authoring tool (widgets, 3D state view, graph view, generation worker) and
# the `contact-atlas` executable. ui/ holds no geometry: every answer comes from catlas_core.
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
find_package(Qt6 REQUIRED COMPONENTS Widgets OpenGLWidgets OpenGL Concurrent Svg Test)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GVC REQUIRED IMPORTED_TARGET libgvc libcgraph)
find_package(QuaZip-Qt6 REQUIRED)  # .catlas project bundles (zip)

file(GLOB CATLAS_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(catlas_ui STATIC ${CATLAS_UI_SOURCES} ${PROJECT_SOURCE_DIR}/resources/contact_atlas.qrc)
target_include_directories(catlas_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(catlas_ui
  PUBLIC catlas_core Qt6::Widgets Qt6::OpenGLWidgets Qt6::OpenGL Qt6::Concurrent Qt6::Svg
  PRIVATE PkgConfig::GVC QuaZip::QuaZip)
target_compile_definitions(catlas_ui PUBLIC QT_NO_KEYWORDS PRIVATE CATLAS_VERSION="${PROJECT_VERSION}")

add_executable(contact-atlas ${PROJECT_SOURCE_DIR}/app/contact_atlas_main.cpp)
target_link_libraries(contact-atlas PRIVATE catlas_ui)
install(TARGETS contact-atlas RUNTIME DESTINATION bin)
install(FILES ${PROJECT_SOURCE_DIR}/resources/contact-atlas.desktop DESTINATION share/applications)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/contact-atlas.svg
        DESTINATION share/icons/hicolor/scalable/apps)
install(FILES ${PROJECT_SOURCE_DIR}/resources/io.github.contact_atlas.ContactAtlas.metainfo.xml
        DESTINATION share/metainfo)
