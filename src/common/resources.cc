#include "common/resources.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <vector>

#include "common/config.h"

namespace mmc {
namespace {

// bin/ is one level below its prefix; lib/pythonX.Y/dist-packages/ three
constexpr int kPrefixLevels = 3;

}  // namespace

std::string DataDir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("CHEETAH_MMC_DATA"); env && *env) {
    if (!fs::is_directory(env)) throw ConfigError(std::string("CHEETAH_MMC_DATA: ") + env + ": no such folder");
    return env;
  }
  // the executable or shared object this code was linked into (the CLI, a test, the
  // Python module): the share folder of the nearest prefix above it
  std::vector<fs::path> tried;
  Dl_info info{};
  std::error_code ec;
  if (dladdr(reinterpret_cast<void*>(&DataDir), &info) && info.dli_fname) {
    fs::path dir = fs::canonical(info.dli_fname, ec).parent_path();
    for (int up = 0; !ec && up < kPrefixLevels && dir.has_relative_path(); ++up) {
      dir = dir.parent_path();
      tried.push_back(dir / "share" / "cheetah-mmc");
      if (fs::is_directory(tried.back() / "models")) return tried.back().string();
    }
  }
  std::string looked;
  for (const fs::path& dir : tried) looked += (looked.empty() ? "" : ", ") + dir.string();
  throw ConfigError("no data folder: set CHEETAH_MMC_DATA, or install to a prefix holding " +
                    std::string("share/cheetah-mmc (looked in ") + looked + ")");
}

std::string DataPath(const std::string& relative) { return DataDir() + "/" + relative; }

}  // namespace mmc
