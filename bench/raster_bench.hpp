#pragma once
// `swbench raster`: what one full-screen pass costs on the device, by what it shades.
// Each probe clears a colour target (the scene's R8G8B8A8_SRGB) and a D32 depth target
// and draws one triangle over every pixel with depth test and write, as the lit pass's
// surfaces do. The differences between rows price a texture read, a shadow compare and
// one ps3.0 point light; the first row is the floor any pass pays on a CPU rasteriser.
#include <cstdint>
#include <string>
#include <vector>

namespace sw::vk { class Context; }
namespace sw::render { class ShaderLibrary; }

namespace sw::bench {

struct RasterSetting {
    std::string probe;  // what the pass shades (rasterProbes)
    uint32_t width = 1280, height = 720;
    uint32_t passes = 12; // timed, in one submission
};

struct RasterResult {
    double msPerPass = 0.0;          // wall time from submitting the timed passes to their fence, per pass
    double timestampMsPerPass = 0.0; // the median of the device's timestamps around each pass
    int64_t fragments = -1;      // fragment shader invocations of one pass; -1 where not counted
    double nsPerPixel = 0.0;     // msPerPass over the target's pixels
};

std::vector<RasterSetting> rasterSettings(bool quick);
RasterResult runRasterSetting(vk::Context& context, render::ShaderLibrary& shaders, const RasterSetting& setting);
std::string rasterJson(const RasterSetting& setting, const RasterResult& result);
std::string rasterTableHeader();
std::string rasterTableRow(const RasterSetting& setting, const RasterResult& result);

} // namespace sw::bench
