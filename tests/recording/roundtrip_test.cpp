// Record -> read: every frame, configuration and side table comes back identical, the frames
// and configs tables have the columns cli.md promises, and bad input is refused without harm.

#include "recordingtestutil.h"

#include "framecodec.h"
#include "recorder.h"
#include "recordingreader.h"
#include "recordingschema.h"

#include <sqlite3.h>

#include <chrono>
#include <thread>

using namespace radar;
using namespace radar::recording;
using namespace radar::recording::test;

namespace {

RadarConfig otherConfig()
{
    RadarConfig c;
    c.adc.samples = 256;
    c.processing.window = WindowKind::Hann;
    return c;
}

SessionInfo testSession()
{
    SessionInfo s;
    s.idn = "IGEP,Lambda-SIM,0,0.1.0";
    s.source = "tcp://127.0.0.1:5025";
    s.sceneJson = R"({"format":"radar-scene/1","name":"lab"})";
    return s;
}

struct Recorded {
    std::vector<Frame> frames;
};

// Writes IF frames 10..19 (config 1), skips 20..22, spectrum frames 23..27 (config 2).
Recorded recordSample(const std::string &path)
{
    Recorded r;
    Recorder rec;
    EXPECT_TRUE(rec.create(path, testSession())) << rec.lastError();
    EXPECT_TRUE(rec.addConfig(1, configJson(RadarConfig{}, 1), derivedJson(RadarConfig{})));
    EXPECT_TRUE(rec.addConfig(2, configJson(otherConfig(), 2), derivedJson(otherConfig())));
    for (std::uint64_t seq = 10; seq < 20; ++seq)
        r.frames.push_back(makeIfFrame(seq, 1));
    for (std::uint64_t seq = 23; seq < 28; ++seq)
        r.frames.push_back(makeSpectrumFrame(seq, 2));
    for (const Frame &f : r.frames)
        EXPECT_TRUE(rec.writeFrame(f)) << rec.lastError();
    EXPECT_TRUE(rec.addAnnotation({123, "wizard_step", "materials: place the brick sample", 15}));
    EXPECT_TRUE(rec.addAnnotation({124, "note", "door opened", -1}));
    EXPECT_TRUE(rec.addPose({125, 1.0, 2.0, 0.5, 45.0, "localisation"}));
    EXPECT_TRUE(rec.addDeviceAngle({126, "stage", 0.25}));
    EXPECT_EQ(rec.framesWritten(), r.frames.size());
    EXPECT_EQ(rec.framesMissed(), 3u);
    EXPECT_EQ(rec.gapCount(), 1u);
    EXPECT_TRUE(rec.close()) << rec.error();
    EXPECT_EQ(rec.framesCommitted(), r.frames.size());
    return r;
}

} // namespace

TEST(RecordingRoundTrip, FramesComeBackIdenticalByIndexSeqTimeAndCursor)
{
    ScratchDir dir;
    const std::string path = dir.file("a.radrec");
    const Recorded r = recordSample(path);

    RecordingReader reader;
    std::string error;
    ASSERT_TRUE(reader.open(path, error)) << error;
    ASSERT_EQ(reader.frameCount(), r.frames.size());
    EXPECT_EQ(reader.firstTimeNs(), r.frames.front().tNs);
    EXPECT_EQ(reader.lastTimeNs(), r.frames.back().tNs);
    for (std::size_t i = 0; i < r.frames.size(); ++i) {
        Frame f;
        ASSERT_TRUE(reader.readFrame(i, f, error)) << error;
        expectSameFrame(f, r.frames[i]);
        Frame bySeq;
        ASSERT_TRUE(reader.readFrameBySeq(r.frames[i].seq, bySeq, error)) << error;
        expectSameFrame(bySeq, r.frames[i]);
        EXPECT_EQ(reader.indexAtTime(r.frames[i].tNs), i);
        Frame atTime;
        ASSERT_TRUE(reader.readFrameAtTime(r.frames[i].tNs - 1, atTime, error)) << error;
        EXPECT_EQ(atTime.seq, r.frames[i].seq);
        EXPECT_EQ(reader.indexOfSeq(r.frames[i].seq), i);
    }
    // Seq 21 was missed: the first frame at or after it is seq 23, index 10.
    EXPECT_EQ(reader.indexOfSeq(21), 10u);
    EXPECT_FALSE(reader.indexOfSeq(28).has_value());
    Frame f;
    EXPECT_FALSE(reader.readFrameBySeq(21, f, error));
    EXPECT_NE(error.find("seq 21"), std::string::npos) << error;
    EXPECT_FALSE(reader.readFrameAtTime(r.frames.back().tNs + 1, f, error));
    EXPECT_NE(error.find("no frame at or after"), std::string::npos) << error;
    EXPECT_FALSE(reader.readFrame(r.frames.size(), f, error));
    EXPECT_NE(error.find("outside the recording"), std::string::npos) << error;

    FrameCursor cursor = reader.cursor(3);
    std::size_t i = 3;
    while (cursor.next(f, error))
        expectSameFrame(f, r.frames[i++]);
    EXPECT_TRUE(error.empty()) << error;
    EXPECT_EQ(i, r.frames.size());
}

