#include "csvexporter.h"

#include "spectrumpipeline.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace radar::exporting {
namespace {

namespace fs = std::filesystem;

bool loadConfigs(const recording::RecordingReader &reader, SpectrumPipeline &out, std::string &error)
{
    for (const auto &c : reader.configs()) {
        if (!out.addConfigJson(c.configId, c.json, error)) {
            error = "the recording's " + error;
            return false;
        }
    }
    return true;
}

void appendNumber(std::string &line, double v)
{
    line += ',';
    if (std::isnan(v))
        return;
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
    line.append(buffer, result.ptr);
}

void appendFloat(std::string &line, float v)
{
    line += ',';
    if (std::isnan(v))
        return;
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
    line.append(buffer, result.ptr);
}

} // namespace

bool CsvExporter::run(recording::RecordingReader &reader, const std::string &outPath, std::string &error)
{
    m_frames = 0;
    SpectrumPipeline pipeline; // the frame's own configuration: window, padding and ramps as recorded
    std::vector<recording::RecordingReader::Shape> shapes;
    if (!loadConfigs(reader, pipeline, error) || !reader.shapes(shapes, error))
        return false;
    std::size_t columns = 0;
    for (const auto &shape : shapes) {
        for (std::uint32_t id : shape.configIds) {
            const DerivedParams *derived = pipeline.derived(id);
            if (!derived) {
                error = "the recording has frames of config_id " + std::to_string(id) + " but no such configuration";
                return false;
            }
            columns = std::max<std::size_t>(columns, shape.kind == FrameKind::If ? static_cast<std::size_t>(derived->binCount)
                                                                                 : shape.count);
        }
    }
    const fs::path temp = outPath + ".part";
    std::ofstream out(temp, std::ios::binary);
    if (!out) {
        error = "cannot create " + outPath;
        return false;
    }
    std::string line = "seq,t_ns,kind,config_id,x,y,z,heading_deg,sweeper_deg,pan_deg,tilt_deg,bin_m";
    for (std::size_t i = 0; i < columns; ++i)
        line += ",db_" + std::to_string(i);
    out << line << '\n';
    recording::FrameCursor cursor = reader.cursor();
    Frame f;
    SpectrumPipeline::Result profile;
    while (out && cursor.next(f, error)) {
        if (!pipeline.process(f, profile)) { // the shapes named every config_id; a damaged file may not
            error = "frame " + std::to_string(f.seq) + " names config_id " + std::to_string(f.configId) +
                    ", which the recording does not hold";
            break;
        }
        const std::vector<float> &db = *profile.db;
        line = std::to_string(f.seq) + ',' + std::to_string(f.tNs) + (f.kind == FrameKind::If ? ",IF," : ",SPECTRUM,") +
               std::to_string(f.configId);
        for (float v : {f.pose.x, f.pose.y, f.pose.z, f.pose.headingDeg, f.sweeperDeg, f.panDeg, f.tiltDeg})
            appendFloat(line, v);
        appendNumber(line, profile.binM);
        for (float v : db)
            appendFloat(line, v);
        line.append(columns - std::min(columns, db.size()), ',');
        out << line << '\n';
        ++m_frames;
    }
    out.close();
    std::error_code ec;
    if (!error.empty() || !out) {
        if (error.empty())
            error = "cannot write " + outPath + " (disk full?)";
        fs::remove(temp, ec);
        return false;
    }
    fs::rename(temp, outPath, ec);
    if (ec) {
        error = "cannot create " + outPath + ": " + ec.message();
        fs::remove(temp, ec);
        return false;
    }
    return true;
}

} // namespace radar::exporting
