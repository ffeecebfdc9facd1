#include "level_blood.hpp"

#include "blood_field_pass.hpp"

#include <glm/common.hpp>

#include <algorithm>

namespace sw::game {

LevelBlood::LevelBlood(vk::Context& context, const scene::Scene& levelScene) {
    if (!render::hasBloodReceivers(levelScene)) return;
    atlas_ = render::buildBloodAtlas(levelScene, kLevelBloodSettings.atlasSize, kLevelBloodSettings.atlasSize);
    if (atlas_.boxes.empty()) return;
    blood_ = std::make_unique<sims::GpuBlood>(context, atlas_.surface, sims::BloodStorage::Fixed32);
    params_.speed = kLevelBloodSettings.speed;
    params_.threshold = kLevelBloodSettings.threshold;
    params_.gravityX = params_.gravityY = 0.0f; // the atlas holds the gravity along each face
    params_.dryRate = kLevelBloodSettings.dryRate;
}

void LevelBlood::setFramesInFlight(uint32_t framesInFlight) {
    framesInFlight_ = std::clamp(framesInFlight, 1u, sims::GpuBlood::kActivitySlots);
}

void LevelBlood::noteSplatter(glm::vec3 position) {
    if (!blood_) return;
    scene::Bounds reach{position - kLevelBloodSettings.reachBelow, position + kLevelBloodSettings.reachAbove};
    // Merge every region the new one overlaps, until none does: the list stays disjoint.
    for (bool merged = true; merged;) {
        merged = false;
        for (auto it = regions_.begin(); it != regions_.end(); ++it) {
            if (!scene::overlaps(*it, reach)) continue;
            reach = {glm::min(it->min, reach.min), glm::max(it->max, reach.max)};
            regions_.erase(it);
            merged = true;
            break;
        }
    }
    regions_.push_back(reach);
    awakeFor_ = kLevelBloodSettings.awakeSeconds;
    asleepFor_ = 0.0f;
    mayBeWet_ = true;
    ++splatters_;
}

// Every readback whose frame has finished (the frame ring waited for the fence of the frame
// declared framesInFlight_ frames ago before this one), oldest or not: each counts alone.
void LevelBlood::readFinished(float seconds) {
    for (uint32_t slot = 0; slot < slots_.size(); ++slot) {
        SlotRecord& record = slots_[slot];
        if (!record.pending || declared_ - record.declaredAt < framesInFlight_) continue;
        record.pending = false;
        const sims::GpuBlood::Activity activity = blood_->activityAt(slot);
        // Blood still moving keeps the field awake past the splatter's few seconds.
        if (awakeFor_ > 0.0f && activity.movingTiles > 0)
            awakeFor_ = std::max(awakeFor_, seconds * static_cast<float>(framesInFlight_ + 1));
        // Nothing wet, as of a drying pass asleep after the last splatter: nothing left to dry.
        if (record.driedAsleep && record.splatters == splatters_ && activity.wetTiles == 0) mayBeWet_ = false;
    }
}

void LevelBlood::declare(render::FrameState& frame, render::ParticleSystem* particles, float seconds) {
    if (!blood_) return;
    ++declared_;
    readFinished(seconds);
    const bool awake = awakeFor_ > 0.0f;
    bool runs = awake;
    if (!awake && mayBeWet_) {
        asleepFor_ += seconds;
        if (asleepFor_ >= kLevelBloodSettings.sleepingDryingSeconds) {
            runs = sims::dryFraction32(params_.dryRate, asleepFor_) != 0;
            if (!runs) mayBeWet_ = false; // drying is off: nothing will ever change while it sleeps
        }
    }
    if (!runs) {
        render::showBloodField(frame, *blood_);
        frame.bloodFilm->regions = &regions_;
        return;
    }
    graph::PassBuilder pass = render::declareBloodFieldPass(frame, *blood_);
    frame.bloodFilm->regions = &regions_;
    std::optional<sims::BloodDepositSource> landed;
    if (awake && particles) landed = particles->takeDeposits(pass);
    const double dryingSeconds = asleepFor_;
    // A slot is taken again kActivitySlots recordings later, long after its frame finished.
    const uint32_t slot = recorded_++ % sims::GpuBlood::kActivitySlots;
    pass.record([this, awake, landed, particles, seconds, dryingSeconds, slot](graph::PassContext& context) {
        const VkCommandBuffer cmd = context.cmd();
        if (awake) {
            if (landed) {
                blood_->recordDeposits(cmd, *landed, params_);
                particles->pool().recordClearDeposits(cmd);
            }
            blood_->recordFrame(cmd, seconds, params_);
        } else {
            blood_->recordDryingFrame(cmd, dryingSeconds, params_);
        }
        blood_->recordDisplayCopy(cmd);
        blood_->recordActivity(cmd, slot);
    });
    if (awake) {
        awakeFor_ -= seconds;
        ++framesSimulated_;
    } else {
        asleepFor_ = 0.0f;
        ++dryingPasses_;
    }
    slots_[slot] = {true, !awake, splatters_, declared_};
}

double LevelBlood::unitsOnTheLevel() {
    if (!blood_) return 0.0;
    const sims::BloodTotals totals = blood_->totals();
    return totals.wet + totals.stain;
}

} // namespace sw::game
