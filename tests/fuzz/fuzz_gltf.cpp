// The glTF loader on a .gltf: any input loads or throws LoadError; nothing else.
#include "fuzz_input_file.hpp"
#include "scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    try {
        (void)sw::scene::loadGltf(sw::fuzz::writeInputFile(data, size, SW_FUZZ_EXTENSION));
    } catch (const sw::scene::LoadError&) {
    }
    return 0;
}
