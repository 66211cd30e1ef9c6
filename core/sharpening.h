#pragma once
// The thesis' sharpening step (eq. 5.1): subtract from each value the mean of the window of
// `width` values centred on it; at the borders the window is clipped to the valid values.

#include <span>
#include <vector>

namespace radar {

void sharpen(std::span<const float> in, int width, std::vector<float> &out);
std::vector<float> sharpen(std::span<const float> in, int width);

} // namespace radar
