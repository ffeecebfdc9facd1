#include "view_command.hpp"

#include "context.hpp"
#include "headless.hpp"
#include "shader_library.hpp"
#include "blood_runner.hpp"
#include "effect_runner.hpp"
#include "view_loop.hpp"


#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>

namespace sw::game {

void addViewCommand(CLI::App& app, ViewOptions& options) {
    CLI::App* view = app.add_subcommand("view", "Render a glTF 2.0 model (.gltf or .glb)");
    view->add_option("file", options.file, "the model to render")->required();
    view->add_flag("--headless", options.headless, "render offscreen, without a window");
    view->add_option("--screenshot", options.screenshot, "write the last frame to this PNG (implies --headless)");
    view->add_option("--frames", options.frames, "frames to render (headless default 1; windowed: until closed)");
    view->add_option("--resize-cycles", options.resizeCycles, "test aid: resize the window N times while rendering");
    addRenderFlags(*view, options.render);
    view->add_option("--effect", options.effect, "run this particle effect (assets/effects/*.json) above the model; reloaded on change");
    view->add_flag("--blood", options.blood,
                   "throw blood spray at the model's blood receivers (extras.blood): the blood field runs, dries and is drawn per tier; "
                   "--effect FILE picks the spray (default assets/effects/blood_burst.json)");
    view->add_option("--summary", options.summary, "write a JSON summary of a headless run to this file");
}

namespace {
// A run with validation on fails on any message, so tests and CI catch them.
int reportValidation(const vk::Context& context) {
    if (context.validationMessages() == 0) return 0;
    std::fprintf(stderr, "error: %d validation message(s)\n", context.validationMessages());
    return 3;
}
std::string jsonEscape(const std::string& text) {
    std::string out;
    for (char c : text) {
        if (c == '"' || c == '\\') out += '\\';
        if (static_cast<unsigned char>(c) < 0x20) continue;
        out += c;
    }
    return out;
}

void writeSummary(const ViewOptions& options, const std::string& tier, const vk::Context& context,
                  const render::HeadlessResult& result) {
    const std::string temp = options.summary + ".part";
    FILE* file = std::fopen(temp.c_str(), "w");
    if (!file) throw std::runtime_error(options.summary + ": cannot write the summary");
    std::fprintf(file, "{\n  \"tier\": \"%s\",\n", tier.c_str());
    std::fprintf(file, "  \"file\": \"%s\",\n  \"device\": \"%s\",\n  \"width\": %u,\n  \"height\": %u,\n",
                 jsonEscape(options.file).c_str(), context.device().properties().deviceName, options.render.settings.width,
                 options.render.settings.height);
    std::fprintf(file, "  \"frames\": %u,\n  \"ms_per_frame\": %.3f,\n  \"draws\": %u,\n  \"draws_culled\": %u,\n",
                 options.frames ? options.frames : 1, result.cpuMsPerFrame, result.statistics.drawsSubmitted,
                 result.statistics.drawsCulled);
    // What the frame skipped or spent on lights (FrameStatistics): the point lights bound
    // to the lit draws, and ps1.1's per-light passes with their scissored pixels.
    std::fprintf(file, "  \"draw_lights\": %u,\n  \"light_passes\": %u,\n  \"light_pass_pixels\": %u,\n",
                 result.statistics.drawLights, result.statistics.lightPasses, result.statistics.lightPassPixels);
    std::fprintf(file, "  \"blood_film_draws\": %u,\n", result.statistics.bloodFilmDraws);
    std::fprintf(file, "  \"gpu_ms\": {");
    for (size_t i = 0; i < result.passTimes.size(); ++i)
        std::fprintf(file, "%s\"%s\": %.3f", i ? ", " : "", result.passTimes[i].name.c_str(), result.passTimes[i].milliseconds);
    // Fragments shaded per pass where the device counts them: over the target's pixels, its overdraw.
    std::fprintf(file, "},\n  \"fragments\": {");
    bool first = true;
    for (const vk::PassTime& pass : result.passTimes) {
        if (pass.fragments < 0) continue;
        std::fprintf(file, "%s\"%s\": %lld", first ? "" : ", ", pass.name.c_str(), static_cast<long long>(pass.fragments));
        first = false;
    }
    std::fprintf(file, "},\n  \"screenshot\": \"%s\",\n  \"validation_messages\": %d\n}\n",
                 jsonEscape(options.screenshot).c_str(),
                 context.validationMessages());
    const bool ok = std::fclose(file) == 0;
    if (!ok || std::rename(temp.c_str(), options.summary.c_str()) != 0)
        throw std::runtime_error(options.summary + ": cannot write the summary");
}

// The renderer's settings from the command line, the tier chosen (calibrated for auto).
render::RenderSettings chooseSettings(const ViewOptions& options, vk::Context& context, render::ShaderLibrary& shaders,
                                      const render::RenderWorld& world) {
    render::RenderSettings settings = renderSettings(options.render);
    settings.tier = chooseTier(options.render.tiers, context, shaders, world, settings);
    noteUnavailablePostEffects(settings.post, settings.tier);
    return settings;
}

} // namespace

// The effect runs at the centre of the model, stepped at 60 Hz per frame.
std::unique_ptr<render::EffectRunner> startEffect(const ViewOptions& options, vk::Context& context,
                                                  render::ShaderLibrary& shaders, render::SceneRenderer& renderer,
                                                  const scene::Scene& scene) {
    if (options.effect.empty() || options.blood) return nullptr; // with --blood the effect is the spray
    const scene::Bounds bounds = scene.worldBounds();
    const glm::vec3 centre = (bounds.min + bounds.max) * 0.5f;
    const std::array<float, 3> origin{centre.x, centre.y, centre.z};
    return std::make_unique<render::EffectRunner>(context, shaders, renderer, options.effect, origin, 1.0 / 60.0);
}

std::unique_ptr<render::BloodRunner> startBlood(const ViewOptions& options, vk::Context& context,
                                                render::ShaderLibrary& shaders, render::SceneRenderer& renderer,
                                                const scene::Scene& scene) {
    if (!options.blood) return nullptr;
    const std::filesystem::path spray =
        options.effect.empty() ? render::sourceRoot() / "assets" / "effects" / "blood_burst.json" : std::filesystem::path(options.effect);
    return std::make_unique<render::BloodRunner>(context, shaders, renderer, scene, spray, 1.0 / 60.0);
}

int runView(const ViewOptions& options) {
    highestAllowedTier(options.render.tiers); // refuse a tier above the profile before any work
    const scene::Scene scene = scene::loadGltf(options.file);
    const render::RenderWorld world(scene);
    const bool headless = options.headless || !options.screenshot.empty() || !render::displayAvailable();
    if (!headless) {
        render::WindowSystem windows; // GLFW stays untouched on the headless path
        vk::Context context(contextOptions(options.render, windows.requiredInstanceExtensions()));
        const render::RenderSettings& given = options.render.settings;
        render::Window window(context.instance().get(), given.width, given.height, "Sweet Water - " + options.file);
        render::ShaderLibrary shaders(context.device(), render::sourceRoot() / "shaders", context.cacheDirectory());
        const render::RenderSettings settings = chooseSettings(options, context, shaders, world);
        render::SceneRenderer renderer(context, shaders, world, settings);
        const auto effect = startEffect(options, context, shaders, renderer, scene);
        const auto blood = startBlood(options, context, shaders, renderer, scene);
        const auto result = runViewLoop(windows, window, context, renderer, settings, {options.frames, options.resizeCycles});
        std::printf("%s: presented %u frame(s), recreated the swapchain %u time(s)\n", options.file.c_str(),
                    result.framesPresented, result.swapchainRecreations);
        return reportValidation(context);
    }

    vk::Context context(contextOptions(options.render));
    render::ShaderLibrary shaders(context.device(), render::sourceRoot() / "shaders", context.cacheDirectory());
    const render::RenderSettings settings = chooseSettings(options, context, shaders, world);
    render::SceneRenderer renderer(context, shaders, world, settings);
    const auto effect = startEffect(options, context, shaders, renderer, scene);
    const auto blood = startBlood(options, context, shaders, renderer, scene);
    const auto result = render::renderHeadless(context, renderer, options.frames ? options.frames : 1);
    if (!options.screenshot.empty()) render::writePng(options.screenshot, result.image);

    std::printf("%s: %ux%u at %s on %s, %u frame(s), %.2f ms/frame (CPU wall), draws %u (culled %u), shadow draws %u%s\n",
                options.file.c_str(), settings.width, settings.height, std::string(tiers::tierName(settings.tier)).c_str(), context.device().properties().deviceName,
                options.frames ? options.frames : 1, result.cpuMsPerFrame, result.statistics.drawsSubmitted,
                result.statistics.drawsCulled, result.statistics.shadowDraws,
                result.statistics.shadowPassRun ? "" : " (shadow map reused: nothing moved)");
    std::printf("  point lights bound to draws %u; per-light passes %u over %u pixels\n", result.statistics.drawLights,
                result.statistics.lightPasses, result.statistics.lightPassPixels);
    if (blood) {
        const sims::BloodTotals totals = blood->field().totals();
        std::printf("  blood: %u drops thrown; on the receivers %.3f units wet, %.3f dried; film over %u draw(s)\n",
                    blood->emittedTotal(), totals.wet, totals.stain, result.statistics.bloodFilmDraws);
    }
    for (const auto& pass : result.passTimes) std::printf("  gpu %-16s %.3f ms\n", pass.name.c_str(), pass.milliseconds);
    if (options.render.frameGraph) std::printf("%s", result.frameGraph.c_str());
    if (!options.screenshot.empty()) std::printf("  wrote %s\n", options.screenshot.c_str());
    if (!options.summary.empty()) {
        writeSummary(options, std::string(tiers::tierName(settings.tier)), context, result);
        std::printf("  wrote %s\n", options.summary.c_str());
    }
    return reportValidation(context);
}

} // namespace sw::game
