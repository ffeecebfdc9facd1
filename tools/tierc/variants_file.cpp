#include "variants_file.hpp"

#include "shader_check.hpp"

#include <sstream>

namespace sw::tierc {

std::vector<VariantLine> parseVariants(std::string_view text, const std::string& fileName) {
    std::vector<VariantLine> variants;
    std::istringstream in{std::string(text)};
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        if (const size_t hash = line.find('#'); hash != std::string::npos) line.erase(hash);
        std::istringstream words(line);
        std::vector<std::string> fields;
        for (std::string word; words >> word;) fields.push_back(word);
        if (fields.empty()) continue;
        const std::string where = fileName + ":" + std::to_string(number) + ": ";
        if (fields.size() < 2) throw VariantsFileError(where + "expected 'SHADER TIERS [DEFINE...]'");

        VariantLine variant;
        variant.lineNumber = number;
        variant.shader = fields[0];
        std::istringstream tierList(fields[1]);
        for (std::string name; std::getline(tierList, name, ',');) {
            const std::optional<tiers::Tier> tier = tiers::parseTier(name);
            if (!tier) throw VariantsFileError(where + "unknown tier '" + name + "' (use ps1.1, ps2.0 or ps3.0)");
            variant.tiers.push_back(*tier);
        }
        if (variant.tiers.empty()) throw VariantsFileError(where + "no tier listed");
        for (size_t i = 2; i < fields.size(); ++i) {
            try {
                variant.defines.push_back(parseDefine(fields[i]));
            } catch (const std::invalid_argument& error) {
                throw VariantsFileError(where + error.what());
            }
        }
        variants.push_back(std::move(variant));
    }
    return variants;
}

} // namespace sw::tierc
