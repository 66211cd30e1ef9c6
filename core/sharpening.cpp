#include "sharpening.h"

#include <algorithm>

namespace radar {

void sharpen(std::span<const float> in, int width, std::vector<float> &out)
{
    const int n = static_cast<int>(in.size());
    out.resize(in.size());
    const int half = std::max(0, width) / 2;
    // Running sums over the window [i - half, i + half], clipped at the borders.
    std::vector<double> prefix(in.size() + 1, 0.0);
    for (int i = 0; i < n; ++i)
        prefix[i + 1] = prefix[i] + in[i];
    for (int i = 0; i < n; ++i) {
        const int a = std::max(0, i - half), b = std::min(n, i + half + 1);
        const double mean = (prefix[b] - prefix[a]) / (b - a);
        out[i] = static_cast<float>(in[i] - mean);
    }
}

std::vector<float> sharpen(std::span<const float> in, int width)
{
    std::vector<float> out;
    sharpen(in, width, out);
    return out;
}

} // namespace radar
