#include "hdf5exporter.h"

#include "exportshapes.h"
#include "hdf5writer.h"
#include "jsonparse.h"

#include "radar/version.h"

#include <array>
#include <filesystem>
#include <memory>

namespace radar::exporting {
namespace {

namespace fs = std::filesystem;

struct ShapeDatasets {
    Hdf5RowWriter payload, seq, tNs, configId, pose, angles;
};

nlohmann::json parseObject(const std::string &text)
{
    nlohmann::json j;
    std::string error;
    return radar::parseJson(text, j, error) && j.is_object() ? j : nlohmann::json::object();
}

bool writeSession(hid_t root, const recording::RecordingReader &reader)
{
    const auto &s = reader.session();
    return writeAttribute(root, "format_version", static_cast<std::int64_t>(s.formatVersion)) &&
           writeAttribute(root, "software_version", s.softwareVersion) && writeAttribute(root, "idn", s.idn) &&
           writeAttribute(root, "source", s.source) && writeAttribute(root, "start_ns", s.startNs) &&
           writeAttribute(root, "start_utc", s.startUtc) && writeAttribute(root, "scene_json", s.sceneJson) &&
           writeAttribute(root, "frames", reader.frameCount()) &&
           writeAttribute(root, "exported_by", std::string("radar-export ") + radar::kVersion);
}

bool writeConfigs(hid_t file, const recording::RecordingReader &reader)
{
    Hdf5Handle configs(H5Gcreate2(file, "configs", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    bool ok = configs.ok();
    for (const auto &c : reader.configs()) {
        Hdf5Handle g(H5Gcreate2(configs.get(), ("config_" + std::to_string(c.configId)).c_str(), H5P_DEFAULT,
                                H5P_DEFAULT, H5P_DEFAULT));
        Hdf5Handle d(g.ok() ? H5Gcreate2(g.get(), "derived", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT) : -1);
        ok = ok && g.ok() && d.ok() && writeJsonAttributes(g.get(), parseObject(c.json)) &&
             writeAttribute(g.get(), "json", c.json) && writeAttribute(g.get(), "derived_json", c.derivedJson) &&
             writeJsonAttributes(d.get(), parseObject(c.derivedJson));
    }
    return ok;
}

bool createShape(hid_t file, const recording::RecordingReader &reader, const recording::RecordingReader::Shape &shape,
                 ShapeDatasets &d)
{
    Hdf5Handle g(H5Gcreate2(file, shapeName(shape.kind, shape.count).c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    if (!g.ok())
        return false;
    const bool isIf = shape.kind == FrameKind::If;
    bool ok = writeAttribute(g.get(), "kind", std::string(isIf ? "IF" : "SPECTRUM")) &&
              writeAttribute(g.get(), "count", static_cast<std::int64_t>(shape.count));
    std::string ids;
    for (std::uint32_t id : shape.configIds)
    {
        if (!ids.empty())
            ids += ',';
        ids += std::to_string(id);
    }
    ok = ok && writeAttribute(g.get(), "config_ids", ids);
    if (shape.configIds.size() == 1)
        if (const auto *c = reader.config(shape.configIds[0]))
            ok = ok && writeJsonAttributes(g.get(), parseObject(c->json));
    const std::uint64_t n = shape.frames;
    return ok &&
           d.payload.create(g.get(), "payload", isIf ? H5T_STD_I16LE : H5T_IEEE_F32LE,
                            isIf ? H5T_NATIVE_INT16 : H5T_NATIVE_FLOAT, isIf ? 2 : 4, n, shape.count) &&
           d.seq.create(g.get(), "seq", H5T_STD_U64LE, H5T_NATIVE_UINT64, 8, n, 0) &&
           d.tNs.create(g.get(), "t_ns", H5T_STD_U64LE, H5T_NATIVE_UINT64, 8, n, 0) &&
           d.configId.create(g.get(), "config_id", H5T_STD_U32LE, H5T_NATIVE_UINT32, 4, n, 0) &&
           d.pose.create(g.get(), "pose", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, 4, n, 4) &&
           d.angles.create(g.get(), "angles", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, 4, n, 3);
}

bool appendFrame(ShapeDatasets &d, const Frame &f)
{
    const std::array<float, 4> pose = {f.pose.x, f.pose.y, f.pose.z, f.pose.headingDeg};
    const std::array<float, 3> angles = {f.sweeperDeg, f.panDeg, f.tiltDeg};
    const void *payload = f.kind == FrameKind::If ? static_cast<const void *>(f.ifCodes.data())
                                                  : static_cast<const void *>(f.spectrumDb.data());
    return d.payload.append(payload) && d.seq.append(&f.seq) && d.tNs.append(&f.tNs) && d.configId.append(&f.configId) &&
           d.pose.append(pose.data()) && d.angles.append(angles.data());
}

bool finishShape(ShapeDatasets &d)
{
    return d.payload.finish() && d.seq.finish() && d.tNs.finish() && d.configId.finish() && d.pose.finish() &&
           d.angles.finish();
}

bool writeGaps(hid_t file, recording::RecordingReader &reader, std::string &error)
{
    std::vector<recording::GapRecord> gaps;
    if (!reader.gaps(gaps, error))
        return false;
    Hdf5RowWriter w;
    bool ok = w.create(file, "gaps", H5T_STD_U64LE, H5T_NATIVE_UINT64, 8, gaps.size(), 2);
    for (const auto &g : gaps) {
        const std::uint64_t row[2] = {g.firstSeq, g.lastSeq};
        ok = ok && w.append(row);
    }
    return ok && w.finish();
}

bool writeAnnotations(hid_t file, recording::RecordingReader &reader, std::string &error)
{
    std::vector<recording::AnnotationRecord> notes;
    if (!reader.annotations(notes, error))
        return false;
    Hdf5Handle g(H5Gcreate2(file, "annotations", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    Hdf5RowWriter tNs, seq;
    bool ok = g.ok() && tNs.create(g.get(), "t_ns", H5T_STD_U64LE, H5T_NATIVE_UINT64, 8, notes.size(), 0) &&
              seq.create(g.get(), "seq", H5T_STD_I64LE, H5T_NATIVE_INT64, 8, notes.size(), 0);
    for (const auto &n : notes)
        ok = ok && tNs.append(&n.tNs) && seq.append(&n.seq);
    ok = ok && tNs.finish() && seq.finish();
    // Variable-length UTF-8 strings: MATLAB reads them as a cell array, h5py as str/bytes.
    Hdf5Handle strType(H5Tcopy(H5T_C_S1));
    H5Tset_size(strType.get(), H5T_VARIABLE);
    H5Tset_cset(strType.get(), H5T_CSET_UTF8);
    for (const char *column : {"kind", "text"}) {
        std::vector<const char *> values;
        for (const auto &n : notes)
            values.push_back(std::string_view(column) == "kind" ? n.kind.c_str() : n.text.c_str());
        const hsize_t dims[1] = {notes.size()};
        Hdf5Handle space(H5Screate_simple(1, dims, nullptr));
        Hdf5Handle d(H5Dcreate2(g.get(), column, strType.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
        ok = ok && d.ok() &&
             (values.empty() || H5Dwrite(d.get(), strType.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) >= 0);
    }
    return ok;
}

} // namespace

bool Hdf5Exporter::writeAll(recording::RecordingReader &reader, long long file, std::string &error)
{
    std::vector<recording::RecordingReader::Shape> shapes;
    if (!reader.shapes(shapes, error))
        return false;
    const hid_t f = static_cast<hid_t>(file);
    if (!writeSession(f, reader) || !writeConfigs(f, reader)) {
        error = "cannot write the session and configurations";
        return false;
    }
    std::vector<std::unique_ptr<ShapeDatasets>> sets;
    for (const auto &shape : shapes) {
        sets.push_back(std::make_unique<ShapeDatasets>());
        if (!createShape(f, reader, shape, *sets.back())) {
            error = "cannot create the datasets of " + shapeName(shape.kind, shape.count);
            return false;
        }
    }
    const auto index = shapeIndex(shapes);
    recording::FrameCursor cursor = reader.cursor();
    Frame frame;
    while (cursor.next(frame, error)) {
        if (!appendFrame(*sets[index.at(shapeKey(frame))], frame)) {
            error = "cannot write frame seq " + std::to_string(frame.seq) + " (disk full?)";
            return false;
        }
        ++m_frames;
    }
    if (!error.empty())
        return false;
    for (auto &s : sets)
        if (!finishShape(*s)) {
            error = "cannot finish the frame datasets (disk full?)";
            return false;
        }
    if (!writeGaps(f, reader, error) || !writeAnnotations(f, reader, error)) {
        if (error.empty())
            error = "cannot write the gaps and annotations";
        return false;
    }
    return true;
}

bool Hdf5Exporter::run(recording::RecordingReader &reader, const std::string &outPath, std::string &error)
{
    m_frames = 0;
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); // errors become our sentences, not HDF5's stack dumps
    const std::string temp = outPath + ".part";
    hid_t file = H5Fcreate(temp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (file < 0) {
        error = "cannot create " + outPath;
        return false;
    }
    bool ok = writeAll(reader, file, error);
    ok = H5Fclose(file) >= 0 && ok;
    std::error_code ec;
    if (ok)
        fs::rename(temp, outPath, ec);
    if (!ok || ec) {
        if (error.empty())
            error = "cannot write " + outPath + (ec ? ": " + ec.message() : std::string(" (disk full?)"));
        fs::remove(temp, ec);
        return false;
    }
    return true;
}

} // namespace radar::exporting
