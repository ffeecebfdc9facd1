#include "spirv_cache.hpp"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <system_error>

#include <unistd.h>

namespace sw::shader {
namespace {

constexpr uint32_t kMagic = 0x32575356; // "VSW2": the second layout, with a checksum
constexpr uint64_t kMostWords = 64u << 20;

// The bytes of an entry with a key of `keySize` bytes and `words` words.
uint64_t entrySize(uint64_t keySize, uint64_t words) { return 4 + 8 + keySize + 8 + 4 * words + 8; }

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

// An entry: the magic, the key's size and the key, the word count and the words, then an
// FNV-1a checksum of every byte before it, so damage anywhere is caught before the words
// reach the driver.
std::optional<std::vector<uint32_t>> SpirvCache::load(const std::string& key) const {
    const auto file = directory_ / "spirv" / (hex64(fnv1a64(key)) + ".spv");
    std::error_code error;
    if (!std::filesystem::exists(file, error)) return std::nullopt;
    const auto damaged = [&](const char* problem) -> std::optional<std::vector<uint32_t>> {
        std::fprintf(stderr, "warning: %s: %s; compiling the shader again\n", file.string().c_str(), problem);
        return std::nullopt;
    };
    const uintmax_t size = std::filesystem::file_size(file, error);
    const uint64_t expected = entrySize(key.size(), 0);
    if (error || size < expected + 4 || size > expected + (uintmax_t{kMostWords} << 2)) return damaged("a damaged entry (its size)");
    std::ifstream in(file, std::ios::binary);
    std::string bytes(size, '\0');
    if (!in.read(bytes.data(), static_cast<std::streamsize>(size))) return damaged("cannot be read");
    uint64_t stored = 0;
    std::memcpy(&stored, bytes.data() + size - sizeof stored, sizeof stored);
    if (stored != fnv1a64(std::string_view(bytes).substr(0, size - sizeof stored))) return damaged("a damaged entry (its checksum)");
    uint32_t magic = 0;
    uint64_t keySize = 0, wordCount = 0;
    std::memcpy(&magic, bytes.data(), sizeof magic);
    std::memcpy(&keySize, bytes.data() + sizeof magic, sizeof keySize);
    if (magic != kMagic) return damaged("not an entry of this version of the cache");
    if (keySize != key.size() || std::string_view(bytes).substr(sizeof magic + sizeof keySize, keySize) != key)
        return damaged("another shader's entry");
    std::memcpy(&wordCount, bytes.data() + sizeof magic + sizeof keySize + keySize, sizeof wordCount);
    if (wordCount == 0 || entrySize(keySize, wordCount) != size) return damaged("a damaged entry (its word count)");
    std::vector<uint32_t> words(wordCount);
    std::memcpy(words.data(), bytes.data() + sizeof magic + sizeof keySize + keySize + sizeof wordCount, wordCount * 4);
    if (words[0] != 0x07230203u) return damaged("not SPIR-V");
    return words;
}

void SpirvCache::store(const std::string& key, const std::vector<uint32_t>& spirv) const {
    std::error_code error;
    const auto dir = directory_ / "spirv";
    // A cache that cannot be written only costs time: said once, the shaders compiled on.
    const auto unwritable = [&](const std::string& why) {
        if (!warnedUnwritable_.exchange(true))
            std::fprintf(stderr, "warning: %s: the SPIR-V cache cannot be written (%s); shaders are compiled every run\n",
                         dir.string().c_str(), why.c_str());
    };
    std::filesystem::create_directories(dir, error);
    if (error) return unwritable(error.message());
    const auto final = dir / (hex64(fnv1a64(key)) + ".spv");
    std::string bytes;
    bytes.reserve(entrySize(key.size(), spirv.size()));
    const auto append = [&](const void* data, size_t size) { bytes.append(static_cast<const char*>(data), size); };
    const uint64_t keySize = key.size(), wordCount = spirv.size();
    append(&kMagic, sizeof kMagic);
    append(&keySize, sizeof keySize);
    append(key.data(), key.size());
    append(&wordCount, sizeof wordCount);
    append(spirv.data(), spirv.size() * 4);
    const uint64_t checksum = fnv1a64(bytes);
    append(&checksum, sizeof checksum);
    // A name no other process or thread writes: parallel tests share one cache folder.
    static std::atomic<uint32_t> counter{0};
    const auto temp = dir / (hex64(fnv1a64(key)) + ".tmp" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    {
        errno = 0; // what the failing write sets, not an older call
        std::ofstream out(temp, std::ios::binary);
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        out.close();
        if (!out) {
            const int reason = errno;
            std::filesystem::remove(temp, error);
            return unwritable(reason ? std::strerror(reason) : "the write failed");
        }
    }
    std::filesystem::rename(temp, final, error); // atomic: readers never see half a file
    if (error) {
        unwritable(error.message());
        std::filesystem::remove(temp, error);
    }
}

} // namespace sw::shader
