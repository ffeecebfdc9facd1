#include "windowed_play.hpp"

#include "audio/audio_engine.hpp"
#include "audio/game_sounds.hpp"
#include "game_effects.hpp"
#include "hud_layer.hpp"
#include "input_mapping.hpp"
#include "level_scene.hpp"
#include "sim/fixed_step.hpp"
#include "window_presenter.hpp"

#include <GLFW/glfw3.h>

#include <chrono>
#include <cstdio>
#include <memory>

namespace sw::game {
namespace {

// Presses (not holds) of the keys the menu reads, so one tap moves one item.
class MenuKeys {
public:
    MenuInput sample(const render::Window& window, const render::GamepadSnapshot& pad) {
        MenuInput input;
        input.up = edge(0, window.keyDown(GLFW_KEY_UP) || window.keyDown(GLFW_KEY_W) || padButton(pad, GLFW_GAMEPAD_BUTTON_DPAD_UP));
        input.down = edge(1, window.keyDown(GLFW_KEY_DOWN) || window.keyDown(GLFW_KEY_S) ||
                                 padButton(pad, GLFW_GAMEPAD_BUTTON_DPAD_DOWN));
        input.left = edge(2, window.keyDown(GLFW_KEY_LEFT) || window.keyDown(GLFW_KEY_A) ||
                                 padButton(pad, GLFW_GAMEPAD_BUTTON_DPAD_LEFT));
        input.right = edge(3, window.keyDown(GLFW_KEY_RIGHT) || window.keyDown(GLFW_KEY_D) ||
                                  padButton(pad, GLFW_GAMEPAD_BUTTON_DPAD_RIGHT));
        input.confirm = edge(4, window.keyDown(GLFW_KEY_ENTER) || window.keyDown(GLFW_KEY_SPACE) ||
                                    padButton(pad, GLFW_GAMEPAD_BUTTON_A));
        input.back = edge(5, padButton(pad, GLFW_GAMEPAD_BUTTON_B));
        return input;
    }

private:
    static bool padButton(const render::GamepadSnapshot& pad, int b) { return pad.connected && pad.buttons[size_t(b)]; }
    bool edge(int index, bool down) {
        const bool pressed = down && !held_[size_t(index)];
        held_[size_t(index)] = down;
        return pressed;
    }
    std::array<bool, 6> held_{};
};

// What the loop does with a frame once the game is updated.
enum class FrameRequest { Render, RenderAndCapture, Skip, Stop };

Volumes volumesOf(const Settings& settings) {
    return {settings.audio.master, settings.audio.music, settings.audio.effects};
}

} // namespace

PlayResult playWindowed(const render::WindowSystem& windows, vk::Context& context, render::ShaderLibrary& shaders,
                        const WindowedPlayOptions& options) {
    const uint64_t seed = 2011;
    const PlayableLevel playable = loadPlayableLevel(kDefaultLevelId);
    World world(playable.level, loadShippedWeapons(), seed);
    const CharacterRigs rigs = loadCharacterRigs();
    const LevelScene level = buildLevelScene(world, playable, rigs);
    render::Window window(context.instance().get(), options.width, options.height, "Sweet Water");
    render::RendererOptions rendererOptions;
    rendererOptions.width = options.width;
    rendererOptions.height = options.height;
    rendererOptions.post = options.post;
    CharacterPresenter characters(rigs, level.player, level.enemies);
    LevelBlood blood(context, level.scene); // outlives the renderers: a tier switch keeps the blood

    // What draws the level at one tier; the pause menu's tier item rebuilds it while the
    // game goes on (the world, the animation and the sound are not touched).
    struct Presentation {
        std::unique_ptr<render::SceneRenderer> renderer;
        std::unique_ptr<HudLayer> hud;
        std::unique_ptr<GameEffects> effects;
    } shown;
    const auto present = [&](const TierOptions& choice) {
        // The layers that hook into the old renderer go before it.
        shown.effects.reset();
        shown.hud.reset();
        shown.renderer.reset();
        rendererOptions.tier = chooseTier(choice, context, shaders, level.scene, rendererOptions);
        shown.renderer = std::make_unique<render::SceneRenderer>(context, shaders, level.scene, rendererOptions);
        shown.hud = std::make_unique<HudLayer>(context, shaders, *shown.renderer);
        shown.effects = std::make_unique<GameEffects>(context, shaders, *shown.renderer, world, &blood);
        std::printf("sweetwater: rendering at %s\n", std::string(tiers::tierName(rendererOptions.tier)).c_str());
    };
    present(options.tiers);

    AudioEngine audio(options.sound, volumesOf(options.settings));
    std::printf("sweetwater: %s\n", audio.status().c_str());
    audio.startMusic();
    GameSounds sounds;

    Replay recording;
    recording.seed = seed;
    recording.levelId = world.level().id;
    FixedStepClock clock;
    PauseMenu menu(options.settings);
    std::string menuTier = menu.settings().video.tier; // a change of it switches the tier
    VkExtent2D menuSize{menu.settings().video.width, menu.settings().video.height}; // a change resizes the window
    bool menuVsync = options.vsync; // in effect (a flag may override the file); a change recreates the swapchain
    bool vsyncToggled = false;                    // the test aid's flip happened
    bool paused = false, pauseWasHeld = true, quit = false, captured = false, switchTier = false, newSwapchain = false;
    MenuKeys menuKeys;
    const KeyDown keyDown = [&](int key) { return window.keyDown(key); };

    render::WindowPresenter presenter(context, window, options.vsync, rendererOptions.framesInFlight);
    // Updates the game for one frame: input, the menu, the steps it owes, the HUD; says
    // what to do with the frame. A tier or vsync change is taken before the next frame.
    const auto update = [&](double seconds) {
        const render::GamepadSnapshot pad = windows.gamepad();
        const bool pauseHeldNow = pauseHeld(menu.settings(), keyDown, pad);
        if (pauseHeldNow && !pauseWasHeld) paused = !paused;
        pauseWasHeld = pauseHeldNow;
        if (paused) {
            const MenuOutcome outcome = menu.handle(menuKeys.sample(window, pad));
            if (outcome == MenuOutcome::Resume) paused = false;
            if (outcome == MenuOutcome::Quit) quit = true;
            if (menu.takeChanged()) {
                const VideoSettings& video = menu.settings().video;
                audio.setVolumes(volumesOf(menu.settings()));
                if (video.width != menuSize.width || video.height != menuSize.height)
                    window.requestSize(video.width, video.height); // the presenter follows the window
                menuSize = {video.width, video.height};
                switchTier = video.tier != menuTier;
                menuTier = video.tier;
                newSwapchain = video.vsync != menuVsync;
                menuVsync = video.vsync;
                if (!options.settingsFile.empty()) saveSettings(options.settingsFile, menu.settings());
            }
        } else {
            menuKeys.sample(window, pad); // keep the edges current while playing
        }
        if (options.switchTierAtStep && world.stepCount() == options.switchTierAtStep && menuTier != options.switchTierTo) {
            switchTier = true;
            menuTier = options.switchTierTo;
        }
        if (options.toggleVsyncAtStep && world.stepCount() == options.toggleVsyncAtStep && !vsyncToggled) {
            vsyncToggled = true; // once: the step count stays the same when the loop comes back
            newSwapchain = true;
            menuVsync = !menuVsync;
        }
        if (quit || switchTier || newSwapchain) return FrameRequest::Skip;
        // Paused: the clock does not run, so resuming does not replay the paused time.
        const StepPlan plan = paused ? StepPlan{0, clock.alpha()}
                              : options.stepsPerFrame ? StepPlan{static_cast<int>(options.stepsPerFrame), 1.0f}
                                                      : clock.advance(seconds);
        const auto stepsLeft = [&] { return !options.maxSteps || world.stepCount() < options.maxSteps; };
        const bool wasRunning = stepsLeft() && world.status() != WorldStatus::Complete;
        int steps = 0;
        for (; steps < plan.steps && world.status() != WorldStatus::Complete && stepsLeft(); ++steps) {
            const InputFrame input = gameInput(menu.settings(), keyDown, window.mouseButtonDown(GLFW_MOUSE_BUTTON_LEFT), pad,
                                               world.player().facing);
            world.step(input);
            shown.hud->observeStep(world);
            characters.observeStep(world);
            shown.effects->observeStep(world);
            for (const SoundCue& cue : sounds.cues(world)) audio.play(cue.sound, cue.pan, cue.gain);
            recording.frames.push_back(input);
        }
        updateLevelScene(*shown.renderer, level, world, plan.alpha);
        // Animation runs on simulation time: paused, it stops; a replay looks the same at any frame rate.
        characters.present(*shown.renderer, world, plan.alpha, static_cast<float>(steps) * kStepSeconds);
        shown.effects->beginFrame(static_cast<float>(steps) * kStepSeconds);
        shown.hud->compose(world, paused ? &menu : nullptr);
        const bool running = stepsLeft() && world.status() != WorldStatus::Complete;
        if (running) return FrameRequest::Render;
        // The last frame: shown (and captured when asked) once, then the loop ends.
        if (!options.screenshot.empty() && !captured) return FrameRequest::RenderAndCapture;
        return wasRunning ? FrameRequest::Render : FrameRequest::Stop;
    };
    auto last = std::chrono::steady_clock::now();
    for (;;) {
        windows.poll();
        if (window.shouldClose() || quit) break;
        if (newSwapchain) { // only the swapchain presents with it
            presenter.setVsync(menuVsync);
            std::printf("sweetwater: vsync %s\n", menuVsync ? "on" : "off");
            newSwapchain = false;
        }
        if (switchTier) { // a new renderer; the window, swapchain and frames in flight stay
            switchTier = false;
            presenter.waitIdle();
            TierOptions choice = options.tiers;
            choice.tier = menuTier;
            try {
                present(choice);
            } catch (const std::runtime_error& refused) { // above the hardware profile: stay
                std::printf("sweetwater: %s; staying at %s\n", refused.what(),
                            std::string(tiers::tierName(rendererOptions.tier)).c_str());
                TierOptions current = options.tiers;
                current.tier = std::string(tiers::tierName(rendererOptions.tier));
                present(current);
            }
        }
        if (!presenter.ready()) { // minimised
            windows.waitEvents();
            continue;
        }
        shown.renderer->resize(presenter.extent().width, presenter.extent().height); // the HUD lays out at this size
        const auto now = std::chrono::steady_clock::now();
        const double seconds = std::chrono::duration<double>(now - last).count();
        last = now;
        const FrameRequest request = update(seconds);
        if (request == FrameRequest::Stop) break;
        if (request == FrameRequest::Skip) continue;
        std::optional<render::Rgba8Image> image;
        const bool capture = request == FrameRequest::RenderAndCapture;
        if (presenter.present(*shown.renderer, capture ? &image : nullptr) && image) {
            render::writePng(options.screenshot, *image);
            captured = true;
        }
    }
    presenter.waitIdle();
    if (!options.record.empty()) writeReplay(options.record, recording);
    if (!options.screenshot.empty() && !captured && !quit)
        throw std::runtime_error(options.screenshot.string() + ": the window closed before the screenshot was taken");

    PlayResult result;
    result.steps = world.stepCount();
    result.stateHash = world.stateHash();
    result.deaths = world.deaths();
    result.result = world.status() == WorldStatus::Complete ? "complete" : "quit";
    if (captured) result.screenshots.push_back(options.screenshot.string());
    return result;
}

} // namespace sw::game
