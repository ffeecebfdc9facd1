// tierc: holds shaders to the capability tiers of docs/tiers.md.
//   tierc check --tier T [--stage vert|frag|comp] [-D NAME[=VALUE]]... [--json] FILE
//   tierc report [--root DIR] [--variants FILE]
// Exit status: 0 fits, 1 exceeds, 2 compile error, invalid SPIR-V or bad usage.
#include "json_report.hpp"
#include "report_table.hpp"
#include "shader_check.hpp"
#include "sw/tiers/analyzer.hpp"
#include "sw/tiers/report_format.hpp"

#include <CLI/CLI.hpp>

#include <cstdlib>
#include <iostream>

namespace {

constexpr int kExitFits = 0, kExitExceeds = 1, kExitError = 2;

struct CheckArguments {
    std::string tier;
    std::string stage;
    std::vector<std::string> defines;
    std::vector<std::string> includeDirs;
    bool json = false;
    std::string file;
};

int runCheck(const CheckArguments& args) {
    using namespace sw;
    const std::optional<tiers::Tier> tier = tiers::parseTier(args.tier);
    if (!tier) {
        std::cerr << "tierc: unknown tier '" << args.tier << "' (use ps1.1, ps2.0 or ps3.0)\n";
        return kExitError;
    }
    tierc::ShaderVariant variant;
    variant.file = args.file;
    variant.displayName = args.file;
    if (!args.stage.empty()) {
        variant.stage = tiers::parseStage(args.stage);
        if (!variant.stage) {
            std::cerr << "tierc: unknown stage '" << args.stage << "' (use vert, frag or comp)\n";
            return kExitError;
        }
    }
    for (const std::string& dir : args.includeDirs) variant.includeDirs.emplace_back(dir);
    try {
        for (const std::string& define : args.defines) variant.defines.push_back(tierc::parseDefine(define));
    } catch (const std::invalid_argument& error) {
        std::cerr << "tierc: " << error.what() << '\n';
        return kExitError;
    }

    tiers::Report report;
    try {
        tiers::Stage stage = tiers::Stage::Fragment;
        const std::vector<uint32_t> spirv = tierc::compileVariant(variant, stage);
        report = tiers::analyze(spirv, stage, *tier);
    } catch (const shader::CompileError& error) {
        std::cerr << error.what() << '\n';
        return kExitError;
    } catch (const tiers::InvalidSpirv& error) {
        std::cerr << args.file << ": invalid SPIR-V: " << error.what() << '\n';
        return kExitError;
    }
    if (args.json) {
        std::cout << tierc::toJson(report) << '\n';
    } else {
        std::cout << tiers::formatSummary(report, args.file);
        for (const tiers::Violation& violation : report.violations)
            std::cout << tiers::formatViolation(violation, report.model, args.file) << '\n';
    }
    return report.verdict() == tiers::Verdict::Fits ? kExitFits : kExitExceeds;
}

std::string defaultRoot() {
    const char* root = std::getenv("SW_SOURCE_ROOT");
    return root && *root ? root : ".";
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"tierc: checks shaders against the ps1.1 / ps2.0 / ps3.0 capability tiers (docs/tiers.md)"};
    app.require_subcommand(1);

    CheckArguments check;
    CLI::App* checkCommand = app.add_subcommand("check", "compile one shader and hold it to a tier");
    checkCommand->add_option("--tier", check.tier, "ps1.1, ps2.0 or ps3.0 (a vertex shader is held to vs1.1/2.0/3.0)")
        ->required();
    checkCommand->add_option("--stage", check.stage, "vert, frag or comp (default: from the file extension)");
    checkCommand->add_option("-D", check.defines, "NAME[=VALUE] feature define, repeatable");
    checkCommand->add_option("-I", check.includeDirs, "include directory, repeatable");
    checkCommand->add_flag("--json", check.json, "print one JSON object instead of the text report");
    checkCommand->add_option("FILE", check.file, "GLSL shader (.vert, .frag, .comp)")->required();

    std::string root = defaultRoot(), variantsFile;
    CLI::App* reportCommand = app.add_subcommand("report", "check every variant listed in shaders/variants.txt");
    reportCommand->add_option("--root", root, "source root holding shaders/ (default: $SW_SOURCE_ROOT or .)");
    reportCommand->add_option("--variants", variantsFile, "variants file (default: ROOT/shaders/variants.txt)");

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& help) {
        return app.exit(help);
    } catch (const CLI::ParseError& error) {
        app.exit(error);
        return kExitError;
    }
    if (*checkCommand) return runCheck(check);
    const std::filesystem::path variants =
        variantsFile.empty() ? std::filesystem::path(root) / "shaders" / "variants.txt" : std::filesystem::path(variantsFile);
    return sw::tierc::runReport(root, variants, std::cout, std::cerr);
}
