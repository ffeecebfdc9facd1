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
        std::string name, path;
        if (!(words >> name)) continue;
        const std::string where = listFile.string() + ":" + std::to_string(number);
        if (!(words >> path)) throw std::runtime_error(where + ": expected 'NAME PATH [blood] [smoke] [edges] [glow]'");
        MatrixScene scene{name, (listFile.parent_path() / path).lexically_normal()};
        for (std::string option; words >> option;) {
            bool* flag = option == "blood"   ? &scene.blood
                         : option == "smoke" ? &scene.smoke
                         : option == "edges" ? &scene.edges
                         : option == "glow"  ? &scene.glow
                                             : nullptr;
            if (!flag)
                throw std::runtime_error(where + ": unknown option '" + option + "' (expected blood, smoke, edges or glow)");
            *flag = true;
        }
        if (name.find_first_of("/\\.") != std::string::npos)
            throw std::runtime_error(listFile.string() + ":" + std::to_string(number) + ": scene name '" + name +
                                     "' must not contain '/', '\\' or '.' (it names a folder)");
        scenes.push_back(scene);
    }
    if (scenes.empty()) throw std::runtime_error(listFile.string() + ": no scenes listed");
    return scenes;
}

} // namespace sw::matrix
