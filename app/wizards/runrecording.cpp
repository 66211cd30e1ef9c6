#include "runrecording.h"

#include "stepannotation.h"

#include "radar/version.h"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>

namespace radar::wizards {

bool RunRecording::create(const QString &path, const QString &idn, const QString &source, QString &error)
{
    recording::SessionInfo session;
    session.softwareVersion = kVersion;
    session.idn = idn.toStdString();
    session.source = source.toStdString();
    const QDateTime now = QDateTime::currentDateTimeUtc();
    session.startNs = static_cast<std::uint64_t>(now.toMSecsSinceEpoch()) * 1000000ull;
    session.startUtc = now.toString(Qt::ISODate).toStdString();
    if (!m_recorder.create(path.toStdString(), session)) {
        error = QString::fromStdString(m_recorder.lastError());
        return false;
    }
    m_path = path;
    return true;
}

bool RunRecording::write(const Frame &f, const std::string &configJson, const std::string &derivedJson, std::string &error)
{
    if (!m_configs.count(f.configId)) {
        if (!m_recorder.addConfig(f.configId, configJson, derivedJson)) {
            error = m_recorder.failed() ? m_recorder.error() : m_recorder.lastError();
            return false;
        }
        m_configs.insert(f.configId);
    }
    if (m_recorder.writeFrame(f))
        return true;
    error = m_recorder.failed() ? m_recorder.error() : m_recorder.lastError();
    return false;
}

void RunRecording::annotate(const std::string &text, std::int64_t seq)
{
    if (!m_recorder.addAnnotation({0, characterization::kAnnotationKind, text, seq}))
        m_error = m_recorder.failed() ? m_recorder.error() : m_recorder.lastError();
}

bool RunRecording::close(QString &error)
{
    if (!m_recorder.isOpen())
        return true;
    if (m_recorder.close())
        return true;
    error = QString::fromStdString(m_recorder.error());
    return false;
}

QString RunRecording::newPath(const QString &folder, const QString &procedure)
{
    QDir().mkpath(folder);
    const QString stamp = QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss"));
    QString path = QDir(folder).filePath(QStringLiteral("%1-%2.rlr").arg(procedure, stamp));
    for (int i = 2; QFileInfo::exists(path); ++i)
        path = QDir(folder).filePath(QStringLiteral("%1-%2-%3.rlr").arg(procedure, stamp).arg(i));
    return path;
}

} // namespace radar::wizards
