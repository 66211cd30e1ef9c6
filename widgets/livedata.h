#pragma once
// The newest data for the plots. Every incoming IF frame goes through core's SpectrumPipeline
// (IfProcessor and Detector per config_id, for the configuration it was taken with; targets'
// ranges through the user's range calibration when one is set), feeds the averaging/hold
// traces and the waterfall; the plots read the results on their own repaint timer, so the
// display rate never depends on the data rate.

#include "framesink.h"
#include "tracestatistics.h"
#include "waterfallbuffer.h"

#include "rangecalibration.h"
#include "spectrumpipeline.h"
#include "target.h"

#include <QObject>

#include <map>
#include <memory>
#include <optional>

namespace radar::widgets {

class LiveData : public QObject, public FrameSink {
    Q_OBJECT
public:
    explicit LiveData(QObject *parent = nullptr);
    ~LiveData() override;

    void setConfiguration(const RadarConfig &config, std::uint32_t configId, const DerivedParams &derived) override;
    void pushFrames(const std::vector<Frame> &frames) override;

    // Processing settings the server has no command for (ramp processing and the CFAR's
    // details) apply to the workbench's own processing: they override the frames'
    // configuration here. nullopt = use the frames' configuration as it is.
    struct LocalProcessing {
        RampProcessing ramps = RampProcessing::PerRamp; // core's default
        CfarKind cfarKind = CfarKind::CellAveraging;
        int guardCells = 2;
        int trainingCells = 8;
        double falseAlarmProbability = 1.0e-4;
        int osRank = 0;
        bool bandOnly = true;
    };
    void setLocalProcessing(const std::optional<LocalProcessing> &local);
    static LocalProcessing localPart(const RadarConfig &config);
    static RadarConfig withLocal(RadarConfig config, const LocalProcessing &local);

    // The user's range calibration for the targets' ranges (spectra stay on the radar's
    // axis); nullopt = the radar's own ranges.
    void setRangeCalibration(const std::optional<RangeCalibration> &calibration);
    const std::optional<RangeCalibration> &rangeCalibration() const { return m_pipeline.rangeCalibration(); }

    // Starts the counters afresh (a new connection).
    void resetCounters();

    // Results of the newest processed frame.
    std::uint64_t revision() const { return m_revision; } // +1 per processed frame
    const Frame &newestFrame() const { return m_newest; }  // IF codes kept, for the IF plot
    const std::vector<float> &spectrumDb() const { return m_spectrumDb; }
    const std::vector<Target> &targets() const { return m_targets; }
    bool hasData() const { return m_revision > 0; }

    // The configuration of the newest processed frame.
    const RadarConfig &config() const { return m_config; }
    const DerivedParams &derived() const { return m_derived; }
    std::uint32_t configId() const { return m_configId; }
    double binM() const { return m_binM; } // of the spectrum (per-ramp spectra are shorter)
    int firstBandBin() const { return m_firstBandBin; }
    int lastBandBin() const { return m_lastBandBin; }
    std::uint64_t configRevision() const { return m_configRevision; } // +1 per configuration change

    TraceStatistics &traces() { return m_traces; }
    WaterfallBuffer &waterfall() { return m_waterfall; }
    const WaterfallBuffer &waterfall() const { return m_waterfall; }
    void setWaterfallPaused(bool paused) { m_waterfallPaused = paused; }
    bool waterfallPaused() const { return m_waterfallPaused; }

    // Counters since resetCounters().
    std::uint64_t framesIngested() const { return m_ingested; }
    std::uint64_t framesMissed() const { return m_missed; }     // seq gaps
    std::uint64_t framesSkipped() const { return m_skipped; }   // no configuration known for them

signals:
    // The processed frames' configuration changed (axes, band, ramps need rebuilding).
    void configurationChanged();

private:
    struct Entry {
        RadarConfig config;
        DerivedParams derived;
    };
    std::optional<std::uint32_t> resolveConfiguration(const Frame &frame) const;
    void selectConfiguration(std::uint32_t configId);
    void process(const Frame &frame);
    void countSeq(std::uint64_t seq);

    std::map<std::uint32_t, Entry> m_known;
    std::optional<std::uint32_t> m_latestGiven;
    std::optional<LocalProcessing> m_local;
    SpectrumPipeline m_pipeline;
    RadarConfig m_config;
    DerivedParams m_derived;
    std::uint32_t m_configId = 0;
    bool m_haveProcessor = false;
    double m_binM = 0;
    int m_firstBandBin = 0;
    int m_lastBandBin = 0;
    std::uint64_t m_configRevision = 0;

    Frame m_newest;
    std::vector<float> m_spectrumDb;
    std::vector<Target> m_targets;
    std::uint64_t m_revision = 0;

    TraceStatistics m_traces;
    WaterfallBuffer m_waterfall;
    bool m_waterfallPaused = false;

    std::uint64_t m_ingested = 0;
    std::uint64_t m_missed = 0;
    std::uint64_t m_skipped = 0;
    std::optional<std::uint64_t> m_lastSeq;
};

} // namespace radar::widgets
