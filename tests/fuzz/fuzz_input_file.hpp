#pragma once
// For the loaders that take a path: each input is written to one file of this process,
// named with the extension the loader dispatches on, and rewritten for the next input.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>

namespace sw::fuzz {

inline std::string writeInputFile(const uint8_t* data, std::size_t size, const char* extension) {
    static const std::filesystem::path folder = [] {
        const char* base = std::getenv("TMPDIR");
        std::filesystem::path path = std::filesystem::path(base && *base ? base : "/tmp") /
                                     ("sw-fuzz-" + std::to_string(::getpid()));
        std::filesystem::create_directories(path);
        return path;
    }();
    const std::filesystem::path file = folder / (std::string("input") + extension);
    std::FILE* out = std::fopen(file.c_str(), "wb");
    if (!out) std::abort(); // the harness's own failure, not the loader's
    if (size > 0 && std::fwrite(data, 1, size, out) != size) std::abort();
    std::fclose(out);
    return file.string();
}

} // namespace sw::fuzz
