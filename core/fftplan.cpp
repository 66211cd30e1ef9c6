#include "fftplan.h"

#include <fftw3.h>

#include <map>
#include <mutex>

namespace radar {
namespace {

std::mutex &plannerMutex()
{
    static std::mutex m;
    return m;
}

// Plans live as long as the process: a handful of lengths are ever used, and keeping them
// avoids re-planning when a configuration is switched back and forth. They are destroyed at
// exit so that leak checkers see a clean process.
struct PlanCache {
    std::map<int, fftwf_plan> plans;
    ~PlanCache()
    {
        for (auto &[length, plan] : plans)
            fftwf_destroy_plan(plan);
        fftwf_cleanup();
    }
};

std::map<int, fftwf_plan> &planCache()
{
    static PlanCache cache;
    return cache.plans;
}

fftwf_plan planFor(int n)
{
    std::lock_guard lock(plannerMutex());
    auto &cache = planCache();
    if (auto it = cache.find(n); it != cache.end())
        return it->second;
    // FFTW_ESTIMATE, not MEASURE: measuring takes 0.1-1 s per length, which would stall the
    // server's processing thread and the GUI at every new padding or sample count, and its
    // timing-based choice would make spectra differ in the last bits from run to run. The
    // estimated plans execute within ~20 % of measured ones at the lengths the radar uses.
    // Execution later uses the new-array interface on buffers with the same (fftwf_malloc)
    // alignment; the input is preserved, so a buffer's zero padding stays zero between frames.
    float *in = fftwf_alloc_real(static_cast<std::size_t>(n));
    fftwf_complex *out = fftwf_alloc_complex(static_cast<std::size_t>(n / 2 + 1));
    fftwf_plan plan = fftwf_plan_dft_r2c_1d(n, in, out, FFTW_ESTIMATE | FFTW_PRESERVE_INPUT);
    fftwf_free(in);
    fftwf_free(out);
    cache.emplace(n, plan);
    return plan;
}

} // namespace

template <typename T>
FftBuffer<T>::FftBuffer(std::size_t n)
    : m_data(static_cast<T *>(fftwf_malloc(sizeof(T) * (n ? n : 1)))), m_size(n)
{
    if (!m_data)
        throw std::bad_alloc();
    for (std::size_t i = 0; i < n; ++i)
        m_data[i] = T{};
}

template <typename T>
void FftBuffer<T>::Free::operator()(T *p) const
{
    fftwf_free(p);
}

template class FftBuffer<float>;
template class FftBuffer<std::complex<float>>;

FftPlan::FftPlan(int n) : m_length(n), m_plan(planFor(n)) {}

void FftPlan::execute(float *in, std::complex<float> *out) const
{
    // std::complex<float> is layout-compatible with fftwf_complex (FFTW manual, 4.1.1).
    fftwf_execute_dft_r2c(static_cast<fftwf_plan>(const_cast<void *>(m_plan)), in,
                          reinterpret_cast<fftwf_complex *>(out));
}

} // namespace radar
