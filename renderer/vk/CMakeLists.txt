add_library(sw_vk STATIC
  check.cpp instance.cpp device.cpp memory.cpp resources.cpp barrier.cpp commands.cpp upload.cpp
  pipeline_cache.cpp gpu_timer.cpp context.cpp frame_ring.cpp swapchain.cpp compute_pipeline.cpp graphics_pipeline.cpp single_set.cpp sampler.cpp pass_summary.cpp pipeline_store.cpp pooled_sets.cpp)
target_include_directories(sw_vk PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sw_vk PUBLIC Vulkan::Vulkan sw_warnings)
