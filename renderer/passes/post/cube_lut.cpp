#include "cube_lut.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>

namespace sw::render {
namespace {

[[noreturn]] void fail(const std::string& source, size_t line, const std::string& problem) {
    throw CubeLutError(source + ":" + std::to_string(line) + ": " + problem);
}

std::vector<std::string_view> words(std::string_view line) {
    std::vector<std::string_view> out;
    size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        const size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
        if (i > start) out.push_back(line.substr(start, i - start));
    }
    return out;
}

float number(std::string_view word, const std::string& source, size_t line) {
    float value = 0.0f;
    const std::string_view digits = word.size() > 1 && word[0] == '+' ? word.substr(1) : word; // from_chars takes no '+'
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (error != std::errc() || end != digits.data() + digits.size() || !std::isfinite(value))
        fail(source, line, "'" + std::string(word) + "' is not a finite number");
    return value;
}

uint32_t tableSize(const std::vector<std::string_view>& w, uint32_t limit, const std::string& source, size_t line) {
    uint32_t size = 0;
    const std::string_view text = w.size() == 2 ? w[1] : std::string_view();
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), size);
    if (w.size() != 2 || error != std::errc() || end != text.data() + text.size() || size < 2 || size > limit)
        fail(source, line, std::string(w[0]) + " must be one whole number from 2 to " + std::to_string(limit));
    return size;
}

Rgb triple(const std::vector<std::string_view>& w, size_t first, const std::string& source, size_t line) {
    if (w.size() != first + 3) fail(source, line, "expected 3 numbers, found " + std::to_string(w.size() - first));
    return {number(w[first], source, line), number(w[first + 1], source, line), number(w[first + 2], source, line)};
}

} // namespace

CubeLut parseCubeLut(std::string_view text, const std::string& source) {
    CubeLut lut;
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3); // a UTF-8 byte order mark
    bool sized = false;
    size_t expected = 0, lineNumber = 0, lastLine = 0;
    for (size_t start = 0; start <= text.size();) {
        size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        std::string_view line = text.substr(start, end - start);
        start = end + 1;
        ++lineNumber;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        if (line.find('\0') != std::string_view::npos) fail(source, lineNumber, "not a text file (a NUL byte)");
        const std::vector<std::string_view> w = words(line);
        if (w.empty() || w[0][0] == '#') {
            if (end == text.size()) break;
            continue;
        }
        lastLine = lineNumber;
        const std::string_view key = w[0];
        const bool numeric = (key[0] >= '0' && key[0] <= '9') || key[0] == '-' || key[0] == '+' || key[0] == '.';
        if (numeric) {
            if (!sized) fail(source, lineNumber, "a table entry before LUT_1D_SIZE or LUT_3D_SIZE");
            if (lut.table.size() == expected)
                fail(source, lineNumber, "more than the " + std::to_string(expected) + " entries the size gives");
            lut.table.push_back(triple(w, 0, source, lineNumber));
        } else if (!lut.table.empty()) {
            fail(source, lineNumber, "'" + std::string(key) + "' after the table has begun");
        } else if (key == "TITLE") {
            const size_t open = line.find('"'), close = line.rfind('"');
            if (open == std::string_view::npos || close == open) fail(source, lineNumber, "TITLE wants a \"quoted\" title");
            lut.title = std::string(line.substr(open + 1, close - open - 1));
        } else if (key == "LUT_1D_SIZE" || key == "LUT_3D_SIZE") {
            if (sized) fail(source, lineNumber, "a second table size");
            lut.threeD = key == "LUT_3D_SIZE";
            lut.size = tableSize(w, lut.threeD ? CubeLutLimits::max3dSize : CubeLutLimits::max1dSize, source, lineNumber);
            expected = lut.threeD ? size_t{lut.size} * lut.size * lut.size : lut.size;
            // The header's claim is checked against the file: each entry takes at least 6 bytes.
            lut.table.reserve(std::min(expected, text.size() / 6 + 1));
            sized = true;
        } else if (key == "DOMAIN_MIN") {
            lut.domainMin = triple(w, 1, source, lineNumber);
        } else if (key == "DOMAIN_MAX") {
            lut.domainMax = triple(w, 1, source, lineNumber);
        } else if (key == "LUT_1D_INPUT_RANGE" || key == "LUT_3D_INPUT_RANGE") {
            if (w.size() != 3) fail(source, lineNumber, std::string(key) + " wants 2 numbers: min max");
            const float low = number(w[1], source, lineNumber), high = number(w[2], source, lineNumber);
            lut.domainMin = {low, low, low};
            lut.domainMax = {high, high, high};
        } else if (std::all_of(key.begin(), key.end(), [](char c) { return (c >= 'A' && c <= 'Z') || c == '_' || (c >= '0' && c <= '9'); })) {
            lut.ignored.emplace_back(key); // another tool's keyword (Resolve's LUT_IN_VIDEO_RANGE): no effect here
        } else {
            fail(source, lineNumber, "'" + std::string(key) + "' is neither a keyword nor a number");
        }
        if (end == text.size()) break;
    }
    if (!sized) throw CubeLutError(source + ": no LUT_1D_SIZE or LUT_3D_SIZE: not a .cube table");
    if (lut.table.size() != expected)
        fail(source, lastLine, "the table has " + std::to_string(lut.table.size()) + " entries, the size gives " +
                                   std::to_string(expected));
    for (int c = 0; c < 3; ++c)
        if (!(lut.domainMin[c] < lut.domainMax[c]) || !std::isfinite(lut.domainMax[c] - lut.domainMin[c]))
            throw CubeLutError(source + ": DOMAIN_MIN must be below DOMAIN_MAX in every channel, by a finite amount");
    return lut;
}

