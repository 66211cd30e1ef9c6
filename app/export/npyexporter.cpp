#include "npyexporter.h"

#include "exportmeta.h"
#include "exportshapes.h"
#include "npywriter.h"

#include <array>
#include <filesystem>
#include <fstream>
#include <memory>

namespace radar::exporting {
namespace {

namespace fs = std::filesystem;

struct ShapeFiles {
    NpyWriter payload, seq, tNs, configId, pose, angles;
};

bool openShape(ShapeFiles &f, const fs::path &dir, const recording::RecordingReader::Shape &shape,
               std::vector<std::pair<fs::path, fs::path>> &renames, std::string &error)
{
    const std::string name = shapeName(shape.kind, shape.count);
    const std::uint64_t n = shape.frames;
    auto path = [&](const std::string &suffix) {
        const fs::path final = dir / (name + suffix + ".npy");
        fs::path temp = final;
        temp += ".part";
        renames.emplace_back(temp, final);
        return temp.string();
    };
    const bool isIf = shape.kind == FrameKind::If;
    return f.payload.open(path(""), isIf ? "<i2" : "<f4", isIf ? 2 : 4, {n, shape.count}, error) &&
           f.seq.open(path("_seq"), "<u8", 8, {n}, error) && f.tNs.open(path("_t_ns"), "<u8", 8, {n}, error) &&
           f.configId.open(path("_config_id"), "<u4", 4, {n}, error) &&
           f.pose.open(path("_pose"), "<f4", 4, {n, 4}, error) && f.angles.open(path("_angles"), "<f4", 4, {n, 3}, error);
}

bool appendFrame(ShapeFiles &f, const Frame &frame, std::string &error)
{
    const std::array<float, 4> pose = {frame.pose.x, frame.pose.y, frame.pose.z, frame.pose.headingDeg};
    const std::array<float, 3> angles = {frame.sweeperDeg, frame.panDeg, frame.tiltDeg};
    const std::uint64_t seq = frame.seq, tNs = frame.tNs;
    const std::uint32_t configId = frame.configId;
    const bool payloadOk = frame.kind == FrameKind::If
                               ? f.payload.appendValues(std::span<const std::int16_t>(frame.ifCodes), error)
                               : f.payload.appendValues(std::span<const float>(frame.spectrumDb), error);
    return payloadOk && f.seq.appendValues(std::span<const std::uint64_t>(&seq, 1), error) &&
           f.tNs.appendValues(std::span<const std::uint64_t>(&tNs, 1), error) &&
           f.configId.appendValues(std::span<const std::uint32_t>(&configId, 1), error) &&
           f.pose.appendValues(std::span<const float>(pose), error) &&
           f.angles.appendValues(std::span<const float>(angles), error);
}

bool finishShape(ShapeFiles &f, std::string &error)
{
    return f.payload.finish(error) && f.seq.finish(error) && f.tNs.finish(error) && f.configId.finish(error) &&
           f.pose.finish(error) && f.angles.finish(error);
}

bool writeGaps(recording::RecordingReader &reader, const fs::path &dir,
               std::vector<std::pair<fs::path, fs::path>> &renames, std::string &error)
{
    std::vector<recording::GapRecord> gaps;
    if (!reader.gaps(gaps, error))
        return false;
    std::vector<std::uint64_t> values;
    for (const auto &g : gaps) {
        values.push_back(g.firstSeq);
        values.push_back(g.lastSeq);
    }
    const fs::path final = dir / "gaps.npy";
    fs::path temp = final;
    temp += ".part";
    renames.emplace_back(temp, final);
    NpyWriter w;
    return w.open(temp.string(), "<u8", 8, {gaps.size(), 2}, error) &&
           w.appendValues(std::span<const std::uint64_t>(values), error) && w.finish(error);
}

bool writeJson(const fs::path &path, const nlohmann::json &j, std::vector<std::pair<fs::path, fs::path>> &renames,
               std::string &error)
{
    fs::path temp = path;
    temp += ".part";
    renames.emplace_back(temp, path);
    std::ofstream out(temp);
    out << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n"; // a damaged string must not throw
    if (!out.flush()) {
        error = "cannot write " + path.string();
        return false;
    }
    return true;
}

} // namespace

bool NpyExporter::run(recording::RecordingReader &reader, const std::string &outDir, std::string &error)
{
    m_frames = 0;
    const fs::path dir(outDir);
    std::error_code ec;
    if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
        error = outDir + " exists and is not a directory (the npy export writes a directory of .npy files)";
        return false;
    }
    fs::create_directories(dir, ec);
    if (ec) {
        error = "cannot create the directory " + outDir + ": " + ec.message();
        return false;
    }
    std::vector<recording::RecordingReader::Shape> shapes;
    if (!reader.shapes(shapes, error))
        return false;
    std::vector<std::pair<fs::path, fs::path>> renames;
    std::vector<std::unique_ptr<ShapeFiles>> files;
    bool ok = true;
    for (const auto &shape : shapes) {
        files.push_back(std::make_unique<ShapeFiles>());
        ok = ok && openShape(*files.back(), dir, shape, renames, error);
    }
    const auto index = shapeIndex(shapes);
    recording::FrameCursor cursor = reader.cursor();
    Frame frame;
    while (ok && cursor.next(frame, error)) {
        ok = appendFrame(*files[index.at(shapeKey(frame))], frame, error);
        ++m_frames;
    }
    ok = ok && error.empty();
    for (auto &f : files)
        ok = ok && finishShape(*f, error);
    ok = ok && writeGaps(reader, dir, renames, error) && writeJson(dir / "configs.json", configsJson(reader), renames, error) &&
         writeJson(dir / "session.json", sessionJson(reader), renames, error);
    for (const auto &[temp, final] : renames) {
        if (ok)
            fs::rename(temp, final, ec);
        else
            fs::remove(temp, ec);
        if (ec && ok) {
            error = "cannot rename " + temp.string() + ": " + ec.message();
            ok = false;
        }
    }
    return ok;
}

} // namespace radar::exporting
