// gltf-check FILE...: loads each glTF (.gltf or .glb) as `sweetwater view` would, with
// no device, and says what the loader made of it: "ok", with its warnings, or the error.
// Exits 0 when every file loaded, 1 when one did not, 2 on a usage error. It serves the
// glTF-Validator corpus run (tools/gltf_check/validator_corpus.py), under ASan too.
#include "scene.hpp"

#include <cstdio>
#include <string>

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: gltf-check FILE...\n");
        return 2;
    }
    int status = 0;
    for (int i = 1; i < argc; ++i) {
        try {
            const sw::scene::Scene scene = sw::scene::loadGltf(argv[i]);
            std::size_t primitives = 0;
            for (const auto& mesh : scene.meshes) primitives += mesh.primitives.size();
            std::printf("ok: %s: %zu primitives, %zu images, %zu warnings\n", argv[i], primitives,
                        scene.images.size(), scene.warnings.size());
            sw::scene::printWarnings(scene);
        } catch (const sw::scene::LoadError& error) {
            std::printf("error: %s\n", error.what());
            status = 1;
        }
    }
    return status;
}
