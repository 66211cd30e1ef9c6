#pragma once
// The range profile's derived traces: exponential average with a time constant in seconds (so
// it feels the same at 25 or 1000 frames/s), peak hold decaying at a rate in dB/s, and min hold.
// Pure logic, fed with each frame's dB spectrum and its acquisition time.

#include <span>
#include <vector>

namespace radar::widgets {

class TraceStatistics {
public:
    // tau <= 0 turns averaging off (the average follows the live trace).
    void setAverageTimeConstant(double seconds) { m_tau = seconds; }
    // 0 = hold forever.
    void setPeakDecay(double dbPerSecond) { m_decay = dbPerSecond < 0 ? 0 : dbPerSecond; }
    double averageTimeConstant() const { return m_tau; }
    double peakDecay() const { return m_decay; }

    // A new frame at time tS (seconds). A different length restarts every trace.
    void add(std::span<const float> db, double tS);
    void reset();   // all traces restart from the next frame
    void resetHolds();

    const std::vector<float> &live() const { return m_live; }
    const std::vector<float> &average() const { return m_averageDb; }
    const std::vector<float> &peak() const { return m_peak; }
    const std::vector<float> &minimum() const { return m_min; }
    long frames() const { return m_frames; }

    // Weight of the new frame for a time step dt: 1 - exp(-dt / tau).
    static double averagingWeight(double dtS, double tauS);

private:
    void start(std::span<const float> db, double tS);

    double m_tau = 0.5;
    double m_decay = 10.0;
    double m_lastT = 0;
    long m_frames = 0;
    std::vector<float> m_live;
    std::vector<float> m_averagePower; // averaging is done on power, as a spectrum analyser does
    std::vector<float> m_averageDb;
    std::vector<float> m_peak;
    std::vector<float> m_min;
};

} // namespace radar::widgets
