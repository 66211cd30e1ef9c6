#pragma once
// The thesis' per-cell rules as plain functions (exact versions; the engine's inner loop uses
// the same formulas with fastPow).

#include <algorithm>
#include <cmath>

namespace radar::mapping {

// Eq. 5.4: the Bayes update factor, p(O|M) = p(O) * upd.
inline double updateFactor(double p, double pMO, double pMF)
{
    return pMO / (pMO * p + pMF * (1.0 - p));
}

// Eq. 5.6: the weighted update p(O) * upd^w.
inline double weightedUpdate(double p, double pMO, double pMF, double w)
{
    return p * std::pow(updateFactor(p, pMO, pMF), w);
}

// The normal term of eq. 5.5: |cos phi|^k, with cos phi the dot product of the cell's unit
// normal and the unit measurement direction.
inline double normalWeight(double cosPhi, double exponent)
{
    return std::pow(std::abs(cosPhi), exponent);
}

// Confidence limiting (5.1.2): the lower bound on p(O) of a cell scanned from `scanned` of
// `bins` direction bins: 1/2 (no confidence in free space) for none, falling linearly to
// pAll when scanned from every direction.
inline double pMinForBins(int scanned, int bins, double pAll)
{
    if (scanned <= 0)
        return 0.0; // never scanned: the cell keeps its prior, no bound needed
    const double f = std::min(1.0, double(scanned) / bins);
    return 0.5 - (0.5 - pAll) * f;
}

} // namespace radar::mapping
