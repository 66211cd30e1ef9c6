#pragma once
// Writes one NumPy .npy file (format 1.0): the magic, a Python-literal header giving dtype,
// order and shape, then the raw little-endian array, row-major. The shape is fixed before the
// data is streamed in, so arrays larger than memory are fine.

#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <vector>

namespace radar::exporting {

class NpyWriter {
public:
    NpyWriter() = default;
    ~NpyWriter();
    NpyWriter(const NpyWriter &) = delete;
    NpyWriter &operator=(const NpyWriter &) = delete;

    // descr is a NumPy type string: "<i2", "<f4", "<u8", "<u4"... itemSize its size in bytes.
    bool open(const std::string &path, const std::string &descr, std::size_t itemSize,
              const std::vector<std::uint64_t> &shape, std::string &error);
    bool append(std::span<const std::uint8_t> bytes, std::string &error);
    template <typename T>
    bool appendValues(std::span<const T> values, std::string &error)
    {
        return append({reinterpret_cast<const std::uint8_t *>(values.data()), values.size_bytes()}, error);
    }
    // Checks that exactly the shape's bytes arrived and closes; false otherwise.
    bool finish(std::string &error);

    // The header bytes for a dtype and shape (exposed for tests).
    static std::string header(const std::string &descr, const std::vector<std::uint64_t> &shape);

private:
    std::FILE *m_file = nullptr;
    std::string m_path;
    std::uint64_t m_expected = 0, m_written = 0;
};

} // namespace radar::exporting
