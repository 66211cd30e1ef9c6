// The materials rules on a known two-level spectrum: the values come out as the differences
// that define them (scene.md).

#include "materialsanalysis.h"
#include "materialsrule.h"

#include "physics.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace radar;
using namespace radar::characterization;

TEST(MaterialsRule, ReflectorBinsSpanHalfARampResolutionAndHalfABin)
{
    const DerivedParams d = derive(RadarConfig{});
    const auto [lo, hi] = reflectorBins(d);
    const double half = kSpeedOfLight / (4.0 * d.bandwidthHz) + d.binM / 2.0;
    EXPECT_EQ(lo, static_cast<int>(std::lround((5.0 - half) / d.binM)));
    EXPECT_EQ(hi, static_cast<int>(std::lround((5.0 + half) / d.binM)));
    EXPECT_EQ(sampleBin(d), static_cast<int>(std::lround(3.0 / d.binM)));
}

namespace {

Frame flat(std::size_t bins, double db, std::uint64_t seq)
{
    Frame f;
    f.seq = seq;
    f.kind = FrameKind::Spectrum;
    f.spectrumDb.assign(bins, static_cast<float>(db));
    return f;
}

} // namespace

TEST(MaterialsRule, TransmittanceAndReflectivityOfATwoLevelSpectrum)
{
    const RadarConfig config;
    const DerivedParams d = derive(config);
    const auto [lo, hi] = reflectorBins(d);
    const int mid = (lo + hi) / 2, s = sampleBin(d);
    const auto bins = static_cast<std::size_t>(d.binCount);
    MaterialsRun run;
    run.context.config = config;
    run.params.samples = {"glass"};
    // Air: the reflector at -20 dBFS (a weaker stripe at -23 beside it), -26 at the sample's bin.
    MaterialsRun::Step air{"air", {flat(bins, -70, 1), flat(bins, -70, 2)}};
    for (Frame &f : air.frames) {
        f.spectrumDb[static_cast<std::size_t>(mid)] = -20.0f;
        f.spectrumDb[static_cast<std::size_t>(mid + 1)] = -23.0f;
        f.spectrumDb[static_cast<std::size_t>(s)] = -26.0f;
    }
    // Glass: the reflector 2.688 dB lower (at the same bin: the rule reads the air's bin even
    // where the neighbour is now higher), the sample's bin at -22.768.
    MaterialsRun::Step glass{"glass", {flat(bins, -70, 3)}};
    glass.frames[0].spectrumDb[static_cast<std::size_t>(mid)] = -22.688f;
    glass.frames[0].spectrumDb[static_cast<std::size_t>(mid + 1)] = -21.0f;
    glass.frames[0].spectrumDb[static_cast<std::size_t>(s)] = -22.768f;
    run.steps = {air, glass};
    const MaterialsReport r = analyseMaterials(run);
    EXPECT_EQ(r.reflectorBin, mid);
    EXPECT_NEAR(r.referenceDb, -20.0, 1e-5);
    EXPECT_NEAR(r.airReflectivityDb, -6.0, 1e-5);
    ASSERT_EQ(r.samples.size(), 1u);
    EXPECT_EQ(r.samples[0].name, "glass");
    EXPECT_NEAR(r.samples[0].transmittanceDb, -2.688, 1e-5);
    EXPECT_NEAR(r.samples[0].reflectivityDb, -2.768, 1e-5);
}

TEST(MaterialsRule, StepLevelsAreAveragedInPower)
{
    // Two frames at -20 and -30 dB: the power mean is 10 log10((0.01 + 0.001) / 2).
    const RadarConfig config;
    const DerivedParams d = derive(config);
    const auto [lo, hi] = reflectorBins(d);
    const auto bins = static_cast<std::size_t>(d.binCount);
    MaterialsRun run;
    run.context.config = config;
    MaterialsRun::Step air{"air", {flat(bins, -70, 1), flat(bins, -70, 2)}};
    air.frames[0].spectrumDb[static_cast<std::size_t>(lo)] = -20.0f;
    air.frames[1].spectrumDb[static_cast<std::size_t>(lo)] = -30.0f;
    run.steps = {air};
    EXPECT_NEAR(analyseMaterials(run).referenceDb, 10.0 * std::log10(0.0055), 1e-5);
    (void)hi;
}
