cmake_minimum_required(VERSION 3.25)
project(SweetWater LANGUAGES C CXX VERSION 0.1.0)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(SW_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(SW_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SW_BUILD_TESTS "Build the test suite" ON)
option(SW_FUZZ "Build the libFuzzer targets (clang), everything with ASan and UBSan (ci/fuzz)" OFF)

include(cmake/Warnings.cmake)
include(cmake/Sanitizers.cmake)

find_package(Threads REQUIRED)
find_package(glslang CONFIG REQUIRED)
find_package(SPIRV-Tools-opt CONFIG REQUIRED)
find_package(Vulkan REQUIRED)
find_package(glfw3 CONFIG REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED)

# Where the program finds shaders and assets when run from the build tree.
set(SW_SOURCE_ROOT "${CMAKE_CURRENT_SOURCE_DIR}")
# The shared specs and sample assets sit beside the repository, here and in CI.
set(SW_SHARED_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../shared" CACHE PATH "the shared/ folder")

add_subdirectory(tiers)
add_subdirectory(renderer)
add_subdirectory(game)
add_subdirectory(tools)
add_subdirectory(bench)

if(SW_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SW_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
