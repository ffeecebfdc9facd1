// tier-matrix: renders every comparison scene at every tier headless (and ps1.1 in each
// of its lightings), writes OUT/<scene>/<configuration>.png and OUT/summary.json (GPU ms per frame and per pass), and,
// with --goldens, compares each image with its golden (writing actual and diff images
// and a table on failure). Exit 0 when every image matches and no validation message
// was printed, 1 otherwise, 2 on bad usage or input.
#include "matrix_scenes.hpp"

#include "blood_runner.hpp"
#include "effect_runner.hpp"
#include "context.hpp"
#include "headless.hpp"
#include "image_compare.hpp"
#include "pass_summary.hpp"
#include "shader_library.hpp"

#include "sw/tiers/tier.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>

namespace fs = std::filesystem;
using namespace sw;

namespace {


// Frames a blood scene runs (at 60 Hz): its spray lands, runs down and begins to dry.
constexpr uint32_t kBloodFrames = 150;
// Frames a smoke scene runs: the plume rises to the top of the frame and overlaps itself.
constexpr uint32_t kSmokeFrames = 150;

struct CellResult {
    double gpuMs = 0.0; // median over the steady frames of the sum of passes
    std::map<std::string, double> passMs; // median per pass over the frames it ran in
    std::map<std::string, int64_t> passFragments; // median fragments shaded per pass, where counted
    bool goldenMatches = true;
    std::string goldenMessage;
};

// The first frame compiles pipelines and renders the (then reused) shadow map: the
// steady state is every later frame.
CellResult measure(const render::HeadlessResult& result) {
    CellResult cell;
    const vk::FrameSummary summary = vk::summarizeFrames(result.frameTimes, 1);
    cell.gpuMs = summary.milliseconds;
    for (const vk::PassSummary& pass : summary.passes) {
        cell.passMs[pass.name] = pass.milliseconds;
        if (pass.fragments >= 0) cell.passFragments[pass.name] = pass.fragments;
    }
    return cell;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"Render every comparison scene at every tier and compare with the goldens"};
    std::string out, goldens, sceneList = std::string(SW_DEFAULT_SOURCE_ROOT) + "/tools/tier_matrix/scenes.txt";
    uint32_t width = 320, height = 240, frames = 6;
    std::vector<float> renderScales;
    app.add_option("--out", out, "output folder: <scene>/<tier>.png and summary.json")->required();
    app.add_option("--goldens", goldens, "folder of golden images <scene>/<tier>.png to compare with");
    app.add_option("--scenes", sceneList, "the scene list (NAME PATH per line)");
    app.add_option("--width", width, "image width")->check(CLI::Range(16u, 4096u));
    app.add_option("--height", height, "image height")->check(CLI::Range(16u, 4096u));
    app.add_option("--frames", frames, "frames per cell (the first is not timed)")->check(CLI::Range(2u, 1000u));
    app.add_option("--render-scales", renderScales, "also render every tier at each of these render scales (TIER@S)")
        ->check(CLI::Range(0.5f, 1.0f));
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
        return app.exit(error) == 0 ? 0 : 2;
    }

    try {
        const auto scenes = matrix::readSceneList(sceneList);
        const std::vector<matrix::MatrixConfig> configs = matrix::matrixConfigs(renderScales);
        vk::ContextOptions contextOptions;
        contextOptions.validation = true; // the matrix requires zero validation messages
        vk::Context context(contextOptions);
        render::ShaderLibrary shaders(context.device(), render::sourceRoot() / "shaders",
                                      shader::SpirvCache::defaultDirectory());
        nlohmann::json summary;
        summary["device"] = context.device().properties().deviceName;
        summary["width"] = width;
        summary["height"] = height;
        summary["frames"] = frames;
        bool allMatch = true;
        std::vector<std::string> table;
        for (const auto& scene : scenes) {
            const scene::Scene loaded = scene::loadGltf(scene.file.string());
            for (const matrix::MatrixConfig& config : configs) {
                const std::string& configName = config.name;
                render::RenderSettings options;
                options.width = width;
                options.height = height;
                options.tier = config.tier;
                options.ps11Lighting = config.ps11Lighting;
                options.renderScale = config.renderScale;
                options.post = scene.post;
                render::RenderWorld rendererWorld(loaded);
                render::SceneRenderer renderer(context, shaders, rendererWorld, options);
                // A blood scene runs its spray long enough for drops to land, run and dry.
                std::unique_ptr<render::BloodRunner> blood;
                if (scene.blood)
                    blood = std::make_unique<render::BloodRunner>(context, shaders, renderer, loaded,
                                                                  render::sourceRoot() / "assets" / "effects" / "blood_burst.json",
                                                                  1.0 / 60.0);
                // A smoke scene's plume rises from the floor under the scene's centre, through
                // what stands there: where it meets surfaces and overlaps itself the tiers differ.
                std::unique_ptr<render::EffectRunner> smoke;
                if (scene.smoke) {
                    const scene::Bounds bounds = loaded.worldBounds();
                    const glm::vec3 centre = (bounds.min + bounds.max) * 0.5f;
                    smoke = std::make_unique<render::EffectRunner>(context, shaders, renderer,
                                                                   render::sourceRoot() / "assets" / "effects" / "smoke.json",
                                                                   std::array<float, 3>{centre.x, bounds.min.y, centre.z}, 1.0 / 60.0);
                }
                const uint32_t cellFrames = scene.blood ? std::max(frames, kBloodFrames)
                                            : scene.smoke ? std::max(frames, kSmokeFrames)
                                                          : frames;
                const auto result = render::renderHeadless(context, renderer, cellFrames);
                const fs::path image = fs::path(out) / scene.name / (configName + ".png");
                render::writePng(image, result.image);
                CellResult cell = measure(result);
                if (!goldens.empty()) {
                    const auto compare = render::compareWithGolden(result.image, fs::path(goldens) / scene.name / (configName + ".png"),
                                                                   fs::path(out) / scene.name / "failures");
                    cell.goldenMatches = compare.matches;
                    cell.goldenMessage = compare.message;
                    allMatch = allMatch && compare.matches;
                }
                auto& entry = summary["scenes"][scene.name][configName];
                entry["tier"] = tiers::tierName(config.tier);
                entry["ps11_lighting"] = render::ps11LightingName(config.ps11Lighting);
                entry["render_scale"] = config.renderScale;
                entry["gpu_ms"] = cell.gpuMs;
                entry["passes"] = cell.passMs;
                if (!cell.passFragments.empty()) entry["fragments"] = cell.passFragments;
                entry["cpu_ms_per_frame"] = result.cpuMsPerFrame;
                entry["image"] = image.string();
                if (!goldens.empty()) {
                    entry["golden_matches"] = cell.goldenMatches;
                    entry["golden"] = cell.goldenMessage;
                }
                char row[256];
                std::snprintf(row, sizeof row, "%-14s %-16s %9.3f ms  %s", scene.name.c_str(), configName.c_str(), cell.gpuMs,
                              goldens.empty() ? "" : (cell.goldenMatches ? "matches golden" : "DIFFERS from golden"));
                table.emplace_back(row);
                std::printf("%s\n", row);
                if (!cell.goldenMatches) std::printf("  %s\n", cell.goldenMessage.c_str());
            }
        }
        summary["validation_messages"] = context.validationMessages();
        fs::create_directories(out);
        std::ofstream(fs::path(out) / "summary.json") << summary.dump(2) << "\n";
        if (!allMatch || context.validationMessages() > 0) {
            std::ofstream failures(fs::path(out) / "failures.txt");
            for (const auto& row : table) failures << row << "\n";
            std::fprintf(stderr, "tier-matrix: %s; %d validation message(s); table in %s\n",
                         allMatch ? "all images match" : "some images differ from their goldens",
                         context.validationMessages(), (fs::path(out) / "failures.txt").c_str());
            return 1;
        }
        std::printf("tier-matrix: %zu scenes x %zu configurations, all match, 0 validation messages; wrote %s\n",
                    scenes.size(), configs.size(), (fs::path(out) / "summary.json").c_str());
        return 0;
    } catch (const std::exception& error) {
        std::fprintf(stderr, "tier-matrix: error: %s\n", error.what());
        return 2;
    }
}
