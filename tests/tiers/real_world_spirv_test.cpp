// Shaders of kinds ours do not use (shaders/tests/tiers/real_world): every one compiles,
// spirv-val accepts it, and the analyzer gives a verdict at every tier, a "does not fit"
// with its reasons where it does not; never "invalid SPIR-V" for what spirv-val accepts.
#include "glsl_fixture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace sw::tiers::test {
namespace {

std::vector<std::string> corpus() {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(testShaderPath("real_world"))) {
        const std::string extension = entry.path().extension().string();
        if (extension == ".frag" || extension == ".vert" || extension == ".comp")
            names.push_back("real_world/" + entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

class RealWorldShader : public ::testing::TestWithParam<std::string> {};

TEST_P(RealWorldShader, SpirvValAcceptsItAndEveryTierGivesAVerdict) {
    const std::string path = testShaderPath(GetParam());
    shader::CompileOptions options;
    options.stage = shader::stageFromPath(path);
    const std::vector<uint32_t> spirv = shader::compileSource(shader::readTextFile(path), GetParam(), options);

    const auto file = std::filesystem::temp_directory_path() /
                      ("sw-real-world-" + std::to_string(::getpid()) + "-" + std::filesystem::path(path).stem().string() + ".spv");
    {
        std::ofstream out(file, std::ios::binary);
        out.write(reinterpret_cast<const char*>(spirv.data()), static_cast<std::streamsize>(spirv.size() * 4));
    }
    const std::string validate = std::string(SW_SPIRV_VAL) + " --target-env vulkan1.2 '" + file.string() + "'";
    const int validated = std::system(validate.c_str());
    std::filesystem::remove(file);
    ASSERT_EQ(validated, 0) << "the corpus holds only what spirv-val accepts: " << validate;

    const Stage stage = options.stage == shader::Stage::Vertex     ? Stage::Vertex
                        : options.stage == shader::Stage::Fragment ? Stage::Fragment
                                                                   : Stage::Compute;
    for (const Tier tier : kAllTiers) {
        Report report;
        try {
            report = analyze(spirv, stage, tier);
        } catch (const InvalidSpirv& error) {
            FAIL() << GetParam() << " at " << tierName(tier) << ": " << error.what();
        }
        for (const Violation& violation : report.violations)
            EXPECT_FALSE(violation.message.empty()) << GetParam() << ": a violation of " << violation.rule << " says nothing";
    }
}

INSTANTIATE_TEST_SUITE_P(Corpus, RealWorldShader, ::testing::ValuesIn(corpus()), [](const auto& testCase) {
    std::string name = std::filesystem::path(testCase.param).filename().string();
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
});

} // namespace
} // namespace sw::tiers::test
