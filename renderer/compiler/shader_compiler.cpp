#include "shader_compiler.hpp"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <glslang/build_info.h>
#include <spirv-tools/optimizer.hpp>

#include <algorithm>
#include <fstream>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>

namespace sw::shader {
namespace {

constexpr int kGlslVersion = 460;

void ensureGlslangInitialised() {
    static std::once_flag once;
    std::call_once(once, [] {
        glslang::InitializeProcess();
        std::atexit([] { glslang::FinalizeProcess(); });
    });
}

EShLanguage toGlslang(Stage stage) {
    switch (stage) {
    case Stage::Vertex: return EShLangVertex;
    case Stage::Fragment: return EShLangFragment;
    case Stage::Compute: return EShLangCompute;
    }
    return EShLangFragment;
}

// spirv-opt's loop-unroll pass (part of the performance passes) only touches loops
// that carry the Unroll hint. fxc unrolled every constant-trip-count loop on its own,
// and the tier analyzer counts the unrolled code, so we ask for unrolling on each loop
// the source did not mark [[dont_unroll]]; loops without a constant trip count stay.
void requestLoopUnrolling(std::vector<uint32_t>& spirv) {
    constexpr uint32_t kOpLoopMerge = 246, kUnroll = 0x1, kDontUnroll = 0x2, kHeaderWords = 5;
    for (size_t at = kHeaderWords; at < spirv.size();) {
        const uint32_t wordCount = spirv[at] >> 16;
        if (wordCount == 0 || at + wordCount > spirv.size()) break;
        if ((spirv[at] & 0xFFFFu) == kOpLoopMerge && wordCount >= 4 && !(spirv[at + 3] & kDontUnroll))
            spirv[at + 3] |= kUnroll;
        at += wordCount;
    }
}

// Defines go in right after #version, followed by #line so that messages and OpLine
// keep the file's own line numbers. (glslang's setPreamble would be simpler, but its
// text has no source name and spirv-opt then rejects the OpLine that points at it.)
std::string withDefines(std::string_view source, const CompileOptions& options) {
    std::string injected = "#extension GL_GOOGLE_include_directive : require\n";
    for (const Define& define : options.defines)
        injected += "#define " + define.name + " " + (define.value.empty() ? "1" : define.value) + "\n";
    size_t versionLine = std::string_view::npos, lineNumber = 1;
    for (size_t pos = 0; pos < source.size(); ++lineNumber) {
        const size_t end = std::min(source.find('\n', pos), source.size());
        const std::string_view line = source.substr(pos, end - pos);
        const size_t first = line.find_first_not_of(" \t");
        if (first != std::string_view::npos && line.substr(first).rfind("#version", 0) == 0) {
            versionLine = end;
            break;
        }
        pos = end + 1;
    }
    if (versionLine == std::string_view::npos) return injected + "#line 1\n" + std::string(source);
    std::string text(source.substr(0, versionLine));
    text += "\n" + injected + "#line " + std::to_string(lineNumber + 1) + "\n";
    if (versionLine + 1 < source.size()) text += source.substr(versionLine + 1);
    return text;
}

// Resolves #include "x" against the including file's folder, then the include dirs.
class FileIncluder final : public glslang::TShader::Includer {
public:
    explicit FileIncluder(std::vector<std::filesystem::path> dirs) : dirs_(std::move(dirs)) {}

    IncludeResult* includeLocal(const char* headerName, const char* includerName, size_t) override {
        std::vector<std::filesystem::path> candidates;
        candidates.push_back(std::filesystem::path(includerName).parent_path() / headerName);
        for (const auto& dir : dirs_) candidates.push_back(dir / headerName);
        for (const auto& candidate : candidates) {
            std::ifstream in(candidate, std::ios::binary);
            if (!in) continue;
            auto* text = new std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
            return new IncludeResult(candidate.lexically_normal().string(), text->data(), text->size(), text);
        }
        return nullptr;
    }
    IncludeResult* includeSystem(const char* headerName, const char* includerName, size_t depth) override {
        return includeLocal(headerName, includerName, depth);
    }
    void releaseInclude(IncludeResult* result) override {
        if (!result) return;
        delete static_cast<std::string*>(result->userData);
        delete result;
    }

private:
    std::vector<std::filesystem::path> dirs_;
};

// glslang writes "ERROR: file:line: 'x' : message" and follows a real error with the
// errors it causes; we keep the first message for each source line, as "file:line: ...".
std::string formatLog(const std::string& log, const std::string& fileName) {
    std::istringstream in(log);
    std::string line, out;
    std::set<std::string> linesSeen;
    while (std::getline(in, line)) {
        if (line.rfind("ERROR: ", 0) != 0) continue;
        line = line.substr(7);
        if (line.find("compilation errors") != std::string::npos || line.find("compilation terminated") != std::string::npos)
            continue;
        const size_t second = line.find(':', line.find(':') + 1);
        const std::string where = line.substr(0, second);
        if (!linesSeen.insert(where).second) continue;
        while (!line.empty() && line.back() == ' ') line.pop_back();
        out += line + "\n";
    }
    if (out.empty()) out = fileName + ": compilation failed: " + log + "\n";
    out.pop_back();
    return out;
}

std::unique_ptr<glslang::TShader> makeShader(const std::string& source, const std::string& fileName,
                                             const CompileOptions& options, const char*& text, int& length,
                                             const char*& name) {
    auto shader = std::make_unique<glslang::TShader>(toGlslang(options.stage));
    text = source.data();
    length = static_cast<int>(source.size());
    name = fileName.c_str();
    shader->setStringsWithLengthsAndNames(&text, &length, &name, 1);
    shader->setEntryPoint("main");
    shader->setEnvInput(glslang::EShSourceGlsl, toGlslang(options.stage), glslang::EShClientVulkan, 100);
    shader->setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_2);
    shader->setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_5);
    return shader;
}

} // namespace

