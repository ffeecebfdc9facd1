#include "auto_front_cache.hpp"

#include "spirv_cache.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>
#include <unistd.h>

namespace sw::game {
namespace {

constexpr int kFormatVersion = 1;

std::string hex(uint64_t value) {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
    return text;
}

// The shaders' sources by relative path: an edited shader changes what a tier costs.
std::string folderFingerprint(const std::filesystem::path& root) {
    std::vector<std::filesystem::path> files;
    std::error_code error;
    for (auto it = std::filesystem::recursive_directory_iterator(root, error); !error && it != decltype(it)(); it.increment(error))
        if (it->is_regular_file()) files.push_back(it->path());
    std::sort(files.begin(), files.end());
    std::string all;
    for (const auto& file : files) all += file.lexically_relative(root).string() + "=" + fileFingerprint(file) + ";";
    return hex(shader::fnv1a64(all));
}

std::optional<FrontEntry> parseEntry(const nlohmann::json& json, std::string& problem) {
    if (!json.is_object()) return problem = "an entry is not an object", std::nullopt;
    const auto tier = tiers::parseTier(json.value("tier", ""));
    const auto lighting = render::ps11LightingNamed(json.value("ps11_lighting", ""));
    const double scale = json.value("render_scale", -1.0), ms = json.value("ms", -1.0), error = json.value("error", -1.0);
    if (!tier) return problem = "an entry's tier is not ps1.1, ps2.0 or ps3.0", std::nullopt;
    if (!lighting) return problem = "an entry's ps11_lighting is not single or multipass", std::nullopt;
    if (!(scale >= 0.5 && scale <= 1.0)) return problem = "an entry's render_scale is outside 0.5 to 1", std::nullopt;
    if (!(std::isfinite(ms) && ms > 0.0)) return problem = "an entry's ms is not a positive number", std::nullopt;
    if (!(std::isfinite(error) && error >= 0.0 && error <= 1.0)) return problem = "an entry's error is outside 0 to 1", std::nullopt;
    return FrontEntry{{*tier, *lighting, static_cast<float>(scale)}, ms, error, false};
}

} // namespace

std::string fileFingerprint(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return "missing";
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return std::to_string(bytes.size()) + ":" + hex(shader::fnv1a64(bytes));
}

std::string frontCacheKey(const vk::Context& context, const std::filesystem::path& shaderRoot, const std::string& scene,
                          const render::RenderSettings& settings, const std::vector<Configuration>& candidates) {
    const VkPhysicalDeviceProperties& device = context.device().properties();
    std::ostringstream key;
    key << "sweetwater auto front " << kFormatVersion << "\n";
    key << "device " << device.deviceName << " vendor " << device.vendorID << " id " << device.deviceID << " driver "
        << device.driverVersion << " cache ";
    for (const uint8_t byte : device.pipelineCacheUUID) key << std::hex << int(byte) << std::dec;
    key << "\nscene " << scene << "\nshaders " << folderFingerprint(shaderRoot) << "\n";
    key << "size " << settings.width << "x" << settings.height << " shadow map " << settings.shadowMapSize
        << " frames in flight " << settings.framesInFlight << "\npost";
    for (const render::PostEffectChoice& effect : settings.post) key << " " << effect.name << "=" << effect.argument;
    key << "\ncandidates";
    for (const Configuration& candidate : candidates) key << " [" << describe(candidate) << "]";
    return key.str();
}

FrontCache::FrontCache(std::filesystem::path folder, std::string key) : key_(std::move(key)) {
    if (!folder.empty()) file_ = folder / "auto-front" / (hex(shader::fnv1a64(key_)) + ".json");
}

std::optional<std::vector<FrontEntry>> FrontCache::read(const std::vector<Configuration>& candidates) const {
    if (file_.empty() || !std::filesystem::exists(file_)) return std::nullopt;
    const auto refuse = [&](const std::string& problem) {
        std::printf("auto: %s: %s; measuring again\n", file_.string().c_str(), problem.c_str());
        return std::nullopt;
    };
    std::ifstream in(file_);
    const nlohmann::json json = nlohmann::json::parse(in, nullptr, false);
    if (json.is_discarded() || !json.is_object()) return refuse("not a JSON object");
    if (json.value("key", "") != key_) return refuse("measured for another device, driver, scene or set of candidates");
    const auto entries = json.find("entries");
    if (entries == json.end() || !entries->is_array() || entries->size() != candidates.size())
        return refuse("not one entry per candidate");
    std::vector<FrontEntry> result;
    std::string problem;
    for (size_t i = 0; i < candidates.size(); ++i) {
        const auto entry = parseEntry((*entries)[i], problem);
        if (!entry) return refuse(problem);
        if (!(entry->configuration == candidates[i])) return refuse("entry " + std::to_string(i) + " is not " + describe(candidates[i]));
        result.push_back(*entry);
    }
    return result;
}

void FrontCache::write(const std::vector<FrontEntry>& entries) const {
    if (file_.empty()) return;
    nlohmann::json json{{"key", key_}, {"entries", nlohmann::json::array()}};
    for (const FrontEntry& entry : entries)
        json["entries"].push_back({{"tier", std::string(tiers::tierName(entry.configuration.tier))},
                                   {"ps11_lighting", render::ps11LightingName(entry.configuration.ps11Lighting)},
                                   {"render_scale", entry.configuration.renderScale},
                                   {"ms", entry.ms},
                                   {"error", entry.error}});
    std::error_code error;
    std::filesystem::create_directories(file_.parent_path(), error);
    const std::filesystem::path temp = file_.string() + ".tmp-" + std::to_string(::getpid());
    {
        std::ofstream out(temp);
        out << json.dump(2) << "\n";
        out.close();
        if (!out) {
            std::filesystem::remove(temp, error);
            std::printf("auto: cannot write %s; the next launch measures again\n", file_.string().c_str());
            return;
        }
    }
    std::filesystem::rename(temp, file_, error);
    if (error) {
        const std::string reason = error.message();
        std::filesystem::remove(temp, error);
        std::printf("auto: cannot write %s (%s); the next launch measures again\n", file_.string().c_str(), reason.c_str());
    }
}

} // namespace sw::game
