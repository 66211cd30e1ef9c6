#include "livedata.h"
#include "testsignals.h"

#include <QSignalSpy>

#include <gtest/gtest.h>

using namespace radar;
using namespace radar::widgets;

TEST(LiveData, AToneIsDetectedAtItsRangeWithTheFramesConfiguration)
{
    LiveData data;
    RadarConfig config;
    config.processing.padding = 4;
    const DerivedParams d = derive(config);
    data.setConfiguration(config, 7, d);
    QSignalSpy changed(&data, &LiveData::configurationChanged);
    data.pushFrames({test::toneFrame(config, 5.0, 1, 7)});
    ASSERT_TRUE(data.hasData());
    EXPECT_EQ(changed.count(), 1);
    EXPECT_EQ(data.configId(), 7u);
    EXPECT_EQ(static_cast<int>(data.spectrumDb().size()), d.binCount);
    ASSERT_FALSE(data.targets().empty());
    EXPECT_NEAR(data.targets().front().rangeM, 5.0, 0.5 * d.binM);
    EXPECT_EQ(data.waterfall().rows(), 1);
    EXPECT_EQ(data.waterfall().width(), d.binCount);
}

TEST(LiveData, SeqGapsAreCountedAndUnknownConfigurationsSkipped)
{
    LiveData data;
    RadarConfig config;
    data.setConfiguration(config, 1, derive(config));
    data.pushFrames({test::toneFrame(config, 3.0, 10, 1), test::toneFrame(config, 3.0, 11, 1),
                     test::toneFrame(config, 3.0, 15, 1)});
    EXPECT_EQ(data.framesIngested(), 3u);
    EXPECT_EQ(data.framesMissed(), 3u);
    // A frame of another sample count and an unknown configuration cannot be processed.
    RadarConfig other;
    other.adc.samples = 144;
    data.pushFrames({test::toneFrame(other, 3.0, 16, 99)});
    EXPECT_EQ(data.framesSkipped(), 1u);
    EXPECT_EQ(data.revision(), 3u);
    data.resetCounters();
    EXPECT_EQ(data.framesIngested(), 0u);
    EXPECT_EQ(data.framesMissed(), 0u);
}

TEST(LiveData, PaddingChangeShowsAtOnceInTheSpectrumLength)
{
    LiveData data;
    RadarConfig a, b;
    b.processing.padding = 8;
    data.setConfiguration(a, 1, derive(a));
    data.pushFrames({test::toneFrame(a, 4.0, 1, 1)});
    const auto before = data.spectrumDb().size();
    data.setConfiguration(b, 2, derive(b));
    data.pushFrames({test::toneFrame(b, 4.0, 2, 2)});
    EXPECT_EQ(data.spectrumDb().size(), static_cast<std::size_t>(derive(b).binCount));
    EXPECT_GT(data.spectrumDb().size(), before);
    EXPECT_EQ(data.configRevision(), 2u);
}

TEST(LiveData, PausedWaterfallKeepsItsRowsButTracesGoOn)
{
    LiveData data;
    RadarConfig config;
    data.setConfiguration(config, 1, derive(config));
    data.pushFrames({test::toneFrame(config, 4.0, 1, 1)});
    data.setWaterfallPaused(true);
    data.pushFrames({test::toneFrame(config, 4.0, 2, 1), test::toneFrame(config, 4.0, 3, 1)});
    EXPECT_EQ(data.waterfall().rows(), 1);
    EXPECT_EQ(data.traces().frames(), 3);
}

