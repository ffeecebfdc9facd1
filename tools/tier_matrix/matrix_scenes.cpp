#include "matrix_scenes.hpp"

#include <cstdio>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace sw::matrix {
namespace {

std::string postEffectNames() {
    std::string names;
    for (const render::PostEffectKind& kind : render::postEffectKinds())
        names += (names.empty() ? "" : ", ") + std::string(kind.name) + (kind.argument.empty() ? "" : "=FILE");
    return names;
}

} // namespace

std::vector<MatrixScene> readSceneList(const std::filesystem::path& listFile) {
    std::ifstream in(listFile);
    if (!in) throw std::runtime_error(listFile.string() + ": cannot open the scene list");
    std::vector<MatrixScene> scenes;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        if (const size_t hash = line.find('#'); hash != std::string::npos) line.erase(hash);
        std::istringstream words(line);
        std::string name, path;
        if (!(words >> name)) continue;
        const std::string where = listFile.string() + ":" + std::to_string(number);
        if (!(words >> path)) throw std::runtime_error(where + ": expected 'NAME PATH [blood] [smoke] [POST EFFECT ...]'");
        MatrixScene scene{name, (listFile.parent_path() / path).lexically_normal()};
        for (std::string option; words >> option;) {
            if (option == "blood" || option == "smoke") {
                (option == "blood" ? scene.blood : scene.smoke) = true;
                continue;
            }
            const size_t equals = option.find('=');
            const std::string effect = option.substr(0, equals);
            const render::PostEffectKind* kind = render::findPostEffect(effect);
            const bool wantsFile = kind && !kind->argument.empty();
            if (!kind || wantsFile != (equals != std::string::npos))
                throw std::runtime_error(where + ": unknown option '" + option +
                                         "' (expected blood, smoke, or a post effect: " + postEffectNames() + ")");
            const std::string file = wantsFile ? (listFile.parent_path() / option.substr(equals + 1)).lexically_normal().string() : "";
            scene.post.push_back({effect, file});
        }
        if (name.find_first_of("/\\.") != std::string::npos)
            throw std::runtime_error(listFile.string() + ":" + std::to_string(number) + ": scene name '" + name +
                                     "' must not contain '/', '\\' or '.' (it names a folder)");
        scenes.push_back(scene);
    }
    if (scenes.empty()) throw std::runtime_error(listFile.string() + ": no scenes listed");
    return scenes;
}

std::vector<MatrixConfig> matrixConfigs(const std::vector<float>& renderScales) {
    std::vector<MatrixConfig> configs;
    for (tiers::Tier tier : tiers::kAllTiers) configs.push_back({std::string(tiers::tierName(tier)), tier});
    for (const render::Ps11LightingName& lighting : render::kPs11LightingNames)
        if (lighting.lighting != render::Ps11Lighting::SinglePass)
            configs.push_back({"ps1.1-" + std::string(lighting.name), tiers::Tier::PS11, lighting.lighting});
    for (float scale : renderScales)
        for (tiers::Tier tier : tiers::kAllTiers) {
            char name[32];
            std::snprintf(name, sizeof name, "%s@%g", std::string(tiers::tierName(tier)).c_str(), static_cast<double>(scale));
            configs.push_back({name, tier, render::Ps11Lighting::SinglePass, scale});
        }
    return configs;
}

} // namespace sw::matrix
