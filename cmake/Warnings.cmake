# One place for the warning set every project target uses.
add_library(sw_warnings INTERFACE)
target_compile_options(sw_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align
  -Wunused -Woverloaded-virtual -Wdouble-promotion -Wformat=2
  -Wimplicit-fallthrough
  # Vulkan structs are written `VkFooInfo info{VK_STRUCTURE_TYPE_FOO_INFO};`: the rest is zero on purpose.
  -Wno-missing-field-initializers)
if(SW_WERROR)
  target_compile_options(sw_warnings INTERFACE -Werror)
endif()
