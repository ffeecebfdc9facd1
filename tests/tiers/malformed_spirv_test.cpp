// Words that are no valid module are rejected with a message: never a crash, a hang
// or an out-of-bounds read (run under -DSW_SANITIZE=ON to check the last).
#include "glsl_fixture.hpp"

#include <gtest/gtest.h>

#include <spirv/unified1/spirv.hpp>

#include <chrono>
#include <random>

namespace sw::tiers::test {
namespace {

const std::vector<uint32_t>& validModule() {
    static const std::vector<uint32_t> words = [] {
        shader::CompileOptions options;
        options.stage = shader::Stage::Fragment;
        const std::string path = testShaderPath("falloff.frag");
        return shader::compileSource(shader::readTextFile(path), "falloff.frag", options);
    }();
    return words;
}

// The message of the InvalidSpirv that analyze() throws; "" when it accepts the words.
std::string rejection(const std::vector<uint32_t>& words, Stage stage = Stage::Fragment) {
    try {
        analyze(words, stage, Tier::PS20);
    } catch (const InvalidSpirv& error) {
        return error.what();
    }
    return {};
}

// Index of the first instruction with `opcode`, or 0.
size_t findInstruction(const std::vector<uint32_t>& words, uint32_t opcode) {
    for (size_t at = 5; at < words.size() && (words[at] >> 16) != 0; at += words[at] >> 16)
        if ((words[at] & 0xFFFF) == opcode) return at;
    return 0;
}

TEST(MalformedSpirv, TheValidModuleIsAccepted) { EXPECT_EQ(rejection(validModule()), ""); }

TEST(MalformedSpirv, EmptyAndShortInput) {
    EXPECT_NE(rejection({}).find("header"), std::string::npos);
    EXPECT_NE(rejection({spv::MagicNumber, 0x10000, 0, 10}).find("header"), std::string::npos);
}

TEST(MalformedSpirv, BadMagic) {
    std::vector<uint32_t> words = validModule();
    words[0] = 0xDEADBEEF;
    EXPECT_NE(rejection(words).find("magic"), std::string::npos);
    words[0] = 0x03022307;
    EXPECT_NE(rejection(words).find("byte order"), std::string::npos);
}

TEST(MalformedSpirv, BadVersionAndBound) {
    std::vector<uint32_t> words = validModule();
    words[1] = 0x00020000;
    EXPECT_NE(rejection(words).find("version"), std::string::npos);
    words = validModule();
    words[3] = 0;
    EXPECT_NE(rejection(words).find("bound"), std::string::npos);
    words[3] = 0xFFFFFFFF;
    EXPECT_NE(rejection(words).find("bound"), std::string::npos);
    words[3] = 3; // smaller than the ids the module defines
    EXPECT_NE(rejection(words).find("out of bound"), std::string::npos);
}

TEST(MalformedSpirv, WordCountZero) {
    std::vector<uint32_t> words = validModule();
    words[5] &= 0xFFFF;
    EXPECT_NE(rejection(words).find("word count 0"), std::string::npos);
}

TEST(MalformedSpirv, Truncated) {
    const std::vector<uint32_t>& valid = validModule();
    const size_t sample = findInstruction(valid, spv::OpImageSampleImplicitLod);
    ASSERT_NE(sample, 0u);
    std::vector<uint32_t> words(valid.begin(), valid.begin() + static_cast<std::ptrdiff_t>(sample + 2));
    EXPECT_NE(rejection(words).find("truncated"), std::string::npos) << rejection(words);
    // Cut at every length: each prefix is rejected or, at an instruction boundary with
    // the function complete, accepted; none may crash.
    for (size_t length = 0; length < valid.size(); ++length) {
        std::vector<uint32_t> prefix(valid.begin(), valid.begin() + static_cast<std::ptrdiff_t>(length));
        EXPECT_NE(rejection(prefix), "") << "prefix of " << length << " words accepted";
    }
}

TEST(MalformedSpirv, OperandIdOutOfBound) {
    std::vector<uint32_t> words = validModule();
    const size_t sample = findInstruction(words, spv::OpImageSampleImplicitLod);
    ASSERT_NE(sample, 0u);
    words[sample + 4] = words[3] + 7; // the coordinate
    EXPECT_NE(rejection(words).find("out of bound"), std::string::npos) << rejection(words);
    words[3] += 5; // raise the bound: ids up to it are in bound but never defined
    words[sample + 4] = words[3] - 1;
    EXPECT_NE(rejection(words).find("never defined"), std::string::npos) << rejection(words);
}

TEST(MalformedSpirv, UnterminatedString) {
    std::vector<uint32_t> words = validModule();
    const size_t entry = findInstruction(words, spv::OpEntryPoint);
    ASSERT_NE(entry, 0u);
    words[entry + 3] = 0x41414141; // "main\0" becomes "AAAA" with no terminator...
    words[entry + 4] = 0x41414141; // ...reaching into the interface ids
    const size_t count = words[entry] >> 16;
    for (size_t i = 3; i < count; ++i) words[entry + i] = 0x41414141;
    EXPECT_NE(rejection(words).find("not terminated"), std::string::npos) << rejection(words);
}

TEST(MalformedSpirv, MissingEntryPoint) {
    EXPECT_NE(rejection(validModule(), Stage::Vertex).find("no vert entry point"), std::string::npos);
}

TEST(MalformedSpirv, GarbageAfterTheFunction) {
    std::vector<uint32_t> words = validModule();
    words.push_back((3u << 16) | spv::OpFunction); // an OpFunction cut short, never ended
    words.push_back(1);
    words.push_back(words[3] - 1);
    EXPECT_NE(rejection(words), "");
}

// Random words and random mutations of a valid module: every outcome is a report or an
// InvalidSpirv; bounded and fast.
TEST(MalformedSpirv, FuzzedWordsNeverCrash) {
    const auto start = std::chrono::steady_clock::now();
    std::mt19937 random(20240601u); // fixed: a failure reproduces
    // Seeds covering loops, phis, discard, uniform blocks and a vertex shader.
    std::vector<std::vector<uint32_t>> seeds{validModule()};
    for (const char* file : {"uniform_loop.frag", "alpha_test.frag", "dependent_reads.frag", "displacement.vert"}) {
        shader::CompileOptions options;
        options.stage = shader::stageFromPath(file);
        seeds.push_back(shader::compileSource(shader::readTextFile(testShaderPath(file)), file, options));
    }
    const std::vector<uint32_t>& valid = seeds.front();
    auto randomWord = [&]() -> uint32_t {
        switch (random() % 4) {
        case 0: return random();                                   // anything
        case 1: return random() % 64;                              // small ids and literals
        case 2: return ((random() % 8) << 16) | (random() % 400);  // plausible instruction words
        default: return static_cast<uint32_t>(valid.size() + random() % 8);
        }
    };
    int accepted = 0, rejected = 0;
    auto run = [&](const std::vector<uint32_t>& words) {
        for (Stage stage : {Stage::Fragment, Stage::Vertex})
            for (Tier tier : kAllTiers) {
                try {
                    analyze(words, stage, tier);
                    ++accepted;
                } catch (const InvalidSpirv&) {
                    ++rejected;
                }
            }
    };
    for (int i = 0; i < 1000; ++i) { // pure garbage, some with a valid header
        std::vector<uint32_t> words(random() % 48);
        for (uint32_t& word : words) word = randomWord();
        if (words.size() >= 5 && i % 2 == 0) {
            words[0] = spv::MagicNumber;
            words[1] = 0x00010500;
            words[3] = 64;
        }
        run(words);
    }
    for (int i = 0; i < 5000; ++i) { // a valid module with 1 to 4 words changed
        std::vector<uint32_t> words = seeds[static_cast<size_t>(i) % seeds.size()];
        const int changes = 1 + static_cast<int>(random() % 4);
        for (int c = 0; c < changes; ++c) {
            const size_t at = 5 + random() % (words.size() - 5);
            words[at] = random() % 3 == 0 ? words[at] ^ (1u << (random() % 32)) : randomWord();
        }
        run(words);
    }
    EXPECT_GT(rejected, 0);
    EXPECT_GT(accepted, 0) << "mutations of literals and debug strings should still analyze";
    const auto seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, 10.0);
}

} // namespace
} // namespace sw::tiers::test
