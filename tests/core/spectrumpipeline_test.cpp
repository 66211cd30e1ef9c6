// The one frame-to-spectrum path: one processor per config_id, made once; a tone lands in its
// bin exactly as through IfProcessor directly; spectrum frames pass through on their axis.
#include "configjson.h"
#include "spectrumpipeline.h"
#include "synthetictone.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>

using namespace radar;

namespace {

Frame ifFrame(std::uint32_t configId, std::vector<std::int16_t> codes)
{
    Frame f;
    f.kind = FrameKind::If;
    f.configId = configId;
    f.ifCodes = std::move(codes);
    return f;
}

int peakBin(const std::vector<float> &db)
{
    return static_cast<int>(std::max_element(db.begin() + 1, db.end()) - db.begin());
}

} // namespace

TEST(SpectrumPipeline, OneProcessorPerConfigIdMadeOnceAndReused)
{
    SpectrumPipeline pipeline;
    std::string error;
    RadarConfig hann;
    hann.processing.window = WindowKind::Hann;
    ASSERT_TRUE(pipeline.addConfig(1, RadarConfig{}, error)) << error;
    ASSERT_TRUE(pipeline.addConfig(2, hann, error)) << error;
    std::mt19937 rng(1);
    const auto codes = test::makeCapture(288, derive(RadarConfig{}).sampleRateHz, {{10000, 800, 0.2}}, 1.0, rng);
    SpectrumPipeline::Result r;
    EXPECT_EQ(pipeline.processorsMade(), 0u) << "made on first use";
    for (int i = 0; i < 5; ++i)
        ASSERT_TRUE(pipeline.process(ifFrame(1, codes), r));
    EXPECT_EQ(pipeline.processorsMade(), 1u);
    const IfProcessor *first = r.processor;
    ASSERT_TRUE(pipeline.process(ifFrame(2, codes), r));
    ASSERT_TRUE(pipeline.process(ifFrame(1, codes), r));
    EXPECT_EQ(pipeline.processorsMade(), 2u);
    EXPECT_EQ(r.processor, first) << "config 1 keeps its processor";
    EXPECT_EQ(r.processor->config(), RadarConfig{});
    EXPECT_FALSE(pipeline.process(ifFrame(3, codes), r)) << "an unknown config_id is not guessed";
    // A new adjustment makes the processors again, once each.
    pipeline.setAdjust([](RadarConfig c) {
        c.processing.ramps = RampProcessing::WholeCapture;
        return c;
    });
    ASSERT_TRUE(pipeline.process(ifFrame(1, codes), r));
    ASSERT_TRUE(pipeline.process(ifFrame(1, codes), r));
    EXPECT_EQ(pipeline.processorsMade(), 3u);
    EXPECT_EQ(pipeline.processingConfig(1)->processing.ramps, RampProcessing::WholeCapture);
}

TEST(SpectrumPipeline, AToneLandsInItsBinAsThroughTheProcessorItself)
{
    for (RadarConfig config : {RadarConfig{}, thesisWholeCaptureConfig()}) {
        config.processing.padding = 2;
        SpectrumPipeline pipeline;
        std::string error;
        ASSERT_TRUE(pipeline.addConfig(7, config, error)) << error;
        IfProcessor direct(config);
        const DerivedParams &d = direct.derived();
        std::mt19937 rng(2);
        const double f = 40.0 * d.binHz; // the centre of bin 40
        const auto codes = test::makeCapture(config.adc.samples, d.sampleRateHz, {{f, 1000, 0.1}}, 0.5, rng);
        SpectrumPipeline::Result r;
        ASSERT_TRUE(pipeline.process(ifFrame(7, codes), r));
        EXPECT_EQ(peakBin(*r.db), 40) << toString(config.processing.ramps);
        EXPECT_EQ(*r.db, direct.process(codes).db);
        EXPECT_DOUBLE_EQ(r.binM, d.binM);
        EXPECT_EQ(r.firstBandBin, 8); // 1 kHz / 128 Hz = 7.8
        ASSERT_NE(r.spectrum, nullptr);
    }
}

TEST(SpectrumPipeline, SpectrumFramesPassThroughOnTheirConfigurationsAxis)
{
    SpectrumPipeline pipeline;
    std::string error;
    // A recording's configuration: the CONF:ALL? answer, config_id and step included.
    ASSERT_TRUE(pipeline.addConfigJson(4, toJson(RadarConfig{}, 4).dump(), error)) << error;
    Frame f;
    f.kind = FrameKind::Spectrum;
    f.configId = 4;
    f.spectrumDb.assign(145, -80.0f);
    f.spectrumDb[30] = -10.0f;
    SpectrumPipeline::Result r;
    ASSERT_TRUE(pipeline.process(f, r));
    EXPECT_EQ(r.db, &f.spectrumDb);
    EXPECT_EQ(r.spectrum, nullptr);
    const DerivedParams d = derive(RadarConfig{});
    EXPECT_DOUBLE_EQ(r.binM, d.binM);
    EXPECT_EQ(r.firstBandBin, 4);
    EXPECT_EQ(r.lastBandBin, 124);
}

