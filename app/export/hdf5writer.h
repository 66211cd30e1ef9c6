#pragma once
// Small RAII and helper layer over the HDF5 C API for the exporter: handles, attributes from
// JSON values, and a dataset filled row by row in batches.

#include <hdf5.h>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace radar::exporting {

class Hdf5Handle {
public:
    Hdf5Handle() = default;
    explicit Hdf5Handle(hid_t id) : m_id(id) {}
    ~Hdf5Handle() { reset(); }
    Hdf5Handle(Hdf5Handle &&o) noexcept : m_id(o.m_id) { o.m_id = -1; }
    Hdf5Handle &operator=(Hdf5Handle &&o) noexcept
    {
        if (this != &o) {
            reset();
            m_id = o.m_id;
            o.m_id = -1;
        }
        return *this;
    }
    Hdf5Handle(const Hdf5Handle &) = delete;
    Hdf5Handle &operator=(const Hdf5Handle &) = delete;
    void reset()
    {
        if (m_id >= 0)
            H5Idec_ref(m_id);
        m_id = -1;
    }
    hid_t get() const { return m_id; }
    bool ok() const { return m_id >= 0; }

private:
    hid_t m_id = -1;
};

// Attribute writers; false when HDF5 refuses.
bool writeAttribute(hid_t object, const std::string &name, const std::string &value);
bool writeAttribute(hid_t object, const std::string &name, double value);
bool writeAttribute(hid_t object, const std::string &name, std::int64_t value);
bool writeAttribute(hid_t object, const std::string &name, std::uint64_t value);
// Every key of a JSON object as an attribute: numbers as int64/uint64/double, booleans as
// int64 0/1 (MATLAB friendly), strings as strings, arrays and objects as their JSON text.
bool writeJsonAttributes(hid_t object, const nlohmann::json &json);

// A fixed-size dataset of `rows` x `columns` (columns 0: one-dimensional) written row by row.
class Hdf5RowWriter {
public:
    bool create(hid_t parent, const std::string &name, hid_t fileType, hid_t memType, std::size_t itemSize,
                std::uint64_t rows, std::uint64_t columns);
    bool append(const void *row); // one row of columns (or one value)
    bool finish();                 // flushes the last batch; checks the row count
    hid_t id() const { return m_dataset.get(); }

private:
    bool flush();
    Hdf5Handle m_dataset;
    hid_t m_memType = -1;
    std::size_t m_rowBytes = 0;
    std::uint64_t m_rows = 0, m_columns = 0, m_written = 0, m_batchStart = 0;
    std::vector<std::uint8_t> m_batch;
};

} // namespace radar::exporting
