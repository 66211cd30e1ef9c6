#include "livedata.h"

namespace radar::widgets {
namespace {
// Only recent configurations matter: frames of older ones are no longer in flight.
constexpr std::size_t kKeptConfigurations = 16;
double seconds(std::uint64_t tNs) { return static_cast<double>(tNs) * 1e-9; }
} // namespace

LiveData::LiveData(QObject *parent)
    : QObject(parent)
{
    m_pipeline.setCapacity(kKeptConfigurations);
}

LiveData::~LiveData() = default;

void LiveData::setConfiguration(const RadarConfig &config, std::uint32_t configId, const DerivedParams &derived)
{
    auto known = m_known.find(configId);
    const bool changed = known == m_known.end() || !(known->second.config == config);
    m_known[configId] = Entry{config, derived};
    m_latestGiven = configId;
    while (m_known.size() > kKeptConfigurations)
        m_known.erase(m_known.begin());
    if (!changed)
        return; // the same configuration again (a poll): keep its processor and traces
    std::string ignored; // an invalid configuration stays out of the pipeline: its frames are skipped
    m_pipeline.addConfig(configId, config, ignored);
    if (configId == m_configId)
        m_haveProcessor = false;
}

LiveData::LocalProcessing LiveData::localPart(const RadarConfig &c)
{
    return {c.processing.ramps, c.detector.cfarKind, c.detector.guardCells, c.detector.trainingCells,
            c.detector.falseAlarmProbability, c.detector.osRank, c.detector.bandOnly};
}

RadarConfig LiveData::withLocal(RadarConfig c, const LocalProcessing &l)
{
    c.processing.ramps = l.ramps;
    c.detector.cfarKind = l.cfarKind;
    c.detector.guardCells = l.guardCells;
    c.detector.trainingCells = l.trainingCells;
    c.detector.falseAlarmProbability = l.falseAlarmProbability;
    c.detector.osRank = l.osRank;
    c.detector.bandOnly = l.bandOnly;
    return c;
}

void LiveData::setLocalProcessing(const std::optional<LocalProcessing> &local)
{
    m_local = local;
    // Applied to each configuration before its processor is made; one that does not validate
    // with the frames' configuration (per ramp on a capture too short) is not used.
    if (local)
        m_pipeline.setAdjust([l = *local](const RadarConfig &c) { return withLocal(c, l); });
    else
        m_pipeline.setAdjust({});
    m_haveProcessor = false; // the next frame rebuilds the processor with it
}

void LiveData::setRangeCalibration(const std::optional<RangeCalibration> &calibration)
{
    m_pipeline.setRangeCalibration(calibration);
}

void LiveData::pushFrames(const std::vector<Frame> &frames)
{
    for (const Frame &frame : frames) {
        countSeq(frame.seq);
        ++m_ingested;
        process(frame);
    }
}

void LiveData::resetCounters()
{
    m_ingested = 0;
    m_missed = 0;
    m_skipped = 0;
    m_lastSeq.reset();
}

void LiveData::countSeq(std::uint64_t seq)
{
    if (m_lastSeq && seq > *m_lastSeq + 1)
        m_missed += seq - *m_lastSeq - 1;
    m_lastSeq = seq;
}

std::optional<std::uint32_t> LiveData::resolveConfiguration(const Frame &frame) const
{
    if (m_known.count(frame.configId))
        return m_pipeline.has(frame.configId) ? std::optional(frame.configId) : std::nullopt;
    // A frame may overtake its configuration; the newest one given is the best guess then, as
    // long as the frame fits it.
    if (m_latestGiven && m_pipeline.has(*m_latestGiven)) {
        auto latest = m_known.find(*m_latestGiven);
        if (latest != m_known.end() && static_cast<std::size_t>(latest->second.config.adc.samples) == frame.count())
            return *m_latestGiven;
    }
    return std::nullopt;
}

void LiveData::selectConfiguration(std::uint32_t configId)
{
    if (m_haveProcessor && configId == m_configId)
        return;
    m_config = *m_pipeline.processingConfig(configId);
    m_derived = m_known.at(configId).derived;
    m_configId = configId;
    m_haveProcessor = true;
    m_traces.reset();
    ++m_configRevision;
    emit configurationChanged();
}

void LiveData::process(const Frame &frame)
{
    const std::optional<std::uint32_t> configId = resolveConfiguration(frame);
    if (!configId) {
        ++m_skipped;
        return;
    }
    selectConfiguration(*configId);
    SpectrumPipeline::Result r;
    m_pipeline.process(frame, *configId, r);
    m_spectrumDb.assign(r.db->begin(), r.db->end());
    // A server-side spectrum (replays of spectrum recordings) is shown, not detected again.
    m_targets = m_pipeline.detect(r);
    m_binM = r.binM;
    m_firstBandBin = r.firstBandBin;
    m_lastBandBin = r.lastBandBin;
    m_newest = frame; // assignment reuses the buffers: no allocation per frame once sized
    const double t = seconds(frame.tNs);
    m_traces.add(m_spectrumDb, t);
    if (!m_waterfallPaused)
        m_waterfall.pushRow(m_spectrumDb, t);
    ++m_revision;
}

} // namespace radar::widgets
