#pragma once
// Where the server finds its resources: an installed tree (PREFIX/bin/lambda-radard with
// PREFIX/share/radar-workbench beside it, cmake --install or the Debian packages) first, else the
// source tree it was built from.

#include <string>

namespace radar::server {

// The folder of the running program (/proc/self/exe), empty if it cannot be read.
std::string programDir();

// The simulator's default scene: programDir/../share/radar-workbench/scenes/default.json when it
// exists, else sourceDir/resources/scenes/default.json (empty sourceDir: none).
std::string defaultScenePath(const std::string &programDir, const std::string &sourceDir);

} // namespace radar::server
