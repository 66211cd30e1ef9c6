#pragma once
// Window functions in the symmetric form (both ends of the segment on the curve).

#include "radarconfig.h"

#include <vector>

namespace radar {

std::vector<float> makeWindow(WindowKind kind, int length);

} // namespace radar
