#pragma once
// A colour lookup table in the .cube format that Resolve, Photoshop and OCIO write (Adobe's
// Cube LUT specification 1.0): a 1D table (LUT_1D_SIZE, each channel on its own) or a 3D
// one (LUT_3D_SIZE, red varying fastest), over DOMAIN_MIN..DOMAIN_MAX (or Resolve's
// LUT_*_INPUT_RANGE). Its values map display-encoded (sRGB) colour to display-encoded colour.
#include <array>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace sw::render {

class CubeLutError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The limits a file may claim, checked before anything is allocated.
struct CubeLutLimits {
    static constexpr uint32_t max3dSize = 256;   // the specification's own limit
    static constexpr uint32_t max1dSize = 65536;
    static constexpr uintmax_t maxFileBytes = uintmax_t{512} << 20;
};

using Rgb = std::array<float, 3>;

struct CubeLut {
    std::string title;
    bool threeD = true;
    uint32_t size = 0; // entries per axis
    Rgb domainMin{0.0f, 0.0f, 0.0f};
    Rgb domainMax{1.0f, 1.0f, 1.0f};
    std::vector<Rgb> table; // 1D: size entries; 3D: size^3, index r + g size + b size^2
    std::vector<std::string> ignored; // keywords the file has that change nothing here (LUT_IN_VIDEO_RANGE, ...)

    // The table at `rgb` (clamped to the domain): per channel linearly (1D), trilinearly (3D).
    Rgb sample(const Rgb& rgb) const;
};

// Throws CubeLutError "NAME:LINE: what is wrong" (or "NAME: ..." for the whole file).
CubeLut parseCubeLut(std::string_view text, const std::string& sourceName);
CubeLut loadCubeLut(const std::filesystem::path& file);

} // namespace sw::render
