#include "livedata.h"

#include "validation.h"

namespace radar::widgets {
namespace {
// Only recent configurations matter: frames of older ones are no longer in flight.
constexpr std::size_t kKeptConfigurations = 16;
double seconds(std::uint64_t tNs) { return static_cast<double>(tNs) * 1e-9; }
} // namespace

LiveData::LiveData(QObject *parent)
    : QObject(parent)
{
}

LiveData::~LiveData() = default;

void LiveData::setConfiguration(const RadarConfig &config, std::uint32_t configId, const DerivedParams &derived)
{
    m_known[configId] = Entry{config, derived};
    m_latestGiven = configId;
    while (m_known.size() > kKeptConfigurations)
        m_known.erase(m_known.begin());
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
    m_haveProcessor = false; // the next frame rebuilds the processor with it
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

bool LiveData::selectConfiguration(std::uint32_t configId, std::size_t samples)
{
    if (m_haveProcessor && configId == m_configId)
        return true;
    auto it = m_known.find(configId);
    // A frame may overtake its configuration; the newest one given is the best guess then, as
    // long as the frame fits it.
    if (it == m_known.end() && m_latestGiven) {
        auto latest = m_known.find(*m_latestGiven);
        if (latest != m_known.end() && static_cast<std::size_t>(latest->second.config.adc.samples) == samples)
            it = latest;
    }
    if (it == m_known.end() || !validate(it->second.config).empty())
        return false;
    m_config = it->second.config;
    if (m_local) {
        // Per-ramp processing may not fit every configuration: then the frames' own settings.
        const RadarConfig local = withLocal(m_config, *m_local);
        if (validate(local).empty())
            m_config = local;
    }
    m_derived = it->second.derived;
    m_configId = configId;
    m_processor = std::make_unique<IfProcessor>(m_config);
    m_detector = std::make_unique<Detector>(*m_processor);
    m_haveProcessor = true;
    m_traces.reset();
    ++m_configRevision;
    emit configurationChanged();
    return true;
}

void LiveData::process(const Frame &frame)
{
    const std::size_t count = frame.count();
    if (!selectConfiguration(frame.configId, count)) {
        ++m_skipped;
        return;
    }
    if (frame.kind == FrameKind::If) {
        const Spectrum &s = m_processor->process(frame.ifCodes);
        m_spectrumDb.assign(s.db.begin(), s.db.end());
        m_targets = m_detector->detect(s);
        m_binM = s.binM;
        m_firstBandBin = s.firstBandBin;
        m_lastBandBin = s.lastBandBin;
    } else {
        // A server-side spectrum (replays of spectrum recordings): shown, not detected again.
        m_spectrumDb = frame.spectrumDb;
        m_targets.clear();
        m_binM = m_derived.binM;
        m_firstBandBin = m_derived.binOfRange(m_derived.rangeMinM);
        m_lastBandBin = m_derived.binOfRange(m_derived.rangeMaxM);
    }
    m_newest.seq = frame.seq;
    m_newest.tNs = frame.tNs;
    m_newest.kind = frame.kind;
    m_newest.configId = frame.configId;
    m_newest.sweeperDeg = frame.sweeperDeg;
    m_newest.panDeg = frame.panDeg;
    m_newest.tiltDeg = frame.tiltDeg;
    m_newest.pose = frame.pose;
    m_newest.ifCodes = frame.ifCodes;
    const double t = seconds(frame.tNs);
    m_traces.add(m_spectrumDb, t);
    if (!m_waterfallPaused)
        m_waterfall.pushRow(m_spectrumDb, t);
    ++m_revision;
}

} // namespace radar::widgets
