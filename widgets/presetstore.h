#pragma once
// Parameter presets: the built-in ones (the default first, then the thesis' whole-capture
// processing) and user presets stored as JSON files (the core's toJson/fromJson form) in a
// folder.

#include "radarconfig.h"

#include <QString>
#include <QStringList>

#include <vector>

namespace radar::widgets {

struct Preset {
    QString name;
    RadarConfig config;
    bool builtIn = false;
};

class PresetStore {
public:
    explicit PresetStore(QString folder = defaultFolder());

    static QString defaultFolder();
    static std::vector<Preset> builtIns();

    // Built-ins, then the folder's *.json files that load; bad files are listed in problems().
    std::vector<Preset> all();
    QStringList problems() const { return m_problems; }

    // Writes folder/<name>.json. False and a message when the name or the file is not usable.
    bool save(const QString &name, const RadarConfig &config, QString &error) const;

    // Any JSON file in the configuration form; keys left out keep their default.
    static bool loadFile(const QString &path, RadarConfig &out, QString &error);
    static bool saveFile(const QString &path, const RadarConfig &config, QString &error);

    QString folder() const { return m_folder; }

private:
    QString m_folder;
    QStringList m_problems;
};

} // namespace radar::widgets
