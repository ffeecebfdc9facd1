#pragma once
// The device every render test draws on: the first Vulkan device (lavapipe in CI) with
// the validation layer on, and the shader library over the repository's shaders.
#include "context.hpp"
#include "shader_library.hpp"

#include <filesystem>

namespace sw::render::test {

struct TestGpu {
    vk::Context context;
    ShaderLibrary shaders;

    TestGpu()
        : context(validated()), shaders(context.device(), std::filesystem::path(SW_SOURCE_DIR) / "shaders",
                                        shader::SpirvCache::defaultDirectory()) {}

private:
    static vk::ContextOptions validated() {
        vk::ContextOptions options;
        options.validation = true;
        return options;
    }
};

} // namespace sw::render::test
