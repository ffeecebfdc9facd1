// The weapon table (assets/data/weapons.json).
#include "fuzz_parser.hpp"
#include "sim/weapon_table.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    return sw::fuzz::parsedOrRefused<sw::game::WeaponTableError>(
        data, size, [](std::string_view text) { (void)sw::game::parseWeaponTable(text, "fuzz.json"); });
}
