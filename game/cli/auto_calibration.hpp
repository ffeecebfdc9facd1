#pragma once
// Measures the auto tier's candidates on the device in front of it: each renders the
// scene's first frames headless, twice (in two rounds, the second in reverse order). Its
// GPU time per frame is the faster round's median after the warm-up; its error the FLIP
// mean of its last frame against ps3.0 at scale 1 (rendered for the purpose when it is
// not a candidate).
#include "auto_front.hpp"
#include "render_world.hpp"
#include "shader_library.hpp"

#include <vector>

namespace sw::game {

std::vector<FrontEntry> measureCandidates(vk::Context& context, render::ShaderLibrary& shaders, const render::RenderWorld& world,
                                          const render::RenderSettings& base, const std::vector<Configuration>& candidates);

} // namespace sw::game
