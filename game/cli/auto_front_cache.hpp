#pragma once
// The auto tier's measured front on disk, one file per device, driver, scene, shaders,
// output size and post effects, so a second launch chooses without measuring. A file
// that does not parse or does not match what it is read for is measured again, with a
// line saying why; a cache that cannot be written costs the next launch a measurement.
#include "auto_front.hpp"
#include "context.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sw::game {

// Everything a measurement depends on, as text: the program (its size and time), the
// device and driver, the scene, the shaders, the settings and the candidates. The file
// repeats it, so a hash collision or a changed driver never serves another's figures.
std::string frontCacheKey(const vk::Context& context, const std::filesystem::path& shaderRoot, const std::string& scene,
                          const render::RenderSettings& settings, const std::vector<Configuration>& candidates);

// A file's identity for the key: its size and a hash of its bytes ("missing" when unreadable).
std::string fileFingerprint(const std::filesystem::path& file);
// A scene file's: a .gltf's with the buffers and images its URIs name.
std::string sceneFingerprint(const std::filesystem::path& file);

class FrontCache {
public:
    // An empty folder disables the cache.
    FrontCache(std::filesystem::path folder, std::string key);
    const std::filesystem::path& file() const { return file_; }

    // The entries for `candidates` in their order (not yet marked dominated), or nothing:
    // no file, or one that does not parse or match (printed, naming the file and the problem).
    std::optional<std::vector<FrontEntry>> read(const std::vector<Configuration>& candidates) const;
    // Atomically; a failure is printed and otherwise ignored.
    void write(const std::vector<FrontEntry>& entries) const;

private:
    std::string key_;
    std::filesystem::path file_;
};

} // namespace sw::game
