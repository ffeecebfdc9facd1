#pragma once
// Pcg32 (O'Neill's PCG XSH RR 64/32): the simulation's only random generator.
// std::rand and the std::*_distribution types are not used anywhere in the
// simulation: their output differs between standard libraries, which would make a
// replay diverge on another platform.
#include <cstdint>

namespace sw::game {

class Pcg32 {
public:
    explicit Pcg32(std::uint64_t seed = 0x853c49e6748fea9bULL, std::uint64_t stream = 0xda3e39cb94b95bdbULL);

    std::uint32_t nextU32();
    // Uniform in [0, 1): the top 24 bits, so every value is exactly representable.
    float nextUnit();
    // Uniform in [-1, 1).
    float nextSigned() { return nextUnit() * 2.0f - 1.0f; }
    // Uniform integer in [0, bound), without modulo bias (rejection sampling).
    std::uint32_t nextBelow(std::uint32_t bound);

    std::uint64_t state() const { return state_; }
    std::uint64_t increment() const { return increment_; }

private:
    std::uint64_t state_ = 0;
    std::uint64_t increment_ = 0;
};

} // namespace sw::game
