#pragma once
// The workbench's range calibration (issue 12): Characterize > Load range calibration... reads
// a file of the range wizard's "Save calibration..." (or radar-characterize range
// --save-calibration), LiveData applies it to every target's range from then on, the status bar
// says it is on, and QSettings remembers the file for the next start; the live map (MapFeeder)
// is made again with it, as radar-map --range-calibration maps. Clear goes back to the radar's
// own ranges. The spectra stay on the radar's axis either way.

#include "rangecalibration.h"

#include <QObject>
#include <QString>

#include <optional>
#include <string>
#include <vector>

class QAction;
class QLabel;
class QMenu;
class QStatusBar;
class QWidget;

namespace radar::widgets {
class LiveData;
}

namespace radar::workbench {

class MapFeeder;

class RangeCalibrationControl : public QObject {
    Q_OBJECT
public:
    // Takes up the file remembered from the last run (a file that no longer reads is forgotten,
    // with a status message saying why).
    // `map` may be null (the workbench without its live map).
    RangeCalibrationControl(widgets::LiveData *data, MapFeeder *map, QStatusBar *bar, QWidget *dialogParent);

    // "Load range calibration..." and "Clear range calibration" at the end of `menu`.
    void addActions(QMenu *menu);

    // False with `error` (one sentence naming the file and the key) and nothing changed.
    bool load(const QString &path, QString &error);
    void clear();
    const std::optional<RangeCalibration> &calibration() const { return m_calibration; }
    QString path() const { return m_path; }
    QString statusText() const; // the status bar's text, empty when none is applied
    // The radar's configuration now (CONFigure:ALL?'s form): the status bar warns when the
    // calibration was measured with another sweep or processing.
    void setRadarConfig(const nlohmann::json &config);
    std::vector<std::string> mismatch() const;

signals:
    void changed();

private:
    void chooseFile();
    void apply();
    void showStatus();

    widgets::LiveData *m_data;
    MapFeeder *m_map;
    QStatusBar *m_bar;
    QWidget *m_dialogParent;
    QLabel *m_label;
    QAction *m_clear = nullptr;
    std::optional<RangeCalibration> m_calibration;
    QString m_path;
    nlohmann::json m_radarConfig = nlohmann::json::object();
};

} // namespace radar::workbench
