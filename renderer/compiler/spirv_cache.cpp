#include "spirv_cache.hpp"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <system_error>

#include <unistd.h>

namespace sw::shader {
namespace {

constexpr uint32_t kMagic = 0x53575356; // "SWSV"

std::string hex64(uint64_t value) {
    char buffer[17];
    std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(value));
    return buffer;
}

std::string cacheKey(const std::string& preprocessed, const CompileOptions& options) {
    std::string key = compilerVersion();
    key += "\nstage=";
    key += stageName(options.stage);
    key += options.optimize ? " opt" : " noopt";
    key += options.debugLines ? " lines" : " nolines";
    for (const Define& define : options.defines) key += "\n-D" + define.name + "=" + define.value;
    key += "\n";
    key += preprocessed;
    return key;
}

} // namespace

uint64_t fnv1a64(std::string_view text) {
    uint64_t hash = 1469598103934665603ull;
    for (unsigned char c : text) {
        hash ^= c;
        hash *= 1099511628211ull;
    }
    return hash;
}

SpirvCache::SpirvCache(std::filesystem::path directory) : directory_(std::move(directory)) {}

std::filesystem::path SpirvCache::defaultDirectory() {
    if (const char* dir = std::getenv("SW_CACHE_DIR"); dir && *dir) return dir;
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return std::filesystem::path(xdg) / "sweetwater";
    if (const char* home = std::getenv("HOME"); home && *home)
        return std::filesystem::path(home) / ".cache" / "sweetwater";
    return {};
}

CompiledShader SpirvCache::compileFile(const std::filesystem::path& file, const CompileOptions& options) {
    const std::string source = readTextFile(file);
    const std::string name = file.string();
    if (directory_.empty()) return {compileSource(source, name, options), false};

    const std::string key = cacheKey(preprocess(source, name, options), options);
    if (auto cached = load(key)) return {std::move(*cached), true};
    CompiledShader result{compileSource(source, name, options), false};
    store(key, result.spirv);
    return result;
}

std::optional<std::vector<uint32_t>> SpirvCache::load(const std::string& key) const {
    std::ifstream in(directory_ / "spirv" / (hex64(fnv1a64(key)) + ".spv"), std::ios::binary);
    if (!in) return std::nullopt;
    uint32_t magic = 0;
    uint64_t keySize = 0, wordCount = 0;
    in.read(reinterpret_cast<char*>(&magic), sizeof magic);
    in.read(reinterpret_cast<char*>(&keySize), sizeof keySize);
    if (!in || magic != kMagic || keySize != key.size()) return std::nullopt;
    std::string storedKey(keySize, '\0');
    in.read(storedKey.data(), static_cast<std::streamsize>(keySize));
    in.read(reinterpret_cast<char*>(&wordCount), sizeof wordCount);
    if (!in || storedKey != key || wordCount == 0 || wordCount > (64u << 20)) return std::nullopt;
    std::vector<uint32_t> words(wordCount);
    in.read(reinterpret_cast<char*>(words.data()), static_cast<std::streamsize>(wordCount * 4));
    if (!in || words[0] != 0x07230203u) return std::nullopt;
    return words;
}

void SpirvCache::store(const std::string& key, const std::vector<uint32_t>& spirv) const {
    std::error_code error;
    const auto dir = directory_ / "spirv";
    std::filesystem::create_directories(dir, error);
    if (error) return; // a cache that cannot be written only costs time
    const auto final = dir / (hex64(fnv1a64(key)) + ".spv");
    // A name no other process or thread writes: parallel tests share one cache folder.
    static std::atomic<uint32_t> counter{0};
    const auto temp = dir / (hex64(fnv1a64(key)) + ".tmp" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    {
        std::ofstream out(temp, std::ios::binary);
        const uint64_t keySize = key.size(), wordCount = spirv.size();
        out.write(reinterpret_cast<const char*>(&kMagic), sizeof kMagic);
        out.write(reinterpret_cast<const char*>(&keySize), sizeof keySize);
        out.write(key.data(), static_cast<std::streamsize>(key.size()));
        out.write(reinterpret_cast<const char*>(&wordCount), sizeof wordCount);
        out.write(reinterpret_cast<const char*>(spirv.data()), static_cast<std::streamsize>(spirv.size() * 4));
        if (!out) {
            std::filesystem::remove(temp, error);
            return;
        }
    }
    std::filesystem::rename(temp, final, error); // atomic: readers never see half a file
    if (error) std::filesystem::remove(temp, error);
}

} // namespace sw::shader
