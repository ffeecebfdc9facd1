#include "tier_stage.hpp"

namespace sw::shader {

tiers::Stage toTierStage(Stage stage) {
    switch (stage) {
    case Stage::Vertex: return tiers::Stage::Vertex;
    case Stage::Fragment: return tiers::Stage::Fragment;
    case Stage::Compute: return tiers::Stage::Compute;
    }
    return tiers::Stage::Fragment;
}

Stage toCompilerStage(tiers::Stage stage) {
    switch (stage) {
    case tiers::Stage::Vertex: return Stage::Vertex;
    case tiers::Stage::Fragment: return Stage::Fragment;
    case tiers::Stage::Compute: return Stage::Compute;
    }
    return Stage::Fragment;
}

} // namespace sw::shader
