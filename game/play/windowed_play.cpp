#include "windowed_play.hpp"

#include "level_scene.hpp"
#include "sim/fixed_step.hpp"
#include "windowed.hpp"

#include <GLFW/glfw3.h>

#include <cstdio>

namespace sw::game {
namespace {

// Default key bindings: A/D or arrows move, W/Space jump, S/Ctrl crouch, J or the left
// mouse button fire, R reload, Q/E switch weapons, Escape quits.
InputFrame sampleInput(const render::Window& window, int facing) {
    InputFrame input;
    auto any = [&](std::initializer_list<int> keys) {
        for (int key : keys)
            if (window.keyDown(key)) return true;
        return false;
    };
    if (any({GLFW_KEY_A, GLFW_KEY_LEFT})) input.press(Button::Left);
    if (any({GLFW_KEY_D, GLFW_KEY_RIGHT})) input.press(Button::Right);
    if (any({GLFW_KEY_W, GLFW_KEY_SPACE, GLFW_KEY_UP})) input.press(Button::Jump);
    if (any({GLFW_KEY_S, GLFW_KEY_LEFT_CONTROL, GLFW_KEY_DOWN})) input.press(Button::Crouch);
    if (any({GLFW_KEY_J}) || window.mouseButtonDown(GLFW_MOUSE_BUTTON_LEFT)) input.press(Button::Fire);
    if (any({GLFW_KEY_R})) input.press(Button::Reload);
    if (any({GLFW_KEY_E})) input.press(Button::NextWeapon);
    if (any({GLFW_KEY_Q})) input.press(Button::PreviousWeapon);
    // Aim: up/down keys tilt the aim from the facing direction.
    const float tilt = window.keyDown(GLFW_KEY_I) ? 0.7f : window.keyDown(GLFW_KEY_K) ? -0.7f : 0.0f;
    input.aim = glm::vec2(static_cast<float>(facing), tilt);
    return input;
}

} // namespace

PlayResult playWindowed(const render::WindowSystem& windows, vk::Context& context, render::ShaderLibrary& shaders,
                        const WindowedPlayOptions& options) {
    const uint64_t seed = 2011;
    const PlayableLevel playable = loadPlayableLevel(kDefaultLevelId);
    World world(playable.level, loadShippedWeapons(), seed);
    const LevelScene level = buildLevelScene(world, playable);
    render::Window window(context.instance().get(), options.width, options.height, "Sweet Water");
    render::RendererOptions rendererOptions;
    rendererOptions.width = options.width;
    rendererOptions.height = options.height;
    rendererOptions.tier = chooseTier(options.tiers, context, shaders, level.scene, rendererOptions);
    render::SceneRenderer renderer(context, shaders, level.scene, rendererOptions);

    Replay recording;
    recording.seed = seed;
    recording.levelId = world.level().id;
    FixedStepClock clock;
    render::WindowedOptions loop;
    loop.vsync = options.vsync;
    loop.beforeFrame = [&](double seconds) {
        if (window.keyDown(GLFW_KEY_ESCAPE)) return false;
        const StepPlan plan = clock.advance(seconds);
        const auto stepsLeft = [&] { return !options.maxSteps || world.stepCount() < options.maxSteps; };
        for (int s = 0; s < plan.steps && world.status() != WorldStatus::Complete && stepsLeft(); ++s) {
            const InputFrame input = sampleInput(window, world.player().facing);
            world.step(input);
            recording.frames.push_back(input);
        }
        updateLevelScene(renderer, level, world, plan.alpha);
        if (!stepsLeft()) return false;
        return world.status() != WorldStatus::Complete;
    };
    render::runWindowLoop(windows, window, context, renderer, loop);
    if (!options.record.empty()) writeReplay(options.record, recording);

    PlayResult result;
    result.steps = world.stepCount();
    result.stateHash = world.stateHash();
    result.deaths = world.deaths();
    result.result = world.status() == WorldStatus::Complete ? "complete" : "quit";
    return result;
}

} // namespace sw::game
