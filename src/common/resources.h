// Where the shipped data (models/, experiments/) lives, found at run time so that the
// binaries can be installed or moved: $CHEETAH_MMC_DATA if set, else
// <executable>/../share/cheetah-mmc (the install layout, mirrored in the build tree).
#pragma once

#include <string>

namespace mmc {

// The data folder; throws ConfigError naming the places looked at if none exists.
std::string DataDir();

// DataDir() / relative.
std::string DataPath(const std::string& relative);

}  // namespace mmc
