// Exports read back: HDF5 with the HDF5 C library, .npy by parsing its header, CSV by parsing
// its rows; the CSV's range profiles checked against a tone at a known bin. And radar-export's
// command line: exit codes and one-line errors.

#include "recordingtestutil.h"

#include "csvexporter.h"
#include "hdf5exporter.h"
#include "npyexporter.h"
#include "npywriter.h"
#include "recorder.h"
#include "recordingreader.h"
#include "recordingschema.h"

#include <hdf5.h>

#include <array>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <sys/wait.h>

using namespace radar;
using namespace radar::recording;
using namespace radar::recording::test;
using namespace radar::exporting;

namespace {

constexpr int kToneBin = 20;
constexpr double kToneAmplitude = 1024.0; // half of the 12-bit full scale (2048): -6.02 dBFS

// IF frames 0..5 carry a tone exactly at bin kToneBin of the 288-sample default capture.
Frame toneFrame(std::uint64_t seq)
{
    Frame f = makeIfFrame(seq, 1);
    for (std::size_t i = 0; i < f.ifCodes.size(); ++i)
        f.ifCodes[i] = static_cast<std::int16_t>(std::lround(
            kToneAmplitude * std::cos(2 * std::numbers::pi * kToneBin * static_cast<double>(i) / 288.0)));
    return f;
}

class ExportTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        path = dir.file("e.radrec");
        Recorder rec;
        SessionInfo s;
        s.idn = "IGEP,Lambda-SIM,0,test";
        ASSERT_TRUE(rec.create(path, s));
        ASSERT_TRUE(rec.addConfig(1, configJson(RadarConfig{}, 1), derivedJson(RadarConfig{})));
        ASSERT_TRUE(rec.addConfig(2, configJson(RadarConfig{}, 2), derivedJson(RadarConfig{})));
        for (std::uint64_t seq = 0; seq < 6; ++seq)
            frames.push_back(toneFrame(seq));
        for (std::uint64_t seq = 9; seq < 12; ++seq) // seq 6..8 missed
            frames.push_back(makeSpectrumFrame(seq, 2));
        for (const Frame &f : frames)
            ASSERT_TRUE(rec.writeFrame(f));
        ASSERT_TRUE(rec.addAnnotation({42, "note", "tone test", 3}));
        ASSERT_TRUE(rec.close());
        std::string error;
        ASSERT_TRUE(reader.open(path, error)) << error;
    }

    ScratchDir dir;
    std::string path;
    std::vector<Frame> frames;
    RecordingReader reader;
};

std::vector<hsize_t> dimsOf(hid_t file, const char *name)
{
    const hid_t d = H5Dopen2(file, name, H5P_DEFAULT);
    if (d < 0)
        return {};
    const hid_t space = H5Dget_space(d);
    std::vector<hsize_t> dims(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
    H5Sget_simple_extent_dims(space, dims.data(), nullptr);
    H5Sclose(space);
    H5Dclose(d);
    return dims;
}

template <typename T>
std::vector<T> readDataset(hid_t file, const char *name, hid_t memType, std::size_t n)
{
    std::vector<T> out(n);
    const hid_t d = H5Dopen2(file, name, H5P_DEFAULT);
    EXPECT_GE(d, 0) << name;
    EXPECT_GE(H5Dread(d, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), 0) << name;
    H5Dclose(d);
    return out;
}

std::string readStringAttribute(hid_t object, const char *name)
{
    const hid_t a = H5Aopen(object, name, H5P_DEFAULT);
    if (a < 0)
        return "<missing>";
    const hid_t type = H5Aget_type(a);
    std::string value(H5Tget_size(type), '\0');
    H5Aread(a, type, value.data());
    H5Tclose(type);
    H5Aclose(a);
    return value.c_str();
}

template <typename T>
T readAttribute(hid_t object, const char *name, hid_t memType)
{
    T value{};
    const hid_t a = H5Aopen(object, name, H5P_DEFAULT);
    EXPECT_GE(a, 0) << name;
    H5Aread(a, memType, &value);
    H5Aclose(a);
    return value;
}

std::string readFile(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

struct Npy {
    std::string descr, shape;
    std::size_t dataOffset = 0;
    std::string data;
};

Npy parseNpy(const std::string &bytes)
{
    Npy n;
    EXPECT_EQ(bytes.substr(0, 6), "\x93NUMPY");
    EXPECT_EQ(bytes[6], 1);
    const std::size_t length = static_cast<unsigned char>(bytes[8]) | (static_cast<unsigned char>(bytes[9]) << 8);
    n.dataOffset = 10 + length;
    EXPECT_EQ(n.dataOffset % 64, 0u);
    const std::string dict = bytes.substr(10, length);
    EXPECT_EQ(dict.back(), '\n');
    const auto field = [&](const std::string &key, char open, char close) {
        const auto at = dict.find("'" + key + "': ");
        EXPECT_NE(at, std::string::npos) << key;
        const auto start = dict.find(open, at + key.size() + 4);
        return dict.substr(start + 1, dict.find(close, start + 1) - start - 1);
    };
    n.descr = field("descr", '\'', '\'');
    n.shape = field("shape", '(', ')');
    EXPECT_NE(dict.find("'fortran_order': False"), std::string::npos);
    n.data = bytes.substr(n.dataOffset);
    return n;
}

std::vector<std::string> splitCsv(const std::string &line)
{
    std::vector<std::string> out;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ','))
        out.push_back(cell);
    if (!line.empty() && line.back() == ',')
        out.emplace_back();
    return out;
}

} // namespace

