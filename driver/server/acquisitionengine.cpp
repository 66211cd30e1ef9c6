#include "acquisitionengine.h"

#include "configjson.h"
#include "framecodec.h"
#include "numbertext.h"
#include "signalchain.h"
#include "validation.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>

namespace radar::server {

namespace {

SharedBytes encodeBlock(const Frame &frame, std::vector<std::uint8_t> &scratch)
{
    scratch.clear();
    encodeFrame(frame, scratch);
    return std::make_shared<const std::string>(makeBlock(scratch.data(), scratch.size()));
}

std::string targetsLine(std::uint64_t seq, const std::vector<Target> &targets)
{
    std::string s = "{\"seq\":" + std::to_string(seq) + ",\"targets\":[";
    // C-locale numbers: under QApplication's cs_CZ locale snprintf would write 3,5 (invalid JSON);
    // a non-finite value, which JSON cannot hold, is null.
    const auto number = [](double v, int digits) { return std::isfinite(v) ? numberText(v, digits) : std::string("null"); };
    for (std::size_t i = 0; i < targets.size(); ++i)
        s += formatText("%s{\"range_m\":%s,\"level_db\":%s}", i ? "," : "", number(targets[i].rangeM, 6),
                        number(targets[i].levelDb, 4));
    s += "]}\n";
    return s;
}

} // namespace

// Processing state of the current configuration: rebuilt when config_id changes.
class AcquisitionEngine::Processor {
public:
    explicit Processor(const RadarConfig &config) : m_chain(config) {}
    SignalChain &chain() { return m_chain; }

private:
    SignalChain m_chain;
};

AcquisitionEngine::AcquisitionEngine(std::unique_ptr<Backend> backend, bool fast, std::size_t ringFrames, std::size_t ringBytes)
    : m_backend(std::move(backend)), m_fast(fast), m_ring(ringFrames, ringBytes), m_epoch(std::chrono::steady_clock::now())
{
    for (int i = 0; i < 2; ++i)
        m_free.push_back(std::make_unique<Capture>());
}

AcquisitionEngine::~AcquisitionEngine()
{
    stop();
}

bool AcquisitionEngine::start(std::string &error)
{
    if (!m_backend->open(error))
        return false;
    RadarConfig config = m_config;
    if (!m_backend->configure(config, derive(config), error))
        return false;
    m_running = true;
    m_acqDone = false;
    m_acqThread = std::thread([this] { acquisitionLoop(); });
    m_procThread = std::thread([this] { processingLoop(); });
    return true;
}

void AcquisitionEngine::stop()
{
    {
        std::lock_guard lock(m_mutex);
        m_running = false;
    }
    m_workCv.notify_all();
    m_readerCv.notify_all();
    {
        std::lock_guard lock(m_bufferMutex);
    }
    m_bufferCv.notify_all();
    if (m_acqThread.joinable())
        m_acqThread.join();
    m_bufferCv.notify_all();
    if (m_procThread.joinable())
        m_procThread.join();
}

void AcquisitionEngine::setFrameListener(std::function<void()> listener)
{
    std::lock_guard lock(m_mutex);
    m_listener = std::move(listener);
}

RadarConfig AcquisitionEngine::config() const
{
    std::lock_guard lock(m_mutex);
    return m_config;
}

std::uint32_t AcquisitionEngine::configId() const
{
    std::lock_guard lock(m_mutex);
    return m_configId;
}

std::uint32_t AcquisitionEngine::currentConfig(RadarConfig &out) const
{
    std::lock_guard lock(m_mutex);
    out = m_config;
    return m_configId;
}

bool AcquisitionEngine::configById(std::uint32_t id, RadarConfig &out) const
{
    std::lock_guard lock(m_mutex);
    if (id == m_configId) {
        out = m_config;
        return true;
    }
    for (const auto &[oldId, config] : m_configHistory) {
        if (oldId == id) {
            out = config;
            return true;
        }
    }
    return false;
}

void AcquisitionEngine::rememberConfig()
{
    m_configHistory.emplace_back(m_configId, m_config);
    if (m_configHistory.size() > kConfigHistory)
        m_configHistory.pop_front();
}

protocol::ScpiError AcquisitionEngine::setConfig(const RadarConfig &config)
{
    auto errors = validate(config);
    if (!errors.empty()) {
        int code = errors.front().scpiCode;
        for (const auto &e : errors) {
            if (e.scpiCode == protocol::code::SettingsConflict)
                code = protocol::code::SettingsConflict;
        }
        return {code, joinMessages(errors)};
    }
    std::lock_guard lock(m_mutex);
    if (!(config == m_config)) {
        rememberConfig();
        m_config = config;
        ++m_configId;
    }
    return {};
}

void AcquisitionEngine::setContinuous(bool on)
{
    {
        std::lock_guard lock(m_mutex);
        m_continuous = on;
    }
    m_workCv.notify_all();
}

bool AcquisitionEngine::continuous() const
{
    std::lock_guard lock(m_mutex);
    return m_continuous;
}

std::uint64_t AcquisitionEngine::requestMeasurement()
{
    std::uint64_t ticket;
    {
        std::lock_guard lock(m_mutex);
        ticket = m_nextSeq;
        m_maxTicket = std::max(m_maxTicket, ticket);
    }
    m_workCv.notify_all();
    return ticket;
}

void AcquisitionEngine::setPose(const Pose &pose)
{
    std::lock_guard lock(m_mutex);
    m_pose = pose;
    m_poseSetAt = std::chrono::steady_clock::now();
}

std::optional<double> AcquisitionEngine::poseAgeS() const
{
    if (m_backend->drivenPose(deviceNowS()))
        return 0.0;
    std::lock_guard lock(m_mutex);
    if (!m_poseSetAt)
        return std::nullopt;
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - *m_poseSetAt).count();
}

