// docs/gltf.md's extension table says what the loader does with each extension; the
// loader's table (gltf_extensions.cpp) is the truth, and the two must agree.
#include "gltf_extensions.hpp"
#include "load_limits.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

namespace sw::scene::detail {
namespace {

const char* supportWord(ExtensionSupport support) {
    switch (support) {
    case ExtensionSupport::Decoded: return "decoded";
    case ExtensionSupport::Ignored: return "ignored";
    case ExtensionSupport::Refused: return "refused";
    }
    return "?";
}

TEST(GltfDoc, ListsEveryKnownExtensionAsTheLoaderTreatsIt) {
    std::ifstream doc(SW_GLTF_DOC);
    ASSERT_TRUE(doc) << "cannot read " << SW_GLTF_DOC;
    const std::regex row(R"(^\| `([A-Za-z0-9_]+)` \| (\w+) \|)");
    std::map<std::string, std::string> documented;
    for (std::string line; std::getline(doc, line);) {
        std::smatch match;
        if (std::regex_search(line, match, row)) documented[match[1]] = match[2];
    }
    for (const KnownExtension& known : knownExtensions()) {
        const auto it = documented.find(std::string(known.name));
        if (it == documented.end()) {
            ADD_FAILURE() << known.name << " is in the loader's table but not in docs/gltf.md";
            continue;
        }
        EXPECT_EQ(it->second, supportWord(known.support)) << known.name;
        documented.erase(it);
    }
    for (const auto& [name, word] : documented) ADD_FAILURE() << name << " is in docs/gltf.md but not in the loader's table";
}

std::string withThousands(uint64_t value) {
    std::string digits = std::to_string(value);
    for (int at = static_cast<int>(digits.size()) - 3; at > 0; at -= 3) digits.insert(static_cast<std::size_t>(at), ",");
    return digits;
}

TEST(GltfDoc, ListsEveryLoadLimit) {
    std::ifstream doc(SW_GLTF_DOC);
    ASSERT_TRUE(doc) << "cannot read " << SW_GLTF_DOC;
    std::stringstream text;
    text << doc.rdbuf();
    for (const LoadLimit& limit : kLoadLimits) {
        const std::string row = "| " + std::string(limit.name) + " | " + withThousands(limit.value) + " |";
        EXPECT_NE(text.str().find(row), std::string::npos) << "docs/gltf.md lacks the row: " << row;
    }
}

} // namespace
} // namespace sw::scene::detail
