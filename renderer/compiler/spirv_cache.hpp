#pragma once
// On-disk cache of SPIR-V, keyed by the preprocessed source, the defines, the stage
// and the compiler version, so a changed header or a new glslang never serves stale code.
#include "shader_compiler.hpp"

#include <atomic>
#include <filesystem>
#include <optional>

namespace sw::shader {

class SpirvCache {
public:
    // An empty directory disables the cache.
    explicit SpirvCache(std::filesystem::path directory);

    // Compiles `file` with `options`, serving it from the cache when the key matches.
    CompiledShader compileFile(const std::filesystem::path& file, const CompileOptions& options);

    const std::filesystem::path& directory() const { return directory_; }

    // The default: $SW_CACHE_DIR, else $XDG_CACHE_HOME/sweetwater, else ~/.cache/sweetwater.
    static std::filesystem::path defaultDirectory();

private:
    std::optional<std::vector<uint32_t>> load(const std::string& key) const;
    void store(const std::string& key, const std::vector<uint32_t>& spirv) const;

    std::filesystem::path directory_;
    mutable std::atomic<bool> warnedUnwritable_{false};
};

// 64-bit FNV-1a; the cache file name is the key's hash, and the file repeats the key to rule out collisions.
uint64_t fnv1a64(std::string_view text);

} // namespace sw::shader
