#include "spectrumpipeline.h"

#include "configjson.h"
#include "jsonparse.h"
#include "physics.h"
#include "validation.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace radar {

bool SpectrumPipeline::addConfig(std::uint32_t configId, const RadarConfig &config, std::string &error)
{
    const auto errors = validate(config);
    if (!errors.empty()) {
        error = "config_id " + std::to_string(configId) + " is not a valid configuration: " + joinMessages(errors);
        return false;
    }
    Entry entry;
    entry.config = config;
    m_entries.insert_or_assign(configId, std::move(entry));
    while (m_capacity > 0 && m_entries.size() > m_capacity)
        m_entries.erase(m_entries.begin());
    return true;
}

bool SpectrumPipeline::addConfigJson(std::uint32_t configId, std::string_view json, std::string &error)
{
    // Core's parser: a damaged recording may hold 1e400 or nesting deep enough to overflow.
    nlohmann::json settings;
    std::string why;
    const std::string root = "configuration " + std::to_string(configId);
    if (!parseJson(json, settings, why, {.root = root})) {
        error = "config_id " + std::to_string(configId) + " is not valid JSON: " + why;
        return false;
    }
    if (settings.is_object()) {
        // A CONF:ALL? answer carries informative keys the configuration does not take.
        settings.erase("config_id");
        settings.erase("step");
    }
    RadarConfig config;
    const auto errors = fromJson(settings, RadarConfig{}, config);
    if (!errors.empty()) {
        error = "config_id " + std::to_string(configId) + " is not a valid configuration: " + joinMessages(errors);
        return false;
    }
    return addConfig(configId, config, error);
}

void SpectrumPipeline::setAdjust(Adjust adjust)
{
    m_adjust = std::move(adjust);
    for (auto &[id, entry] : m_entries) {
        entry.detector.reset();
        entry.processor.reset();
    }
}

void SpectrumPipeline::setRangeCalibration(const std::optional<RangeCalibration> &calibration)
{
    m_calibration = calibration;
    for (auto &[id, entry] : m_entries) {
        if (entry.detector)
            entry.detector->setRangeCalibration(m_calibration ? &*m_calibration : nullptr);
    }
}

SpectrumPipeline::Entry &SpectrumPipeline::prepare(Entry &entry)
{
    if (entry.processor)
        return entry;
    entry.processing = entry.config;
    if (m_adjust) {
        const RadarConfig adjusted = m_adjust(entry.config);
        if (validate(adjusted).empty())
            entry.processing = adjusted;
    }
    entry.processor = std::make_unique<IfProcessor>(entry.processing);
    entry.derived = entry.processor->derived();
    ++m_made;
    return entry;
}

const RadarConfig *SpectrumPipeline::processingConfig(std::uint32_t configId)
{
    auto it = m_entries.find(configId);
    return it == m_entries.end() ? nullptr : &prepare(it->second).processing;
}

const DerivedParams *SpectrumPipeline::derived(std::uint32_t configId)
{
    auto it = m_entries.find(configId);
    return it == m_entries.end() ? nullptr : &prepare(it->second).derived;
}

IfProcessor *SpectrumPipeline::processor(std::uint32_t configId)
{
    auto it = m_entries.find(configId);
    return it == m_entries.end() ? nullptr : prepare(it->second).processor.get();
}

bool SpectrumPipeline::process(const Frame &frame, Result &out)
{
    return process(frame, frame.configId, out);
}

bool SpectrumPipeline::process(const Frame &frame, std::uint32_t configId, Result &out)
{
    auto it = m_entries.find(configId);
    if (it == m_entries.end())
        return false;
    Entry &entry = prepare(it->second);
    out.processor = entry.processor.get();
    out.configId = configId;
    if (frame.kind == FrameKind::If) {
        const Spectrum &s = entry.processor->process(frame.ifCodes);
        out.db = &s.db;
        out.spectrum = &s;
        out.binM = s.binM;
        out.firstBandBin = s.firstBandBin;
        out.lastBandBin = s.lastBandBin;
    } else {
        // A server-side spectrum (spectrum recordings and their replays): as recorded, on the
        // configuration's range axis.
        out.db = &frame.spectrumDb;
        out.spectrum = nullptr;
        // The band as IfProcessor sets it on its own spectra, so both kinds search the same bins.
        const DerivedParams &d = entry.derived;
        out.binM = d.binM;
        out.firstBandBin = std::clamp(static_cast<int>(std::ceil(kIfLowEdgeHz / d.binHz)), 1, d.binCount - 2);
        const double top = std::min(kIfHighEdgeHz, d.sampleRateHz / 2.0);
        out.lastBandBin = std::clamp(static_cast<int>(std::floor(top / d.binHz)), out.firstBandBin, d.binCount - 2);
    }
    return true;
}

const std::vector<Target> &SpectrumPipeline::detect(const Result &result)
{
    auto it = m_entries.find(result.configId);
    if (!result.spectrum || it == m_entries.end() || !it->second.processor)
        return m_noTargets;
    Entry &entry = it->second;
    if (!entry.detector) {
        entry.detector = std::make_unique<Detector>(*entry.processor);
        entry.detector->setRangeCalibration(m_calibration ? &*m_calibration : nullptr);
    }
    return entry.detector->detect(*result.spectrum);
}

bool SpectrumPipeline::toSpectrumFrame(const Frame &frame, std::string_view configJson, Frame &out, std::string &error)
{
    if (frame.kind == FrameKind::Spectrum) {
        out = frame;
        return true;
    }
    if (!has(frame.configId) && !addConfigJson(frame.configId, configJson, error))
        return false;
    Result r;
    if (!process(frame, r)) {
        error = "config_id " + std::to_string(frame.configId) + " has no usable configuration";
        return false;
    }
    out.seq = frame.seq;
    out.tNs = frame.tNs;
    out.configId = frame.configId;
    out.sweeperDeg = frame.sweeperDeg;
    out.panDeg = frame.panDeg;
    out.tiltDeg = frame.tiltDeg;
    out.pose = frame.pose;
    out.kind = FrameKind::Spectrum;
    out.ifCodes.clear();
    out.spectrumDb = *r.db;
    return true;
}

} // namespace radar
