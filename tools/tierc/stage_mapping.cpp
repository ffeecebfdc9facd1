#include "stage_mapping.hpp"

namespace sw::tierc {

tiers::Stage toTierStage(shader::Stage stage) {
    switch (stage) {
    case shader::Stage::Vertex: return tiers::Stage::Vertex;
    case shader::Stage::Fragment: return tiers::Stage::Fragment;
    case shader::Stage::Compute: return tiers::Stage::Compute;
    }
    return tiers::Stage::Fragment;
}

shader::Stage toCompilerStage(tiers::Stage stage) {
    switch (stage) {
    case tiers::Stage::Vertex: return shader::Stage::Vertex;
    case tiers::Stage::Fragment: return shader::Stage::Fragment;
    case tiers::Stage::Compute: return shader::Stage::Compute;
    }
    return shader::Stage::Fragment;
}

} // namespace sw::tierc
