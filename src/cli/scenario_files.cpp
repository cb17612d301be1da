#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "commands.hpp"
#include "varm/error.hpp"
#include "varm/io/read/yaml_fields.hpp"

namespace varm::cli {

std::string scene_family(const std::filesystem::path& file) {
  const std::string stem = file.stem().string();
  const size_t dash = stem.rfind('-');
  return dash == std::string::npos || dash == 0 ? stem : stem.substr(0, dash);
}

std::vector<std::filesystem::path> scenario_files(const std::vector<std::string>& args) {
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (const std::string& arg : args) {
    std::error_code ec;
    if (fs::is_directory(arg, ec)) {
      std::vector<fs::path> in_dir;
      for (const auto& e : fs::directory_iterator(arg, ec)) {
        const std::string ext = e.path().extension().string();
        if (e.is_regular_file() && (ext == ".yaml" || ext == ".yml" || ext == ".json")) in_dir.push_back(e.path());
      }
      if (in_dir.empty()) throw InputError("SCENES", "scenario files (*.yaml, *.yml, *.json)", "none in " + arg);
      std::sort(in_dir.begin(), in_dir.end());
      files.insert(files.end(), in_dir.begin(), in_dir.end());
    } else if (fs::is_regular_file(arg, ec)) {
      files.emplace_back(arg);
    } else {
      struct stat st{};
      const int err = ::stat(arg.c_str(), &st) != 0 ? errno : 0;
      throw InputError("SCENES", "a scenario file or a folder of them",
                       "\"" + arg + "\": " + (err ? io::path_error_text(err) : std::string("not a regular file")));
    }
  }
  return files;
}

}  // namespace varm::cli
