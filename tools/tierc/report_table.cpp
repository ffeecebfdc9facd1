#include "report_table.hpp"

#include "shader_check.hpp"
#include "sw/tiers/report_format.hpp"
#include "variants_file.hpp"

#include <algorithm>
#include <iomanip>
#include <ostream>

namespace sw::tierc {
namespace {

std::string joinDefines(const std::vector<shader::Define>& defines) {
    std::string text;
    for (const shader::Define& define : defines)
        text += (text.empty() ? "" : " ") + define.name + (define.value.empty() ? "" : "=" + define.value);
    return text.empty() ? "-" : text;
}

} // namespace

int runReport(const std::filesystem::path& root, const std::filesystem::path& variantsFile, std::ostream& out,
              std::ostream& err) {
    const std::filesystem::path shadersDir = root / "shaders";
    std::vector<VariantLine> variants;
    try {
        variants = parseVariants(shader::readTextFile(variantsFile), variantsFile.string());
    } catch (const std::exception& error) {
        err << "tierc: " << error.what() << '\n';
        return 2;
    }

    bool exceeds = false, failed = false;
    std::vector<std::string> problems;
    size_t nameWidth = 8, definesWidth = 9;
    for (const VariantLine& line : variants) {
        nameWidth = std::max(nameWidth, std::string("shaders/").size() + line.shader.size() + 2);
        definesWidth = std::max(definesWidth, joinDefines(line.defines).size() + 2);
    }
    const int shaderColumn = static_cast<int>(nameWidth), definesColumn = static_cast<int>(definesWidth);
    out << std::left << std::setw(shaderColumn) << "shader" << std::setw(definesColumn) << "defines" << std::setw(7) << "model"
        << std::right << std::setw(6) << "arith" << std::setw(5) << "tex" << std::setw(7) << "total"
        << std::setw(6) << "depth" << std::setw(7) << "interp" << std::setw(7) << "consts" << std::setw(5) << "smp"
        << std::setw(6) << "temps" << std::setw(6) << "flow" << "  verdict\n";
    for (const VariantLine& line : variants) {
        ShaderVariant variant;
        variant.file = shadersDir / line.shader;
        variant.displayName = (std::filesystem::path("shaders") / line.shader).generic_string();
        variant.defines = line.defines;
        variant.includeDirs = {shadersDir};
        std::vector<uint32_t> spirv;
        tiers::Stage stage = tiers::Stage::Fragment;
        try {
            spirv = compileVariant(variant, stage);
        } catch (const std::exception& error) {
            err << variantsFile.string() << ":" << line.lineNumber << ": " << error.what() << '\n';
            failed = true;
            continue;
        }
        for (tiers::Tier tier : line.tiers) {
            tiers::Report report;
            try {
                report = tiers::analyze(spirv, stage, tier);
            } catch (const tiers::InvalidSpirv& error) {
                err << variant.displayName << ": invalid SPIR-V: " << error.what() << '\n';
                failed = true;
                continue;
            }
            const bool fits = report.verdict() == tiers::Verdict::Fits;
            exceeds = exceeds || !fits;
            out << std::left << std::setw(shaderColumn) << variant.displayName << std::setw(definesColumn)
                << joinDefines(line.defines)
                << std::setw(7) << report.model << std::right << std::setw(6) << report.slots.arithmetic
                << std::setw(5) << report.slots.texture << std::setw(7) << report.slots.total() << std::setw(6)
                << report.dependentDepth << std::setw(7) << report.interpolants << std::setw(7)
                << report.uniformVectors << std::setw(5) << report.samplers << std::setw(6) << report.temporaries
                << std::setw(6) << (report.flowControl ? "yes" : "no") << "  " << tiers::verdictName(report.verdict())
                << '\n';
            for (const tiers::Violation& violation : report.violations)
                problems.push_back(tiers::formatViolation(violation, report.model, variant.displayName));
        }
    }
    for (const std::string& problem : problems) out << problem << '\n';
    out << variants.size() << " variant lines; " << (failed ? "some failed to compile; " : "")
        << (exceeds ? "some exceed their tier" : "all fit their tiers") << '\n';
    if (failed) return 2;
    return exceeds ? 1 : 0;
}

} // namespace sw::tierc
