#include "matrix_scenes.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace sw::matrix {

std::vector<MatrixScene> readSceneList(const std::filesystem::path& listFile) {
    std::ifstream in(listFile);
    if (!in) throw std::runtime_error(listFile.string() + ": cannot open the scene list");
    std::vector<MatrixScene> scenes;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        if (const size_t hash = line.find('#'); hash != std::string::npos) line.erase(hash);
        std::istringstream words(line);
        std::string name, path, extra;
        if (!(words >> name)) continue;
        std::string more;
        if (!(words >> path) || ((words >> extra) && extra != "blood") || (words >> more))
            throw std::runtime_error(listFile.string() + ":" + std::to_string(number) + ": expected 'NAME PATH' or 'NAME PATH blood'");
        if (name.find_first_of("/\\.") != std::string::npos)
            throw std::runtime_error(listFile.string() + ":" + std::to_string(number) + ": scene name '" + name +
                                     "' must not contain '/', '\\' or '.' (it names a folder)");
        scenes.push_back({name, (listFile.parent_path() / path).lexically_normal(), extra == "blood"});
    }
    if (scenes.empty()) throw std::runtime_error(listFile.string() + ": no scenes listed");
    return scenes;
}

} // namespace sw::matrix
