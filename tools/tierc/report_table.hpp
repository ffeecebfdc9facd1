#pragma once
// `tierc report`: every variant of shaders/variants.txt, one table row per tier.
#include <filesystem>
#include <iosfwd>

namespace sw::tierc {

// Exit status: 0 all fit, 1 some variant exceeds, 2 a file could not be read or compiled.
int runReport(const std::filesystem::path& root, const std::filesystem::path& variantsFile, std::ostream& out,
              std::ostream& err);

} // namespace sw::tierc
