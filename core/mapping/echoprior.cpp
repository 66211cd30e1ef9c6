#include "echoprior.h"

#include "missarc.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace radar::mapping {

float firstEchoPrior(float l, std::uint16_t bits, double towardsCellRad, const MappingParams &params)
{
    // Misses that all came through the beam's flank (none within focusFlankMissDeg of the
    // boresight) say little: a surface answers where the boresight meets it.
    if (params.focusFlankMissDeg > 0 && !(bits & kMissCoreBit))
        l *= static_cast<float>(params.focusFlankMissShare);
    if (!(params.focusMissArcDeg > 0))
        return l;
    const double deg = missSectorDistanceDeg(bits, towardsCellRad + std::numbers::pi);
    if (deg <= 0)
        return l;
    return static_cast<float>(l * lobeWeight(deg, params.focusMissArcDeg));
}

double otherFaceShare(double phiDeg, const MappingParams &params)
{
    if (!(params.focusOtherFaceDeg > 0) || phiDeg < params.focusOtherFaceDeg)
        return 1.0;
    return lobeWeight(phiDeg, params.focusNormalDeg);
}

float otherFacePrior(float l, float nx, float ny, double ux, double uy, const MappingParams &params)
{
    if (!(params.focusOtherFaceDeg > 0))
        return l;
    const double n = std::hypot(double(nx), double(ny));
    if (!(n > 0))
        return l;
    const double cs = std::clamp((nx * ux + ny * uy) / n, -1.0, 1.0);
    return static_cast<float>(l * otherFaceShare(std::acos(cs) * 180.0 / std::numbers::pi, params));
}

} // namespace radar::mapping
