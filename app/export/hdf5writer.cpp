#include "hdf5writer.h"

#include <algorithm>
#include <cstring>

namespace radar::exporting {
namespace {

constexpr std::size_t kBatchBytes = 1 << 20;

bool writeScalar(hid_t object, const std::string &name, hid_t fileType, hid_t memType, const void *value)
{
    Hdf5Handle space(H5Screate(H5S_SCALAR));
    if (H5Aexists(object, name.c_str()) > 0)
        H5Adelete(object, name.c_str());
    Hdf5Handle attr(H5Acreate2(object, name.c_str(), fileType, space.get(), H5P_DEFAULT, H5P_DEFAULT));
    return attr.ok() && H5Awrite(attr.get(), memType, value) >= 0;
}

} // namespace

bool writeAttribute(hid_t object, const std::string &name, const std::string &value)
{
    Hdf5Handle type(H5Tcopy(H5T_C_S1));
    H5Tset_size(type.get(), value.size() + 1);
    H5Tset_strpad(type.get(), H5T_STR_NULLTERM);
    H5Tset_cset(type.get(), H5T_CSET_UTF8);
    return writeScalar(object, name, type.get(), type.get(), value.c_str());
}

bool writeAttribute(hid_t object, const std::string &name, double value)
{
    return writeScalar(object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
}

bool writeAttribute(hid_t object, const std::string &name, std::int64_t value)
{
    return writeScalar(object, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &value);
}

bool writeAttribute(hid_t object, const std::string &name, std::uint64_t value)
{
    return writeScalar(object, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, &value);
}

bool writeJsonAttributes(hid_t object, const nlohmann::json &json)
{
    if (!json.is_object())
        return false;
    bool ok = true;
    for (const auto &[key, value] : json.items()) {
        if (value.is_number_unsigned())
            ok = ok && writeAttribute(object, key, value.get<std::uint64_t>());
        else if (value.is_number_integer())
            ok = ok && writeAttribute(object, key, value.get<std::int64_t>());
        else if (value.is_number_float())
            ok = ok && writeAttribute(object, key, value.get<double>());
        else if (value.is_boolean())
            ok = ok && writeAttribute(object, key, static_cast<std::int64_t>(value.get<bool>() ? 1 : 0));
        else if (value.is_string())
            ok = ok && writeAttribute(object, key, value.get<std::string>());
        else
            ok = ok && writeAttribute(object, key, value.dump());
    }
    return ok;
}

bool Hdf5RowWriter::create(hid_t parent, const std::string &name, hid_t fileType, hid_t memType, std::size_t itemSize,
                           std::uint64_t rows, std::uint64_t columns)
{
    m_memType = memType;
    m_rows = rows;
    m_columns = columns;
    m_rowBytes = itemSize * std::max<std::uint64_t>(columns, 1);
    m_written = m_batchStart = 0;
    m_batch.clear();
    const int rank = columns ? 2 : 1;
    const hsize_t dims[2] = {rows, columns};
    Hdf5Handle space(H5Screate_simple(rank, dims, nullptr));
    Hdf5Handle dcpl(H5Pcreate(H5P_DATASET_CREATE));
    if (rows > 0) {
        // Chunks of about 64 KiB rows let readers take a few frames without reading all.
        const hsize_t chunkRows = std::clamp<hsize_t>(65536 / m_rowBytes, 1, rows);
        const hsize_t chunk[2] = {chunkRows, std::max<hsize_t>(columns, 1)};
        H5Pset_chunk(dcpl.get(), rank, chunk);
    }
    m_dataset = Hdf5Handle(H5Dcreate2(parent, name.c_str(), fileType, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT));
    return m_dataset.ok();
}

bool Hdf5RowWriter::append(const void *row)
{
    if (m_written >= m_rows)
        return false;
    const auto *p = static_cast<const std::uint8_t *>(row);
    m_batch.insert(m_batch.end(), p, p + m_rowBytes);
    ++m_written;
    return m_batch.size() < kBatchBytes || flush();
}

bool Hdf5RowWriter::flush()
{
    if (m_batch.empty())
        return true;
    const hsize_t batchRows = m_batch.size() / m_rowBytes;
    const int rank = m_columns ? 2 : 1;
    const hsize_t start[2] = {m_batchStart, 0};
    const hsize_t count[2] = {batchRows, m_columns};
    Hdf5Handle fileSpace(H5Dget_space(m_dataset.get()));
    Hdf5Handle memSpace(H5Screate_simple(rank, count, nullptr));
    const bool ok = H5Sselect_hyperslab(fileSpace.get(), H5S_SELECT_SET, start, nullptr, count, nullptr) >= 0 &&
                    H5Dwrite(m_dataset.get(), m_memType, memSpace.get(), fileSpace.get(), H5P_DEFAULT, m_batch.data()) >= 0;
    m_batchStart += batchRows;
    m_batch.clear();
    return ok;
}

bool Hdf5RowWriter::finish()
{
    const bool ok = flush() && m_written == m_rows;
    m_dataset.reset();
    return ok;
}

} // namespace radar::exporting
