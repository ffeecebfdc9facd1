find_package(GTest REQUIRED)
include(GoogleTest)

# Every test runs with a private XDG_RUNTIME_DIR (the Vulkan loader wants one), its own
# shader cache, and the validation layer on (SW_VALIDATION=1): any message fails the test.
set(SW_TEST_ENV "XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg-runtime;SW_CACHE_DIR=${CMAKE_BINARY_DIR}/test-cache;SW_SOURCE_ROOT=${SW_SOURCE_ROOT};SW_VALIDATION=1")
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/xdg-runtime)
file(CHMOD ${CMAKE_BINARY_DIR}/xdg-runtime DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)

# The ASan + UBSan build (ci/test) builds only what this target gathers: the parsers of untrusted input.
add_custom_target(sw_sanitized_tests)

foreach(area compiler tiers scene vk render cli)
  if(area STREQUAL "tiers" AND NOT SW_BUILD_TIERS)
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
