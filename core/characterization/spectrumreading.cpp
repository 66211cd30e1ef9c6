#include "spectrumreading.h"

#include "derivedparams.h"
#include "ifprocessor.h"
#include "physics.h"

#include <algorithm>
#include <cmath>

namespace radar::characterization {

int SpectrumGeometry::binOfRange(double rangeM) const
{
    if (binM <= 0 || binCount <= 0)
        return 0;
    return static_cast<int>(std::clamp<long>(std::lround(rangeM / binM), 0, binCount - 1));
}

SpectrumGeometry geometryOf(const RadarConfig &config)
{
    // The processor knows the window's length (per ramp or whole capture); the band edges are
    // marked the way IfProcessor marks them on every spectrum.
    const IfProcessor processor(config);
    const DerivedParams &d = processor.derived();
    SpectrumGeometry g;
    g.binM = d.binM;
    g.bandwidthHz = d.bandwidthHz;
    g.rangeMinM = d.rangeMinM;
    g.binCount = d.binCount;
    g.firstBandBin = std::clamp(static_cast<int>(std::ceil(kIfLowEdgeHz / d.binHz)), 1, d.binCount - 2);
    const double top = std::min(kIfHighEdgeHz, d.sampleRateHz / 2.0);
    g.lastBandBin = std::clamp(static_cast<int>(std::floor(top / d.binHz)), g.firstBandBin, d.binCount - 2);
    g.windowLength = processor.windowLength();
    g.fftLength = d.fftLength;
    g.window = config.processing.window;
    return g;
}

std::vector<double> meanPowerDb(const std::vector<Frame> &frames)
{
    std::size_t bins = 0;
    for (const Frame &f : frames)
        bins = std::max(bins, f.spectrumDb.size());
    std::vector<double> sum(bins, 0.0);
    std::vector<int> count(bins, 0);
    for (const Frame &f : frames) {
        for (std::size_t k = 0; k < f.spectrumDb.size(); ++k) {
            sum[k] += std::pow(10.0, static_cast<double>(f.spectrumDb[k]) / 10.0);
            ++count[k];
        }
    }
    for (std::size_t k = 0; k < bins; ++k)
        sum[k] = 10.0 * std::log10(std::max(sum[k] / count[k], 1e-30));
    return sum;
}

namespace {

template <typename T>
int strongest(const std::vector<T> &db, int lo, int hi)
{
    lo = std::max(lo, 0);
    hi = std::min(hi, static_cast<int>(db.size()) - 1);
    if (lo > hi)
        return -1;
    return static_cast<int>(std::max_element(db.begin() + lo, db.begin() + hi + 1) - db.begin());
}

} // namespace

int strongestBin(const std::vector<double> &db, int lo, int hi)
{
    return strongest(db, lo, hi);
}

int strongestBin(const std::vector<float> &db, int lo, int hi)
{
    return strongest(db, lo, hi);
}

double gateHalfWidthM(const SpectrumGeometry &g)
{
    return kSpeedOfLight / (4.0 * g.bandwidthHz) + g.binM / 2.0;
}

double bandMedianDb(const std::vector<double> &db, const SpectrumGeometry &g)
{
    const int lo = std::max(g.firstBandBin, 0), hi = std::min(g.lastBandBin, static_cast<int>(db.size()) - 1);
    if (lo > hi)
        return 0;
    std::vector<double> band(db.begin() + lo, db.begin() + hi + 1);
    std::nth_element(band.begin(), band.begin() + static_cast<long>(band.size() / 2), band.end());
    return band[band.size() / 2];
}

} // namespace radar::characterization
