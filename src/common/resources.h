// Where the shipped data (models/, experiments/) lives, found at run time so that the
// binaries can be installed or moved: $CHEETAH_MMC_DATA if set, else
// P/share/cheetah-mmc for the nearest prefix P up to three levels above the executable or
// shared object holding this code: P/bin/cheetah-mmc, P/lib/python3.11/dist-packages/
// cheetah_mmc*.so, and the build tree, which mirrors that layout.
#pragma once

#include <string>

namespace mmc {

// The data folder; throws ConfigError naming the places looked at if none exists.
std::string DataDir();

// DataDir() / relative.
std::string DataPath(const std::string& relative);

}  // namespace mmc
