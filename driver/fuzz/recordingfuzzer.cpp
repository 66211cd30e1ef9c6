// libFuzzer target: damaged recordings. The input either mutates a small valid recording (made
// once with the Recorder: IF and spectrum frames, two configurations, gaps, poses, unknown
// angles, annotations) at the offsets it names, or is the file itself. Whatever the file holds,
// the reader opens it or refuses it with a reason, every frame reads or is reported damaged, and
// replaying it ends or keeps going: never a crash, a hang or an unbounded allocation.
//
// Input, by byte 0: bit 0 set: bytes 1.. are the whole file. 0: bytes 1.. are mutations of
// 4 bytes each: offset (uint16 little-endian, modulo the file size), operation (0 set, 1 xor,
// 2 truncate the file here, 3 add), value. 2: bytes 1.. are SQL run on the valid recording (what
// another tool could write into a sound SQLite file: wrong types, odd values, dropped tables),
// fenced in: no ATTACH, no PRAGMA, 1 MB values, a bounded number of steps.

#include "configjson.h"
#include "manualclock.h"
#include "recorder.h"
#include "recordingreader.h"
#include "replaysource.h"

#include <nlohmann/json.hpp>
#include <sqlite3.h>

#include <cctype>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path &workDir()
{
    static const fs::path dir = [] {
        fs::path d = fs::temp_directory_path() / ("radar-recording-fuzz-" + std::to_string(::getpid()));
        fs::remove_all(d);
        fs::create_directories(d);
        return d;
    }();
    return dir;
}

void removeRecording(const fs::path &path)
{
    std::error_code ec;
    for (const char *suffix : {"", "-wal", "-shm", "-journal"})
        fs::remove(path.string() + suffix, ec);
}

std::vector<std::uint8_t> readAll(const fs::path &path)
{
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

radar::Frame frameOf(std::uint64_t seq, bool spectrum)
{
    radar::Frame f;
    f.seq = seq;
    f.tNs = 1'700'000'000'000'000'000ULL + seq * 4'000'000ULL;
    f.kind = spectrum ? radar::FrameKind::Spectrum : radar::FrameKind::If;
    f.configId = spectrum ? 2 : 1;
    f.sweeperDeg = seq == 3 ? std::numeric_limits<float>::quiet_NaN() : static_cast<float>(seq);
    f.pose = {static_cast<float>(seq) * 0.1f, 1.0f, 0.5f, 90.0f};
    if (seq == 4)
        f.pose = {};
    if (spectrum)
        f.spectrumDb.assign(9, -40.0f + static_cast<float>(seq));
    else
        for (int i = 0; i < 16; ++i)
            f.ifCodes.push_back(static_cast<std::int16_t>((seq * 131 + static_cast<std::uint64_t>(i) * 17) % 4096) - 2048);
    return f;
}

std::string configText(int samples, std::uint32_t id)
{
    radar::RadarConfig c;
    c.adc.samples = samples;
    return radar::toJson(c, id).dump();
}

// The valid recording every mutation starts from, kept small so offsets reach all of it.
const std::vector<std::uint8_t> &templateRecording()
{
    static const std::vector<std::uint8_t> bytes = [] {
        const fs::path path = workDir() / "template.radrec";
        removeRecording(path);
        radar::recording::Recorder rec;
        radar::recording::SessionInfo session;
        session.idn = "IGEP,Lambda-SIM,0,fuzz";
        session.sceneJson = R"({"name":"fuzz"})";
        radar::recording::RecorderOptions options;
        options.backgroundCommit = false;
        options.fullSync = false;
        if (!rec.create(path.string(), session, options) ||
            !rec.addConfig(1, configText(16, 1), radar::toJson(radar::derive(radar::RadarConfig{})).dump()) ||
            !rec.addConfig(2, configText(32, 2), "{}")) {
            std::fprintf(stderr, "recording_fuzzer: cannot make the template: %s\n", rec.lastError().c_str());
            std::abort();
        }
        for (std::uint64_t seq : {0, 1, 2, 3, 4, 6, 7, 9})
            rec.writeFrame(frameOf(seq, seq >= 7));
        rec.addAnnotation({1, "note", "fuzz", 2});
        rec.addGap(10, 12, 5);
        rec.addPose({7, 1, 2, 3, 4, "localisation"});
        rec.addDeviceAngle({8, "stage", 0.5});
        if (!rec.close()) {
            std::fprintf(stderr, "recording_fuzzer: cannot close the template: %s\n", rec.error().c_str());
            std::abort();
        }
        std::vector<std::uint8_t> data = readAll(path);
        removeRecording(path);
        return data;
    }();
    return bytes;
}

std::vector<std::uint8_t> fileFromInput(const std::uint8_t *data, std::size_t size)
{
    if (size > 0 && (data[0] & 1))
        return {data + 1, data + size};
    std::vector<std::uint8_t> file = templateRecording();
    for (std::size_t i = 1; i + 4 <= size && !file.empty(); i += 4) {
        const std::size_t at = (static_cast<std::size_t>(data[i]) | static_cast<std::size_t>(data[i + 1]) << 8) % file.size();
        const std::uint8_t value = data[i + 3];
        switch (data[i + 2] & 3) {
        case 0: file[at] = value; break;
        case 1: file[at] ^= value; break;
        case 2: file.resize(at); break;
        default: file[at] = static_cast<std::uint8_t>(file[at] + value); break;
        }
    }
    return file;
}

int denyEscapes(void *, int action, const char *, const char *, const char *, const char *)
{
    return action == SQLITE_ATTACH || action == SQLITE_DETACH || action == SQLITE_PRAGMA ? SQLITE_DENY : SQLITE_OK;
}

void applySql(const fs::path &path, const std::uint8_t *sql, std::size_t size)
{
    sqlite3 *db = nullptr;
    if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr) == SQLITE_OK) {
        sqlite3_limit(db, SQLITE_LIMIT_LENGTH, 1 << 20);
        sqlite3_set_authorizer(db, denyEscapes, nullptr);
        int steps = 0;
        sqlite3_progress_handler(db, 1000, [](void *n) { return ++*static_cast<int *>(n) > 2000 ? 1 : 0; }, &steps);
        const std::string text(reinterpret_cast<const char *>(sql), size);
        std::string lower = text;
        for (char &c : lower)
            c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        // VACUUM INTO writes a file wherever it is told: the one statement kept out by name.
        if (lower.find("vacuum") == std::string::npos)
            sqlite3_exec(db, text.c_str(), nullptr, nullptr, nullptr);
        sqlite3_set_authorizer(db, nullptr, nullptr);
        sqlite3_exec(db, "PRAGMA wal_checkpoint(TRUNCATE)", nullptr, nullptr, nullptr);
    }
    sqlite3_close_v2(db);
}