TEST_F(ExportTest, Hdf5HasOneRowPerFrameAndTheConfigurationAsAttributes)
{
    const std::string out = dir.file("e.h5");
    Hdf5Exporter exporter;
    std::string error;
    ASSERT_TRUE(exporter.run(reader, out, error)) << error;
    EXPECT_EQ(exporter.framesExported(), frames.size());
    const hid_t file = H5Fopen(out.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    EXPECT_EQ(dimsOf(file, "/if_288/payload"), (std::vector<hsize_t>{6, 288}));
    const auto codes = readDataset<std::int16_t>(file, "/if_288/payload", H5T_NATIVE_INT16, 6 * 288);
    for (std::size_t r = 0; r < 6; ++r)
        EXPECT_TRUE(std::equal(frames[r].ifCodes.begin(), frames[r].ifCodes.end(), codes.begin() + r * 288)) << r;
    EXPECT_EQ(readDataset<std::uint64_t>(file, "/if_288/seq", H5T_NATIVE_UINT64, 6),
              (std::vector<std::uint64_t>{0, 1, 2, 3, 4, 5}));
    EXPECT_EQ(readDataset<std::uint64_t>(file, "/if_288/t_ns", H5T_NATIVE_UINT64, 6)[5], frames[5].tNs);
    const auto pose = readDataset<float>(file, "/if_288/pose", H5T_NATIVE_FLOAT, 6 * 4);
    EXPECT_EQ(pose[4 * 5 + 0], frames[5].pose.x);
    EXPECT_EQ(pose[4 * 5 + 3], frames[5].pose.headingDeg);
    const auto angles = readDataset<float>(file, "/if_288/angles", H5T_NATIVE_FLOAT, 6 * 3);
    EXPECT_EQ(angles[3 * 2 + 0], frames[2].sweeperDeg);
    EXPECT_EQ(dimsOf(file, "/spectrum_145/payload"), (std::vector<hsize_t>{3, 145}));
    const auto db = readDataset<float>(file, "/spectrum_145/payload", H5T_NATIVE_FLOAT, 3 * 145);
    EXPECT_TRUE(std::equal(frames[8].spectrumDb.begin(), frames[8].spectrumDb.end(), db.begin() + 2 * 145));
    const auto spectrumPose = readDataset<float>(file, "/spectrum_145/pose", H5T_NATIVE_FLOAT, 3 * 4);
    EXPECT_TRUE(std::isnan(spectrumPose[0])); // unknown pose stays NaN
    EXPECT_EQ(readDataset<std::uint64_t>(file, "/gaps", H5T_NATIVE_UINT64, 2), (std::vector<std::uint64_t>{6, 8}));

    EXPECT_EQ(readStringAttribute(file, "idn"), "IGEP,Lambda-SIM,0,test");
    EXPECT_EQ(readAttribute<std::int64_t>(file, "format_version", H5T_NATIVE_INT64), kFormatVersion);
    const hid_t config = H5Gopen2(file, "/configs/config_1", H5P_DEFAULT);
    ASSERT_GE(config, 0);
    EXPECT_EQ(readAttribute<std::int64_t>(config, "samples", H5T_NATIVE_INT64), 288);
    EXPECT_EQ(readStringAttribute(config, "window"), "RECTANGULAR");
    EXPECT_EQ(readStringAttribute(config, "json"), configJson(RadarConfig{}, 1));
    H5Gclose(config);
    const hid_t derived = H5Gopen2(file, "/configs/config_1/derived", H5P_DEFAULT);
    EXPECT_DOUBLE_EQ(readAttribute<double>(derived, "bin_m", H5T_NATIVE_DOUBLE), derive(RadarConfig{}).binM);
    H5Gclose(derived);
    const hid_t shape = H5Gopen2(file, "/if_288", H5P_DEFAULT);
    EXPECT_EQ(readStringAttribute(shape, "kind"), "IF");
    EXPECT_EQ(readAttribute<std::int64_t>(shape, "divider", H5T_NATIVE_INT64), 8);
    H5Gclose(shape);
    // Variable-length annotation text.
    const hid_t text = H5Dopen2(file, "/annotations/text", H5P_DEFAULT);
    const hid_t type = H5Dget_type(text);
    char *value = nullptr;
    ASSERT_GE(H5Dread(text, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &value), 0);
    EXPECT_STREQ(value, "tone test");
    H5free_memory(value);
    H5Tclose(type);
    H5Dclose(text);
    H5Fclose(file);
    EXPECT_FALSE(std::filesystem::exists(out + ".part"));
}

TEST_F(ExportTest, NpyArraysHaveValidHeadersAndTheRawValues)
{
    const std::string out = dir.file("npy");
    NpyExporter exporter;
    std::string error;
    ASSERT_TRUE(exporter.run(reader, out, error)) << error;
    const Npy payload = parseNpy(readFile(out + "/if_288.npy"));
    EXPECT_EQ(payload.descr, "<i2");
    EXPECT_EQ(payload.shape, "6, 288");
    ASSERT_EQ(payload.data.size(), 6u * 288 * 2);
    std::vector<std::int16_t> codes(6 * 288);
    std::memcpy(codes.data(), payload.data.data(), payload.data.size());
    EXPECT_TRUE(std::equal(frames[3].ifCodes.begin(), frames[3].ifCodes.end(), codes.begin() + 3 * 288));
    const Npy seq = parseNpy(readFile(out + "/spectrum_145_seq.npy"));
    EXPECT_EQ(seq.descr, "<u8");
    EXPECT_EQ(seq.shape, "3,");
    std::array<std::uint64_t, 3> seqs{};
    std::memcpy(seqs.data(), seq.data.data(), 24);
    EXPECT_EQ(seqs, (std::array<std::uint64_t, 3>{9, 10, 11}));
    const Npy gaps = parseNpy(readFile(out + "/gaps.npy"));
    EXPECT_EQ(gaps.shape, "1, 2");
    const Npy pose = parseNpy(readFile(out + "/if_288_pose.npy"));
    EXPECT_EQ(pose.descr, "<f4");
    EXPECT_EQ(pose.shape, "6, 4");
    const auto configs = nlohmann::json::parse(readFile(out + "/configs.json"));
    EXPECT_EQ(configs["1"]["config"]["samples"], 288);
    EXPECT_EQ(nlohmann::json::parse(readFile(out + "/session.json"))["frames"], frames.size());
    for (const auto &entry : std::filesystem::directory_iterator(out))
        EXPECT_NE(entry.path().extension(), ".part") << entry.path();
}

TEST(NpyWriterHeader, MatchesNumpysLayoutForEveryRank)
{
    for (const auto &shape : {std::vector<std::uint64_t>{7}, {3, 288}, {2, 3, 4}, {0, 2}}) {
        const std::string h = NpyWriter::header("<f4", shape);
        EXPECT_EQ(h.size() % 64, 0u);
        EXPECT_EQ(static_cast<std::size_t>(static_cast<unsigned char>(h[8]) | (static_cast<unsigned char>(h[9]) << 8)),
                  h.size() - 10);
    }
    EXPECT_NE(NpyWriter::header("<i2", {7}).find("'shape': (7,), }"), std::string::npos);
    EXPECT_NE(NpyWriter::header("<i2", {2, 3, 4}).find("'shape': (2, 3, 4), }"), std::string::npos);
}

TEST_F(ExportTest, CsvRangeProfilesPeakAtTheToneBinWithItsLevel)
{
    const std::string out = dir.file("e.csv");
    CsvExporter exporter;
    std::string error;
    ASSERT_TRUE(exporter.run(reader, out, error)) << error;
    std::ifstream in(out);
    std::string line;
    ASSERT_TRUE(std::getline(in, line));
    const auto header = splitCsv(line);
    const std::size_t bins = static_cast<std::size_t>(derive(RadarConfig{}).binCount);
    ASSERT_EQ(header.size(), 12 + bins);
    EXPECT_EQ(header[0], "seq");
    EXPECT_EQ(header[11], "bin_m");
    EXPECT_EQ(header[12], "db_0");
    std::vector<std::vector<std::string>> rows;
    while (std::getline(in, line))
        rows.push_back(splitCsv(line));
    ASSERT_EQ(rows.size(), frames.size());
    const double expectedDb = 20.0 * std::log10(kToneAmplitude / 2048.0);
    for (std::size_t r = 0; r < 6; ++r) {
        ASSERT_EQ(rows[r].size(), header.size());
        EXPECT_EQ(rows[r][0], std::to_string(r));
        EXPECT_EQ(rows[r][2], "IF");
        EXPECT_NEAR(std::stod(rows[r][11]), derive(RadarConfig{}).binM, 1e-12);
        std::size_t peak = 0;
        for (std::size_t b = 1; b < bins; ++b)
            if (std::stod(rows[r][12 + b]) > std::stod(rows[r][12 + peak]))
                peak = b;
        EXPECT_EQ(peak, static_cast<std::size_t>(kToneBin));
        EXPECT_NEAR(std::stod(rows[r][12 + peak]), expectedDb, 0.1);
    }
    // Spectrum frames are written as recorded; their unknown pose is an empty field.
    EXPECT_EQ(rows[7][2], "SPECTRUM");
    EXPECT_EQ(rows[7][4], "");
    EXPECT_FLOAT_EQ(std::stof(rows[7][12 + 10]), frames[7].spectrumDb[10]);
}

namespace {

struct CommandResult {
    int exitCode = -1;
    std::string output;
};

CommandResult runExport(const std::string &args)
{
    const std::string command = std::string(RADAR_BINARY_DIR) + "/bin/radar-export " + args + " 2>&1";
    CommandResult r;
    FILE *pipe = ::popen(command.c_str(), "r");
    if (!pipe)
        return r;
    char buffer[4096];
    std::size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0)
        r.output.append(buffer, n);
    const int status = ::pclose(pipe);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

int lineCount(const std::string &s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

} // namespace

TEST_F(ExportTest, CommandLineExitCodesAndMessages)
{
    EXPECT_EQ(runExport("--help").exitCode, 0);
    const CommandResult version = runExport("--version");
    EXPECT_EQ(version.exitCode, 0);
    EXPECT_NE(version.output.find("radar-export "), std::string::npos);
    const CommandResult noArgs = runExport("");
    EXPECT_EQ(noArgs.exitCode, 2);
    EXPECT_EQ(lineCount(noArgs.output), 1) << noArgs.output;
    const CommandResult badFormat = runExport("--recording " + path + " --format mat --out " + dir.file("x"));
    EXPECT_EQ(badFormat.exitCode, 2);
    EXPECT_NE(badFormat.output.find("allowed: hdf5, csv, npy"), std::string::npos) << badFormat.output;
    EXPECT_EQ(runExport("--frobnicate").exitCode, 2);
    std::ofstream(dir.file("junk.radrec")) << "hello";
    const CommandResult junk = runExport("--recording " + dir.file("junk.radrec") + " --format csv --out " + dir.file("j.csv"));
    EXPECT_EQ(junk.exitCode, 1);
    EXPECT_EQ(lineCount(junk.output), 1) << junk.output;
    EXPECT_NE(junk.output.find("not a recording"), std::string::npos) << junk.output;
    EXPECT_FALSE(std::filesystem::exists(dir.file("j.csv")));
    const CommandResult ok = runExport("--recording " + path + " --format hdf5 --out " + dir.file("ok.h5"));
    EXPECT_EQ(ok.exitCode, 0) << ok.output;
    EXPECT_NE(ok.output.find("exported 9 frames"), std::string::npos) << ok.output;
    EXPECT_TRUE(std::filesystem::exists(dir.file("ok.h5")));
}

// An old recording exports as well as a new one: the version-1 fixture (16-sample IF frames).
TEST(ExportOldVersion, VersionOneFixtureExportsToEveryFormat)
{
    ScratchDir dir;
    const std::string path = dir.file("v1.radrec");
    std::filesystem::copy_file(std::string(RADAR_SOURCE_DIR) + "/tests/recording/fixtures/recording-v1.radrec", path);
    RecordingReader reader;
    std::string error;
    ASSERT_TRUE(reader.open(path, error)) << error;
    CsvExporter csv;
    ASSERT_TRUE(csv.run(reader, dir.file("v1.csv"), error)) << error;
    EXPECT_EQ(csv.framesExported(), 3u);
    NpyExporter npy;
    ASSERT_TRUE(npy.run(reader, dir.file("v1npy"), error)) << error;
    EXPECT_EQ(parseNpy(readFile(dir.file("v1npy/if_16.npy"))).shape, "3, 16");
    Hdf5Exporter h5;
    ASSERT_TRUE(h5.run(reader, dir.file("v1.h5"), error)) << error;
    const hid_t file = H5Fopen(dir.file("v1.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    EXPECT_EQ(readDataset<std::uint64_t>(file, "/if_16/seq", H5T_NATIVE_UINT64, 3),
              (std::vector<std::uint64_t>{100, 101, 103}));
    EXPECT_EQ(readAttribute<std::int64_t>(file, "format_version", H5T_NATIVE_INT64), 1);
    H5Fclose(file);
}

// An unknown device angle (NaN on the frame, NULL in the file) is NaN in HDF5 and NumPy and an
// empty field in CSV, like an unknown pose; the known angles beside it are untouched.
TEST(ExportUnknownValues, UnknownAnglesAreNaNOrEmptyInEveryFormat)
{
    ScratchDir dir;
    const std::string path = dir.file("nan.radrec");
    Recorder rec;
    ASSERT_TRUE(rec.create(path, SessionInfo{}));
    ASSERT_TRUE(rec.addConfig(1, configJson(RadarConfig{}, 1), derivedJson(RadarConfig{})));
    Frame known = makeIfFrame(0);
    Frame unknown = makeIfFrame(1);
    unknown.sweeperDeg = std::numeric_limits<float>::quiet_NaN();
    unknown.tiltDeg = std::numeric_limits<float>::quiet_NaN();
    ASSERT_TRUE(rec.writeFrame(known)) << rec.lastError();
    ASSERT_TRUE(rec.writeFrame(unknown)) << rec.lastError();
    ASSERT_TRUE(rec.close()) << rec.error();
    RecordingReader reader;
    std::string error;
    ASSERT_TRUE(reader.open(path, error)) << error;

    Hdf5Exporter h5;
    ASSERT_TRUE(h5.run(reader, dir.file("nan.h5"), error)) << error;
    const hid_t file = H5Fopen(dir.file("nan.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    const auto angles = readDataset<float>(file, "/if_288/angles", H5T_NATIVE_FLOAT, 2 * 3);
    H5Fclose(file);
    EXPECT_EQ(angles[0], known.sweeperDeg);
    EXPECT_TRUE(std::isnan(angles[3]));
    EXPECT_EQ(angles[4], unknown.panDeg);
    EXPECT_TRUE(std::isnan(angles[5]));

    NpyExporter npy;
    ASSERT_TRUE(npy.run(reader, dir.file("npy"), error)) << error;
    const Npy npyAngles = parseNpy(readFile(dir.file("npy/if_288_angles.npy")));
    EXPECT_EQ(npyAngles.shape, "2, 3");
    ASSERT_EQ(npyAngles.data.size(), 6u * 4);
    std::array<float, 6> values{};
    std::memcpy(values.data(), npyAngles.data.data(), npyAngles.data.size());
    EXPECT_EQ(values[2], known.tiltDeg);
    EXPECT_TRUE(std::isnan(values[3]));
    EXPECT_EQ(values[4], unknown.panDeg);

    CsvExporter csv;
    ASSERT_TRUE(csv.run(reader, dir.file("nan.csv"), error)) << error;
    std::ifstream in(dir.file("nan.csv"));
    std::string line;
    std::vector<std::vector<std::string>> rows;
    while (std::getline(in, line))
        rows.push_back(splitCsv(line));
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[0][8], "sweeper_deg");
    EXPECT_EQ(rows[2][8], "");   // sweeper unknown
    EXPECT_FLOAT_EQ(std::stof(rows[2][9]), unknown.panDeg);
    EXPECT_EQ(rows[2][10], "");  // tilt unknown
    EXPECT_FLOAT_EQ(std::stof(rows[1][8]), known.sweeperDeg);
}
