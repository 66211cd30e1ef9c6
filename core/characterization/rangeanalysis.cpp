#include "rangeanalysis.h"

#include "detector.h"
#include "ifprocessor.h"
#include "subbinrefiner.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace radar::characterization {

ErrorStats errorStats(const std::vector<double> &errors)
{
    ErrorStats s;
    s.n = static_cast<int>(errors.size());
    if (errors.empty())
        return s;
    double sum = 0, sumSq = 0;
    for (double e : errors) {
        sum += e;
        sumSq += e * e;
    }
    s.meanM = sum / s.n;
    s.rmsM = std::sqrt(sumSq / s.n);
    double var = 0;
    for (double e : errors)
        var += (e - s.meanM) * (e - s.meanM);
    s.stdM = std::sqrt(var / s.n);
    return s;
}

Histogram histogram(const std::vector<double> &values, double widthM)
{
    Histogram h;
    h.binWidthM = widthM;
    if (values.empty() || !(widthM > 0))
        return h;
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    h.fromM = std::floor(*lo / widthM) * widthM;
    // Bounded so that a wild estimate cannot ask for millions of bins.
    const auto bins = static_cast<std::size_t>(std::min(10000.0, std::floor((*hi - h.fromM) / widthM) + 1));
    h.counts.assign(bins, 0);
    for (double v : values) {
        const auto i = static_cast<std::size_t>(std::clamp(std::floor((v - h.fromM) / widthM), 0.0, static_cast<double>(bins - 1)));
        ++h.counts[i];
    }
    return h;
}

LinearFit fitLine(const std::vector<double> &x, const std::vector<double> &y)
{
    LinearFit f;
    f.n = static_cast<int>(std::min(x.size(), y.size()));
    if (f.n < 3)
        return f;
    const auto n = static_cast<Eigen::Index>(f.n);
    Eigen::MatrixXd a(n, 2);
    Eigen::VectorXd b(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        a(i, 0) = x[static_cast<std::size_t>(i)];
        a(i, 1) = 1.0;
        b(i) = y[static_cast<std::size_t>(i)];
    }
    const Eigen::Matrix2d normal = a.transpose() * a;
    if (std::abs(normal.determinant()) <= 1e-12 * normal.squaredNorm())
        return f; // all true values equal: the scale is undetermined
    const Eigen::Vector2d p = a.colPivHouseholderQr().solve(b);
    const double s2 = (a * p - b).squaredNorm() / static_cast<double>(n - 2);
    const Eigen::Matrix2d cov = s2 * normal.inverse();
    f.ok = true;
    f.scale = p(0);
    f.offsetM = p(1);
    f.scaleStd = std::sqrt(std::max(0.0, cov(0, 0)));
    f.offsetStdM = std::sqrt(std::max(0.0, cov(1, 1)));
    return f;
}

double histogramWidthM(double binM)
{
    return std::max(0.001, binM / 10.0);
}

namespace {

// Per-frame estimates of one configuration: the chosen detector and the power refiner.
class Estimator {
public:
    Estimator(const RadarConfig &config, DetectorMode mode)
        : m_geometry(geometryOf(config)),
          m_refiner(config.processing.window, m_geometry.windowLength, m_geometry.fftLength, SubBinRefiner::Input::Power),
          m_mode(mode)
    {
        if (mode != DetectorMode::Max) {
            RadarConfig c = config;
            c.detector.mode = mode;
            m_processor.emplace(c);
            m_detector.emplace(*m_processor);
        }
    }

    const SpectrumGeometry &geometry() const { return m_geometry; }

    // The peak bin of the frame (-1: none) and the refined range.
    int estimate(const Frame &frame, double &refinedM)
    {
        const int bins = static_cast<int>(frame.spectrumDb.size());
        const int lo = std::min(m_geometry.firstBandBin, bins - 2), hi = std::min(m_geometry.lastBandBin, bins - 2);
        m_power.resize(frame.spectrumDb.size());
        for (std::size_t k = 0; k < m_power.size(); ++k)
            m_power[k] = std::pow(10.0f, frame.spectrumDb[k] / 10.0f);
        int k = -1;
        if (m_mode == DetectorMode::Max) {
            k = strongestBin(frame.spectrumDb, std::max(lo, 1), hi);
        } else {
            m_spectrum.db = frame.spectrumDb;
            m_spectrum.power = m_power;
            m_spectrum.binM = m_geometry.binM;
            m_spectrum.firstBandBin = m_geometry.firstBandBin;
            m_spectrum.lastBandBin = m_geometry.lastBandBin;
            const std::vector<Target> &targets = m_detector->detect(m_spectrum);
            if (!targets.empty())
                k = static_cast<int>(std::lround(targets.front().bin));
        }
        if (k < 1 || k > bins - 2)
            return -1;
        refinedM = (k + m_refiner.refinePower(m_power, k).offset) * m_geometry.binM;
        return k;
    }

private:
    SpectrumGeometry m_geometry;
    SubBinRefiner m_refiner;
    DetectorMode m_mode;
    std::optional<IfProcessor> m_processor;
    std::optional<Detector> m_detector;
    std::vector<float> m_power;
    Spectrum m_spectrum;
};

std::vector<float> meanRow(const std::vector<Frame> &frames)
{
    const std::vector<double> db = meanPowerDb(frames);
    return std::vector<float>(db.begin(), db.end());
}

} // namespace

RangeReport analyseRange(const RangeRun &run)
{
    RangeReport r;
    Estimator estimator(run.context.config, run.params.detector);
    const SpectrumGeometry &g = estimator.geometry();
    r.minValidM = g.rangeMinM;
    r.binM = g.binM;
    std::vector<double> errors, refinedErrors, fitTrue, fitRefined;
    for (const RangeRun::Step &s : run.steps) {
        RangeStepResult step;
        step.trueM = s.trueM;
        for (const Frame &f : s.frames) {
            double refined = 0;
            const int k = estimator.estimate(f, refined);
            if (k < 0)
                continue; // nothing detected in this frame: no estimate
            step.measuredM.push_back(k * g.binM);
            step.refinedM.push_back(refined);
            step.seqs.push_back(f.seq);
        }
        step.meanDb = meanRow(s.frames);
        if (s.trueM > r.minValidM) {
            for (std::size_t i = 0; i < step.measuredM.size(); ++i) {
                errors.push_back(step.measuredM[i] - s.trueM);
                refinedErrors.push_back(step.refinedM[i] - s.trueM);
                fitTrue.push_back(s.trueM);
                fitRefined.push_back(step.refinedM[i]);
            }
        }
        r.steps.push_back(std::move(step));
    }
    r.error = errorStats(errors);
    r.refinedError = errorStats(refinedErrors);
    r.histogram = histogram(errors, histogramWidthM(g.binM));
    r.refinedHistogram = histogram(refinedErrors, histogramWidthM(g.binM));
    r.fit = fitLine(fitTrue, fitRefined);
    return r;
}

} // namespace radar::characterization
