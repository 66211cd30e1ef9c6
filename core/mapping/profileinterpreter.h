#pragma once
// Range-response vector interpretation (thesis 5.4): sharpening by the local mean (eq. 5.1),
// targets by the threshold T, the update terms p(M|O), p(M|F) of eqs. 5.2 and 5.3 with n targets
// before the bin out of N, and linear interpolation of range, amplitude and probabilities
// between bins onto a fine range step. Also precomputes the range weight of eq. 5.5.

#include "mappingparams.h"

#include <span>
#include <vector>

namespace radar::mapping {

struct BinTerms {
    double pMO = 0.5; // p(M|O(r)), eq. 5.2
    double pMF = 0.5; // p(M|F(r)), eq. 5.3
};

// Eqs. 5.2 and 5.3 for one bin: above threshold or not, n targets before it out of N.
// N == 0 (nothing detected) means nothing hides the bin: full information, factor 1.
BinTerms binTerms(const MappingParams &p, bool aboveThreshold, int n, int N);

// Eq. 5.5's range term: 1 at range 0, 1/r_falloff at r_max, linear between (clamped outside).
double rangeWeight(const MappingParams &p, double r);

class ProfileInterpreter {
public:
    // withLogOdds: also fill logOdds() (the baseline's; costs a log per entry).
    explicit ProfileInterpreter(const MappingParams &params, bool withLogOdds = true);

    // Interprets one profile; the tables below are valid until the next call.
    void interpret(std::span<const float> db, double binM);

    // Per-bin results.
    const std::vector<float> &sharpened() const { return m_sharp; } // 0 outside the valid bins
    const std::vector<int> &targetsBefore() const { return m_before; } // n per bin
    int targetCount() const { return m_targets; }                         // N
    const std::vector<BinTerms> &binTermsTable() const { return m_terms; }

    // Interpolated table: entry k is at range rStart() + k * step().
    double rStart() const { return m_r0; }
    double rEnd() const { return m_rEnd; } // nothing beyond it carries information
    double step() const { return m_step; }
    int entries() const { return static_cast<int>(m_pMO.size()); }
    const std::vector<float> &pMO() const { return m_pMO; }
    const std::vector<float> &pMF() const { return m_pMF; }
    const std::vector<float> &amplitude() const { return m_amp; } // sharpened a'
    const std::vector<float> &weight() const { return m_rangeW; }  // range term of eq. 5.5
    const std::vector<float> &logOdds() const { return m_logOdds; } // ln(pMO/pMF), the baseline's

private:
    void findTargets(int first, int last);
    void buildTable(int first, int last, double binM);

    MappingParams m_p;
    bool m_withLogOdds = true;
    std::vector<float> m_sharp;
    std::vector<float> m_valid;
    std::vector<int> m_before;
    std::vector<char> m_above;
    std::vector<BinTerms> m_terms;
    int m_targets = 0;
    double m_r0 = 0, m_rEnd = 0, m_step = 0;
    std::vector<float> m_pMO, m_pMF, m_amp, m_rangeW, m_logOdds;
};

} // namespace radar::mapping