const char* stageName(Stage stage) {
    switch (stage) {
    case Stage::Vertex: return "vert";
    case Stage::Fragment: return "frag";
    case Stage::Compute: return "comp";
    }
    return "?";
}

Stage stageFromPath(const std::filesystem::path& file) {
    const std::string ext = file.extension().string();
    if (ext == ".vert") return Stage::Vertex;
    if (ext == ".frag") return Stage::Fragment;
    if (ext == ".comp") return Stage::Compute;
    throw CompileError(file.string() + ": cannot tell the shader stage from the extension '" + ext +
                       "' (use .vert, .frag or .comp)");
}

std::string compilerVersion() {
    std::ostringstream out;
    out << "glslang " << GLSLANG_VERSION_MAJOR << '.' << GLSLANG_VERSION_MINOR << '.' << GLSLANG_VERSION_PATCH
        << " spirv-tools " << spvSoftwareVersionString() << " glsl" << kGlslVersion << " vk1.2 spv1.5 sw-compiler-3";
    return out.str();
}

std::string readTextFile(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw CompileError(file.string() + ": cannot open the file");
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string preprocess(std::string_view source, const std::string& fileName, const CompileOptions& options) {
    ensureGlslangInitialised();
    const std::string fullSource = withDefines(source, options);
    const char* text = nullptr;
    int length = 0;
    const char* name = nullptr;
    auto shader = makeShader(fullSource, fileName, options, text, length, name);
    FileIncluder includer(options.includeDirs);
    std::string output;
    const auto messages = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules);
    if (!shader->preprocess(GetDefaultResources(), kGlslVersion, ECoreProfile, false, false, messages, &output,
                            includer))
        throw CompileError(formatLog(shader->getInfoLog(), fileName));
    return output;
}

std::vector<uint32_t> compileSource(std::string_view source, const std::string& fileName,
                                    const CompileOptions& options) {
    ensureGlslangInitialised();
    const std::string fullSource = withDefines(source, options);
    const char* text = nullptr;
    int length = 0;
    const char* name = nullptr;
    auto shader = makeShader(fullSource, fileName, options, text, length, name);
    FileIncluder includer(options.includeDirs);
    const auto messages = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules);
    if (!shader->parse(GetDefaultResources(), kGlslVersion, ECoreProfile, false, false, messages, includer))
        throw CompileError(formatLog(shader->getInfoLog(), fileName));

    glslang::TProgram program;
    program.addShader(shader.get());
    if (!program.link(messages)) throw CompileError(formatLog(program.getInfoLog(), fileName));

    glslang::SpvOptions spvOptions;
    spvOptions.generateDebugInfo = options.debugLines;
    spvOptions.disableOptimizer = true; // we run spirv-opt ourselves, below
    spvOptions.validate = false;
    std::vector<uint32_t> spirv;
    spv::SpvBuildLogger logger;
    glslang::GlslangToSpv(*program.getIntermediate(toGlslang(options.stage)), spirv, &logger, &spvOptions);
    if (!logger.getAllMessages().empty() && spirv.empty())
        throw CompileError(fileName + ": SPIR-V generation failed: " + logger.getAllMessages());

    if (options.optimize) {
        spvtools::Optimizer optimizer(SPV_ENV_VULKAN_1_2);
        std::string optimizerLog;
        optimizer.SetMessageConsumer([&](spv_message_level_t level, const char*, const spv_position_t&,
                                         const char* message) {
            if (level <= SPV_MSG_ERROR) optimizerLog += std::string(message) + "\n";
        });
        optimizer.RegisterPerformancePasses();
        requestLoopUnrolling(spirv);
        std::vector<uint32_t> optimised;
        spvtools::ValidatorOptions validatorOptions;
        spvtools::OptimizerOptions optimizerOptions;
        optimizerOptions.set_run_validator(true);
        optimizerOptions.set_validator_options(validatorOptions);
        if (!optimizer.Run(spirv.data(), spirv.size(), &optimised, optimizerOptions))
            throw CompileError(fileName + ": spirv-opt failed: " + optimizerLog);
        spirv = std::move(optimised);
    }
    return spirv;
}

} // namespace sw::shader
