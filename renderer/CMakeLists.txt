add_subdirectory(compiler)
add_subdirectory(scene)
add_subdirectory(vk)
add_subdirectory(render)
