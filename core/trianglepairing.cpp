#include "trianglepairing.h"

#include "physics.h"

#include <algorithm>
#include <cmath>

namespace radar {

double rangeShiftPerSpeed(const DerivedParams &d)
{
    // f_D = 2 v f_c / c per m/s, times the range per Hz of IF.
    return 2.0 * d.carrierHz / kSpeedOfLight * d.rangePerHzM;
}

std::vector<MovingTarget> pairTriangle(const std::vector<Target> &up, const std::vector<Target> &down,
                                       const DerivedParams &derived, const PairingOptions &options)
{
    const double k = rangeShiftPerSpeed(derived);
    const double maxShift = options.maxSpeedMps * k;
    std::vector<bool> used(down.size(), false);
    std::vector<MovingTarget> out;
    // Strongest up-sweep detections first, each with the closest unused down-sweep detection
    // of similar level: strong targets are the ones least likely to be paired wrongly.
    std::vector<std::size_t> order(up.size());
    for (std::size_t i = 0; i < order.size(); ++i)
        order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return up[a].levelDb > up[b].levelDb; });
    for (std::size_t ui : order) {
        const Target &u = up[ui];
        std::size_t best = down.size();
        double bestDistance = 0;
        for (std::size_t di = 0; di < down.size(); ++di) {
            const double shift = (down[di].rangeM - u.rangeM) / 2.0;
            if (used[di] || std::abs(shift) > maxShift || std::abs(down[di].levelDb - u.levelDb) > options.maxLevelDiffDb)
                continue;
            if (best == down.size() || std::abs(shift) < bestDistance) {
                best = di;
                bestDistance = std::abs(shift);
            }
        }
        if (best == down.size())
            continue;
        used[best] = true;
        const Target &d = down[best];
        out.push_back({(u.rangeM + d.rangeM) / 2.0, (d.rangeM - u.rangeM) / (2.0 * k), std::max(u.levelDb, d.levelDb)});
    }
    return out;
}

} // namespace radar
