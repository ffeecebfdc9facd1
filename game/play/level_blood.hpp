#pragma once
// The blood field on the level: the hull faces behind the play plane (materials with
// extras.blood, placed in one atlas by the level generator), fed by the splatter that
// wounds and deaths throw at them (game_effects.hpp). It runs only while blood may still
// move: a splatter wakes it for a few seconds (the drops' flight), and it stays awake
// while the GPU's own count of active tiles, read back a frame-ring turn late, says blood
// is moving. Asleep, the film keeps showing the last display, and every few seconds one
// pass dries the field for the whole time slept, until the readback says nothing is wet;
// after that it records no work at all.
// The film is drawn only around where splatter was thrown (BloodFilmInput::regions).
#include "blood_atlas.hpp"
#include "frame_state.hpp"
#include "particle_system.hpp"
#include "render_settings.hpp"

#include "blood_gpu.hpp"

#include <array>
#include <memory>
#include <optional>

namespace sw::game {

// The one table of the level's blood settings.
struct LevelBloodSettings {
    uint32_t atlasSize = 512;   // the level generator lays its charts out on this many texels
    double speed = 30.0;        // texels per second at full slope
    double threshold = 0.03;    // units: thinner films stop (the trail)
    double dryRate = 0.02;      // 1/s
    float awakeSeconds = 3.0f;  // after a splatter: its drops' flight, then the active-tile count decides
    float sleepingDryingSeconds = 2.0f; // asleep and still wet: one drying pass this often
    // Where a splatter's blood can end up around its origin: 1.8 m aside, 1.5 m up, and
    // 3.5 m down (where it runs). The film costs its area on the screen.
    glm::vec3 reachBelow{1.8f, 3.5f, 3.0f};
    glm::vec3 reachAbove{1.8f, 1.5f, 3.0f};
};
inline constexpr LevelBloodSettings kLevelBloodSettings{};

class LevelBlood {
public:
    // A level without receivers has no field: every call is then a no-op.
    LevelBlood(vk::Context& context, const scene::Scene& levelScene);

    bool hasField() const { return blood_ != nullptr; }
    // The receivers' collision boxes (surface 0) for the particles that deposit.
    const std::vector<sims::gpu::ParticleBox>& receiverBoxes() const { return atlas_.boxes; }
    // Renderers run `framesInFlight` frames at once: a readback is safe that many frames later.
    void setFramesInFlight(uint32_t framesInFlight);
    void noteSplatter(glm::vec3 position);
    // In a frame, after the particles declared their step (`particles`, or null when they
    // did not step): the field's pass when it is awake (taking the step's deposits) or
    // drying asleep, and the film's input either way.
    void declare(render::FrameState& frame, render::ParticleSystem* particles, float seconds);

    uint64_t framesSimulated() const { return framesSimulated_; } // awake frames: flow and drying
    sims::GpuBlood* field() { return blood_.get(); }              // null without receivers (tests seed it)
    uint64_t dryingPasses() const { return dryingPasses_; }       // asleep: drying alone
    double unitsOnTheLevel(); // wet + dried, read back from the device

private:
    render::BloodAtlas atlas_;
    std::unique_ptr<sims::GpuBlood> blood_;
    sims::BloodParams params_;
    std::vector<scene::Bounds> regions_; // disjoint: a splatter that overlaps one grows it
    float awakeFor_ = 0.0f;
    float asleepFor_ = 0.0f;    // since the last drying pass, while asleep
    bool mayBeWet_ = false;     // until a readback recorded after the last splatter says no tile is wet
    uint64_t splatters_ = 0;
    uint64_t framesSimulated_ = 0, dryingPasses_ = 0;
    uint32_t framesInFlight_ = render::RenderSettings{}.framesInFlight; // setFramesInFlight: the renderer's
    // What each activity slot's readback was recorded after.
    struct SlotRecord {
        bool pending = false;     // a readback waits in the slot
        bool driedAsleep = false; // from a drying pass while asleep: only such a count of 0 wet
                                  // tiles means the field is dry (awake, drops may still be in flight)
        uint64_t splatters = 0;   // splatters_ when it was recorded
        uint64_t declaredAt = 0;  // declared_ then: it can be read framesInFlight_ frames later
    };
    void readFinished(float seconds);
    std::array<SlotRecord, sims::GpuBlood::kActivitySlots> slots_{};
    uint64_t declared_ = 0;       // frames declared
    uint32_t recorded_ = 0;       // frames that recorded work: the next readback slot
};

} // namespace sw::game
