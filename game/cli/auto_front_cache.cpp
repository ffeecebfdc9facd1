#include "auto_front_cache.hpp"

#include "json_file.hpp"
#include "spirv_cache.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <fstream>
#include <iterator>
#include <sstream>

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

// The program itself, by its size and time: a new build may change what a pass costs.
std::string programFingerprint() {
    std::error_code error;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
    if (error) return "unknown";
    const uintmax_t size = std::filesystem::file_size(self, error);
    const auto time = std::filesystem::last_write_time(self, error);
    if (error) return "unknown";
    return std::to_string(size) + "@" + std::to_string(time.time_since_epoch().count());
}

} // namespace

std::string fileFingerprint(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return "missing";
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return std::to_string(bytes.size()) + ":" + hex(shader::fnv1a64(bytes));
}

std::string sceneFingerprint(const std::filesystem::path& file) {
    std::string fingerprint = fileFingerprint(file);
    if (file.extension() != ".gltf") return fingerprint; // a .glb holds its buffers and images
    std::ifstream in(file);
    const nlohmann::json json = nlohmann::json::parse(in, nullptr, false);
    if (json.is_discarded() || !json.is_object()) return fingerprint;
    for (const char* kind : {"buffers", "images"}) {
        const auto list = json.find(kind);
        if (list == json.end() || !list->is_array()) continue;
        for (const nlohmann::json& item : *list) {
            const auto uri = item.is_object() ? item.find("uri") : item.end();
            if (uri == item.end() || !uri->is_string() || uri->get<std::string>().rfind("data:", 0) == 0) continue;
            fingerprint += " " + uri->get<std::string>() + "=" + fileFingerprint(file.parent_path() / uri->get<std::string>());
        }
    }
    return fingerprint;
}

std::string frontCacheKey(const vk::Context& context, const std::filesystem::path& shaderRoot, const std::string& scene,
                          const render::RenderSettings& settings, const std::vector<Configuration>& candidates) {
    const VkPhysicalDeviceProperties& device = context.device().properties();
    std::ostringstream key;
    key << "sweetwater auto front " << kFormatVersion << "\n";
    key << "program " << programFingerprint() << "\n";
    key << "device " << device.deviceName << " vendor " << device.vendorID << " id " << device.deviceID << " driver "
        << device.driverVersion << " cache ";
    for (const uint8_t byte : device.pipelineCacheUUID) key << std::hex << std::setw(2) << std::setfill('0') << int(byte) << std::dec;
    key << "\nscene " << scene << "\nshaders " << folderFingerprint(shaderRoot) << "\n";
    key << "size " << settings.width << "x" << settings.height << " shadow map " << settings.shadowMapSize
        << " frames in flight " << settings.framesInFlight << "\npost";
    for (const render::PostEffectChoice& effect : settings.post)
        key << " " << effect.name << "=" << effect.argument << (effect.argument.empty() ? "" : " " + fileFingerprint(effect.argument));
    key << "\ncandidates";
    for (const Configuration& candidate : candidates) key << " [" << describe(candidate) << "]";
    return key.str();
}

FrontCache::FrontCache(std::filesystem::path folder, std::string key) : key_(std::move(key)) {
    if (!folder.empty()) file_ = folder / "auto-front" / (hex(shader::fnv1a64(key_)) + ".json");
}

std::optional<std::vector<FrontEntry>> FrontCache::read(const std::vector<Configuration>& candidates) const {
    std::error_code missing;
    if (file_.empty() || !std::filesystem::exists(file_, missing)) return std::nullopt;
    const auto refuse = [&](const std::string& problem) {
        std::printf("auto: %s: %s; measuring again\n", file_.string().c_str(), problem.c_str());
        return std::nullopt;
    };
    std::ifstream in(file_);
    const nlohmann::json json = nlohmann::json::parse(in, nullptr, false);
    if (json.is_discarded() || !json.is_object()) return refuse("not a JSON object");
    const auto key = json.find("key");
    if (key == json.end() || !key->is_string() || key->get<std::string>() != key_)
        return refuse("measured for another device, driver, program, scene or set of candidates");
    const auto entries = json.find("entries");
    if (entries == json.end() || !entries->is_array() || entries->size() != candidates.size())
        return refuse("not one entry per candidate");
    std::vector<FrontEntry> result;
    std::string problem;
    for (size_t i = 0; i < candidates.size(); ++i) {
        const auto entry = entryFromJson((*entries)[i], problem);
        if (!entry) return refuse(problem);
        if (!(entry->configuration == candidates[i])) return refuse("entry " + std::to_string(i) + " is not " + describe(candidates[i]));
        result.push_back(*entry);
    }
    return result;
}

void FrontCache::write(const std::vector<FrontEntry>& entries) const {
    if (file_.empty()) return;
    nlohmann::json json{{"key", key_}, {"entries", nlohmann::json::array()}};
    for (const FrontEntry& entry : entries) {
        // JSON has no NaN: a figure that is not a number would come back as null.
        if (!std::isfinite(entry.ms) || !std::isfinite(entry.error)) return;
        json["entries"].push_back(entryJson(entry));
    }
    try {
        writeJsonFile(file_, json);
    } catch (const std::exception& failure) {
        std::printf("auto: %s; the next launch measures again\n", failure.what());
    }
}

} // namespace sw::game
