#include "particle_effect.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace sw::sims {
namespace {

using nlohmann::json;

// Every field an effect file may hold; any other key is a typo and an error.
const std::set<std::string> kFields = {"name", "blend", "rate", "burst", "lifetime", "speed", "cone_degrees",
                                       "direction", "gravity", "drag", "collide", "restitution", "deposit_blood",
                                       "size_over_life", "colour_over_life"};
// Fields without which an effect means nothing.
const std::set<std::string> kRequired = {"name", "blend", "lifetime", "speed", "size_over_life", "colour_over_life"};

class Reader {
public:
    Reader(const json& root, std::string source) : root_(root), source_(std::move(source)) {}

    [[noreturn]] void fail(const std::string& field, const std::string& what) const {
        throw EffectError(source_ + ": field '" + field + "': " + what);
    }
    bool has(const std::string& field) const { return root_.contains(field); }

    double number(const json& value, const std::string& field, double lo, double hi) const {
        if (!value.is_number()) fail(field, "must be a number, got " + value.dump());
        const double x = value.get<double>();
        if (!std::isfinite(x) || x < lo || x > hi) {
            std::ostringstream range;
            range << "must be in [" << lo << ", " << hi << "], got " << value.dump();
            fail(field, range.str());
        }
        return x;
    }
    float number(const std::string& field, double lo, double hi) const {
        return static_cast<float>(number(root_.at(field), field, lo, hi));
    }
    template <size_t N>
    std::array<float, N> numbers(const json& value, const std::string& field, double lo, double hi) const {
        if (!value.is_array() || value.size() != N) fail(field, "must be an array of " + std::to_string(N) + " numbers");
        std::array<float, N> out{};
        for (size_t i = 0; i < N; ++i)
            out[i] = static_cast<float>(number(value[i], field + "[" + std::to_string(i) + "]", lo, hi));
        return out;
    }
    template <size_t N> std::array<float, N> numbers(const std::string& field, double lo, double hi) const {
        return numbers<N>(root_.at(field), field, lo, hi);
    }
    // [min, max] with min <= max.
    std::array<float, 2> range(const std::string& field, double lo, double hi) const {
        const auto r = numbers<2>(field, lo, hi);
        if (r[0] > r[1]) fail(field, "min is above max");
        return r;
    }
    bool boolean(const std::string& field) const {
        if (!root_.at(field).is_boolean()) fail(field, "must be true or false");
        return root_.at(field).get<bool>();
    }
    std::string string(const std::string& field) const {
        if (!root_.at(field).is_string()) fail(field, "must be a string");
        return root_.at(field).get<std::string>();
    }
    const json& at(const std::string& field) const { return root_.at(field); }

private:
    const json& root_;
    std::string source_;
};

constexpr double kHuge = 1e6; // bounds that only reject nonsense (and keep floats finite)

} // namespace

