find_package(CLI11 CONFIG REQUIRED)
add_executable(sweetwater main.cpp cli/view_command.cpp)
target_include_directories(sweetwater PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sweetwater PRIVATE sw_renderer CLI11::CLI11 sw_warnings)
