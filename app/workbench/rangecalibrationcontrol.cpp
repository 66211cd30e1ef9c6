#include "rangecalibrationcontrol.h"

#include "livedata.h"
#include "mapfeeder.h"

#include <QAction>
#include <QFileDialog>
#include <QLabel>
#include <QLocale>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QStringList>

namespace radar::workbench {
namespace {
const QString kSettingsKey = QStringLiteral("rangeCalibration/path");
} // namespace

RangeCalibrationControl::RangeCalibrationControl(widgets::LiveData *data, MapFeeder *map, QStatusBar *bar,
                                                 QWidget *dialogParent)
    : QObject(dialogParent), m_data(data), m_map(map), m_bar(bar), m_dialogParent(dialogParent), m_label(new QLabel(bar))
{
    setObjectName(QStringLiteral("RangeCalibrationControl"));
    m_label->setObjectName(QStringLiteral("rangeCalibrationLabel"));
    m_label->hide();
    bar->addPermanentWidget(m_label);
    const QString remembered = QSettings().value(kSettingsKey).toString();
    if (remembered.isEmpty())
        return;
    QString error;
    if (!load(remembered, error)) {
        QSettings().remove(kSettingsKey); // so that it is said once, not at every start
        bar->showMessage(tr("The range calibration of the last session is not applied: %1").arg(error), 15000);
    }
}

void RangeCalibrationControl::addActions(QMenu *menu)
{
    menu->addSeparator();
    QAction *load = menu->addAction(tr("Load range &calibration..."));
    load->setObjectName(QStringLiteral("loadRangeCalibration"));
    connect(load, &QAction::triggered, this, &RangeCalibrationControl::chooseFile);
    m_clear = menu->addAction(tr("C&lear range calibration"));
    m_clear->setObjectName(QStringLiteral("clearRangeCalibration"));
    m_clear->setEnabled(m_calibration.has_value());
    connect(m_clear, &QAction::triggered, this, &RangeCalibrationControl::clear);
}

bool RangeCalibrationControl::load(const QString &path, QString &error)
{
    RangeCalibration c;
    std::string why;
    if (!loadRangeCalibration(path.toStdString(), c, why)) {
        error = QString::fromStdString(why);
        return false;
    }
    m_calibration = std::move(c);
    m_path = path;
    QSettings().setValue(kSettingsKey, path);
    apply();
    return true;
}

void RangeCalibrationControl::clear()
{
    m_calibration.reset();
    m_path.clear();
    QSettings().remove(kSettingsKey);
    apply();
}

QString RangeCalibrationControl::statusText() const
{
    if (!m_calibration)
        return {};
    // In the user's locale, as the other figures of the window (Czech: 1,0200).
    const QLocale locale;
    QString text = tr("Range calibration: scale %1, offset %2 m")
                       .arg(locale.toString(m_calibration->scale, 'f', 4), locale.toString(m_calibration->offsetM, 'f', 3));
    const std::vector<std::string> keys = mismatch();
    if (!keys.empty()) {
        QStringList names;
        for (const std::string &k : keys)
            names << QString::fromStdString(k);
        text += tr(" (measured with another configuration: %1)").arg(names.join(QStringLiteral(", ")));
    }
    return text;
}

std::vector<std::string> RangeCalibrationControl::mismatch() const
{
    return m_calibration ? rangeCalibrationMismatch(*m_calibration, m_radarConfig) : std::vector<std::string>{};
}

void RangeCalibrationControl::setRadarConfig(const nlohmann::json &config)
{
    m_radarConfig = config;
    showStatus();
}

void RangeCalibrationControl::apply()
{
    m_data->setRangeCalibration(m_calibration);
    if (m_map) {
        MapFeeder::Settings s = m_map->settings();
        s.rangeCalibration = m_calibration;
        QString ignored; // only the mapping parameters are checked, and they are unchanged
        if (m_map->setSettings(s, ignored))
            m_map->remap(); // the frames so far, on the calibrated axis
    }
    showStatus();
    if (m_calibration) {
        m_label->setToolTip(tr("Target ranges are corrected with %1 (%2, measured %3 on %4); spectra stay raw.")
                                .arg(m_path, QString::fromStdString(m_calibration->summary()),
                                     QString::fromStdString(m_calibration->date), QString::fromStdString(m_calibration->server)));
    }
    if (m_clear)
        m_clear->setEnabled(m_calibration.has_value());
    emit changed();
}

void RangeCalibrationControl::showStatus()
{
    m_label->setText(statusText());
    m_label->setVisible(m_calibration.has_value());
    // Amber, as a stale pose: applied, but perhaps not right for this sweep.
    m_label->setStyleSheet(mismatch().empty() ? QString() : QStringLiteral("color: #c07000"));
}

void RangeCalibrationControl::chooseFile()
{
    const QString path = QFileDialog::getOpenFileName(m_dialogParent, tr("Load range calibration"), QString(),
                                                      tr("Range calibration (*.json)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!load(path, error))
        QMessageBox::warning(m_dialogParent, tr("Load range calibration"), error);
    else
        m_bar->showMessage(statusText(), 8000);
}

} // namespace radar::workbench