TEST(SpectrumPipeline, BadConfigurationsAreRefusedNamingTheIdAndChangeNothing)
{
    SpectrumPipeline pipeline;
    std::string error;
    RadarConfig bad;
    bad.adc.samples = 99999;
    EXPECT_FALSE(pipeline.addConfig(9, bad, error));
    EXPECT_NE(error.find("config_id 9"), std::string::npos) << error;
    EXPECT_NE(error.find("samples"), std::string::npos) << error;
    EXPECT_FALSE(pipeline.has(9));
    EXPECT_FALSE(pipeline.addConfigJson(9, R"({"samples": 1e400})", error));
    EXPECT_NE(error.find("config_id 9"), std::string::npos) << error;
    EXPECT_FALSE(pipeline.addConfigJson(9, R"({"no_such_key": 1})", error));
    EXPECT_NE(error.find("no_such_key"), std::string::npos) << error;
    EXPECT_FALSE(pipeline.has(9));
    // An adjustment that makes a configuration invalid is not used: the frames' own is.
    ASSERT_TRUE(pipeline.addConfig(1, RadarConfig{}, error));
    pipeline.setAdjust([](RadarConfig c) {
        c.processing.padding = 99;
        return c;
    });
    EXPECT_EQ(*pipeline.processingConfig(1), RadarConfig{});
}

TEST(SpectrumPipeline, CapacityKeepsTheNewestIds)
{
    SpectrumPipeline pipeline;
    pipeline.setCapacity(2);
    std::string error;
    for (std::uint32_t id : {1u, 2u, 3u})
        ASSERT_TRUE(pipeline.addConfig(id, RadarConfig{}, error));
    EXPECT_FALSE(pipeline.has(1));
    EXPECT_TRUE(pipeline.has(2));
    EXPECT_TRUE(pipeline.has(3));
}

TEST(SpectrumPipeline, DetectedRangesGoThroughTheCalibrationAndBinsStayRaw)
{
    RadarConfig config;
    config.processing.padding = 4;
    SpectrumPipeline pipeline;
    std::string error;
    ASSERT_TRUE(pipeline.addConfig(3, config, error)) << error;
    const DerivedParams d = derive(config);
    std::mt19937 rng(3);
    const double f = 5.0 / d.rangePerHzM; // a tone at 5 m
    const auto codes = test::makeCapture(config.adc.samples, d.sampleRateHz, {{f, 1000, 0.3}}, 0.5, rng);
    SpectrumPipeline::Result r;
    ASSERT_TRUE(pipeline.process(ifFrame(3, codes), r));
    ASSERT_FALSE(pipeline.detect(r).empty());
    const Target raw = pipeline.detect(r).front();
    EXPECT_NEAR(raw.rangeM, 5.0, 0.5 * d.binM);
    EXPECT_DOUBLE_EQ(raw.rangeM, raw.bin * r.binM) << "without a calibration the radar's own range";
    RangeCalibration c;
    c.scale = 1.02;
    c.offsetM = 0.05;
    pipeline.setRangeCalibration(c);
    ASSERT_TRUE(pipeline.process(ifFrame(3, codes), r));
    const Target calibrated = pipeline.detect(r).front();
    EXPECT_DOUBLE_EQ(calibrated.bin, raw.bin) << "raw bins stay raw";
    EXPECT_NEAR(calibrated.rangeM, (raw.rangeM - 0.05) / 1.02, 1e-12);
    EXPECT_DOUBLE_EQ(calibrated.levelDb, raw.levelDb);
    // Cleared: the radar's ranges again (a detector made before and after alike).
    pipeline.setRangeCalibration(std::nullopt);
    ASSERT_TRUE(pipeline.process(ifFrame(3, codes), r));
    EXPECT_DOUBLE_EQ(pipeline.detect(r).front().rangeM, raw.rangeM);
    // A spectrum frame has no power to refine on: no targets, as before the pipeline.
    Frame s;
    s.kind = FrameKind::Spectrum;
    s.configId = 3;
    s.spectrumDb.assign(static_cast<std::size_t>(d.binCount), -80.0f);
    ASSERT_TRUE(pipeline.process(s, r));
    EXPECT_TRUE(pipeline.detect(r).empty());
}

TEST(SpectrumPipeline, ToSpectrumFrameAddsTheConfigurationOnceAndKeepsTheHeader)
{
    SpectrumPipeline pipeline;
    std::mt19937 rng(4);
    const RadarConfig config;
    const auto codes = test::makeCapture(config.adc.samples, derive(config).sampleRateHz, {{10000, 800, 0.2}}, 1.0, rng);
    Frame in = ifFrame(5, codes);
    in.seq = 17;
    in.panDeg = 3.5f;
    in.pose = {1, 2, 3, 90};
    Frame out;
    std::string error;
    ASSERT_TRUE(pipeline.toSpectrumFrame(in, toJson(config, 5).dump(), out, error)) << error;
    EXPECT_EQ(out.kind, FrameKind::Spectrum);
    EXPECT_TRUE(out.ifCodes.empty());
    EXPECT_EQ(out.seq, 17u);
    EXPECT_EQ(out.configId, 5u);
    EXPECT_EQ(out.panDeg, 3.5f);
    EXPECT_EQ(out.pose.headingDeg, 90.0f);
    EXPECT_EQ(out.spectrumDb, IfProcessor(config).process(codes).db);
    // Known now: the text is not read again (a bad one would be refused otherwise).
    ASSERT_TRUE(pipeline.toSpectrumFrame(in, "not json", out, error)) << error;
    EXPECT_EQ(pipeline.processorsMade(), 1u);
    Frame other = ifFrame(6, codes);
    EXPECT_FALSE(pipeline.toSpectrumFrame(other, R"({"adc": {"samples": 3}})", out, error));
    EXPECT_NE(error.find("config_id 6"), std::string::npos) << error;
    // A spectrum frame passes as it is, without a configuration.
    Frame s;
    s.kind = FrameKind::Spectrum;
    s.configId = 99;
    s.spectrumDb = {1, 2, 3};
    ASSERT_TRUE(pipeline.toSpectrumFrame(s, "", out, error));
    EXPECT_EQ(out.spectrumDb, s.spectrumDb);
}
