#include "character_presenter.hpp"

#include "shader_library.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace sw::game {
namespace {

constexpr float kRunSpeed = 0.5f;       // m/s of horizontal speed that reads as running
constexpr int kFireHoldSteps = 18;       // the aim is held this long after a shot (0.3 s)

CharacterRig loadRig(const char* name) {
    const std::filesystem::path file = render::sourceRoot() / "assets" / "characters" / (std::string(name) + ".gltf");
    return CharacterRig(scene::loadGltf(file.string()), file.string());
}

// The models face +x; facing left turns them about the vertical. Either way they turn a
// third of the way toward the camera, so the side view shows a face and a chest, not a profile.
constexpr float kTowardCamera = glm::radians(30.0f);

glm::mat4 characterRoot(glm::vec2 feet, int facing, bool lying) {
    glm::mat4 root = glm::translate(glm::mat4(1.0f), glm::vec3(feet, 0.0f));
    root = glm::rotate(root, facing < 0 ? glm::pi<float>() + kTowardCamera : -kTowardCamera, glm::vec3(0, 1, 0));
    // A dead guard falls backwards and lies where it fell.
    if (lying) root = glm::rotate(glm::translate(root, glm::vec3(-0.3f, 0.2f, 0.0f)), glm::half_pi<float>(), glm::vec3(0, 0, 1));
    return root;
}

} // namespace

CharacterRigs loadCharacterRigs() { return {loadRig("prisoner"), loadRig("guard")}; }

AnimationIntent intentFor(bool grounded, bool crouching, float speedX, bool reloading, bool firedRecently) {
    AnimationIntent intent;
    intent.locomotion = !grounded                      ? Clip::Jump
                        : crouching                    ? Clip::Crouch
                        : std::abs(speedX) > kRunSpeed ? Clip::Run
                                                       : Clip::Idle;
    if (reloading) intent.action = Clip::Reload;
    else if (firedRecently) intent.action = Clip::Fire;
    return intent;
}

CharacterPresenter::CharacterPresenter(const CharacterRigs& rigs, const CharacterNodes& player, std::vector<CharacterNodes> enemies) {
    player_ = std::make_unique<Animated>(Animated{&rigs.prisoner, player, CharacterAnimator(rigs.prisoner)});
    for (const CharacterNodes& nodes : enemies)
        enemies_.push_back(std::make_unique<Animated>(Animated{&rigs.guard, nodes, CharacterAnimator(rigs.guard)}));
}

void CharacterPresenter::observeStep(const World& world) {
    auto all = [&](auto&& visit) {
        visit(*player_);
        for (auto& enemy : enemies_) visit(*enemy);
    };
    all([](Animated& a) { ++a.stepsSinceShot; });
    for (const GameEvent& event : world.events()) {
        Animated* who = event.subject < 0 ? player_.get()
                        : static_cast<size_t>(event.subject) < enemies_.size() ? enemies_[size_t(event.subject)].get()
                                                                              : nullptr;
        if (!who) continue;
        if (event.kind == EventKind::Shot) {
            who->stepsSinceShot = 0;
            who->actionStarted = true;
        } else if (event.kind == EventKind::ReloadStarted) {
            who->actionStarted = true;
        }
    }
}

void CharacterPresenter::pose(render::RenderWorld& view, Animated& character, const AnimationIntent& given,
                              const glm::mat4& root, float seconds) {
    AnimationIntent intent = given;
    intent.actionStarted = character.actionStarted && intent.action.has_value();
    character.actionStarted = false;
    character.animator.update(intent, seconds);
    view.setSkinPose(character.nodes.body, skinMatrices(*character.rig, character.animator.pose(), root));
}

void CharacterPresenter::present(render::RenderWorld& view, const World& world, float alpha, float seconds) {
    const Player& player = world.player();
    // The dead player is out of sight until the respawn.
    view.setVisible(player_->nodes.body, player.alive());
    const glm::vec2 feet = glm::mix(player.previousFeet, player.feet, alpha);
    pose(view, *player_,
         intentFor(player.grounded, player.crouching, player.velocity.x, player.arsenal.reloading(),
                   player_->stepsSinceShot < kFireHoldSteps),
         characterRoot(feet, player.facing, false), seconds);
    for (size_t i = 0; i < enemies_.size() && i < world.enemies().size(); ++i) {
        const Enemy& enemy = world.enemies()[i];
        Animated& animated = *enemies_[i];
        const AnimationIntent intent =
            enemy.alive() ? intentFor(enemy.grounded, enemy.crouching, enemy.velocity.x, enemy.arsenal.reloading(),
                                      animated.stepsSinceShot < kFireHoldSteps)
                          : AnimationIntent{Clip::Idle, std::nullopt, false};
        pose(view, animated, intent, characterRoot(glm::mix(enemy.previousFeet, enemy.feet, alpha), enemy.facing, !enemy.alive()),
             seconds);
    }
}

} // namespace sw::game
