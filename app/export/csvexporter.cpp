#include "csvexporter.h"

#include "configjson.h"
#include "ifprocessor.h"
#include "validation.h"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>

namespace radar::exporting {
namespace {

namespace fs = std::filesystem;

struct ConfigProcessing {
    std::unique_ptr<IfProcessor> processor;
    double binM = 0;
    int bins = 0;
};

bool loadConfigs(const recording::RecordingReader &reader, std::map<std::uint32_t, ConfigProcessing> &out,
                 std::string &error)
{
    for (const auto &c : reader.configs()) {
        RadarConfig config;
        const auto errors = fromJsonText(c.json, RadarConfig{}, config, "configuration " + std::to_string(c.configId));
        if (!errors.empty()) {
            error = "config_id " + std::to_string(c.configId) + " in the recording is not a valid configuration: " +
                    joinMessages(errors);
            return false;
        }
        ConfigProcessing p;
        p.processor = std::make_unique<IfProcessor>(config);
        p.binM = p.processor->derived().binM;
        p.bins = p.processor->derived().binCount;
        out[c.configId] = std::move(p);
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
    std::map<std::uint32_t, ConfigProcessing> configs;
    std::vector<recording::RecordingReader::Shape> shapes;
    if (!loadConfigs(reader, configs, error) || !reader.shapes(shapes, error))
        return false;
    std::size_t columns = 0;
    for (const auto &shape : shapes) {
        for (std::uint32_t id : shape.configIds) {
            const auto it = configs.find(id);
            if (it == configs.end()) {
                error = "the recording has frames of config_id " + std::to_string(id) + " but no such configuration";
                return false;
            }
            columns = std::max<std::size_t>(columns, shape.kind == FrameKind::If ? static_cast<std::size_t>(it->second.bins)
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
    while (out && cursor.next(f, error)) {
        ConfigProcessing &p = configs.at(f.configId);
        const std::vector<float> &db = f.kind == FrameKind::If ? p.processor->process(f.ifCodes).db : f.spectrumDb;
        line = std::to_string(f.seq) + ',' + std::to_string(f.tNs) + (f.kind == FrameKind::If ? ",IF," : ",SPECTRUM,") +
               std::to_string(f.configId);
        for (float v : {f.pose.x, f.pose.y, f.pose.z, f.pose.headingDeg, f.sweeperDeg, f.panDeg, f.tiltDeg})
            appendFloat(line, v);
        appendNumber(line, p.binM);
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
