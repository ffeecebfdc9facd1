#pragma once
// The comparison scenes of the tier matrix, read from a list file: one "NAME PATH" per
// line, PATH relative to the list file's folder, optionally followed by options: "blood"
// (the scene's blood receivers get spray and a running field, blood_runner.hpp), "smoke"
// (assets/effects/smoke.json rising from the floor under the scene's centre: additive at
// ps1.1 and ps2.0, sorted and soft at ps3.0), and the name of any post effect
// (post_effect.hpp's table: NAME, or NAME=FILE for one that takes a file, the file
// relative to the list's folder); '#' starts a comment.
#include "post_effect.hpp"
#include "render_settings.hpp"

#include "sw/tiers/tier.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace sw::matrix {

struct MatrixScene {
    std::string name;
    std::filesystem::path file;
    bool blood = false;
    bool smoke = false;
    std::vector<render::PostEffectChoice> post;
};

// A column of the matrix: a tier, how ps1.1 lights, the render scale. Its name names the image.
struct MatrixConfig {
    std::string name;
    tiers::Tier tier = tiers::Tier::PS30;
    render::Ps11Lighting ps11Lighting = render::Ps11Lighting::SinglePass;
    float renderScale = 1.0f;
};

// Every tier as it renders by default, then ps1.1's other lighting ("ps1.1-multipass"),
// then every tier at each of `renderScales` ("ps2.0@0.5").
std::vector<MatrixConfig> matrixConfigs(const std::vector<float>& renderScales = {});

// Throws std::runtime_error naming the list file and line for a malformed entry.
std::vector<MatrixScene> readSceneList(const std::filesystem::path& listFile);

} // namespace sw::matrix