Pose AcquisitionEngine::pose() const
{
    std::lock_guard lock(m_mutex);
    return m_pose;
}

double AcquisitionEngine::nowS() const
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - m_epoch).count();
}

double AcquisitionEngine::deviceNowS() const
{
    if (!m_simulatedTime)
        return nowS();
    // Acquiring: the time of the next frame. Idle: the clock runs on with the wall clock.
    return m_simStepping.load() ? m_simNextS.load() : nowS() + m_simOffsetS.load();
}

double AcquisitionEngine::acquisitionTime(std::chrono::steady_clock::time_point start, double periodS, bool afterIdle)
{
    const double wall = std::chrono::duration<double>(start - m_epoch).count();
    if (!m_simulatedTime)
        return wall;
    // Back to back: exactly one frame period after the previous frame, however long the
    // simulator took. After a pause: the time the device clock ran on to meanwhile.
    double t = m_lastTS < 0 ? wall : m_lastTS + periodS;
    if (afterIdle)
        t = std::max(t, wall + m_simOffsetS.load());
    m_simOffsetS.store(t - wall);
    m_lastTS = t;
    m_simNextS.store(t + periodS);
    return t;
}

std::string AcquisitionEngine::lastError() const
{
    std::lock_guard lock(m_mutex);
    return m_lastError;
}

void AcquisitionEngine::setError(const std::string &error)
{
    std::lock_guard lock(m_mutex);
    m_lastError = error;
}

void AcquisitionEngine::setReaderFloor(std::optional<std::uint64_t> lastSeqRead)
{
    {
        std::lock_guard lock(m_readerMutex);
        m_haveReader = lastSeqRead.has_value();
        m_readerFloor = lastSeqRead.value_or(0);
        m_readerStampS = nowS();
    }
    m_readerCv.notify_all();
}

std::uint64_t AcquisitionEngine::readerLagLimit() const
{
    // A ring bounded by bytes (large frames) holds fewer frames than its capacity.
    std::size_t held = m_ring.capacity();
    if (m_ring.byteBudget() != SIZE_MAX && m_ring.bytes() >= m_ring.byteBudget() / 10 * 9)
        held = std::min(held, m_ring.size());
    return std::max<std::uint64_t>(2, held / 2);
}

void AcquisitionEngine::waitForReaders(std::uint64_t seq)
{
    if (!pacesToReaders())
        return;
    const std::uint64_t limit = readerLagLimit();
    std::unique_lock lock(m_readerMutex);
    const auto free = [&] {
        return !m_running || !m_haveReader || seq <= m_readerFloor + limit || nowS() - m_readerStampS > kReaderActiveS;
    };
    if (free())
        return;
    ++m_heldBack;
    // Short waits: a reader that stops reporting is let go after kReaderActiveS.
    while (!free())
        m_readerCv.wait_for(lock, std::chrono::milliseconds(20));
}

bool AcquisitionEngine::waitForWork(bool &idle)
{
    std::unique_lock lock(m_mutex);
    const auto work = [this] { return !m_running || m_continuous || m_nextSeq <= m_maxTicket; };
    // Idle: nothing was asked for, or measurements one at a time (the clock ran on meanwhile).
    idle = !m_continuous || !work();
    m_simStepping.store(!idle);
    m_workCv.wait(lock, work);
    if (idle)
        m_simStepping.store(false);
    return m_running;
}

bool AcquisitionEngine::applyPendingConfig(RadarConfig &config, DerivedParams &derived, std::uint32_t &id)
{
    std::uint32_t wanted;
    RadarConfig next;
    {
        std::lock_guard lock(m_mutex);
        wanted = m_configId;
        next = m_config;
    }
    if (wanted == id)
        return true;
    DerivedParams nextDerived = derive(next);
    std::string error;
    if (!m_backend->configure(next, nextDerived, error)) {
        setError("backend refused the configuration: " + error);
        return false;
    }
    config = next;
    derived = nextDerived;
    id = wanted;
    return true;
}

void AcquisitionEngine::adoptRecorded(Capture &capture, RadarConfig &config, DerivedParams &derived, std::uint32_t &id)
{
    const RadarConfig &recorded = *capture.context.recordedConfig;
    if (!(recorded == config)) {
        std::lock_guard lock(m_mutex);
        rememberConfig();
        m_config = recorded;
        id = ++m_configId;
        config = recorded;
        derived = derive(recorded);
    }
    capture.config = config;
    capture.configId = id;
}

