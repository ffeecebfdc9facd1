// assets/data/weapons.json: the shipped file loads; broken files name file and field.
#include "test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace sw::game {
namespace {

std::string shippedText() {
    std::ifstream file(SW_WEAPONS_JSON);
    std::ostringstream text;
    text << file.rdbuf();
    return text.str();
}

// The shipped file with one edit, parsed; returns the error message ("" if it parsed).
template <typename Edit>
std::string errorAfterEdit(Edit edit) {
    nlohmann::json document = nlohmann::json::parse(shippedText());
    edit(document);
    try {
        parseWeaponTable(document.dump(), "weapons-under-test.json");
    } catch (const WeaponTableError& error) {
        return error.what();
    }
    return "";
}

TEST(WeaponTable, TheShippedFileLoadsWithTheValuesItHolds) {
    const nlohmann::json document = nlohmann::json::parse(shippedText());
    const WeaponTable& table = test::shippedWeapons();
    for (int i = 0; i < kWeaponCount; ++i) {
        const auto id = static_cast<WeaponId>(i);
        const nlohmann::json& entry = document["weapons"][std::string(weaponName(id))];
        EXPECT_EQ(table[id].damage, entry["damage"].get<int>());
        EXPECT_EQ(table[id].pellets, entry["pellets"].get<int>());
        EXPECT_EQ(table[id].magazine, entry["magazine"].get<int>());
        EXPECT_EQ(table[id].ammoCap, entry["ammo_cap"].get<int>());
        EXPECT_EQ(table[id].fireIntervalSteps, std::max(1, static_cast<int>(std::lround(entry["fire_interval_s"].get<double>() * 60.0))));
        EXPECT_EQ(table[id].reloadSteps, static_cast<int>(std::lround(entry["reload_time_s"].get<double>() * 60.0)));
        EXPECT_FLOAT_EQ(table[id].range, entry["range_m"].get<float>());
    }
}

TEST(WeaponTable, AMissingFieldIsNamedWithItsPath) {
    const std::string message = errorAfterEdit([](nlohmann::json& d) { d["weapons"]["shotgun"].erase("pellets"); });
    EXPECT_NE(message.find("weapons-under-test.json"), std::string::npos) << message;
    EXPECT_NE(message.find("weapons.shotgun.pellets"), std::string::npos) << message;
    EXPECT_NE(message.find("missing"), std::string::npos) << message;
}

TEST(WeaponTable, WrongTypesAndOutOfRangeValuesAreRefused) {
    EXPECT_NE(errorAfterEdit([](nlohmann::json& d) { d["weapons"]["rifle"]["damage"] = "lots"; }).find("weapons.rifle.damage: expected an integer"),
              std::string::npos);
    EXPECT_NE(errorAfterEdit([](nlohmann::json& d) { d["weapons"]["smg"]["magazine"] = 0; }).find("weapons.smg.magazine: expected 1 to"),
              std::string::npos);
    EXPECT_NE(errorAfterEdit([](nlohmann::json& d) { d["weapons"]["pistol"]["spread_degrees"] = -1; }).find("weapons.pistol.spread_degrees"),
              std::string::npos);
    EXPECT_NE(errorAfterEdit([](nlohmann::json& d) { d["weapons"]["pistol"]["automatic"] = 1; }).find("expected true or false"),
              std::string::npos);
}

TEST(WeaponTable, MisspeltFieldsMissingWeaponsAndUnknownWeaponsAreRefused) {
    EXPECT_NE(errorAfterEdit([](nlohmann::json& d) { d["weapons"]["smg"]["ammo_capp"] = 3; }).find("weapons.smg.ammo_capp: unknown field"),
              std::string::npos);
    EXPECT_NE(errorAfterEdit([](nlohmann::json& d) { d["weapons"].erase("rifle"); }).find("weapons.rifle: missing"), std::string::npos);
    EXPECT_NE(errorAfterEdit([](nlohmann::json& d) { d["weapons"]["bazooka"] = d["weapons"]["rifle"]; }).find("weapons.bazooka: unknown field"),
              std::string::npos);
    EXPECT_NE(errorAfterEdit([](nlohmann::json& d) { d["version"] = 2; }).find("unsupported version 2"), std::string::npos);
    EXPECT_EQ(errorAfterEdit([](nlohmann::json& d) { d.erase("comment"); }), "") << "the comment is optional";
}

TEST(WeaponTable, SyntaxErrorsAndMissingFilesNameTheFile) {
    try {
        parseWeaponTable("{ \"version\": 1, ", "broken.json");
        FAIL() << "parsed broken JSON";
    } catch (const WeaponTableError& error) {
        EXPECT_NE(std::string(error.what()).find("broken.json: not valid JSON"), std::string::npos) << error.what();
    }
    try {
        parseWeaponTable("{ \"version\": 1e999 }", "huge.json");
        FAIL() << "parsed a number past double";
    } catch (const WeaponTableError& error) { // nlohmann's out_of_range, which ci/fuzz found escaping
        EXPECT_NE(std::string(error.what()).find("huge.json: not valid JSON"), std::string::npos) << error.what();
    }
    try {
        loadWeaponTable("/nonexistent/weapons.json");
        FAIL() << "loaded a missing file";
    } catch (const WeaponTableError& error) {
        EXPECT_NE(std::string(error.what()).find("/nonexistent/weapons.json: cannot open"), std::string::npos) << error.what();
    }
}

} // namespace
} // namespace sw::game
