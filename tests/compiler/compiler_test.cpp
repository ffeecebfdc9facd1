// glslang as a library: includes, defines, file:line errors, and the SPIR-V disk cache.
#include "spirv_cache.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <functional>
#include <iterator>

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

// a.frag and the header it includes, the shader the cache tests compile.
void writeShader(const TempDir& dir) {
    dir.write("common.glsl", "vec4 baseColor() { return vec4(0.25); }\n");
    dir.write("a.frag", kShader);
}

TEST(SpirvCache, SecondCompileComesFromCacheAndHeaderChangesMiss) {
    TempDir dir;
    writeShader(dir);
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
    writeShader(dir);
    SpirvCache cache(dir.path() / "cache");
    const auto first = cache.compileFile(dir.path() / "a.frag", fragment());
    for (const auto& entry : fs::directory_iterator(dir.path() / "cache" / "spirv")) {
        fs::resize_file(entry.path(), fs::file_size(entry.path()) - 7);
    }
    const auto again = cache.compileFile(dir.path() / "a.frag", fragment());
    EXPECT_FALSE(again.fromCache);
    EXPECT_EQ(again.spirv, first.spirv);
}

// Damage anywhere in an entry (its header, key, words or checksum; cut short, emptied, or
// replaced by another shader's entry) is caught before the words reach a driver: the
// shader is compiled again, the same words, with one warning naming the file.
TEST(SpirvCache, DamageAnywhereInAnEntryIsCaughtAndRecompiled) {
    TempDir dir;
    writeShader(dir);
    SpirvCache cache(dir.path() / "cache");
    const auto first = cache.compileFile(dir.path() / "a.frag", fragment());
    const auto other = cache.compileFile(dir.path() / "a.frag", fragment({{"USE_RED", ""}, {"RED_LEVEL", "1.0"}}));
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir.path() / "cache" / "spirv")) files.push_back(entry.path());
    ASSERT_EQ(files.size(), 2u);
    // Which file is a.frag's without defines: the one whose words are first's.
    const auto bytesOf = [](const fs::path& file) {
        std::ifstream in(file, std::ios::binary);
        return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    };
    const std::string firstWords(reinterpret_cast<const char*>(first.spirv.data()), first.spirv.size() * 4);
    const fs::path entry = bytesOf(files[0]).find(firstWords) != std::string::npos ? files[0] : files[1];
    const fs::path otherEntry = entry == files[0] ? files[1] : files[0];
    const std::string good = bytesOf(entry);
    const size_t wordsStart = good.find(firstWords);
    ASSERT_NE(wordsStart, std::string::npos);
    const auto flip = [&](size_t offset) {
        std::string bytes = good;
        bytes[offset] = static_cast<char>(bytes[offset] ^ 0x10);
        std::ofstream(entry, std::ios::binary) << bytes;
    };
    const std::vector<std::pair<std::string, std::function<void()>>> damages{
        {"the magic", [&] { flip(1); }},
        {"the key's size", [&] { flip(5); }},
        {"the key", [&] { flip(12 + 20); }},
        {"the word count", [&] { flip(wordsStart - 4); }},
        {"the first word", [&] { flip(wordsStart); }},
        {"a word in the middle", [&] { flip(wordsStart + firstWords.size() / 2); }},
        {"the last word", [&] { flip(wordsStart + firstWords.size() - 1); }},
        {"the checksum", [&] { flip(good.size() - 1); }},
        {"cut short", [&] { fs::resize_file(entry, good.size() - 9); }},
        {"emptied", [&] { std::ofstream(entry, std::ios::binary | std::ios::trunc); }},
        {"another shader's entry", [&] { fs::copy_file(otherEntry, entry, fs::copy_options::overwrite_existing); }},
    };
    for (const auto& [what, damage] : damages) {
        damage();
        ::testing::internal::CaptureStderr();
        const auto again = cache.compileFile(dir.path() / "a.frag", fragment());
        const std::string printed = ::testing::internal::GetCapturedStderr();
        EXPECT_FALSE(again.fromCache) << what;
        EXPECT_EQ(again.spirv, first.spirv) << what;
        EXPECT_NE(printed.find("warning: " + entry.string()), std::string::npos) << what << ": " << printed;
        EXPECT_EQ(std::count(printed.begin(), printed.end(), '\n'), 1) << what << ": " << printed;
        EXPECT_TRUE(cache.compileFile(dir.path() / "a.frag", fragment()).fromCache) << what << ": rewritten";
    }
    EXPECT_TRUE(cache.compileFile(dir.path() / "a.frag", fragment({{"USE_RED", ""}, {"RED_LEVEL", "1.0"}})).fromCache);
    EXPECT_EQ(cache.compileFile(dir.path() / "a.frag", fragment({{"USE_RED", ""}, {"RED_LEVEL", "1.0"}})).spirv, other.spirv);
}

TEST(Compiler, StageFromExtension) {
    EXPECT_EQ(stageFromPath("x.vert"), Stage::Vertex);
    EXPECT_EQ(stageFromPath("x.frag"), Stage::Fragment);
    EXPECT_EQ(stageFromPath("x.comp"), Stage::Compute);
    EXPECT_THROW(stageFromPath("x.glsl"), CompileError);
}

} // namespace
