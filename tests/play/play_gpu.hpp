#pragma once
// The device and shaders the play tests run on, with validation on, and a frame runner
// that lists which passes each frame ran.
#include "context.hpp"
#include "headless.hpp"
#include "shader_library.hpp"

#include <algorithm>
#include <filesystem>
#include <string>

namespace sw::game::test {

inline vk::ContextOptions validated() {
    vk::ContextOptions options;
    options.validation = true;
    return options;
}

struct PlayGpu {
    vk::Context context{validated()};
    render::ShaderLibrary shaders{context.device(), std::filesystem::path(SW_SOURCE_DIR) / "shaders",
                                  shader::SpirvCache::defaultDirectory()};
};

// Whether the frame the presenter last ran had a pass named `name`.
inline bool ranPass(const render::HeadlessPresenter& presenter, const std::string& name) {
    const graph::GraphDecl& decl = presenter.graph().lastDecl();
    const graph::FramePlan& plan = presenter.graph().lastPlan();
    return std::any_of(plan.passes.begin(), plan.passes.end(),
                       [&](const graph::PlannedPass& pass) { return decl.passes[pass.pass].name == name; });
}

inline render::RenderSettings smallSettings(tiers::Tier tier) {
    render::RenderSettings settings;
    settings.width = 96;
    settings.height = 64;
    settings.tier = tier;
    return settings;
}

} // namespace sw::game::test
