// The level loader (the glTF, then the game's node extras): loads or throws LevelFileError.
#include "fuzz_input_file.hpp"
#include "level/level_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    try {
        (void)sw::game::loadLevel(sw::fuzz::writeInputFile(data, size, ".gltf"));
    } catch (const sw::game::LevelFileError&) {
    }
    return 0;
}
