// Recording throughput (issue 5): frames/s the Recorder sustains writing 288-sample IF frames
// (goal >= 20,000) and the replay read rate (goal >= 100,000 frames/s). Every figure comes
// with a baseline measured in the same run on the same disk:
//   - writing: a bare SQLite loop inserting (seq, payload) rows in one transaction per batch,
//     and a memcpy of the same payloads (the cost floor of touching the bytes);
//   - reading: a bare SQLite SELECT stepping over the same rows.
// Counters: frames_per_s, baseline_frames_per_s and ratio (ours / baseline).

#include "framecursor.h"
#include "manualclock.h"
#include "recorder.h"
#include "recordingreader.h"
#include "replaysource.h"

#include "configjson.h"
#include "derivedparams.h"

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>
#include <sqlite3.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <unistd.h>

namespace {

using namespace radar;
using namespace radar::recording;
using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

constexpr std::size_t kSamples = 288;
constexpr std::uint64_t kFrames = 20000;

fs::path benchDir()
{
    // Next to the build (a real disk), not /dev/shm: the figure must include the file system.
    const fs::path dir = fs::temp_directory_path() / ("radar-recording-bench-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir;
}

Frame frameOf(std::uint64_t seq)
{
    Frame f;
    f.seq = seq;
    f.tNs = 1'700'000'000'000'000'000ULL + seq * 4'000'000ULL;
    f.configId = 1;
    f.pose = {1.0f, 2.0f, 0.3f, 90.0f};
    f.ifCodes.resize(kSamples);
    for (std::size_t i = 0; i < kSamples; ++i)
        f.ifCodes[i] = static_cast<std::int16_t>((seq * 7 + i * 13) % 4096) - 2048;
    return f;
}

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

double recordFrames(const std::string &path, const std::vector<Frame> &frames)
{
    fs::remove(path);
    Recorder rec;
    rec.create(path, SessionInfo{});
    const RadarConfig config;
    rec.addConfig(1, toJson(config, 1).dump(), toJson(derive(config)).dump());
    const auto t0 = Clock::now();
    for (const Frame &f : frames)
        rec.writeFrame(f);
    rec.commit();
    const auto t1 = Clock::now();
    rec.close();
    return seconds(t0, t1);
}

// The least a SQLite recorder can do: same journal and sync settings, one row per frame with
// its payload, a transaction per 4096 rows, no indexes, no side tables.
double bareSqliteInsert(const std::string &path, const std::vector<Frame> &frames)
{
    fs::remove(path);
    sqlite3 *db = nullptr;
    sqlite3_open(path.c_str(), &db);
    sqlite3_exec(db, "PRAGMA journal_mode=WAL; PRAGMA synchronous=FULL; CREATE TABLE f(seq INTEGER, payload BLOB)",
                 nullptr, nullptr, nullptr);
    sqlite3_stmt *st = nullptr;
    sqlite3_prepare_v2(db, "INSERT INTO f VALUES (?1, ?2)", -1, &st, nullptr);
    const auto t0 = Clock::now();
    sqlite3_exec(db, "BEGIN", nullptr, nullptr, nullptr);
    std::size_t n = 0;
    for (const Frame &f : frames) {
        sqlite3_bind_int64(st, 1, static_cast<sqlite3_int64>(f.seq));
        sqlite3_bind_blob(st, 2, f.ifCodes.data(), static_cast<int>(f.ifCodes.size() * 2), SQLITE_STATIC);
        sqlite3_step(st);
        sqlite3_reset(st);
        if (++n % 4096 == 0)
            sqlite3_exec(db, "COMMIT; BEGIN", nullptr, nullptr, nullptr);
    }
    sqlite3_exec(db, "COMMIT", nullptr, nullptr, nullptr);
    const auto t1 = Clock::now();
    sqlite3_finalize(st);
    sqlite3_close(db);
    return seconds(t0, t1);
}

double bareSqliteRead(const std::string &path, std::uint64_t &checksum)
{
    sqlite3 *db = nullptr;
    sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
    sqlite3_stmt *st = nullptr;
    sqlite3_prepare_v2(db, "SELECT seq, payload FROM f", -1, &st, nullptr);
    std::vector<std::int16_t> codes(kSamples);
    const auto t0 = Clock::now();
    while (sqlite3_step(st) == SQLITE_ROW) {
        std::memcpy(codes.data(), sqlite3_column_blob(st, 1), static_cast<std::size_t>(sqlite3_column_bytes(st, 1)));
        checksum += static_cast<std::uint64_t>(sqlite3_column_int64(st, 0)) + static_cast<std::uint16_t>(codes[5]);
    }
    const auto t1 = Clock::now();
    sqlite3_finalize(st);
    sqlite3_close(db);
    return seconds(t0, t1);
}

void report(benchmark::State &state, double ours, double baseline, std::uint64_t frames)
{
    state.counters["frames_per_s"] = static_cast<double>(frames) / ours;
    state.counters["baseline_frames_per_s"] = static_cast<double>(frames) / baseline;
    state.counters["ratio"] = baseline / ours; // ours relative to the baseline's rate
}

std::vector<Frame> makeFrames()
{
    std::vector<Frame> frames;
    frames.reserve(kFrames);
    for (std::uint64_t s = 0; s < kFrames; ++s)
        frames.push_back(frameOf(s));
    return frames;
}

void BM_RecorderWriteIf288(benchmark::State &state)
{
    const auto frames = makeFrames();
    const fs::path dir = benchDir();
    double ours = 0, baseline = 0;
    for (auto _ : state) {
        const double t = recordFrames((dir / "rec.radrec").string(), frames);
        baseline += bareSqliteInsert((dir / "bare.db").string(), frames);
        ours += t;
        state.SetIterationTime(t);
    }
    report(state, ours, baseline, kFrames * static_cast<std::uint64_t>(state.iterations()));
    fs::remove_all(dir);
}
BENCHMARK(BM_RecorderWriteIf288)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_MemcpyBaselineIf288(benchmark::State &state)
{
    const auto frames = makeFrames();
    std::vector<std::uint8_t> sink(kSamples * 2 * 1024);
    std::size_t at = 0;
    for (auto _ : state) {
        for (const Frame &f : frames) {
            std::memcpy(sink.data() + at, f.ifCodes.data(), kSamples * 2);
            at = (at + kSamples * 2) % sink.size();
        }
        benchmark::DoNotOptimize(sink.data());
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(kFrames) * state.iterations());
}
BENCHMARK(BM_MemcpyBaselineIf288)->Unit(benchmark::kMillisecond);

struct ReadFixture {
    fs::path dir = benchDir();
    std::string recording = (dir / "rec.radrec").string();
    std::string bare = (dir / "bare.db").string();
    ReadFixture()
    {
        const auto frames = makeFrames();
        recordFrames(recording, frames);
        bareSqliteInsert(bare, frames);
    }
    ~ReadFixture() { fs::remove_all(dir); }
};

void BM_ReaderCursorIf288(benchmark::State &state)
{
    ReadFixture fx;
    RecordingReader reader;
    std::string error;
    reader.open(fx.recording, error);
    double ours = 0, baseline = 0;
    std::uint64_t checksum = 0;
    for (auto _ : state) {
        FrameCursor cursor = reader.cursor();
        Frame f;
        const auto t0 = Clock::now();
        while (cursor.next(f, error))
            checksum += f.seq + static_cast<std::uint16_t>(f.ifCodes[5]);
        const double t = seconds(t0, Clock::now());
        ours += t;
        baseline += bareSqliteRead(fx.bare, checksum);
        state.SetIterationTime(t);
    }
    benchmark::DoNotOptimize(checksum);
    report(state, ours, baseline, kFrames * static_cast<std::uint64_t>(state.iterations()));
}
BENCHMARK(BM_ReaderCursorIf288)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(5);

// Replay as fast as possible: what lambda-radard --backend replay or an export pass gets.
void BM_ReplayAsFastAsPossibleIf288(benchmark::State &state)
{
    ReadFixture fx;
    ManualClock clock;
    double ours = 0, baseline = 0;
    std::uint64_t checksum = 0;
    for (auto _ : state) {
        ReplaySource source(&clock);
        std::string error;
        source.open(fx.recording, error);
        source.setAsFastAsPossible(true);
        Frame f;
        const auto t0 = Clock::now();
        while (source.poll(f))
            checksum += f.seq;
        const double t = seconds(t0, Clock::now());
        ours += t;
        baseline += bareSqliteRead(fx.bare, checksum);
        state.SetIterationTime(t);
    }
    benchmark::DoNotOptimize(checksum);
    report(state, ours, baseline, kFrames * static_cast<std::uint64_t>(state.iterations()));
}
BENCHMARK(BM_ReplayAsFastAsPossibleIf288)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(5);

// Random access by index (the GUI's scrubbing); baseline: the sequential bare read.
void BM_ReaderRandomIndexIf288(benchmark::State &state)
{
    ReadFixture fx;
    RecordingReader reader;
    std::string error;
    reader.open(fx.recording, error);
    double ours = 0, baseline = 0;
    std::uint64_t checksum = 0, x = 12345;
    for (auto _ : state) {
        Frame f;
        const auto t0 = Clock::now();
        for (std::uint64_t i = 0; i < kFrames; ++i) {
            x = x * 6364136223846793005ULL + 1442695040888963407ULL;
            reader.readFrame((x >> 33) % kFrames, f, error);
            checksum += f.seq;
        }
        const double t = seconds(t0, Clock::now());
        ours += t;
        baseline += bareSqliteRead(fx.bare, checksum);
        state.SetIterationTime(t);
    }
    benchmark::DoNotOptimize(checksum);
    report(state, ours, baseline, kFrames * static_cast<std::uint64_t>(state.iterations()));
}
BENCHMARK(BM_ReaderRandomIndexIf288)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);

} // namespace