ParticleEffect parseParticleEffect(const std::string& text, const std::string& source) {
    json root;
    try {
        root = json::parse(text);
    } catch (const json::exception& error) { // parse_error, and out_of_range for a number past double
        throw EffectError(source + ": not JSON: " + error.what());
    }
    if (!root.is_object()) throw EffectError(source + ": the effect must be a JSON object");
    const Reader read(root, source);
    for (const auto& [key, value] : root.items())
        if (!kFields.count(key)) read.fail(key, "unknown field");
    for (const auto& field : kRequired)
        if (!read.has(field)) read.fail(field, "missing");

    ParticleEffect effect;
    effect.name = read.string("name");
    const std::string blend = read.string("blend");
    if (blend == "additive") effect.blend = ParticleBlend::Additive;
    else if (blend == "alpha") effect.blend = ParticleBlend::Alpha;
    else read.fail("blend", "must be \"additive\" or \"alpha\", got \"" + blend + "\"");
    if (read.has("rate")) effect.rate = static_cast<double>(read.number("rate", 0.0, kHuge));
    if (read.has("burst")) effect.burst = static_cast<uint32_t>(read.number("burst", 0.0, kHuge));
    if (effect.rate == 0.0 && effect.burst == 0) read.fail("rate", "rate and burst are both 0: the effect emits nothing");
    effect.lifetime = read.range("lifetime", 1e-3, kHuge);
    effect.speed = read.range("speed", 0.0, kHuge);
    if (read.has("cone_degrees")) effect.coneDegrees = read.number("cone_degrees", 0.0, 180.0);
    if (read.has("direction")) {
        effect.direction = read.numbers<3>("direction", -kHuge, kHuge);
        const auto& d = effect.direction;
        if (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] < 1e-12f) read.fail("direction", "must not be zero");
    }
    if (read.has("gravity")) effect.gravity = read.numbers<3>("gravity", -kHuge, kHuge);
    if (read.has("drag")) effect.drag = read.number("drag", 0.0, kHuge);
    if (read.has("collide")) effect.collide = read.boolean("collide");
    if (read.has("restitution")) effect.restitution = read.number("restitution", 0.0, 1.0);
    if (read.has("deposit_blood")) effect.depositBlood = read.number("deposit_blood", 0.0, kHuge);
    if (effect.depositBlood > 0.0f && !effect.collide) read.fail("deposit_blood", "blood spray must have \"collide\": true");
    effect.sizeOverLife = read.numbers<SW_PARTICLE_CURVE_KEYS>("size_over_life", 0.0, kHuge);
    const json& colours = read.at("colour_over_life");
    if (!colours.is_array() || colours.size() != SW_PARTICLE_CURVE_KEYS)
        read.fail("colour_over_life", "must be an array of " + std::to_string(SW_PARTICLE_CURVE_KEYS) + " [r, g, b, a]");
    for (size_t k = 0; k < SW_PARTICLE_CURVE_KEYS; ++k)
        effect.colourOverLife[k] =
            read.numbers<4>(colours[k], "colour_over_life[" + std::to_string(k) + "]", 0.0, kHuge);
    return effect;
}

ParticleEffect loadParticleEffect(const std::filesystem::path& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) throw EffectError(path.string() + ": cannot open");
    std::ostringstream text;
    text << file.rdbuf();
    return parseParticleEffect(text.str(), path.string());
}

gpu::ParticleEmitter emitterFor(const ParticleEffect& effect, std::array<float, 3> origin, uint32_t seed) {
    gpu::ParticleEmitter e{};
    e.originX = origin[0];
    e.originY = origin[1];
    e.originZ = origin[2];
    e.coneCos = static_cast<float>(std::cos(static_cast<double>(effect.coneDegrees) * 3.14159265358979 / 180.0));
    e.dirX = effect.direction[0];
    e.dirY = effect.direction[1];
    e.dirZ = effect.direction[2];
    e.speedMin = effect.speed[0];
    e.speedMax = effect.speed[1];
    e.lifetimeMin = effect.lifetime[0];
    e.lifetimeMax = effect.lifetime[1];
    e.drag = effect.drag;
    e.accelX = effect.gravity[0];
    e.accelY = effect.gravity[1];
    e.accelZ = effect.gravity[2];
    e.restitution = effect.restitution;
    e.flags = (effect.collide ? SW_PARTICLE_COLLIDE : 0u) | (effect.depositBlood > 0.0f ? SW_PARTICLE_DEPOSIT : 0u) |
              (effect.blend == ParticleBlend::Additive ? SW_PARTICLE_ADDITIVE : 0u);
    e.depositAmount = effect.depositBlood;
    for (uint32_t k = 0; k < SW_PARTICLE_CURVE_KEYS; ++k) {
        e.size[k] = effect.sizeOverLife[k];
        for (uint32_t c = 0; c < 4; ++c) e.colour[4 * k + c] = effect.colourOverLife[k][c];
    }
    e.seed = seed;
    return e;
}

} // namespace sw::sims