TEST(RecordingRoundTrip, SessionConfigsAndSideTablesComeBack)
{
    ScratchDir dir;
    const std::string path = dir.file("a.radrec");
    recordSample(path);
    RecordingReader reader;
    std::string error;
    ASSERT_TRUE(reader.open(path, error)) << error;
    const SessionInfo &s = reader.session();
    EXPECT_EQ(s.formatVersion, kFormatVersion);
    EXPECT_EQ(s.idn, testSession().idn);
    EXPECT_EQ(s.source, testSession().source);
    EXPECT_EQ(s.sceneJson, testSession().sceneJson);
    EXPECT_FALSE(s.softwareVersion.empty());
    EXPECT_GT(s.startNs, 0u);
    EXPECT_EQ(s.startUtc.size(), 24u) << s.startUtc;

    ASSERT_EQ(reader.configs().size(), 2u);
    ASSERT_NE(reader.config(2), nullptr);
    EXPECT_EQ(reader.config(2)->json, configJson(otherConfig(), 2));
    EXPECT_EQ(reader.config(2)->derivedJson, derivedJson(otherConfig()));
    // The stored JSON is core's and turns back into the same configuration.
    RadarConfig back;
    EXPECT_TRUE(fromJson(nlohmann::json::parse(reader.config(2)->json), RadarConfig{}, back).empty());
    EXPECT_EQ(back, otherConfig());
    EXPECT_EQ(reader.config(3), nullptr);

    std::vector<GapRecord> gaps;
    ASSERT_TRUE(reader.gaps(gaps, error)) << error;
    ASSERT_EQ(gaps.size(), 1u);
    EXPECT_EQ(gaps[0].firstSeq, 20u);
    EXPECT_EQ(gaps[0].lastSeq, 22u);

    std::vector<AnnotationRecord> notes;
    ASSERT_TRUE(reader.annotations(notes, error)) << error;
    ASSERT_EQ(notes.size(), 2u);
    EXPECT_EQ(notes[0].kind, "wizard_step");
    EXPECT_EQ(notes[0].seq, 15);
    EXPECT_EQ(notes[1].text, "door opened");
    EXPECT_EQ(notes[1].seq, -1);
    EXPECT_EQ(notes[1].tNs, 124u);

    // Poses: one per pose change on IF frames (x changes every frame), none for the spectrum
    // frames' unknown pose, plus the explicit one.
    std::vector<PoseRecord> poses;
    ASSERT_TRUE(reader.poses(poses, error)) << error;
    ASSERT_EQ(poses.size(), 11u);
    EXPECT_EQ(poses.back().source, "localisation");
    EXPECT_DOUBLE_EQ(poses.back().headingDeg, 45.0);

    std::vector<DeviceAngleRecord> angles;
    ASSERT_TRUE(reader.deviceAngles(angles, error)) << error;
    std::size_t sweeper = 0, pan = 0, stage = 0;
    for (const auto &a : angles) {
        sweeper += a.device == "sweeper";
        pan += a.device == "pan";
        stage += a.device == "stage";
    }
    EXPECT_EQ(pan, 1u);    // constant over the recording: logged once
    EXPECT_EQ(stage, 1u);
    EXPECT_EQ(sweeper, 15u); // seq % 7 changes on every consecutive frame, including across the gap
    EXPECT_EQ(reader.verify(), "");
}

