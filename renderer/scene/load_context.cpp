#include "load_context.hpp"

namespace sw::scene::detail {

void LoadContext::fail(const std::string& element, const std::string& problem) const {
    throw LoadError(file + ": " + element + ": " + problem);
}

void LoadContext::warn(const std::string& element, const std::string& problem) const {
    if (warnings) warnings->push_back(file + ": " + element + ": " + problem);
}

void ElementFailure::operator()(const std::string& problem) const {
    throw LoadError(path + ": " + element + ": " + problem);
}

std::string elementName(const char* array, std::size_t index) {
    return std::string(array) + "[" + std::to_string(index) + "]";
}

} // namespace sw::scene::detail
