# swbench: benchmarks that print figures (time per step, error against a reference), not pass/fail.
add_executable(swbench main.cpp blood_bench.cpp json_line.cpp particle_bench.cpp particle_copy_bandwidth.cpp raster_bench.cpp sort_bench.cpp)
target_include_directories(swbench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swbench PRIVATE sw_sims sw_renderer sw_warnings) # the renderer: ps3.0's particle sort
