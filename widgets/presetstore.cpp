#include "presetstore.h"

#include "fielderrortext.h"

#include "configjson.h"
#include "jsonparse.h"
#include "validation.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QStandardPaths>

#include <nlohmann/json.hpp>

namespace radar::widgets {
namespace {
QString tr(const char *text) { return QCoreApplication::translate("radar::widgets::PresetStore", text); }
} // namespace

PresetStore::PresetStore(QString folder)
    : m_folder(std::move(folder))
{
}

QString PresetStore::defaultFolder()
{
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/presets");
}

std::vector<Preset> PresetStore::builtIns()
{
    std::vector<Preset> out;
    // The default first: the thesis' best combination (Table 4.1) processed per ramp. The
    // thesis' own whole-capture processing, stripes and all, stays one choice away.
    out.push_back({tr("Default: thesis settings, per ramp"), RadarConfig{}, true});
    out.push_back({tr("Thesis: whole capture (Table 4.1)"), thesisWholeCaptureConfig(), true});
    RadarConfig fine;
    fine.processing.padding = 8;
    fine.processing.window = WindowKind::Hann;
    out.push_back({tr("Fine range grid (Hann, padding 8)"), fine, true});
    RadarConfig far;
    far.adc.divider = 16;
    far.processing.window = WindowKind::Hann;
    out.push_back({tr("Longer reach (divider 16, Hann)"), far, true});
    RadarConfig fast;
    fast.adc.samples = 144;
    fast.dds.nincr = 256;
    out.push_back({tr("Fast frames (half capture)"), fast, true});
    return out;
}

std::vector<Preset> PresetStore::all()
{
    m_problems.clear();
    std::vector<Preset> out = builtIns();
    const QDir dir(m_folder);
    for (const QFileInfo &info : dir.entryInfoList({QStringLiteral("*.json")}, QDir::Files, QDir::Name)) {
        RadarConfig config;
        QString error;
        if (loadFile(info.filePath(), config, error))
            out.push_back({info.completeBaseName(), config, false});
        else
            m_problems << error;
    }
    return out;
}

bool PresetStore::save(const QString &name, const RadarConfig &config, QString &error) const
{
    static const QRegularExpression allowed(QStringLiteral("^[\\w][\\w .+-]{0,63}$"));
    if (!allowed.match(name).hasMatch()) {
        error = tr("Preset name \"%1\" is not allowed; use 1-64 letters, digits, spaces, '.', '+', '-' or '_', "
                   "starting with a letter or digit")
                    .arg(name);
        return false;
    }
    if (!QDir().mkpath(m_folder)) {
        error = tr("Cannot create the preset folder %1").arg(m_folder);
        return false;
    }
    return saveFile(m_folder + QLatin1Char('/') + name + QStringLiteral(".json"), config, error);
}

bool PresetStore::saveFile(const QString &path, const RadarConfig &config, QString &error)
{
    const auto problems = validate(config);
    if (!problems.empty()) {
        error = tr("The configuration is not valid and was not saved: %1")
                    .arg(FieldErrorText::join(problems));
        return false;
    }
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate)) {
        error = tr("Cannot write %1: %2").arg(path, file.errorString());
        return false;
    }
    const std::string text = toJson(config).dump(2) + "\n";
    if (file.write(text.data(), static_cast<qint64>(text.size())) != static_cast<qint64>(text.size())) {
        error = tr("Cannot write %1: %2").arg(path, file.errorString());
        return false;
    }
    return true;
}

bool PresetStore::loadFile(const QString &path, RadarConfig &out, QString &error)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        error = tr("Cannot read %1: %2").arg(path, file.errorString());
        return false;
    }
    const QByteArray bytes = file.readAll();
    // Core's parser: never throws (1e400), and refuses nesting beyond 64 levels before a deep
    // value exists (copying or printing one would overflow the stack).
    nlohmann::json settings;
    std::string why;
    if (!parseJson(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())), settings, why)) {
        error = tr("%1 is not valid JSON; a preset is a JSON object of configuration keys").arg(path);
        return false;
    }
    if (settings.is_object()) {
        // A saved CONF:ALL? answer carries informative keys the configuration does not take.
        settings.erase("config_id");
        settings.erase("step");
    }
    const auto problems = fromJson(settings, RadarConfig{}, out);
    if (!problems.empty()) {
        error = tr("%1: %2").arg(QFileInfo(path).fileName(), FieldErrorText::join(problems));
        return false;
    }
    return true;
}

} // namespace radar::widgets