// Everything a program does with a recording: the reader's every call, the exporters' walk
// (shapes, cursor, configurations), and a replay that loops.
void exercise(const std::string &path)
{
    using namespace radar::recording;
    RecordingReader reader;
    std::string error;
    if (!reader.open(path, error)) {
        if (error.empty())
            std::abort(); // a refusal always says why
        return;
    }
    for (const ConfigRecord &c : reader.configs()) {
        radar::RadarConfig config;
        radar::fromJsonText(c.json, radar::RadarConfig{}, config, "JSON");
        reader.config(c.configId);
    }
    std::vector<RecordingReader::Shape> shapes;
    reader.shapes(shapes, error);
    std::vector<GapRecord> gaps;
    std::vector<PoseRecord> poses;
    std::vector<DeviceAngleRecord> angles;
    std::vector<AnnotationRecord> notes;
    reader.gaps(gaps, error);
    reader.poses(poses, error);
    reader.deviceAngles(angles, error);
    reader.annotations(notes, error);
    radar::Frame frame;
    FrameCursor cursor = reader.cursor();
    for (int i = 0; i < 64 && cursor.next(frame, error); ++i) {
    }
    const std::uint64_t n = reader.frameCount();
    for (std::uint64_t index : {std::uint64_t{0}, n / 2, n - 1, n})
        reader.readFrame(index, frame, error);
    reader.readFrameBySeq(3, frame, error);
    reader.readFrameAtTime(reader.firstTimeNs(), frame, error);
    reader.indexOfSeq(5);
    reader.indexAtTime(reader.lastTimeNs());
    reader.refresh(error);
    reader.verify();
    reader.close();

    ManualClock clock;
    ReplaySource replay(&clock);
    if (!replay.open(path, error))
        return;
    replay.setLoop(true);
    replay.setMonotonic(true);
    for (int i = 0; i < 40; ++i) {
        // No recorded time may hold the next frame back longer than ReplaySource::kMaxStepNs.
        if (replay.waitFrame(frame, 2 * ReplaySource::kMaxStepNs)) {
            replay.config(frame.configId);
        } else if (replay.atEnd()) {
            break;
        } else {
            std::fprintf(stderr, "recording_fuzzer: the replay stalled at frame %llu\n",
                         static_cast<unsigned long long>(replay.position()));
            std::abort();
        }
    }
    replay.seekIndex(0);
    replay.seekTime(0);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const bool sqlMode = size > 0 && (data[0] & 3) == 2;
    const std::vector<std::uint8_t> file = sqlMode ? templateRecording() : fileFromInput(data, size);
    const fs::path path = workDir() / "input.radrec";
    removeRecording(path);
    {
        std::ofstream out(path, std::ios::binary);
        out.write(reinterpret_cast<const char *>(file.data()), static_cast<std::streamsize>(file.size()));
    }
    if (sqlMode)
        applySql(path, data + 1, size - 1);
    exercise(path.string());
    removeRecording(path);
    return 0;
}
