#pragma once
// The recording of a wizard's run (docs/recording-format.md), as radar-characterize keeps one:
// every frame a step collected with its configuration, and the procedure's step annotations,
// so that `radar-characterize analyse` rebuilds the report from it.

#include "qtinstrument.h"

#include "recorder.h"

#include <QString>

#include <set>

namespace radar::wizards {

class RunRecording : public client::CollectSink {
public:
    bool create(const QString &path, const QString &idn, const QString &source, QString &error);
    bool write(const Frame &ifFrame, const std::string &configJson, const std::string &derivedJson, std::string &error) override;
    // Failures are kept for error(): an annotation is never worth stopping the run for here,
    // the next frame's write reports a dead recording anyway.
    void annotate(const std::string &text, std::int64_t seq);
    bool close(QString &error);
    bool isOpen() const { return m_recorder.isOpen(); }
    const QString &path() const { return m_path; }
    QString error() const { return QString::fromStdString(m_error); }
    quint64 framesWritten() const { return m_recorder.framesWritten(); }

    // A new file name for a run of `procedure` in `folder` (made when missing).
    static QString newPath(const QString &folder, const QString &procedure);

private:
    recording::Recorder m_recorder;
    QString m_path;
    std::set<std::uint32_t> m_configs;
    std::string m_error;
};

} // namespace radar::wizards
