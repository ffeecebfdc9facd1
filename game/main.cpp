// sweetwater: the game, and the tools that render through the same renderer.
#include "cli/view_command.hpp"

#include "instance.hpp"
#include "scene.hpp"
#include "shader_compiler.hpp"

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
    CLI::App app{"Sweet Water: a 2.5D platform shooter on a tiered Vulkan renderer"};
    app.require_subcommand(0, 1);
    sw::game::ViewOptions view;
    view.validation = sw::vk::validationRequestedByEnvironment();
    sw::game::addViewCommand(app, view);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
        return app.exit(error) == 0 ? 0 : 2;
    }
    try {
        if (app.got_subcommand("view")) return sw::game::runView(view);
        std::fprintf(stderr, "sweetwater: the game is not playable yet; try `sweetwater view FILE.gltf` (see --help)\n");
        return 2;
    } catch (const sw::scene::LoadError& error) {
        std::fprintf(stderr, "error: %s\n", error.what());
    } catch (const sw::shader::CompileError& error) {
        std::fprintf(stderr, "error: %s\n", error.what());
    } catch (const std::exception& error) {
        std::fprintf(stderr, "error: %s\n", error.what());
    }
    return 1;
}
