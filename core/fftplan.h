#pragma once
// FFTW plans made once per length and shared: planner calls are serialised (FFTW's planner is
// not thread-safe), execution uses the new-array interface so one plan serves every buffer of
// that length with FFTW's alignment.

#include <complex>
#include <cstddef>
#include <memory>

namespace radar {

// Memory with FFTW's alignment, fixed size, released with fftwf_free.
template <typename T>
class FftBuffer {
public:
    FftBuffer() = default;
    explicit FftBuffer(std::size_t n);
    T *data() { return m_data.get(); }
    const T *data() const { return m_data.get(); }
    std::size_t size() const { return m_size; }
    T &operator[](std::size_t i) { return m_data[i]; }
    const T &operator[](std::size_t i) const { return m_data[i]; }

private:
    struct Free { void operator()(T *p) const; };
    std::unique_ptr<T[], Free> m_data;
    std::size_t m_size = 0;
};

// A real-to-complex forward plan of length n (n real in, n/2+1 complex out), from the cache.
class FftPlan {
public:
    FftPlan() = default;
    explicit FftPlan(int n);
    int length() const { return m_length; }
    // Thread-safe: FFTW's execute functions may run concurrently on one plan.
    void execute(float *in, std::complex<float> *out) const;

private:
    int m_length = 0;
    const void *m_plan = nullptr; // fftwf_plan, owned by the cache for the process' lifetime
};

} // namespace radar
