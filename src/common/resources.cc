#include "common/resources.h"

#include <cstdlib>
#include <filesystem>

#include "common/config.h"

namespace mmc {

std::string DataDir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("CHEETAH_MMC_DATA"); env && *env) {
    if (!fs::is_directory(env)) throw ConfigError(std::string("CHEETAH_MMC_DATA: ") + env + ": no such folder");
    return env;
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const fs::path dir = exe.parent_path().parent_path() / "share" / "cheetah-mmc";
  if (ec || !fs::is_directory(dir / "models")) {
    throw ConfigError("no data folder: set CHEETAH_MMC_DATA, or install to a prefix holding " +
                      dir.string());
  }
  return dir.string();
}

std::string DataPath(const std::string& relative) { return DataDir() + "/" + relative; }

}  // namespace mmc
