// World::stateHash: every field that can influence a future step, in a fixed order.
// Adding a state field means adding it here, or two diverged games could hash alike.
#include "sim/state_hasher.hpp"
#include "sim/world.hpp"

namespace sw::game {
namespace {

void hashArsenal(StateHasher& hash, const Arsenal& arsenal) {
    for (const WeaponSlot& slot : arsenal.slots) {
        hash.addBool(slot.owned);
        hash.addI32(slot.magazine);
        hash.addI32(slot.reserve);
    }
    hash.addI32(static_cast<int>(arsenal.current));
    hash.addI32(arsenal.cooldownSteps);
    hash.addI32(arsenal.reloadStepsLeft);
    hash.addBool(arsenal.infiniteReserve);
}

void hashPlayer(StateHasher& hash, const Player& player) {
    hash.addVec2(player.feet);
    hash.addVec2(player.velocity);
    hash.addBool(player.grounded);
    hash.addBool(player.crouching);
    hash.addBool(player.risingFromJump);
    hash.addI32(player.facing);
    hash.addVec2(player.aim);
    hash.addI32(player.coyoteStepsLeft);
    hash.addI32(player.jumpBufferStepsLeft);
    hash.addI32(player.health);
    hash.addI32(player.respawnStepsLeft);
    hashArsenal(hash, player.arsenal);
    hash.addU32(player.previousInput.buttons);
    hash.addVec2(player.previousInput.aim);
}

void hashEnemy(StateHasher& hash, const Enemy& enemy) {
    hash.addVec2(enemy.feet);
    hash.addVec2(enemy.velocity);
    hash.addBool(enemy.grounded);
    hash.addBool(enemy.crouching);
    hash.addI32(enemy.facing);
    hash.addI32(enemy.health);
    hashArsenal(hash, enemy.arsenal);
    hash.addI32(static_cast<int>(enemy.mode));
    hash.addI32(static_cast<int>(enemy.tactic));
    hash.addI32(enemy.coverIndex);
    hash.addBool(enemy.seesPlayer);
    hash.addI32(enemy.patrolDirection);
    hash.addI32(enemy.patrolWaitStepsLeft);
    hash.addI32(enemy.reactionStepsLeft);
    hash.addI32(enemy.memoryStepsLeft);
    hash.addI32(enemy.hitStunStepsLeft);
    hash.addI32(enemy.coverPhaseStep);
}

} // namespace

std::uint64_t World::stateHash() const {
    StateHasher hash;
    hash.addString(level_.id);
    hash.addU64(stepCount_);
    hash.addI32(static_cast<int>(status_));
    hash.addI32(deaths_);
    hash.addI32(activeCheckpoint_);
    hash.addU64(rng_.state());
    hash.addU64(rng_.increment());
    hashPlayer(hash, player_);
    hash.addU32(static_cast<std::uint32_t>(enemies_.size()));
    for (const Enemy& enemy : enemies_) hashEnemy(hash, enemy);
    hash.addU32(static_cast<std::uint32_t>(pickups_.size()));
    for (const Pickup& pickup : pickups_) {
        hash.addVec2(pickup.item.position);
        hash.addI32(static_cast<int>(pickup.item.kind));
        hash.addI32(static_cast<int>(pickup.item.weapon));
        hash.addI32(pickup.item.rounds);
        hash.addBool(pickup.taken);
    }
    return hash.value();
}

} // namespace sw::game
