#include "window.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace radar {

std::vector<float> makeWindow(WindowKind kind, int length)
{
    std::vector<float> w(static_cast<std::size_t>(std::max(length, 0)), 1.0f);
    if (length < 2 || kind == WindowKind::Rectangular)
        return w;
    // Generalised cosine windows a0 - a1 cos(x) + a2 cos(2x), symmetric over the segment.
    double a0 = 0.5, a1 = 0.5, a2 = 0.0;
    if (kind == WindowKind::Hamming) {
        a0 = 0.54;
        a1 = 0.46;
    } else if (kind == WindowKind::Blackman) {
        a0 = 0.42;
        a1 = 0.5;
        a2 = 0.08;
    }
    const double step = 2.0 * std::numbers::pi / (length - 1);
    for (int n = 0; n < length; ++n)
        w[n] = static_cast<float>(a0 - a1 * std::cos(step * n) + a2 * std::cos(2.0 * step * n));
    return w;
}

} // namespace radar
