#include "glsl_fixture.hpp"

#include "sw/tiers/report_format.hpp"

namespace sw::tiers::test {
namespace {

shader::Stage compilerStage(Stage stage) {
    switch (stage) {
    case Stage::Vertex: return shader::Stage::Vertex;
    case Stage::Fragment: return shader::Stage::Fragment;
    case Stage::Compute: return shader::Stage::Compute;
    }
    return shader::Stage::Fragment;
}

} // namespace

std::vector<uint32_t> compileGlsl(const std::string& source, Stage stage, const std::vector<shader::Define>& defines) {
    shader::CompileOptions options;
    options.stage = compilerStage(stage);
    options.defines = defines;
    return shader::compileSource(source, "test.glsl", options);
}

Report analyzeGlsl(const std::string& source, Stage stage, Tier tier, const std::vector<shader::Define>& defines) {
    const std::vector<uint32_t> spirv = compileGlsl(source, stage, defines);
    return analyze(spirv, stage, tier);
}

std::string testShaderPath(const std::string& fileName) { return std::string(SW_TIERS_TEST_SHADERS) + "/" + fileName; }

Report analyzeTestShader(const std::string& fileName, Tier tier, const std::vector<shader::Define>& defines) {
    const std::string path = testShaderPath(fileName);
    shader::CompileOptions options;
    options.stage = shader::stageFromPath(path);
    options.defines = defines;
    const std::vector<uint32_t> spirv = shader::compileSource(shader::readTextFile(path), fileName, options);
    const Stage stage = options.stage == shader::Stage::Vertex ? Stage::Vertex
                        : options.stage == shader::Stage::Compute ? Stage::Compute
                                                                  : Stage::Fragment;
    return analyze(spirv, stage, tier);
}

const Violation* findViolation(const Report& report, std::string_view rule) {
    for (const Violation& violation : report.violations)
        if (violation.rule == rule) return &violation;
    return nullptr;
}

bool hasViolation(const Report& report, std::string_view rule) { return findViolation(report, rule) != nullptr; }

std::string describe(const Report& report) {
    std::string text = formatSummary(report, "test.glsl");
    for (const Violation& violation : report.violations)
        text += formatViolation(violation, report.model, "test.glsl") + "\n";
    return text;
}

} // namespace sw::tiers::test
