#pragma once
// The built-in test level and the scripted input stream that plays it from start to
// exit. Small on purpose: enough boxes, guards, pickups and checkpoints to exercise
// every system, until the glTF level of issue 5 item 2 replaces it.
#include "sim/level.hpp"
#include "sim/replay_file.hpp"

namespace sw::game {

inline constexpr const char* kTestLevelId = "test_level";
inline constexpr std::uint64_t kTestLevelDemoSeed = 20110311; // any value; fixed so the demo's hash is stable

//   start room (floor y=0)       red balcony      drop        lower hall (floor y=-3)
//   spawn  ammo   pistol guard    one-way y=2   wall x=30   checkpoint  shotgun guard  cover  rifle guard  exit
Level makeTestLevel();

// The scripted playthrough of makeTestLevel(): walk, shoot the pistol guard, take his
// ammo, jump onto the balcony and over the wall, drop into the hall, shoot the shotgun
// guard, take his shotgun, deal with the rifle guard behind cover, reach the exit.
Replay makeTestLevelDemo();

} // namespace sw::game
