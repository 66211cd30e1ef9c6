#pragma once
// Window functions (periodic-free, symmetric form) and their coherent gain.

#include "radarconfig.h"

#include <vector>

namespace radar {

std::vector<float> makeWindow(WindowKind kind, int length);

} // namespace radar
