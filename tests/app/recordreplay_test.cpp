// The record button's backend and the replay controller, through the core's recording files.
#include "recording.h"
#include "replaycontroller.h"
#include "session.h"

#include "recordingreader.h"

#include <QTemporaryDir>
#include <QTest>

#include "waitfor.h"

#include <gtest/gtest.h>

using namespace radar;
using namespace radar::workbench;

namespace {
using radar::test::waitFor;
} // namespace

TEST(RecordReplay, RecordedLiveFramesAndANoteReplayIntoTheLiveData)
{
    QTemporaryDir dir;
    const QString path = dir.filePath("lab.sqlite");
    quint64 recorded = 0;
    quint32 configId = 0;
    {
        Session session;
        QString error;
        ASSERT_TRUE(session.start(Options{}, error)) << error.toStdString();
        ASSERT_TRUE(waitFor([&] { return session.serverConfig().has_value(); }, 15000));
        configId = session.serverConfigId();
        Recording *rec = session.recording();
        QString noteError;
        EXPECT_FALSE(rec->addNote("too early", noteError));
        EXPECT_TRUE(noteError.contains("start recording"));
        ASSERT_TRUE(rec->start(path, session.client()->identity(), session.sourceDescription(), error)) << error.toStdString();
        ASSERT_TRUE(waitFor([&] { return rec->frames() >= 50; }, 15000));
        EXPECT_TRUE(rec->addNote("reflector at 4 m", noteError)) << noteError.toStdString();
        rec->stop();
        recorded = rec->frames();
        EXPECT_FALSE(rec->active());
        // A second recording never overwrites the first.
        EXPECT_FALSE(rec->start(path, {}, {}, error));
        EXPECT_TRUE(error.contains("exists"));
        session.stop();
    }
    recording::RecordingReader reader;
    std::string why;
    ASSERT_TRUE(reader.open(path.toStdString(), why)) << why;
    EXPECT_EQ(reader.frameCount(), recorded);
    std::vector<recording::AnnotationRecord> notes;
    ASSERT_TRUE(reader.annotations(notes, why));
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_EQ(notes[0].text, "reflector at 4 m");
    reader.close();

    widgets::LiveData data;
    ReplayController replay(&data);
    QString error;
    ASSERT_TRUE(replay.open(path, error)) << error.toStdString();
    replay.setSpeed(8.0);
    ASSERT_TRUE(waitFor([&] { return data.framesIngested() >= 20; }, 15000));
    EXPECT_EQ(data.configId(), configId);
    EXPECT_EQ(data.framesSkipped(), 0u);
    EXPECT_FALSE(data.targets().empty()); // the default scene has reflectors
    replay.setPlaying(false);
    QTest::qWait(50);
    const auto paused = data.framesIngested();
    QTest::qWait(200);
    EXPECT_EQ(data.framesIngested(), paused);
    replay.seek(0.0);
    EXPECT_NEAR(replay.position(), 0.0, 1e-9);
    EXPECT_FALSE(replay.open(dir.filePath("missing.sqlite"), error));
    EXPECT_TRUE(error.contains("missing.sqlite"));
}
