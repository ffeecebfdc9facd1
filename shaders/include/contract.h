// What every header shared by C++ and GLSL begins with: the GLSL types by the same names
// in C++ (glm), and SW_STRUCT for a block whose C++ layout is its std140 and std430 layout
// (only vec4, mat4 and scalars packed into vec4s). The C++ names live in sw::gpu.
#ifndef SW_CONTRACT_H
#define SW_CONTRACT_H

#ifdef __cplusplus
#include <glm/glm.hpp>

#include <cstdint>
#define SW_CONTRACT_BEGIN                                                                                                 \
    namespace sw::gpu {                                                                                                   \
    using vec4 = glm::vec4;                                                                                               \
    using mat4 = glm::mat4;                                                                                               \
    using uint = std::uint32_t;
#define SW_CONTRACT_END }
#define SW_STRUCT(name) struct alignas(16) name
#else
#define SW_CONTRACT_BEGIN
#define SW_CONTRACT_END
#define SW_STRUCT(name) struct name
#endif

#endif
