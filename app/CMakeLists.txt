find_package(nlohmann_json 3 REQUIRED)
add_executable(catlas catlas_main.cpp)
target_link_libraries(catlas PRIVATE catlas_core nlohmann_json::nlohmann_json)
install(TARGETS catlas RUNTIME DESTINATION bin)
