#pragma once
// The blood field's surface for a scene: every primitive whose material has
// extras.blood = true is rasterized into one atlas at its TEXCOORD_1 (blood_film.frag
// reads the field there). Per texel the flow direction the simulation adds to its push
// gravity: the world's gravity along the surface plus the normal map's slope, both in
// the atlas's texel axes, so that one field holds walls (blood runs down), floors (it
// pools) and anything between. Also a box per receiver for the particles' collisions,
// mapping a world point to the same atlas UV, so landed spray deposits where the film
// is drawn. Where two charts meet in the world but not in the atlas, the surface's seams
// join them (blood_seams.hpp).
#include "scene.hpp"

#include "blood_surface.hpp"
#include "sims/particle_shared.h"

#include <vector>

namespace sw::render {

// The one table of how strongly the scene steers the blood, in direction units (the
// scheme's d before the clamp: |d| = 1 moves at the full speed).
struct BloodFlowStrengths {
    float gravity = 0.9f; // along a vertical wall
    float normalMap = 0.6f; // per unit of the normal map's tangent-space slope
};
inline constexpr BloodFlowStrengths kBloodFlowStrengths{};

struct BloodAtlas {
    sims::BloodSurface surface;              // flow per texel; 0 outside every receiver
    std::vector<sims::gpu::ParticleBox> boxes; // one per receiver primitive instance, surface 0
    size_t coveredTexels = 0;                // texels inside a receiver triangle
    uint32_t seamEdges = 0;                  // receiver edges where two charts meet (blood_seams.hpp): linked in surface.seams
    uint32_t unjoinedSeamEdges = 0;          // of those, not along an atlas axis: walls
};

// Throws std::runtime_error naming the primitive when a receiver's atlas UV leaves
// [0, 1] or a triangle's atlas mapping is degenerate.
BloodAtlas buildBloodAtlas(const scene::Scene& scene, uint32_t width, uint32_t height,
                           glm::vec3 worldGravity = {0.0f, -1.0f, 0.0f});

bool hasBloodReceivers(const scene::Scene& scene);

} // namespace sw::render
