#include "materialsrule.h"

#include "physics.h"

#include <algorithm>
#include <cmath>

namespace radar::characterization {
namespace {

double at(const std::vector<double> &db, int bin)
{
    return bin >= 0 && bin < static_cast<int>(db.size()) ? db[static_cast<std::size_t>(bin)] : std::nan("");
}

} // namespace

std::pair<int, int> reflectorBins(const DerivedParams &d, double reflectorM)
{
    const double half = kSpeedOfLight / (4.0 * d.bandwidthHz) + d.binM / 2.0;
    return {d.binOfRange(reflectorM - half), d.binOfRange(reflectorM + half)};
}

int sampleBin(const DerivedParams &d, double sampleM)
{
    return d.binOfRange(sampleM);
}

MaterialsReference materialsReference(const std::vector<double> &airDb, const DerivedParams &d, double reflectorM,
                                      double sampleM)
{
    MaterialsReference ref;
    const auto [lo, hi] = reflectorBins(d, reflectorM);
    ref.reflectorBin = lo;
    for (int k = lo; k <= std::min(hi, static_cast<int>(airDb.size()) - 1); ++k)
        if (airDb[static_cast<std::size_t>(k)] > airDb[static_cast<std::size_t>(ref.reflectorBin)])
            ref.reflectorBin = k;
    ref.sampleBin = sampleBin(d, sampleM);
    ref.referenceDb = at(airDb, ref.reflectorBin);
    ref.airAtSampleDb = at(airDb, ref.sampleBin);
    return ref;
}

double transmittanceDb(const MaterialsReference &ref, const std::vector<double> &withSampleDb)
{
    return at(withSampleDb, ref.reflectorBin) - ref.referenceDb;
}

double reflectivityDb(const MaterialsReference &ref, const std::vector<double> &withSampleDb)
{
    return at(withSampleDb, ref.sampleBin) - ref.referenceDb;
}

} // namespace radar::characterization
