// docs/gltf.md's extension table says what the loader does with each extension; the
// loader's table (gltf_extensions.cpp) is the truth, and the two must agree.
#include "gltf_extensions.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>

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

} // namespace
} // namespace sw::scene::detail
