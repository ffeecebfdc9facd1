#pragma once
// GLSL -> optimised SPIR-V through glslang and SPIRV-Tools, used as libraries.
// Knows nothing of Vulkan objects: tools (tierc) and the renderer share it.
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace sw::shader {

enum class Stage { Vertex, Fragment, Compute };

const char* stageName(Stage stage);
// Stage from a file's extension (.vert, .frag, .comp); throws CompileError otherwise.
Stage stageFromPath(const std::filesystem::path& file);

struct Define {
    std::string name;
    std::string value; // empty means "1"
};

struct CompileOptions {
    Stage stage = Stage::Fragment;
    std::vector<Define> defines;
    // Directories searched for #include "..." after the including file's own folder.
    std::vector<std::filesystem::path> includeDirs;
    bool optimize = true;  // spirv-opt performance passes
    bool debugLines = true; // OpLine in the module, so the tier analyzer can name source lines
};

// A compile failure; what() is one or more lines "file:line: message".
class CompileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct CompiledShader {
    std::vector<uint32_t> spirv;
    bool fromCache = false;
};

// Identifies the compiler for cache keys: glslang and SPIRV-Tools versions plus our flags.
std::string compilerVersion();

// Runs only the preprocessor: the text that, with the defines and compiler version,
// keys the SPIR-V cache.
std::string preprocess(std::string_view source, const std::string& fileName, const CompileOptions& options);

std::vector<uint32_t> compileSource(std::string_view source, const std::string& fileName,
                                    const CompileOptions& options);

std::string readTextFile(const std::filesystem::path& file); // throws CompileError naming the file

} // namespace sw::shader
