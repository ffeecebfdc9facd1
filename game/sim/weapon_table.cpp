#include "sim/weapon_table.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>

namespace sw::game {
namespace {

using nlohmann::json;

constexpr std::array<std::string_view, kWeaponCount> kWeaponNames{"pistol", "shotgun", "smg", "rifle"};

class FieldReader {
public:
    FieldReader(const json& object, std::string path, const std::string& source)
        : object_(object), path_(std::move(path)), source_(source) {}

    [[noreturn]] void fail(std::string_view field, const std::string& problem) const {
        throw WeaponTableError(source_ + ": " + path_ + "." + std::string(field) + ": " + problem);
    }

    void allow(std::string_view field) { seen_.insert(std::string(field)); }

    const json& get(std::string_view field) {
        seen_.insert(std::string(field));
        const auto found = object_.find(field);
        if (found == object_.end()) fail(field, "missing");
        return *found;
    }

    int integer(std::string_view field, int minimum, int maximum) {
        const json& value = get(field);
        if (!value.is_number_integer()) fail(field, "expected an integer, got " + value.dump());
        const auto number = value.get<long long>();
        if (number < minimum || number > maximum)
            fail(field, "expected " + std::to_string(minimum) + " to " + std::to_string(maximum) + ", got " + value.dump());
        return static_cast<int>(number);
    }

    float number(std::string_view field, double minimum, double maximum) {
        const json& value = get(field);
        if (!value.is_number()) fail(field, "expected a number, got " + value.dump());
        const auto number = value.get<double>();
        if (!std::isfinite(number) || number < minimum || number > maximum)
            fail(field, "expected " + trimmed(minimum) + " to " + trimmed(maximum) + ", got " + value.dump());
        return static_cast<float>(number);
    }

    bool boolean(std::string_view field) {
        const json& value = get(field);
        if (!value.is_boolean()) fail(field, "expected true or false, got " + value.dump());
        return value.get<bool>();
    }

    // A misspelt field would otherwise be ignored silently and its default used.
    void rejectUnknownFields() const {
        for (const auto& [key, value] : object_.items())
            if (!seen_.contains(key)) fail(key, "unknown field");
    }

private:
    static std::string trimmed(double value) {
        std::ostringstream text;
        text << value;
        return text.str();
    }

    const json& object_;
    std::string path_;
    const std::string& source_;
    std::set<std::string, std::less<>> seen_;
};

WeaponStats readWeapon(const json& object, const std::string& path, const std::string& source) {
    FieldReader fields(object, path, source);
    WeaponStats stats;
    stats.damage = fields.integer("damage", 1, 1000);
    stats.pellets = fields.integer("pellets", 1, 32);
    stats.spreadRadians = fields.number("spread_degrees", 0.0, 45.0) * (std::numbers::pi_v<float> / 180.0f);
    const float interval = fields.number("fire_interval_s", 1.0 / 60.0, 10.0);
    stats.fireIntervalSteps = std::max(1, static_cast<int>(std::lround(interval * 60.0f)));
    stats.automatic = fields.boolean("automatic");
    stats.magazine = fields.integer("magazine", 1, 500);
    stats.reloadSteps = static_cast<int>(std::lround(fields.number("reload_time_s", 0.0, 30.0) * 60.0f));
    stats.range = fields.number("range_m", 0.5, 1000.0);
    stats.ammoCap = fields.integer("ammo_cap", 0, 10000);
    fields.rejectUnknownFields();
    return stats;
}

} // namespace

std::string_view weaponName(WeaponId id) {
    const auto index = static_cast<std::size_t>(id);
    return index < kWeaponNames.size() ? kWeaponNames[index] : std::string_view("?");
}

WeaponTable parseWeaponTable(std::string_view jsonText, const std::string& sourceName) {
    json document;
    try {
        document = json::parse(jsonText);
    } catch (const json::exception& error) { // parse_error, and out_of_range for a number past double
        throw WeaponTableError(sourceName + ": not valid JSON: " + error.what());
    }
    if (!document.is_object()) throw WeaponTableError(sourceName + ": the top level must be an object");
    FieldReader top(document, "(top)", sourceName);
    const int version = top.integer("version", 0, 1000);
    if (version != 1) top.fail("version", "unsupported version " + std::to_string(version) + " (this build reads 1)");
    const json& weapons = top.get("weapons");
    if (!weapons.is_object()) top.fail("weapons", "expected an object keyed by weapon name");
    top.allow("comment"); // optional prose for whoever edits the file
    top.rejectUnknownFields();

    WeaponTable table;
    FieldReader byName(weapons, "weapons", sourceName);
    for (std::size_t i = 0; i < kWeaponNames.size(); ++i) {
        const json& entry = byName.get(kWeaponNames[i]);
        const std::string path = "weapons." + std::string(kWeaponNames[i]);
        if (!entry.is_object()) throw WeaponTableError(sourceName + ": " + path + ": expected an object");
        table.weapons[i] = readWeapon(entry, path, sourceName);
    }
    byName.rejectUnknownFields();
    return table;
}

WeaponTable loadWeaponTable(const std::filesystem::path& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) throw WeaponTableError(path.string() + ": cannot open the weapon table for reading");
    std::ostringstream contents;
    contents << file.rdbuf();
    return parseWeaponTable(contents.str(), path.string());
}

} // namespace sw::game
