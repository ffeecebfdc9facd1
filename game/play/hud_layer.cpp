#include "hud_layer.hpp"

namespace sw::game {

HudLayer::HudLayer(vk::Context& context, render::ShaderLibrary& shaders, render::SceneRenderer& renderer)
    : pass_(context, shaders, renderer.tier(), renderer.formats().color, VK_FORMAT_UNDEFINED, renderer.framesInFlight()),
      renderer_(renderer) {
    renderer.addContributor(this);
}

void HudLayer::compose(const World& world, const PauseMenu* menu) {
    list_.clear();
    const VkExtent2D extent = renderer_.outputExtent();
    const float width = static_cast<float>(extent.width), height = static_cast<float>(extent.height);
    hud_.draw(list_, hud_.state(world), width, height);
    if (menu) menu->draw(list_, width, height);
}

} // namespace sw::game
