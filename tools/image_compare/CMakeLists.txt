add_executable(image-compare image_compare_main.cpp)
target_link_libraries(image-compare PRIVATE sw_renderer sw_warnings)