AcquireContext AcquisitionEngine::makeContext(double tS) const
{
    AcquireContext c;
    c.tS = tS;
    MotionSnapshot m = m_motion.snapshot(tS);
    c.panDeg = m.panDeg;
    c.tiltDeg = m.tiltDeg;
    c.sweeperDeg = m.sweeperDeg;
    c.stageM = m.stageM;
    if (auto driven = m_backend->drivenPose(tS))
        c.pose = *driven;
    else
        c.pose = pose();
    return c;
}

void AcquisitionEngine::acquisitionLoop()
{
    RadarConfig config;
    DerivedParams derived;
    std::uint32_t id = 0; // forces the first apply
    auto nextStart = std::chrono::steady_clock::now();
    bool idle = true;
    while (waitForWork(idle)) {
        if (!applyPendingConfig(config, derived, id)) {
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
            continue;
        }
        std::unique_ptr<Capture> capture;
        {
            std::unique_lock lock(m_bufferMutex);
            m_bufferCv.wait(lock, [this] { return !m_free.empty() || !m_running; });
            if (m_free.empty())
                break;
            capture = std::move(m_free.front());
            m_free.pop_front();
        }
        if (pacesToReaders()) {
            std::uint64_t seq;
            {
                std::lock_guard lock(m_mutex);
                seq = m_nextSeq;
            }
            waitForReaders(seq);
        }
        auto start = std::chrono::steady_clock::now();
        if (!m_fast && m_backend->needsPacing() && start < nextStart) {
            std::this_thread::sleep_until(nextStart);
            start = nextStart;
        }
        {
            std::lock_guard lock(m_mutex);
            capture->seq = m_nextSeq++;
        }
        capture->tNs = static_cast<std::uint64_t>(
            std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
        capture->configId = id;
        capture->config = config;
        capture->context = makeContext(acquisitionTime(start, derived.framePeriodS, idle));
        std::string error;
        if (!m_backend->acquire(capture->context, capture->codes, error)) {
            // No frame rather than a made-up one; the seq it had stays unused (a gap clients see).
            setError("acquisition failed: " + error);
            {
                std::lock_guard lock(m_bufferMutex);
                m_free.push_back(std::move(capture));
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
            continue;
        }
        if (capture->context.recordedConfig)
            adoptRecorded(*capture, config, derived, id);
        if (capture->context.recordedTimeNs)
            capture->tNs = *capture->context.recordedTimeNs;
        ++m_acquired;
        // Next start one module frame period after this one; a late start does not try to catch up.
        auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(derived.framePeriodS));
        nextStart = std::max(start + period, std::chrono::steady_clock::now() - period);
        {
            std::lock_guard lock(m_bufferMutex);
            m_filled.push_back(std::move(capture));
        }
        m_bufferCv.notify_all();
    }
    {
        std::lock_guard lock(m_bufferMutex);
        m_acqDone = true;
    }
    m_bufferCv.notify_all();
}

void AcquisitionEngine::processingLoop()
{
    std::unique_ptr<Processor> processor;
    std::uint32_t processorId = 0;
    std::vector<std::uint8_t> scratch;
    Frame frame;
    while (true) {
        std::unique_ptr<Capture> capture;
        {
            std::unique_lock lock(m_bufferMutex);
            m_bufferCv.wait(lock, [this] { return !m_filled.empty() || m_acqDone; });
            if (m_filled.empty())
                return;
            capture = std::move(m_filled.front());
            m_filled.pop_front();
        }
        if (!processor || processorId != capture->configId) {
            processor = std::make_unique<Processor>(capture->config);
            processorId = capture->configId;
        }
        RingEntry entry;
        entry.seq = capture->seq;
        entry.configId = capture->configId;
        frame.seq = capture->seq;
        frame.tNs = capture->tNs;
        frame.configId = capture->configId;
        frame.sweeperDeg = static_cast<float>(capture->context.sweeperDeg);
        frame.panDeg = static_cast<float>(capture->context.panDeg);
        frame.tiltDeg = static_cast<float>(capture->context.tiltDeg);
        frame.pose = capture->context.pose;
        frame.kind = FrameKind::If;
        frame.ifCodes = capture->codes;
        frame.spectrumDb.clear();
        entry.ifBlock = encodeBlock(frame, scratch);
        auto result = processor->chain().run(capture->codes);
        frame.kind = FrameKind::Spectrum;
        frame.ifCodes.clear();
        frame.spectrumDb = result.spectrum->db;
        entry.spectrumBlock = encodeBlock(frame, scratch);
        entry.targetsLine = std::make_shared<const std::string>(targetsLine(capture->seq, *result.targets));
        m_ring.push(std::move(entry));
        {
            std::lock_guard lock(m_bufferMutex);
            m_free.push_back(std::move(capture));
        }
        m_bufferCv.notify_all();
        std::function<void()> listener;
        {
            std::lock_guard lock(m_mutex);
            listener = m_listener;
        }
        if (listener)
            listener();
    }
}

} // namespace radar::server
