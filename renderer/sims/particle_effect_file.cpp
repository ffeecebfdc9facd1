#include "particle_effect_file.hpp"

#include <system_error>

namespace sw::sims {

ParticleEffectFile::ParticleEffectFile(std::filesystem::path path) : path_(std::move(path)) {
    std::error_code code;
    loadedTime_ = std::filesystem::last_write_time(path_, code);
    effect_ = loadParticleEffect(path_);
}

bool ParticleEffectFile::poll() {
    std::error_code code;
    const auto time = std::filesystem::last_write_time(path_, code);
    if (code) { // mid-save editors delete and recreate: try again next poll
        error_ = path_.string() + ": " + code.message();
        return false;
    }
    if (time == loadedTime_) return false;
    loadedTime_ = time; // a broken version is reported once, not on every poll
    try {
        effect_ = loadParticleEffect(path_);
        error_.clear();
        return true;
    } catch (const EffectError& error) {
        error_ = error.what();
        return false;
    }
}

} // namespace sw::sims