TEST(LiveData, LocalProcessingOverridesWhatTheServerCannotHold)
{
    LiveData data;
    RadarConfig config;
    data.setConfiguration(config, 1, derive(config));
    data.pushFrames({test::toneFrame(config, 4.0, 1, 1)});
    EXPECT_EQ(data.config().detector.guardCells, 2);
    RadarConfig wanted = config;
    wanted.detector.guardCells = 5;
    wanted.detector.cfarKind = CfarKind::OrderedStatistic;
    data.setLocalProcessing(LiveData::localPart(wanted));
    data.pushFrames({test::toneFrame(config, 4.0, 2, 1)});
    EXPECT_EQ(data.config().detector.guardCells, 5);
    EXPECT_EQ(data.config().detector.cfarKind, CfarKind::OrderedStatistic);
    EXPECT_EQ(data.config().adc.samples, config.adc.samples); // the frames' own part stays
    EXPECT_FALSE(data.targets().empty());
    // A local setting that does not validate with the frames' configuration is not used.
    RadarConfig bad = config;
    bad.detector.trainingCells = 1000;
    data.setLocalProcessing(LiveData::localPart(bad));
    data.pushFrames({test::toneFrame(config, 4.0, 3, 1)});
    EXPECT_EQ(data.config().detector.trainingCells, config.detector.trainingCells);
    data.setLocalProcessing(std::nullopt);
    data.pushFrames({test::toneFrame(config, 4.0, 4, 1)});
    EXPECT_EQ(data.config(), config);
}

TEST(LiveData, RangeCalibrationMovesTheTargetsRangesNotTheSpectrum)
{
    // The same frame each time (its noise is seeded by seq): only the calibration differs.
    LiveData data;
    RadarConfig config;
    config.processing.padding = 4;
    const DerivedParams d = derive(config);
    data.setConfiguration(config, 1, d);
    data.pushFrames({test::toneFrame(config, 5.0, 1, 1)});
    ASSERT_FALSE(data.targets().empty());
    const Target raw = data.targets().front();
    const std::vector<float> rawSpectrum = data.spectrumDb();
    RangeCalibration c;
    c.scale = 1.02;
    c.offsetM = 0.05;
    data.setRangeCalibration(c);
    ASSERT_TRUE(data.rangeCalibration());
    data.pushFrames({test::toneFrame(config, 5.0, 1, 1)});
    ASSERT_FALSE(data.targets().empty());
    EXPECT_NEAR(data.targets().front().rangeM, (raw.rangeM - 0.05) / 1.02, 1e-9);
    EXPECT_DOUBLE_EQ(data.targets().front().bin, raw.bin) << "the bin stays the radar's";
    EXPECT_EQ(data.spectrumDb(), rawSpectrum) << "the spectrum stays on the radar's axis";
    EXPECT_DOUBLE_EQ(data.binM(), d.binM);
    // Local processing made again keeps the calibration; clearing it gives the raw range back.
    data.setLocalProcessing(LiveData::localPart(config));
    data.pushFrames({test::toneFrame(config, 5.0, 1, 1)});
    EXPECT_NEAR(data.targets().front().rangeM, (raw.rangeM - 0.05) / 1.02, 1e-9);
    data.setRangeCalibration(std::nullopt);
    data.pushFrames({test::toneFrame(config, 5.0, 1, 1)});
    EXPECT_DOUBLE_EQ(data.targets().front().rangeM, raw.rangeM);
}

TEST(LiveData, TheSameConfigurationGivenAgainKeepsItsTraces)
{
    LiveData data;
    RadarConfig config;
    data.setConfiguration(config, 1, derive(config));
    data.pushFrames({test::toneFrame(config, 4.0, 1, 1), test::toneFrame(config, 4.0, 2, 1)});
    data.setConfiguration(config, 1, derive(config)); // a poll of CONF:ALL? answering the same
    data.pushFrames({test::toneFrame(config, 4.0, 3, 1)});
    EXPECT_EQ(data.traces().frames(), 3);
    EXPECT_EQ(data.configRevision(), 1u);
    // Another configuration under the same id (the server reused it) is taken up.
    RadarConfig padded = config;
    padded.processing.padding = 2;
    data.setConfiguration(padded, 1, derive(padded));
    data.pushFrames({test::toneFrame(padded, 4.0, 4, 1)});
    EXPECT_EQ(data.configRevision(), 2u);
    EXPECT_EQ(data.spectrumDb().size(), static_cast<std::size_t>(derive(padded).binCount));
}
