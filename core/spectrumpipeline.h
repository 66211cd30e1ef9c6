#pragma once
// One "frame to spectrum" path for everything that turns frames into range profiles: the
// exporters, radar-map and the workbench's live data. An IF frame is processed by core's
// IfProcessor for the configuration it was taken with, one processor per config_id, made on
// first use and kept (an IfProcessor allocates its plan and buffers once); a spectrum frame
// is passed on as recorded, with its configuration's bin size and band. Detection runs with a
// Detector per config_id too, and its targets' ranges go through the user's range calibration
// (rangecalibration.h) when one is set, so every consumer reports the same calibrated ranges.

#include "derivedparams.h"
#include "detector.h"
#include "frame.h"
#include "ifprocessor.h"
#include "radarconfig.h"
#include "rangecalibration.h"
#include "target.h"

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace radar {

class SpectrumPipeline {
public:
    // Applied to every configuration before its processor is made: what the consumer
    // processes differently from the radar (radar-map's --ramps, the workbench's local CFAR
    // settings). It may return its argument unchanged; an invalid result is not used.
    using Adjust = std::function<RadarConfig(const RadarConfig &)>;

    SpectrumPipeline() = default;
    explicit SpectrumPipeline(Adjust adjust) : m_adjust(std::move(adjust)) {}

    // Registers config_id's configuration (replacing one of the same id). False, with a
    // message naming the id and the rule, when it is not a valid configuration.
    bool addConfig(std::uint32_t configId, const RadarConfig &config, std::string &error);
    // The same from a configuration's JSON (a recording's or CONF:ALL?'s; "config_id" and
    // "step" are ignored, keys left out take the defaults).
    bool addConfigJson(std::uint32_t configId, std::string_view json, std::string &error);

    // A new adjustment: processors are made again on next use.
    void setAdjust(Adjust adjust);
    // Keeps at most `count` configurations, dropping the lowest ids (0 = keep all).
    void setCapacity(std::size_t count) { m_capacity = count; }

    bool has(std::uint32_t configId) const { return m_entries.count(configId) > 0; }
    // The configuration frames of that id are processed with (adjusted), or nullptr. Makes
    // its processor if there is none yet.
    const RadarConfig *processingConfig(std::uint32_t configId);
    const DerivedParams *derived(std::uint32_t configId);
    // The processor of that id (made if needed), or nullptr; valid until its configuration is
    // replaced or dropped, or the adjustment changes.
    IfProcessor *processor(std::uint32_t configId);

    struct Result {
        const std::vector<float> *db = nullptr;  // dBFS per bin, valid until the next process()
        const Spectrum *spectrum = nullptr;      // IF frames: power and bins too; else nullptr
        const IfProcessor *processor = nullptr;  // the frame's processor (for a Detector)
        std::uint32_t configId = 0;              // the configuration it was processed with
        double binM = 0;
        int firstBandBin = 0;
        int lastBandBin = 0;
    };
    // False when the frame's config_id was never added.
    bool process(const Frame &frame, Result &out);
    // The same with configuration `configId` instead of the frame's own (a frame that overtook
    // its configuration, processed with the newest one).
    bool process(const Frame &frame, std::uint32_t configId, Result &out);

    // The targets of a processed IF frame by the Detector of its configuration (made on first
    // use), strongest first, ranges calibrated; empty for a spectrum frame (no power to refine
    // on). Valid until the next detect().
    const std::vector<Target> &detect(const Result &result);
    // Applied to detect()'s ranges from now on; nullopt = the radar's own ranges.
    void setRangeCalibration(const std::optional<RangeCalibration> &calibration);
    const std::optional<RangeCalibration> &rangeCalibration() const { return m_calibration; }

    // An IF frame as a SPECTRUM frame (header kept, dBFS per bin), a spectrum frame as it is.
    // `configJson` (CONFigure:ALL?'s text, a recording's configs.json) is added the first time
    // the frame's config_id is met. False with `error` when it is not a usable configuration.
    bool toSpectrumFrame(const Frame &frame, std::string_view configJson, Frame &out, std::string &error);

    // How many IfProcessors were made so far (the cache's test).
    std::size_t processorsMade() const { return m_made; }

private:
    struct Entry {
        RadarConfig config;      // as the radar ran it
        RadarConfig processing;  // after the adjustment
        DerivedParams derived;
        std::unique_ptr<IfProcessor> processor;
        std::unique_ptr<Detector> detector; // made by detect(), with the processor
    };
    Entry &prepare(Entry &entry);

    std::map<std::uint32_t, Entry> m_entries;
    Adjust m_adjust;
    std::optional<RangeCalibration> m_calibration;
    std::vector<Target> m_noTargets;
    std::size_t m_capacity = 0;
    std::size_t m_made = 0;
};

} // namespace radar
