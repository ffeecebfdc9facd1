// sweetwater: the game, and the tools that render through the same renderer.
#include "cli/play_command.hpp"
#include "cli/view_command.hpp"
#include "play/freed_memory.hpp"

#include "instance.hpp"

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
    sw::game::keepLargeBlocksOutOfTheHeap();
    CLI::App app{"Sweet Water: a 2.5D platform shooter on a tiered Vulkan renderer"};
    app.require_subcommand(0, 1);
    sw::game::ViewOptions view;
    view.render.validation = sw::vk::validationRequestedByEnvironment();
    sw::game::addViewCommand(app, view);
    sw::game::PlayCommandOptions play;
    play.render.validation = view.render.validation;
    sw::game::addPlayOptions(app, play);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
        return app.exit(error) == 0 ? 0 : 2;
    }
    try {
        if (app.got_subcommand("view")) return sw::game::runView(view);
        return sw::game::runPlay(play);
    } catch (const std::exception& error) {
        // Every error type (LoadError, CompileError, ReplayError, VulkanError, ...) names its
        // file or call and the problem: one line, non-zero exit.
        std::fprintf(stderr, "error: %s\n", error.what());
    }
    return 1;
}
