#include "mapfeeder.h"

#include "framemeasurer.h"
#include "mapwriter.h"

#include <QMetaObject>

#include <chrono>
#include <ctime>
#include <pthread.h>
#include <stdexcept>
#include <variant>

namespace radar::workbench {

// One entry of the worker's queue, in arrival order: configurations before their frames.
struct MapFeeder::Item {
    enum class Kind { Config, Frame, Reset, Remap } kind = Kind::Frame;
    std::uint32_t configId = 0;
    RadarConfig config;
    DerivedParams derived;
    Frame frame;
};

// What only the worker thread touches: the frame converter and the frames mapped so far.
struct MapFeeder::WorkerState {
    mapapp::FrameMeasurer measurer;
    mapping::Measurement measurement;
    std::deque<Item> history; // configurations and frames, for a re-map
    std::size_t historyFrames = 0;
    std::optional<DerivedParams> firstDerived; // the range limits' source
};

MapFeeder::MapFeeder(QObject *parent)
    : QObject(parent)
    , m_worker(std::make_unique<WorkerState>())
{
    m_thread = std::thread([this] { run(); });
}

MapFeeder::~MapFeeder()
{
    {
        std::lock_guard lock(m_mutex);
        m_stop = true;
    }
    m_cv.notify_all();
    m_thread.join();
}

void MapFeeder::enqueue(Item item)
{
    {
        std::lock_guard lock(m_mutex);
        m_queue.push_back(std::move(item));
    }
    m_cv.notify_one();
}

void MapFeeder::setConfiguration(const RadarConfig &config, std::uint32_t configId, const DerivedParams &derived)
{
    Item item;
    item.kind = Item::Kind::Config;
    item.configId = configId;
    item.config = config;
    item.derived = derived;
    enqueue(std::move(item));
}

void MapFeeder::pushFrames(const std::vector<Frame> &frames)
{
    const std::int64_t now = PoseHealth::nowMs();
    std::deque<Item> batch;
    for (const Frame &f : frames) {
        ++m_received;
        m_health.note(f, now);
        if (!f.pose.known()) {
            ++m_noPose;
            continue;
        }
        if (m_paused.load()) {
            ++m_pausedFrames;
            continue;
        }
        Item item;
        item.kind = Item::Kind::Frame;
        item.frame = f;
        batch.push_back(std::move(item));
    }
    if (batch.empty())
        return;
    {
        std::lock_guard lock(m_mutex);
        for (Item &i : batch)
            m_queue.push_back(std::move(i));
    }
    m_cv.notify_one();
}

std::shared_ptr<mapping::Mapper> MapFeeder::mapper() const
{
    std::lock_guard lock(m_mutex);
    return m_mapper;
}

MapFeeder::Settings MapFeeder::settings() const
{
    std::lock_guard lock(m_mutex);
    return m_settings;
}

mapping::MappingParams MapFeeder::effectiveParams() const
{
    std::lock_guard lock(m_mutex);
    return m_effective;
}

bool MapFeeder::setSettings(const Settings &settings, QString &error)
{
    const std::string why = mapping::validate(settings.params);
    if (!why.empty()) {
        error = QString::fromStdString(why);
        return false;
    }
    std::lock_guard lock(m_mutex);
    m_settings = settings;
    return true;
}

void MapFeeder::reset()
{
    m_health.reset();
    Item item;
    item.kind = Item::Kind::Reset;
    enqueue(std::move(item));
}

void MapFeeder::remap()
{
    Item item;
    item.kind = Item::Kind::Remap;
    enqueue(std::move(item));
}

MapFeeder::Counters MapFeeder::counters() const
{
    Counters c;
    c.received = m_received.load();
    c.mapped = m_mapped.load();
    c.noPose = m_noPose.load();
    c.rejected = m_rejected.load();
    c.paused = m_pausedFrames.load();
    c.remapDone = m_remapDone.load();
    c.remapTotal = m_remapTotal.load();
    std::lock_guard lock(m_mutex);
    c.queued = m_queue.size();
    return c;
}

double MapFeeder::workerCpuSeconds() const
{
    clockid_t id;
    timespec ts{};
    if (pthread_getcpuclockid(const_cast<std::thread &>(m_thread).native_handle(), &id) != 0 || clock_gettime(id, &ts) != 0)
        return 0;
    return static_cast<double>(ts.tv_sec) + ts.tv_nsec * 1e-9;
}

bool MapFeeder::waitIdle(int timeoutMs) const
{
    std::unique_lock lock(m_mutex);
    return m_idleCv.wait_for(lock, std::chrono::milliseconds(timeoutMs), [this] { return m_queue.empty() && !m_busy; });
}

bool MapFeeder::exportMap(const QString &prefix, QString &error) const
{
    const std::shared_ptr<mapping::Mapper> m = mapper();
    if (!m || m->measurementCount() == 0) {
        error = tr("no map to export: no frame with a usable pose was mapped");
        return false;
    }
    // The layers and image options radar-map writes with by default.
    const mapping::MapSnapshot snapshot = m->snapshot(mapping::Mapper::Occupancy | mapping::Mapper::Directions | mapping::Mapper::Trajectory);
    std::string why;
    if (!mapping::writeRosMap(snapshot, prefix.toStdString(), why)
        || !mapping::writeImage(snapshot, prefix.toStdString() + ".png", mapping::ImageOptions{}, why)) {
        error = QString::fromStdString(why);
        return false;
    }
    return true;
}

void MapFeeder::run()
{
    while (true) {
        Item item;
        {
            std::unique_lock lock(m_mutex);
            m_busy = false;
            if (m_queue.empty())
                m_idleCv.notify_all();
            m_cv.wait(lock, [this] { return m_stop || !m_queue.empty(); });
            if (m_stop)
                return;
            item = std::move(m_queue.front());
            m_queue.pop_front();
            m_busy = true;
        }
        handle(item);
    }
}

void MapFeeder::handle(Item &item)
{
    WorkerState &w = *m_worker;
    switch (item.kind) {
    case Item::Kind::Config:
        w.measurer.setConfiguration(item.configId, item.config, item.derived.binM);
        if (!w.firstDerived) {
            w.firstDerived = item.derived;
            startMapper(settings());
        }
        w.history.push_back(std::move(item));
        return;
    case Item::Kind::Frame:
        integrate(item.frame);
        if (w.historyFrames < kHistoryFrames) {
            w.history.push_back(std::move(item));
            ++w.historyFrames;
        }
        return;
    case Item::Kind::Reset: {
        // Keep the configurations (frames after the reset still need them), drop the frames.
        std::deque<Item> configs;
        for (Item &i : w.history)
            if (i.kind == Item::Kind::Config)
                configs.push_back(std::move(i));
        w.history = std::move(configs);
        w.historyFrames = 0;
        startMapper(settings());
        return;
    }
    case Item::Kind::Remap:
        replayHistory();
        return;
    }
}

void MapFeeder::startMapper(const Settings &settings)
{
    mapping::MappingParams params = settings.params;
    if (settings.rangesFromDerived && m_worker->firstDerived) {
        params.rangeMinM = m_worker->firstDerived->rangeMinM;
        params.rangeMaxM = m_worker->firstDerived->rangeMaxM;
    }
    if (m_worker->measurer.perRamp() != settings.perRamp) {
        // Another IF processing: the configurations are taken up again from the history.
        m_worker->measurer = mapapp::FrameMeasurer(settings.perRamp);
        for (const Item &i : m_worker->history)
            if (i.kind == Item::Kind::Config)
                m_worker->measurer.setConfiguration(i.configId, i.config, i.derived.binM);
    }
    m_worker->measurer.setRangeCalibration(settings.rangeCalibration);
    std::shared_ptr<mapping::Mapper> mapper;
    try {
        mapper = mapping::makeMapper(settings.algorithm, params);
    } catch (const std::exception &) {
        mapper = mapping::makeMapper(mapping::Algorithm::Radar, mapping::MappingParams{}); // setSettings validated
    }
    {
        std::lock_guard lock(m_mutex);
        m_mapper = std::move(mapper);
        m_effective = params;
    }
    m_mapped.store(0);
    m_rejected.store(0);
    QMetaObject::invokeMethod(this, &MapFeeder::mapperChanged, Qt::QueuedConnection);
}

void MapFeeder::integrate(const Frame &frame)
{
    WorkerState &w = *m_worker;
    std::shared_ptr<mapping::Mapper> mapper = this->mapper();
    if (!mapper || w.measurer.measure(frame, w.measurement) != mapapp::FrameMeasurer::Result::Ok) {
        ++m_rejected;
        return;
    }
    std::string why;
    if (mapper->integrate(w.measurement, why))
        ++m_mapped;
    else
        ++m_rejected;
}

void MapFeeder::replayHistory()
{
    WorkerState &w = *m_worker;
    startMapper(settings());
    m_remapDone.store(0);
    m_remapTotal.store(std::max<std::uint64_t>(1, w.historyFrames));
    for (const Item &i : w.history) {
        if (i.kind != Item::Kind::Frame)
            continue;
        integrate(i.frame);
        ++m_remapDone;
        std::lock_guard lock(m_mutex);
        if (m_stop)
            break;
    }
    m_remapDone.store(m_remapTotal.load());
}

} // namespace radar::workbench
