// The player's settings file (settings.json). What parses must also survive its own
// writing: the file the game saves from it parses again to the same text.
#include "fuzz_parser.hpp"
#include "settings.hpp"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    return sw::fuzz::parsedOrRefused<sw::game::SettingsError>(data, size, [](std::string_view text) {
        const std::string saved = sw::game::serializeSettings(sw::game::parseSettings(text, "fuzz.json"));
        try {
            // A file the game saved and cannot read back would lose the player's settings.
            if (sw::game::serializeSettings(sw::game::parseSettings(saved, "saved.json")) != saved) std::abort();
        } catch (const sw::game::SettingsError&) {
            std::abort();
        }
    });
}
