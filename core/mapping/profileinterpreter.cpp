#include "profileinterpreter.h"

#include "sharpening.h"

#include <algorithm>
#include <cmath>

namespace radar::mapping {

BinTerms binTerms(const MappingParams &p, bool aboveThreshold, int n, int N)
{
    const double f = N > 0 ? double(N - n) / N : 1.0;
    if (aboveThreshold)
        return {0.5 + p.occupiedHitOffset * f, 0.5 - p.freeHitOffset * f};
    return {0.5 - p.occupiedMissOffset * f, 0.5 + p.freeMissOffset * f};
}

double rangeWeight(const MappingParams &p, double r)
{
    if (!p.useRangeWeight)
        return 1.0;
    const double rc = std::clamp(r, 0.0, p.rangeMaxM);
    const double rf = p.rangeFalloff;
    return (p.rangeMaxM - rc) / p.rangeMaxM * (rf - 1.0) / rf + 1.0 / rf;
}

ProfileInterpreter::ProfileInterpreter(const MappingParams &params, bool withLogOdds)
    : m_p(params), m_withLogOdds(withLogOdds)
{
}

void ProfileInterpreter::interpret(std::span<const float> db, double binM)
{
    const int bins = static_cast<int>(db.size());
    m_before.assign(db.size(), 0);
    m_above.assign(db.size(), 0);
    m_terms.assign(db.size(), BinTerms{});
    m_pMO.clear();
    m_pMF.clear();
    m_amp.clear();
    m_rangeW.clear();
    m_logOdds.clear();
    m_targets = 0;
    m_step = m_p.stepM();
    // Clamped in double before the conversion: a tiny bin size must not overflow an int.
    const int first = static_cast<int>(std::clamp(std::ceil(m_p.rangeMinM / binM - 1e-9), 0.0, double(bins)));
    const int last = static_cast<int>(std::clamp(std::floor(m_p.rangeMaxM / binM + 1e-9), -1.0, double(bins - 1)));
    m_r0 = m_rEnd = first * binM;
    m_sharp.assign(db.size(), 0.0f);
    if (bins == 0 || !(binM > 0) || last <= first)
        return;
    // Eq. 5.1 over the valid bins only: the bins below the band edge (DC removed, high-pass)
    // would drag the local mean down and fake targets next to them.
    sharpen(db.subspan(first, last - first + 1), m_p.sharpenWidth, m_valid);
    std::copy(m_valid.begin(), m_valid.end(), m_sharp.begin() + first);
    findTargets(first, last);
    buildTable(first, last, binM);
}

void ProfileInterpreter::findTargets(int first, int last)
{
    // A target is a run of consecutive bins above T: one obstacle may span several bins.
    int runs = 0;
    for (int i = first; i <= last; ++i) {
        m_above[i] = m_sharp[i] > m_p.thresholdDb;
        if (m_above[i] && (i == first || !m_above[i - 1]))
            ++runs;
    }
    m_targets = runs;
    int before = 0;
    for (int i = first; i <= last; ++i) {
        if (i > first && m_above[i - 1] && !m_above[i])
            ++before; // the run that ended at i - 1 now lies between the sensor and bin i
        m_before[i] = before;
        m_terms[i] = binTerms(m_p, m_above[i], before, m_targets);
    }
}

void ProfileInterpreter::buildTable(int first, int last, double binM)
{
    // Behind the last target (n == N) both terms are 1/2: no information, so the table and with
    // it the cell iteration end at the first bin past the last target.
    int endBin = last;
    if (m_targets > 0)
        for (int i = first; i <= last; ++i)
            if (m_before[i] == m_targets) {
                endBin = i;
                break;
            }
    m_rEnd = endBin * binM;
    const int count = static_cast<int>(std::floor((m_rEnd - m_r0) / m_step + 1e-9)) + 1;
    m_pMO.resize(count);
    m_pMF.resize(count);
    m_amp.resize(count);
    m_rangeW.resize(count);
    m_logOdds.resize(m_withLogOdds ? count : 0);
    for (int k = 0; k < count; ++k) {
        const double r = m_r0 + k * m_step;
        const double f = r / binM;
        const int i = std::clamp(static_cast<int>(std::floor(f)), first, std::max(first, endBin - 1));
        const int j = std::min(i + 1, endBin);
        const double t = std::clamp(f - i, 0.0, 1.0);
        const double pMO = m_terms[i].pMO + t * (m_terms[j].pMO - m_terms[i].pMO);
        const double pMF = m_terms[i].pMF + t * (m_terms[j].pMF - m_terms[i].pMF);
        m_pMO[k] = static_cast<float>(pMO);
        m_pMF[k] = static_cast<float>(pMF);
        m_amp[k] = static_cast<float>(m_sharp[i] + t * (m_sharp[j] - m_sharp[i]));
        m_rangeW[k] = static_cast<float>(rangeWeight(m_p, r));
        if (m_withLogOdds)
            m_logOdds[k] = static_cast<float>(std::log(pMO / pMF));
    }
}

} // namespace radar::mapping
