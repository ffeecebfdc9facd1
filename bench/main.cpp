// swbench: the simulations' benchmarks, and the rasteriser's cost per full-screen pass.
// `swbench blood|particles|sort|raster [--json] [--quick] [--validation]`
// prints one line per setting (a JSON object with --json). Times are the device's own
// timestamps; errors are against the double-precision CPU reference (blood) or the
// analytic path (particles); the sort's rows say whether its result came out ordered.
#include "blood_bench.hpp"
#include "particle_bench.hpp"
#include "raster_bench.hpp"
#include "sort_bench.hpp"

#include "context.hpp"
#include "shader_library.hpp"

#include <cstdio>
#include <exception>
#include <string>

namespace {

int usage() {
    std::fprintf(stderr,
                 "usage: swbench blood|particles|sort|raster [--json] [--quick] [--validation]\n"
                 "  --json        one JSON object per line, one line per setting\n"
                 "  --quick       a few small settings (CI smoke test)\n"
                 "  --validation  Vulkan validation on; any message makes the exit status 1\n");
    return 2;
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 2) return usage();
    const std::string sim = argv[1];
    if (sim != "blood" && sim != "particles" && sim != "sort" && sim != "raster") return usage();
    bool json = false, quick = false, validation = false;
    for (int i = 2; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--json") json = true;
        else if (arg == "--quick") quick = true;
        else if (arg == "--validation") validation = true;
        else return usage();
    }
    try {
        sw::vk::ContextOptions options;
        options.validation = validation;
        sw::vk::Context context(options);
        if (sim == "blood") {
            if (!json) std::printf("%s\n", sw::bench::bloodTableHeader().c_str());
            sw::bench::BloodReferences references;
            for (const auto& setting : sw::bench::bloodSettings(quick)) {
                if (setting.storage == sw::sims::BloodStorage::Fp16 && !context.device().supportsStorage16Bit()) {
                    std::fprintf(stderr, "swbench: %s has no 16-bit storage: fp16 rows skipped\n",
                                 context.device().properties().deviceName);
                    continue;
                }
                for (const auto& result : sw::bench::runBloodSetting(context, setting, references)) {
                    const std::string line =
                        json ? sw::bench::bloodJson(setting, result) : sw::bench::bloodTableRow(setting, result);
                    std::printf("%s\n", line.c_str());
                    std::fflush(stdout);
                }
            }
        } else if (sim == "raster") {
            sw::render::ShaderLibrary shaders(context.device(), sw::render::sourceRoot() / "shaders",
                                              sw::shader::SpirvCache::defaultDirectory());
            if (!json) std::printf("%s\n", sw::bench::rasterTableHeader().c_str());
            for (const auto& setting : sw::bench::rasterSettings(quick)) {
                const auto result = sw::bench::runRasterSetting(context, shaders, setting);
                const std::string line =
                    json ? sw::bench::rasterJson(setting, result) : sw::bench::rasterTableRow(setting, result);
                std::printf("%s\n", line.c_str());
                std::fflush(stdout);
            }
        } else if (sim == "sort") {
            if (!json) std::printf("%s\n", sw::bench::sortTableHeader().c_str());
            for (const auto& setting : sw::bench::sortSettings(quick)) {
                const auto result = sw::bench::runSortSetting(context, setting);
                const std::string line = json ? sw::bench::sortJson(setting, result) : sw::bench::sortTableRow(setting, result);
                std::printf("%s\n", line.c_str());
                std::fflush(stdout);
            }
        } else {
            if (!json) std::printf("%s\n", sw::bench::particleTableHeader().c_str());
            for (const auto& setting : sw::bench::particleSettings(quick)) {
                const auto result = sw::bench::runParticleSetting(context, setting);
                const std::string line =
                    json ? sw::bench::particleJson(setting, result) : sw::bench::particleTableRow(setting, result);
                std::printf("%s\n", line.c_str());
                std::fflush(stdout);
            }
        }
        if (validation && context.validationMessages() != 0) {
            std::fprintf(stderr, "swbench: %d validation messages\n", context.validationMessages());
            return 1;
        }
    } catch (const std::exception& error) {
        std::fprintf(stderr, "swbench: %s\n", error.what());
        return 1;
    }
    return 0;
}
