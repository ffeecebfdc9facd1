// glslang as a library: includes, defines, file:line errors, and the SPIR-V disk cache.
#include "spirv_cache.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace fs = std::filesystem;
using namespace sw::shader;

namespace {

class TempDir {
public:
    TempDir() : path_(fs::temp_directory_path() / ("sw-compiler-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                                   "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name())) {
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~TempDir() { fs::remove_all(path_); }
    const fs::path& path() const { return path_; }
    void write(const std::string& name, const std::string& text) const { std::ofstream(path_ / name) << text; }

private:
    fs::path path_;
};

const char* kShader = R"(#version 460
#include "common.glsl"
layout(location = 0) out vec4 color;
void main() {
#if defined(USE_RED)
    color = vec4(RED_LEVEL, 0.0, 0.0, 1.0);
#else
    color = baseColor();
#endif
}
)";

CompileOptions fragment(std::vector<Define> defines = {}) {
    CompileOptions options;
    options.stage = Stage::Fragment;
    options.defines = std::move(defines);
    return options;
}

TEST(Compiler, CompilesWithIncludesToValidSpirv) {
    TempDir dir;
    dir.write("common.glsl", "vec4 baseColor() { return vec4(0.25); }\n");
    dir.write("a.frag", kShader);
    const auto spirv = compileSource(readTextFile(dir.path() / "a.frag"), (dir.path() / "a.frag").string(), fragment());
    ASSERT_GT(spirv.size(), 5u);
    EXPECT_EQ(spirv[0], 0x07230203u);
}

TEST(Compiler, DefinesSelectCode) {
    TempDir dir;
    dir.write("common.glsl", "vec4 baseColor() { return vec4(0.25); }\n");
    dir.write("a.frag", kShader);
    const std::string file = (dir.path() / "a.frag").string();
    const auto plain = compileSource(readTextFile(file), file, fragment());
    const auto red = compileSource(readTextFile(file), file, fragment({{"USE_RED", ""}, {"RED_LEVEL", "0.5"}}));
    EXPECT_NE(plain, red);
    // A define without its companion leaves RED_LEVEL undefined: a compile error.
    EXPECT_THROW(compileSource(readTextFile(file), file, fragment({{"USE_RED", ""}})), CompileError);
}

TEST(Compiler, ErrorsNameFileAndLine) {
    TempDir dir;
    dir.write("bad.frag", "#version 460\nlayout(location = 0) out vec4 c;\nvoid main() {\n    c = nothingHere;\n}\n");
    const std::string file = (dir.path() / "bad.frag").string();
    try {
        compileSource(readTextFile(file), file, fragment());
        FAIL() << "expected a compile error";
    } catch (const CompileError& error) {
        const std::string message = error.what();
        EXPECT_EQ(message.rfind(file + ":4:", 0), 0u) << message;
        EXPECT_NE(message.find("nothingHere"), std::string::npos) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << "one message, no cascade: " << message;
    }
}

TEST(Compiler, ErrorsInIncludedFilesNameTheHeader) {
    TempDir dir;
    dir.write("common.glsl", "vec4 baseColor() {\n  return vec4(oops);\n}\n");
    dir.write("a.frag", kShader);
    try {
        compileSource(readTextFile(dir.path() / "a.frag"), (dir.path() / "a.frag").string(), fragment());
        FAIL() << "expected a compile error";
    } catch (const CompileError& error) {
        EXPECT_NE(std::string(error.what()).find("common.glsl:2:"), std::string::npos) << error.what();
    }
}

TEST(Compiler, MissingIncludeIsAnError) {
    TempDir dir;
    dir.write("a.frag", kShader);
    EXPECT_THROW(compileSource(readTextFile(dir.path() / "a.frag"), (dir.path() / "a.frag").string(), fragment()),
                 CompileError);
}

TEST(SpirvCache, SecondCompileComesFromCacheAndHeaderChangesMiss) {
    TempDir dir;
    dir.write("common.glsl", "vec4 baseColor() { return vec4(0.25); }\n");
    dir.write("a.frag", kShader);
    SpirvCache cache(dir.path() / "cache");
    const auto first = cache.compileFile(dir.path() / "a.frag", fragment());
    EXPECT_FALSE(first.fromCache);
    const auto second = cache.compileFile(dir.path() / "a.frag", fragment());
    EXPECT_TRUE(second.fromCache);
    EXPECT_EQ(first.spirv, second.spirv);
    // Other defines: another key.
    EXPECT_FALSE(cache.compileFile(dir.path() / "a.frag", fragment({{"USE_RED", ""}, {"RED_LEVEL", "1.0"}})).fromCache);
    // A changed header changes the preprocessed text: a miss, and different code.
    dir.write("common.glsl", "vec4 baseColor() { return vec4(0.75); }\n");
    const auto third = cache.compileFile(dir.path() / "a.frag", fragment());
    EXPECT_FALSE(third.fromCache);
    EXPECT_NE(third.spirv, first.spirv);
}

TEST(SpirvCache, CorruptEntryIsRecompiled) {
    TempDir dir;
    dir.write("common.glsl", "vec4 baseColor() { return vec4(0.25); }\n");
    dir.write("a.frag", kShader);
    SpirvCache cache(dir.path() / "cache");
    const auto first = cache.compileFile(dir.path() / "a.frag", fragment());
    for (const auto& entry : fs::directory_iterator(dir.path() / "cache" / "spirv")) {
        fs::resize_file(entry.path(), fs::file_size(entry.path()) - 7);
    }
    const auto again = cache.compileFile(dir.path() / "a.frag", fragment());
    EXPECT_FALSE(again.fromCache);
    EXPECT_EQ(again.spirv, first.spirv);
}

TEST(Compiler, StageFromExtension) {
    EXPECT_EQ(stageFromPath("x.vert"), Stage::Vertex);
    EXPECT_EQ(stageFromPath("x.frag"), Stage::Fragment);
    EXPECT_EQ(stageFromPath("x.comp"), Stage::Compute);
    EXPECT_THROW(stageFromPath("x.glsl"), CompileError);
}

} // namespace