CubeLut loadCubeLut(const std::filesystem::path& file) {
    std::error_code error;
    const uintmax_t bytes = std::filesystem::file_size(file, error);
    if (error) throw CubeLutError(file.string() + ": cannot read the file: " + error.message());
    if (bytes > CubeLutLimits::maxFileBytes)
        throw CubeLutError(file.string() + ": " + std::to_string(bytes) + " bytes, more than the " +
                           std::to_string(CubeLutLimits::maxFileBytes >> 20) + " MiB a .cube file may have here");
    std::ifstream in(file, std::ios::binary);
    if (!in) throw CubeLutError(file.string() + ": cannot open the file");
    std::string text(static_cast<size_t>(bytes), '\0');
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    if (!in) throw CubeLutError(file.string() + ": cannot read the file");
    return parseCubeLut(text, file.string());
}

Rgb CubeLut::sample(const Rgb& rgb) const {
    // Where the colour falls on each axis: a cell index and the fraction into it.
    std::array<uint32_t, 3> cell{};
    Rgb fraction{};
    for (int c = 0; c < 3; ++c) {
        const float t = std::clamp((rgb[c] - domainMin[c]) / (domainMax[c] - domainMin[c]), 0.0f, 1.0f) *
                        static_cast<float>(size - 1);
        cell[c] = std::min(static_cast<uint32_t>(t), size - 2);
        fraction[c] = t - static_cast<float>(cell[c]);
    }
    if (!threeD) {
        Rgb out{};
        for (int c = 0; c < 3; ++c) out[c] = table[cell[c]][c] * (1.0f - fraction[c]) + table[cell[c] + 1][c] * fraction[c];
        return out;
    }
    Rgb out{0.0f, 0.0f, 0.0f};
    for (int corner = 0; corner < 8; ++corner) {
        const uint32_t r = cell[0] + (corner & 1), g = cell[1] + ((corner >> 1) & 1), b = cell[2] + ((corner >> 2) & 1);
        const float weight = ((corner & 1) ? fraction[0] : 1.0f - fraction[0]) *
                             (((corner >> 1) & 1) ? fraction[1] : 1.0f - fraction[1]) *
                             (((corner >> 2) & 1) ? fraction[2] : 1.0f - fraction[2]);
        const Rgb& entry = table[r + size_t{g} * size + size_t{b} * size * size];
        for (int c = 0; c < 3; ++c) out[c] += entry[c] * weight;
    }
    return out;
}

} // namespace sw::render
