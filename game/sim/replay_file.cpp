#include "sim/replay_file.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <system_error>

namespace sw::game {
namespace {


class LineReader {
public:
    LineReader(std::string_view text, const std::string& source) : text_(text), source_(source) {}

    // The next line that is neither blank nor a comment, split on spaces and tabs.
    bool next(std::vector<std::string_view>& fields) {
        while (position_ < text_.size()) {
            std::size_t end = text_.find('\n', position_);
            if (end == std::string_view::npos) end = text_.size();
            std::string_view line = text_.substr(position_, end - position_);
            position_ = end + 1;
            ++lineNumber_;
            if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
            fields.clear();
            std::size_t at = 0;
            while (at < line.size()) {
                while (at < line.size() && (line[at] == ' ' || line[at] == '\t')) ++at;
                std::size_t start = at;
                while (at < line.size() && line[at] != ' ' && line[at] != '\t') ++at;
                if (at > start) fields.push_back(line.substr(start, at - start));
            }
            if (fields.empty() || fields.front().front() == '#') continue;
            return true;
        }
        return false;
    }

    [[noreturn]] void fail(const std::string& problem) const {
        throw ReplayError(source_ + ":" + std::to_string(lineNumber_) + ": " + problem);
    }
    [[noreturn]] void failAtEnd(const std::string& problem) const { throw ReplayError(source_ + ": " + problem); }

private:
    std::string_view text_;
    const std::string& source_;
    std::size_t position_ = 0;
    int lineNumber_ = 0;
};

template <typename Integer>
bool parseInteger(std::string_view text, Integer& value) {
    auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    return error == std::errc{} && end == text.data() + text.size();
}

bool parseFloat(std::string_view text, float& value) {
    auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    return error == std::errc{} && end == text.data() + text.size() && std::isfinite(value);
}

bool isLevelIdCharacter(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
}

std::string quoted(std::string_view text) { return "'" + std::string(text.substr(0, 40)) + "'"; }

std::uint16_t parseButtons(std::string_view text, const LineReader& reader) {
    if (text == "none") return 0;
    std::uint16_t buttons = 0;
    std::size_t start = 0;
    while (start <= text.size()) {
        std::size_t end = text.find('+', start);
        if (end == std::string_view::npos) end = text.size();
        const std::string_view name = text.substr(start, end - start);
        const auto button = buttonFromName(name);
        if (!button)
            reader.fail("unknown button " + quoted(name) +
                        " (expected none or left, right, jump, crouch, fire, reload, next, prev joined by '+')");
        buttons = static_cast<std::uint16_t>(buttons | static_cast<std::uint16_t>(*button));
        start = end + 1;
    }
    return buttons;
}

} // namespace

Replay parseReplay(std::string_view text, const std::string& sourceName) {
    LineReader reader(text, sourceName);
    std::vector<std::string_view> fields;
    Replay replay;

    if (!reader.next(fields)) reader.failAtEnd("empty file, expected the header 'sweetwater-replay 1'");
    if (fields.size() != 2 || fields[0] != "sweetwater-replay")
        reader.fail("not a replay: expected the header 'sweetwater-replay <version>'");
    if (!parseInteger(fields[1], replay.version)) reader.fail("version " + quoted(fields[1]) + " is not an integer");
    if (replay.version != kReplayFormatVersion)
        reader.fail("unsupported replay version " + std::to_string(replay.version) + " (this build reads version " +
                    std::to_string(kReplayFormatVersion) + ")");

    if (!reader.next(fields) || fields.size() != 2 || fields[0] != "seed")
        reader.fail("expected 'seed <unsigned integer>' after the header");
    if (!parseInteger(fields[1], replay.seed)) reader.fail("seed " + quoted(fields[1]) + " is not an unsigned 64-bit integer");

    if (!reader.next(fields) || fields.size() != 2 || fields[0] != "level")
        reader.fail("expected 'level <id>' after the seed");
    for (char c : fields[1])
        if (!isLevelIdCharacter(c)) reader.fail("level id " + quoted(fields[1]) + " may hold only letters, digits, '_' and '-'");
    replay.levelId = std::string(fields[1]);

    std::uint64_t total = 0;
    while (reader.next(fields)) {
        if (fields.size() != 4)
            reader.fail("expected '<repeat> <buttons> <aim x> <aim y>', got " + std::to_string(fields.size()) + " fields");
        std::uint64_t repeat = 0;
        if (!parseInteger(fields[0], repeat) || repeat == 0) reader.fail("repeat " + quoted(fields[0]) + " is not a positive integer");
        InputFrame frame;
        frame.buttons = parseButtons(fields[1], reader);
        if (!parseFloat(fields[2], frame.aim.x)) reader.fail("aim x " + quoted(fields[2]) + " is not a finite number");
        if (!parseFloat(fields[3], frame.aim.y)) reader.fail("aim y " + quoted(fields[3]) + " is not a finite number");
        if (repeat > kMaxReplayFrames - total) reader.fail("more than " + std::to_string(kMaxReplayFrames) + " steps (ten hours)");
        total += repeat;
        replay.frames.insert(replay.frames.end(), static_cast<std::size_t>(repeat), frame);
    }
    return replay;
}

Replay readReplay(const std::filesystem::path& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) throw ReplayError(path.string() + ": cannot open the replay for reading");
    std::ostringstream contents;
    contents << file.rdbuf();
    if (file.bad()) throw ReplayError(path.string() + ": read error");
    return parseReplay(contents.str(), path.string());
}

std::string formatReplayRun(std::uint64_t repeat, const InputFrame& frame) {
    char number[64];
    std::snprintf(number, sizeof number, " %.9g %.9g\n", static_cast<double>(frame.aim.x), static_cast<double>(frame.aim.y));
    return std::to_string(repeat) + " " + buttonsToText(frame.buttons) + number;
}

std::string formatReplay(const Replay& replay) {
    std::string text = "sweetwater-replay " + std::to_string(replay.version) + "\n";
    text += "seed " + std::to_string(replay.seed) + "\n";
    text += "level " + replay.levelId + "\n";
    for (std::size_t i = 0; i < replay.frames.size();) {
        std::size_t run = 1;
        while (i + run < replay.frames.size() && replay.frames[i + run] == replay.frames[i]) ++run;
        text += formatReplayRun(run, replay.frames[i]);
        i += run;
    }
    return text;
}

void writeReplay(const std::filesystem::path& path, const Replay& replay) {
    const std::filesystem::path temporary = path.string() + ".tmp";
    {
        std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
        if (!file) throw ReplayError(temporary.string() + ": cannot open for writing");
        file << formatReplay(replay);
        file.flush();
        if (!file) throw ReplayError(temporary.string() + ": write error");
    }
    std::error_code error;
    std::filesystem::rename(temporary, path, error);
    if (error) throw ReplayError(path.string() + ": cannot replace: " + error.message());
}

} // namespace sw::game
