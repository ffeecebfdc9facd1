#pragma once
// Compiles GLSL through sw_shader_compiler, as the renderer and tierc do (optimised,
// with line info), and runs the analyzer on it.
#include "shader_compiler.hpp"
#include "sw/tiers/analyzer.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace sw::tiers::test {

std::vector<uint32_t> compileGlsl(const std::string& source, Stage stage,
                                  const std::vector<shader::Define>& defines = {});
Report analyzeGlsl(const std::string& source, Stage stage, Tier tier,
                   const std::vector<shader::Define>& defines = {});
// A file under shaders/tests/tiers.
Report analyzeTestShader(const std::string& fileName, Tier tier, const std::vector<shader::Define>& defines = {});
std::string testShaderPath(const std::string& fileName);

const Violation* findViolation(const Report& report, std::string_view rule);
bool hasViolation(const Report& report, std::string_view rule);
// The summary and violations, for assertion messages.
std::string describe(const Report& report);

} // namespace sw::tiers::test