// cli.md: Python's sqlite3 plus numpy.frombuffer read the file without the project's code.
TEST(RecordingRoundTrip, PlainSqliteSeesTheContractColumns)
{
    ScratchDir dir;
    const std::string path = dir.file("a.radrec");
    const Recorded r = recordSample(path);
    sqlite3 *db = nullptr;
    ASSERT_EQ(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
    sqlite3_stmt *st = nullptr;
    ASSERT_EQ(sqlite3_prepare_v2(db,
                                 "SELECT seq, t_ns, kind, config_id, x, y, z, heading_deg, sweeper_deg, pan_deg, "
                                 "tilt_deg, payload FROM frames ORDER BY idx",
                                 -1, &st, nullptr),
              SQLITE_OK)
        << sqlite3_errmsg(db);
    std::size_t i = 0;
    while (sqlite3_step(st) == SQLITE_ROW) {
        const Frame &f = r.frames[i++];
        EXPECT_EQ(static_cast<std::uint64_t>(sqlite3_column_int64(st, 0)), f.seq);
        EXPECT_EQ(static_cast<std::uint64_t>(sqlite3_column_int64(st, 1)), f.tNs);
        EXPECT_EQ(sqlite3_column_int(st, 2), static_cast<int>(f.kind));
        const auto *blob = static_cast<const std::uint8_t *>(sqlite3_column_blob(st, 11));
        const std::vector<std::uint8_t> bytes(blob, blob + sqlite3_column_bytes(st, 11));
        EXPECT_EQ(bytes, encodePayload(f));
        if (f.kind == FrameKind::If) { // little-endian int16, as numpy.frombuffer(dtype='<i2') reads it
            EXPECT_EQ(static_cast<std::int16_t>(bytes[2] | (bytes[3] << 8)), f.ifCodes[1]);
        }
    }
    EXPECT_EQ(i, r.frames.size());
    sqlite3_finalize(st);
    ASSERT_EQ(sqlite3_prepare_v2(db, "SELECT config_id, json, derived_json FROM configs", -1, &st, nullptr), SQLITE_OK);
    int configs = 0;
    while (sqlite3_step(st) == SQLITE_ROW)
        ++configs;
    EXPECT_EQ(configs, 2);
    sqlite3_finalize(st);
    char *journal = nullptr;
    sqlite3_exec(
        db, "PRAGMA journal_mode",
        [](void *out, int, char **values, char **) {
            *static_cast<char **>(out) = sqlite3_mprintf("%s", values[0]);
            return 0;
        },
        &journal, nullptr);
    EXPECT_STREQ(journal, "wal");
    sqlite3_free(journal);
    sqlite3_close(db);
}

TEST(RecordingRoundTrip, BadInputIsRefusedAndChangesNothing)
{
    ScratchDir dir;
    const std::string path = dir.file("a.radrec");
    Recorder rec;
    ASSERT_TRUE(rec.create(path, testSession()));
    ASSERT_TRUE(rec.addConfig(1, configJson(RadarConfig{}, 1), derivedJson(RadarConfig{})));
    ASSERT_TRUE(rec.writeFrame(makeIfFrame(5, 1)));

    EXPECT_FALSE(rec.writeFrame(makeIfFrame(6, 9)));
    EXPECT_NE(rec.lastError().find("config_id 9"), std::string::npos) << rec.lastError();
    EXPECT_FALSE(rec.writeFrame(makeIfFrame(5, 1)));
    EXPECT_NE(rec.lastError().find("seq must increase"), std::string::npos) << rec.lastError();
    EXPECT_FALSE(rec.addConfig(2, "not json", "{}"));
    EXPECT_NE(rec.lastError().find("not a JSON object"), std::string::npos) << rec.lastError();
    EXPECT_FALSE(rec.addConfig(1, configJson(otherConfig(), 1), "{}"));
    EXPECT_NE(rec.lastError().find("different configuration"), std::string::npos) << rec.lastError();
    EXPECT_TRUE(rec.addConfig(1, configJson(RadarConfig{}, 1), derivedJson(RadarConfig{}))); // same again: fine
    EXPECT_FALSE(rec.addDeviceAngle({0, "turntable", 1.0}));
    EXPECT_NE(rec.lastError().find("allowed: sweeper, pan, tilt, stage"), std::string::npos);
    EXPECT_FALSE(rec.addGap(9, 3));
    EXPECT_FALSE(rec.failed()); // bad input never stops a recording
    ASSERT_TRUE(rec.writeFrame(makeIfFrame(6, 1)));
    EXPECT_EQ(rec.framesMissed(), 0u);

    Recorder second;
    EXPECT_FALSE(second.create(path, testSession()));
    EXPECT_NE(second.lastError().find("never overwritten"), std::string::npos) << second.lastError();
    ASSERT_TRUE(rec.close());

    RecordingReader reader;
    std::string error;
    ASSERT_TRUE(reader.open(path, error)) << error;
    EXPECT_EQ(reader.frameCount(), 2u);
    EXPECT_EQ(reader.configs().size(), 1u);
}

TEST(RecordingRoundTrip, AppendContinuesAnExistingRecording)
{
    ScratchDir dir;
    const std::string path = dir.file("a.radrec");
    const Recorded r = recordSample(path);
    Recorder rec;
    ASSERT_TRUE(rec.openAppend(path)) << rec.lastError();
    EXPECT_TRUE(rec.hasConfig(2));
    EXPECT_FALSE(rec.writeFrame(makeIfFrame(27, 1))); // seq continues after the file's last
    ASSERT_TRUE(rec.writeFrame(makeIfFrame(30, 1))) << rec.lastError();
    EXPECT_EQ(rec.framesMissed(), 2u);
    ASSERT_TRUE(rec.close());
    RecordingReader reader;
    std::string error;
    ASSERT_TRUE(reader.open(path, error)) << error;
    ASSERT_EQ(reader.frameCount(), r.frames.size() + 1);
    Frame f;
    ASSERT_TRUE(reader.readFrame(r.frames.size(), f, error));
    expectSameFrame(f, makeIfFrame(30, 1));
}

// The format promises a commit at least every second even when frames stop coming.
TEST(RecordingRoundTrip, PendingFramesAreCommittedWithoutFurtherCalls)
{
    ScratchDir dir;
    const std::string path = dir.file("a.radrec");
    RecorderOptions options;
    options.commitInterval = std::chrono::milliseconds(50);
    Recorder rec;
    ASSERT_TRUE(rec.create(path, testSession(), options));
    ASSERT_TRUE(rec.addConfig(1, configJson(RadarConfig{}, 1), derivedJson(RadarConfig{})));
    for (std::uint64_t seq = 0; seq < 3; ++seq)
        ASSERT_TRUE(rec.writeFrame(makeIfFrame(seq)));
    // A second connection (like the GUI following the file) sees them once committed.
    RecordingReader reader;
    std::string error;
    ASSERT_TRUE(reader.open(path, error)) << error;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (reader.frameCount() < 3 && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        ASSERT_TRUE(reader.refresh(error)) << error;
    }
    EXPECT_EQ(reader.frameCount(), 3u);
    EXPECT_EQ(rec.framesCommitted(), 3u);
}

TEST(RecordingRoundTrip, CommitIntervalOutsideTheFormatsPromiseIsRefused)
{
    ScratchDir dir;
    RecorderOptions options;
    options.commitInterval = std::chrono::milliseconds(5000);
    Recorder rec;
    EXPECT_FALSE(rec.create(dir.file("a.radrec"), testSession(), options));
    EXPECT_NE(rec.lastError().find("1-1000 ms"), std::string::npos) << rec.lastError();
    EXPECT_FALSE(std::filesystem::exists(dir.file("a.radrec")));
}
