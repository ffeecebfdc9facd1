#pragma once
// Places one loaded scene inside another (a character in a level): every array is
// appended and every index re-based, so the copy draws, skins and lights as it did alone.
#include "scene.hpp"

namespace sw::scene {

struct AppendedScene {
    int nodeOffset = 0;  // source node i is target node nodeOffset + i
    int skinOffset = 0;
    std::vector<int> roots; // the copy's roots, in target indices
};

// Appends `source` to `target`; the copy's roots join target.roots. Animations are not
// copied (an animator samples them from the source and poses the copy by node offset).
AppendedScene appendScene(Scene& target, const Scene& source);

} // namespace sw::scene
