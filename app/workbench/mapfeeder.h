#pragma once
// The live map's feeder: one of the session's sinks. Every frame with a usable pose goes, in
// order, to the core mapping engine in a worker thread, converted by radar-map's own code
// (mapapp::FrameMeasurer) with radar-map's parameters, so a replayed recording maps exactly as
// `radar-map --recording` maps it. The GUI thread only appends to a queue (a short lock, never
// a wait for the engine) and reads the engine's consistent snapshots; no frame is skipped when
// the display skips paints. Frames without a usable pose are counted, not mapped.
//
// The range limits of the map are the configuration's derived ones (the IF band edges), unless
// the parameters given say otherwise. Reset starts an empty map; re-map builds a new one from
// the frames mapped so far (kept in memory, up to kHistoryFrames) with other settings.

#include "framesink.h"
#include "mapper.h"
#include "posehealth.h"
#include "rangecalibration.h"

#include <QObject>

#include <atomic>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

namespace radar::workbench {

class MapFeeder : public QObject, public widgets::FrameSink {
    Q_OBJECT
public:
    struct Settings {
        mapping::Algorithm algorithm = mapping::Algorithm::Focused; // radar-map's default too (docs/mapping.md)
        mapping::MappingParams params;   // the thesis' values by default
        bool rangesFromDerived = true;   // false: params' own range limits
        bool perRamp = true;             // radar-map's default IF processing (--ramps ramp)
        std::optional<RangeCalibration> rangeCalibration; // the workbench's (radar-map --range-calibration)
    };
    struct Counters {
        std::uint64_t received = 0;   // frames handed to the feeder
        std::uint64_t mapped = 0;     // integrated into the current map
        std::uint64_t noPose = 0;     // without a usable pose: not mapped
        std::uint64_t rejected = 0;   // refused by the engine (non-finite values) or no configuration
        std::uint64_t paused = 0;     // arrived while mapping was paused
        std::uint64_t queued = 0;     // waiting for the worker
        std::uint64_t remapDone = 0, remapTotal = 0; // progress of a re-map (total 0: none running)
    };
    static constexpr std::size_t kHistoryFrames = 400000;

    explicit MapFeeder(QObject *parent = nullptr);
    ~MapFeeder() override;

    void setConfiguration(const RadarConfig &config, std::uint32_t configId, const DerivedParams &derived) override;
    void pushFrames(const std::vector<Frame> &frames) override;

    // The engine now shown (nullptr before the first configuration). Thread-safe to read.
    std::shared_ptr<mapping::Mapper> mapper() const;
    Settings settings() const;
    // The parameters the current map was made with (range limits filled in).
    mapping::MappingParams effectiveParams() const;
    // Checks the settings (core's validate) and makes them the next map's. False and a sentence
    // when they are unusable; nothing changes then.
    bool setSettings(const Settings &settings, QString &error);
    void reset();                 // an empty map with the current settings
    void remap();                 // a new map from the frames so far, with the current settings
    void setPaused(bool paused) { m_paused.store(paused); }
    bool paused() const { return m_paused.load(); }

    Counters counters() const;
    const PoseHealth &poseHealth() const { return m_health; }
    // The server's POSE:AGE? answer (PoseAgePoller), GUI thread.
    void noteServerPoseAge(std::optional<double> ageS) { m_health.noteServerAge(ageS, PoseHealth::nowMs()); }
    // CPU time the worker thread used so far (the benchmark's per-frame cost of mapping).
    double workerCpuSeconds() const;
    // Until the worker has mapped everything queued; false on timeout (tests, export at quit).
    bool waitIdle(int timeoutMs) const;
    // radar-map's files of the current map: PREFIX.yaml + PREFIX.pgm and PREFIX.png (--export-map).
    bool exportMap(const QString &prefix, QString &error) const;

signals:
    // Emitted in the GUI thread when another engine takes over (first configuration, reset, re-map).
    void mapperChanged();

private:
    struct Item;
    void run();
    void handle(Item &item);
    void startMapper(const Settings &settings);
    void integrate(const Frame &frame);
    void replayHistory();
    void enqueue(Item item);

    mutable std::mutex m_mutex; // guards the queue, the settings and the mapper pointer
    mutable std::condition_variable m_cv, m_idleCv;
    std::deque<Item> m_queue;
    bool m_busy = false;
    bool m_stop = false;
    Settings m_settings;
    mapping::MappingParams m_effective;
    std::shared_ptr<mapping::Mapper> m_mapper;

    // Worker thread only.
    struct WorkerState;
    std::unique_ptr<WorkerState> m_worker;

    std::atomic<bool> m_paused{false};
    std::atomic<std::uint64_t> m_received{0}, m_mapped{0}, m_noPose{0}, m_rejected{0}, m_pausedFrames{0};
    std::atomic<std::uint64_t> m_remapDone{0}, m_remapTotal{0};
    PoseHealth m_health; // GUI thread
    std::thread m_thread;
};

} // namespace radar::workbench
