#include "npywriter.h"

namespace radar::exporting {

NpyWriter::~NpyWriter()
{
    if (m_file)
        std::fclose(m_file);
}

std::string NpyWriter::header(const std::string &descr, const std::vector<std::uint64_t> &shape)
{
    std::string shapeText; // "(5,)" and "(5, 3)", as NumPy writes them
    for (std::size_t i = 0; i < shape.size(); ++i) {
        if (i)
            shapeText += ", ";
        shapeText += std::to_string(shape[i]);
    }
    if (shape.size() == 1)
        shapeText += ",";
    std::string dict = "{'descr': '" + descr + "', 'fortran_order': False, 'shape': (" + shapeText + "), }";
    // Magic (6) + version (2) + length (2) + dict + padding + '\n' is a multiple of 64, which
    // lets NumPy memory-map the data aligned.
    std::size_t total = 10 + dict.size() + 1;
    const std::size_t padded = (total + 63) / 64 * 64;
    dict.append(padded - total, ' ');
    dict += '\n';
    const std::size_t length = dict.size();
    std::string out("\x93NUMPY\x01\x00", 8);
    out += static_cast<char>(length & 0xff);
    out += static_cast<char>((length >> 8) & 0xff);
    return out + dict;
}

bool NpyWriter::open(const std::string &path, const std::string &descr, std::size_t itemSize,
                     const std::vector<std::uint64_t> &shape, std::string &error)
{
    m_path = path;
    m_file = std::fopen(path.c_str(), "wb");
    if (!m_file) {
        error = "cannot create " + path;
        return false;
    }
    m_expected = itemSize;
    for (std::uint64_t n : shape)
        m_expected *= n;
    m_written = 0;
    const std::string h = header(descr, shape);
    if (std::fwrite(h.data(), 1, h.size(), m_file) != h.size()) {
        error = "cannot write " + path + " (disk full?)";
        return false;
    }
    return true;
}

bool NpyWriter::append(std::span<const std::uint8_t> bytes, std::string &error)
{
    if (!m_file) {
        error = "no .npy file is open";
        return false;
    }
    if (bytes.empty())
        return true;
    if (std::fwrite(bytes.data(), 1, bytes.size(), m_file) != bytes.size()) {
        error = "cannot write " + m_path + " (disk full?)";
        return false;
    }
    m_written += bytes.size();
    return true;
}

bool NpyWriter::finish(std::string &error)
{
    if (!m_file) {
        error = "no .npy file is open";
        return false;
    }
    const bool closed = std::fclose(m_file) == 0;
    m_file = nullptr;
    if (!closed) {
        error = "cannot finish " + m_path + " (disk full?)";
        return false;
    }
    if (m_written != m_expected) {
        error = m_path + " received " + std::to_string(m_written) + " bytes of data, its shape needs " +
                std::to_string(m_expected);
        return false;
    }
    return true;
}

} // namespace radar::exporting
