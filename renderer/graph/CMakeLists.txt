# sw_graph: the frame graph. Its planning (graph_plan.cpp) needs no device; recording does.
add_library(sw_graph STATIC uses.cpp graph_builder.cpp graph_plan.cpp rendering_merge.cpp graph_listing.cpp pass_context.cpp
  transient_pool.cpp frame_graph.cpp)
target_include_directories(sw_graph PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sw_graph PUBLIC sw_vk PRIVATE sw_warnings)
