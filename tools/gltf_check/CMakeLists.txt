add_executable(gltf-check gltf_check_main.cpp)
target_link_libraries(gltf-check PRIVATE sw_scene sw_warnings)
