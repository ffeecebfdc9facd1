#pragma once
// An effect file that reloads itself when it changes on disk: poll() compares the
// modification time. A broken edit keeps the last good effect and reports why.
#include "particle_effect.hpp"

#include <filesystem>
#include <string>

namespace sw::sims {

class ParticleEffectFile {
public:
    // Throws EffectError when the file cannot be read or parsed: there is no good effect yet.
    explicit ParticleEffectFile(std::filesystem::path path);

    // True when the file changed and the new text parsed: effect() is the new one.
    // False when unchanged, or when the edit is broken: then error() says why and
    // effect() is still the last good one.
    bool poll();

    const ParticleEffect& effect() const { return effect_; }
    const std::string& error() const { return error_; } // empty after a good load
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
    std::filesystem::file_time_type loadedTime_{};
    ParticleEffect effect_;
    std::string error_;
};

} // namespace sw::sims
