#include "cfar.h"

#include "kernels.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <map>
#include <mutex>
#include <tuple>

namespace radar {

Cfar::Cfar(const DetectorConfig &config, int cellScale, int looks)
    : m_config(config), m_cellScale(std::max(1, cellScale)), m_looks(std::max(1, looks)), m_guard(m_cellScale * config.guardCells),
      m_training(m_cellScale * config.trainingCells)
{
}

namespace {
// The x >= 0 where a falling false-alarm curve pfaOf(x) reaches pfa: bracket, then bisect.
template<typename F>
double solveFalling(const F &pfaOf, double pfa)
{
    double lo = 0.0, hi = 1.0;
    while (pfaOf(hi) > pfa && hi < 1e12)
        hi *= 2.0;
    for (int iter = 0; iter < 100; ++iter) {
        const double mid = 0.5 * (lo + hi);
        (pfaOf(mid) > pfa ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}
} // namespace

double Cfar::caAlpha(int n, double pfa)
{
    return n * (std::pow(pfa, -1.0 / n) - 1.0);
}

double Cfar::caAlphaLooks(int n, int looks, double pfa)
{
    if (looks <= 1)
        return caAlpha(n, pfa);
    const double nl = static_cast<double>(n) * looks;
    // Pfa(t) = sum_{k=0}^{L-1} C(nL+k-1, k) t^k (1+t)^-(nL+k), in logs; falls monotonically with t.
    const auto pfaOf = [&](double t) {
        double sum = 0.0;
        for (int k = 0; k < looks; ++k) {
            const double logC = std::lgamma(nl + k) - std::lgamma(k + 1.0) - std::lgamma(nl);
            sum += std::exp(logC + k * std::log(t) - (nl + k) * std::log1p(t));
        }
        return sum;
    };
    return n * solveFalling(pfaOf, pfa);
}

double Cfar::osAlpha(int n, int k, double pfa)
{
    // Pfa(alpha) = prod_{i=0}^{k-1} (n - i) / (n - i + alpha) falls monotonically with alpha.
    const auto pfaOf = [&](double alpha) {
        double logP = 0.0;
        for (int i = 0; i < k; ++i)
            logP += std::log((n - i) / (n - i + alpha));
        return std::exp(logP);
    };
    return solveFalling(pfaOf, pfa);
}

namespace {

// Q_L(x) = P(gamma(L, 1) > x) = e^-x sum_{j<L} x^j / j!, for whole L >= 1.
double gammaSurvival(int looks, double x)
{
    double term = 1.0, sum = 1.0;
    for (int j = 1; j < looks; ++j) {
        term *= x / j;
        sum += term;
    }
    return std::exp(-x) * sum;
}

// P_L(x) = 1 - Q_L(x); below the mode by its series e^-x sum_{j>=L} x^j / j!, which keeps the
// small values that 1 - Q_L would round away.
double gammaDistribution(int looks, double x)
{
    if (x >= looks)
        return 1.0 - gammaSurvival(looks, x);
    double term = std::exp(-x + looks * std::log(x) - std::lgamma(looks + 1.0)), sum = 0.0;
    for (int j = looks; term > 1e-17 * sum && j < looks + 400; ++j) {
        sum += term;
        term *= x / (j + 1);
    }
    return sum;
}

// The k-th of n order statistic's Simpson weights on a grid of z (gamma(L, 1) cells): the
// false-alarm probability for alpha is then sum_i weight[i] Q_L(alpha z[i]).
struct OrderStatisticGrid {
    std::vector<double> z, weight;

    OrderStatisticGrid(int n, int k, int looks)
    {
        // Evenly spaced in log z: Q_L(alpha z) falls over a z range of 1/alpha, which an even grid
        // in z misses for large alpha, while every factor is smooth in log z (powers near 0, an
        // exponential in the tail). From where the density (at least z^(L k) with L >= 2) is
        // negligible to far enough into the tail that Q_L(zMax) < 1e-20.
        const double zMax = looks + 12.0 * std::sqrt(static_cast<double>(looks)) + 50.0;
        const double sMin = std::log(1e-9), sMax = std::log(zMax);
        constexpr int kIntervals = 2000; // even, for Simpson's rule
        const double h = (sMax - sMin) / kIntervals;
        const double logChoose = std::log(static_cast<double>(k)) + std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0);
        for (int i = 0; i <= kIntervals; ++i) {
            const double zi = std::exp(sMin + i * h);
            const double q = gammaSurvival(looks, zi), p = gammaDistribution(looks, zi);
            const double logDensity = (looks - 1) * std::log(zi) - zi - std::lgamma(static_cast<double>(looks));
            const double simpson = (i == 0 || i == kIntervals ? 1.0 : (i % 2 ? 4.0 : 2.0)) * h / 3.0;
            const double logW = logChoose + (k - 1) * std::log(p) + (n - k) * std::log(q) + logDensity + std::log(zi); // dz = z ds
            if (p > 0 && q > 0 && logW > -745.0) {
                z.push_back(zi);
                weight.push_back(simpson * std::exp(logW));
            }
        }
    }
};

} // namespace

double Cfar::osAlphaLooks(int n, int k, int looks, double pfa)
{
    if (looks <= 1)
        return osAlpha(n, k, pfa);
    // Cfar objects are made per configuration and the integral costs a few milliseconds: keep it.
    using Key = std::tuple<int, int, int, double>;
    static std::mutex mutex;
    static std::map<Key, double> solved;
    const Key key{n, k, looks, pfa};
    {
        std::lock_guard lock(mutex);
        if (const auto it = solved.find(key); it != solved.end())
            return it->second;
    }
    const OrderStatisticGrid grid(n, k, looks);
    const auto pfaOf = [&](double alpha) {
        double sum = 0.0;
        for (std::size_t i = 0; i < grid.z.size(); ++i)
            sum += grid.weight[i] * gammaSurvival(looks, alpha * grid.z[i]);
        return sum;
    };
    const double alpha = solveFalling(pfaOf, pfa);
    std::lock_guard lock(mutex);
    solved.emplace(key, alpha);
    return alpha;
}

int Cfar::osRank(int n) const
{
    const int k = m_config.osRank > 0 ? m_config.osRank : (3 * n + 3) / 4;
    return std::clamp(k, 1, std::max(1, n));
}

double Cfar::alphaFor(int n) const
{
    if (n < 1)
        return 1e30; // no reference cells: nothing can be declared
    const bool os = m_config.cfarKind == CfarKind::OrderedStatistic;
    return os ? osAlphaLooks(n, osRank(n), m_looks, m_config.falseAlarmProbability) : caAlphaLooks(n, m_looks, m_config.falseAlarmProbability);
}

void Cfar::prepare(int size, int lo, int hi)
{
    m_size = size;
    m_lo = lo;
    m_hi = hi;
    m_alpha.assign(static_cast<std::size_t>(size), 0.0f);
    m_caFactor.assign(static_cast<std::size_t>(size), 0.0f);
    std::vector<double> alphaByCells;
    for (int i = lo; i <= hi; ++i) {
        const int left = std::max(0, i - m_guard) - std::max(0, i - m_guard - m_training);
        const int right = std::min(size, i + m_guard + 1 + m_training) - std::min(size, i + m_guard + 1);
        const int cells = left + right;
        if (static_cast<std::size_t>(cells) >= alphaByCells.size())
            alphaByCells.resize(static_cast<std::size_t>(cells) + 1, -1.0);
        double &alpha = alphaByCells[static_cast<std::size_t>(cells)];
        if (alpha < 0)
            alpha = alphaFor((cells + m_cellScale - 1) / m_cellScale);
        m_alpha[i] = static_cast<float>(alpha);
        m_caFactor[i] = cells > 0 ? static_cast<float>(alpha / cells) : 0.0f;
    }
    m_scratch.reserve(static_cast<std::size_t>(2 * m_training));
}

void Cfar::thresholds(const std::vector<float> &power, int lo, int hi, std::vector<float> &threshold)
{
    const int size = static_cast<int>(power.size());
    if (size != m_size || lo != m_lo || hi != m_hi)
        prepare(size, lo, hi);
    threshold.resize(power.size());
    if (m_config.cfarKind == CfarKind::OrderedStatistic)
        osThresholds(power, threshold);
    else
        caThresholds(power, threshold);
}

double Cfar::noiseAt(const std::vector<float> &threshold, int i) const
{
    return m_alpha[i] > 0 ? threshold[i] / m_alpha[i] : 0.0;
}

void Cfar::caThresholds(const std::vector<float> &power, std::vector<float> &threshold)
{
    const int size = m_size, g = m_guard, t = m_training;
    const float *p = power.data();
    // Interior cells, whose windows [i-g-t, i-g) and [i+g+1, i+g+1+t) lie inside the spectrum,
    // read two entries of the box sums of length t; the box sums are built by doubling, in
    // passes that vectorise (a running sum would be one long dependency chain).
    const float *box = boxSums(p, size, t);
    const int first = std::max(m_lo, g + t), last = std::min(m_hi, size - 1 - g - t);
    const float *factor = m_caFactor.data();
    float *out = threshold.data();
    if (box)
        kernels::combineWindows(box, first, last, g + t, g + 1, factor, out);
    // Cells near the ends have windows clipped by the spectrum's ends: a clipped window is a
    // prefix or a suffix of at most t bins, from two short running sums.
    m_head.assign(static_cast<std::size_t>(t) + 1, 0.0);
    m_tail.assign(static_cast<std::size_t>(t) + 1, 0.0);
    for (int k = 0; k < t && k < size; ++k) {
        m_head[k + 1] = m_head[k] + p[k];
        m_tail[k + 1] = m_tail[k] + p[size - 1 - k];
    }
    const auto windowSum = [&](int x, int y) -> double { // [x, y) clipped to [0, size)
        x = std::max(x, 0);
        y = std::min(y, size);
        if (y <= x)
            return 0.0;
        if (box && y - x == t)
            return box[x];
        if (x == 0 && y <= t)
            return m_head[y];
        if (y == size && size - x <= t)
            return m_tail[size - x];
        double sum = 0; // a spectrum shorter than the windows
        for (int j = x; j < y; ++j)
            sum += p[j];
        return sum;
    };
    for (int i = m_lo; i <= m_hi; ++i) {
        if (i == first && first <= last)
            i = last + 1; // the interior is done
        if (i > m_hi)
            break;
        out[i] = static_cast<float>((windowSum(i - g - t, i - g) + windowSum(i + g + 1, i + g + 1 + t)) * factor[i]);
    }
}

const float *Cfar::boxSums(const float *p, int size, int length)
{
    // Returns b with b[i] = p[i] + ... + p[i + length - 1] for i in [0, size - length].
    const int n = size - length + 1;
    if (n <= 0 || length <= 0)
        return nullptr;
    // Sums of windows of `span` values, doubled from one buffer into the other.
    m_level.resize(static_cast<std::size_t>(size));
    m_level2.resize(static_cast<std::size_t>(size));
    const float *level = p;
    auto doubleSpan = [&](int span) {
        float *next = level == m_level.data() ? m_level2.data() : m_level.data();
        kernels::addShifted(level, size - 2 * span + 1, span, next);
        level = next;
    };
    if (std::has_single_bit(static_cast<unsigned>(length))) {
        // The common case (8 training cells): the last doubling is the answer.
        for (int span = 1; span < length; span *= 2)
            doubleSpan(span);
        return level;
    }
    m_box.assign(static_cast<std::size_t>(n), 0.0f);
    int span = 1, offset = 0;
    for (int bits = length; bits > 0; bits >>= 1) {
        if (bits & 1) {
            for (int i = 0; i < n; ++i)
                m_box[i] += level[i + offset];
            offset += span;
        }
        if (bits > 1) {
            doubleSpan(span);
            span *= 2;
        }
    }
    return m_box.data();
}

void Cfar::osThresholds(const std::vector<float> &power, std::vector<float> &threshold)
{
    const int size = m_size, g = m_guard, t = m_training;
    for (int i = m_lo; i <= m_hi; ++i) {
        m_scratch.clear();
        for (int j = std::max(0, i - g - t); j < std::max(0, i - g); ++j)
            m_scratch.push_back(power[j]);
        for (int j = std::min(size, i + g + 1); j < std::min(size, i + g + 1 + t); ++j)
            m_scratch.push_back(power[j]);
        if (m_scratch.empty()) {
            threshold[i] = 0.0f;
            continue;
        }
        const int independent = std::max(1, static_cast<int>(m_scratch.size() + m_cellScale - 1) / m_cellScale);
        // The k-th of `independent` cells sits at the same quantile of the padded cells.
        const int k = osRank(independent);
        const double position = std::ceil(static_cast<double>(k) * m_scratch.size() / independent) - 1.0;
        const auto index = static_cast<std::size_t>(std::clamp(position, 0.0, m_scratch.size() - 1.0));
        std::nth_element(m_scratch.begin(), m_scratch.begin() + static_cast<std::ptrdiff_t>(index), m_scratch.end());
        threshold[i] = m_scratch[index] * m_alpha[i];
    }
}

} // namespace radar
