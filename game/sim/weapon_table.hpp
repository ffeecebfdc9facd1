#pragma once
// The four weapons' stats, read from assets/data/weapons.json (format in
// docs/game-core.md). Seconds from the file become whole simulation steps here, once.
#include <array>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace sw::game {

enum class WeaponId : int { Pistol = 0, Shotgun = 1, Smg = 2, Rifle = 3 };
inline constexpr int kWeaponCount = 4;

std::string_view weaponName(WeaponId id); // "pistol", "shotgun", "smg", "rifle"

struct WeaponStats {
    int damage = 0;             // per pellet, in health points
    int pellets = 1;            // rays per shot
    float spreadRadians = 0.0f; // each pellet deviates uniformly within +-spread
    int fireIntervalSteps = 1;  // steps between shots
    bool automatic = false;     // holding fire keeps shooting; otherwise one shot per press
    int magazine = 1;           // rounds per reload
    int reloadSteps = 0;
    float range = 0.0f;         // metres; pellets stop here
    int ammoCap = 0;            // most reserve rounds a character can carry
};

struct WeaponTable {
    std::array<WeaponStats, kWeaponCount> weapons{};
    const WeaponStats& operator[](WeaponId id) const { return weapons[static_cast<std::size_t>(id)]; }
};

// The message names the file and the field ("weapons.shotgun.pellets: ...").
class WeaponTableError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

WeaponTable parseWeaponTable(std::string_view jsonText, const std::string& sourceName);
WeaponTable loadWeaponTable(const std::filesystem::path& path);

} // namespace sw::game
