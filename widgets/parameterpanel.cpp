#include "parameterpanel.h"

#include "flowlayout.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

#include <limits>

namespace radar::widgets {
namespace {
const char *kErrorStyle = "background-color: #ffd2d2; border: 1px solid #c00000;";
const char *kChangedStyle = "background-color: #fff3bf;";

QString number(double v, int digits) { return QString::number(v, 'f', digits); }

template <typename T>
void setQuiet(T *w, auto value)
{
    const QSignalBlocker block(w);
    if constexpr (std::is_same_v<T, QComboBox>)
        w->setCurrentIndex(value);
    else if constexpr (std::is_same_v<T, QCheckBox>)
        w->setChecked(value);
    else
        w->setValue(value);
}
} // namespace

ParameterPanel::ParameterPanel(QWidget *parent)
    : QWidget(parent)
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(buildPresets());
    layout->addWidget(buildDds());
    layout->addWidget(buildAdcAndProcessing());
    layout->addWidget(buildDetector());
    layout->addWidget(buildDerived());
    m_errors = new QLabel(this);
    m_errors->setWordWrap(true);
    m_errors->setStyleSheet(QStringLiteral("color: #b00000;"));
    layout->addWidget(m_errors);
    auto *buttons = new QHBoxLayout;
    m_apply = new QPushButton(tr("&Apply"), this);
    m_apply->setToolTip(tr("Send the configuration to the radar (Ctrl+Return)"));
    m_apply->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Return));
    m_revert = new QPushButton(tr("Revert"), this);
    m_revert->setToolTip(tr("Back to the configuration the radar runs"));
    auto *defaults = new QPushButton(tr("Defaults"), this);
    defaults->setToolTip(tr("The protocol's defaults, the thesis' best combination"));
    buttons->addWidget(m_apply);
    buttons->addWidget(m_revert);
    buttons->addWidget(defaults);
    layout->addLayout(buttons);
    m_configId = new QLabel(this);
    layout->addWidget(m_configId);
    m_answer = new QLabel(tr("Not applied yet."), this);
    m_answer->setWordWrap(true);
    layout->addWidget(m_answer);
    layout->addStretch(1);
    // In a narrow dock (a small screen) a field goes below its label instead of widening it.
    for (QFormLayout *form : findChildren<QFormLayout *>())
        form->setRowWrapPolicy(QFormLayout::WrapLongRows);

    connect(m_apply, &QPushButton::clicked, this, [this] {
        if (!applyEnabled())
            return;
        m_answer->setText(tr("Applying..."));
        emit applyRequested(m_model.config());
    });
    connect(m_revert, &QPushButton::clicked, this, [this] {
        m_parseErrors.clear();
        m_model.setConfig(m_model.applied());
        loadFields();
    });
    connect(defaults, &QPushButton::clicked, this, [this] {
        m_parseErrors.clear();
        m_model.setConfig(RadarConfig{});
        loadFields();
    });
    connect(&m_model, &ParameterModel::changed, this, &ParameterPanel::modelChanged);
    reloadPresets();
    loadFields();
    modelChanged();
}

QSpinBox *ParameterPanel::intField(const QString &field, int lo, int hi, void (*set)(RadarConfig &, int))
{
    auto *spin = new QSpinBox(this);
    // Wider than allowed on purpose: the core's validate() names what is allowed, the spin
    // box would only clamp silently.
    spin->setRange(lo, hi);
    connect(spin, &QSpinBox::valueChanged, this, [this, set](int v) {
        if (!m_loading)
            m_model.edit([set, v](RadarConfig &c) { set(c, v); });
    });
    m_fields.insert(field, spin);
    return spin;
}

QComboBox *ParameterPanel::enumField(const QString &field, const QStringList &items, void (*set)(RadarConfig &, int))
{
    auto *box = new QComboBox(this);
    box->addItems(items);
    connect(box, &QComboBox::currentIndexChanged, this, [this, set](int v) {
        if (!m_loading && v >= 0)
            m_model.edit([set, v](RadarConfig &c) { set(c, v); });
    });
    m_fields.insert(field, box);
    return box;
}

QWidget *ParameterPanel::buildDds()
{
    auto *group = new QGroupBox(tr("DDS sweep"), this);
    auto *form = new QFormLayout(group);
    form->addRow(tr("Pattern"), enumField("pattern", {tr("Saw"), tr("Triangle")},
                                          [](RadarConfig &c, int v) { c.dds.pattern = static_cast<SweepPattern>(v); }));
    auto *fstart = intField("fstart", 0, std::numeric_limits<int>::max(),
                            [](RadarConfig &c, int v) { c.dds.fstart = v; });
    fstart->setToolTip(tr("FSTART register: start frequency = 6103.515625 Hz x FSTART"));
    form->addRow(tr("FSTART"), fstart);
    auto *slope = intField("slope", 0, 4096, [](RadarConfig &c, int v) { c.dds.slope = v; });
    slope->setToolTip(tr("SLOPE register: 20 ns x SLOPE per frequency step"));
    form->addRow(tr("SLOPE"), slope);
    auto *nincr = intField("nincr", 0, 16384, [](RadarConfig &c, int v) { c.dds.nincr = v; });
    nincr->setToolTip(tr("NINCR register: frequency steps per ramp"));
    form->addRow(tr("NINCR"), nincr);
    m_bandwidth = new QDoubleSpinBox(this);
    m_bandwidth->setRange(0.0, 1000.0);
    m_bandwidth->setDecimals(3);
    m_bandwidth->setSuffix(tr(" MHz"));
    m_bandwidth->setToolTip(tr("Sweep bandwidth; the server derives STEP from it"));
    connect(m_bandwidth, &QDoubleSpinBox::valueChanged, this, [this](double mhz) {
        if (!m_loading)
            m_model.edit([mhz](RadarConfig &c) { c.dds.bandwidthHz = mhz * 1e6; });
    });
    m_fields.insert("bandwidth_hz", m_bandwidth);
    form->addRow(tr("Bandwidth"), m_bandwidth);
    return group;
}

QWidget *ParameterPanel::buildAdcAndProcessing()
{
    auto *group = new QGroupBox(tr("ADC and processing"), this);
    auto *form = new QFormLayout(group);
    auto *divider = intField("divider", 0, 1024, [](RadarConfig &c, int v) { c.adc.divider = v; });
    divider->setToolTip(tr("Decimation: sample rate = 590 ksps / divider"));
    form->addRow(tr("Divider"), divider);
    auto *samples = intField("samples", 0, 32768, [](RadarConfig &c, int v) { c.adc.samples = v; });
    samples->setToolTip(tr("Samples per capture; samples x divider at most 16384"));
    form->addRow(tr("Samples"), samples);
    form->addRow(tr("Window"), enumField("window", {tr("Rectangular"), tr("Hann"), tr("Hamming"), tr("Blackman")},
                                         [](RadarConfig &c, int v) { c.processing.window = static_cast<WindowKind>(v); }));
    auto *padding = intField("padding", 0, 64, [](RadarConfig &c, int v) { c.processing.padding = v; });
    padding->setToolTip(tr("Zero-padding factor: FFT length = samples x padding"));
    form->addRow(tr("Padding"), padding);
    form->addRow(tr("Ramps"), enumField("ramps", {tr("Whole capture"), tr("Per ramp")}, [](RadarConfig &c, int v) {
                     c.processing.ramps = static_cast<RampProcessing>(v);
                 }));
    return group;
}

QWidget *ParameterPanel::buildDetector()
{
    auto *group = new QGroupBox(tr("Detector"), this);
    auto *form = new QFormLayout(group);
    form->addRow(tr("Mode"), enumField("detector_mode", {tr("Maximum"), tr("Threshold"), tr("CFAR")},
                                       [](RadarConfig &c, int v) { c.detector.mode = static_cast<DetectorMode>(v); }));
    m_threshold = new QDoubleSpinBox(this);
    m_threshold->setRange(-400.0, 200.0);
    m_threshold->setDecimals(1);
    m_threshold->setSuffix(tr(" dBFS"));
    connect(m_threshold, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        if (!m_loading)
            m_model.edit([v](RadarConfig &c) { c.detector.thresholdDb = v; });
    });
    m_fields.insert("threshold_db", m_threshold);
    form->addRow(tr("Threshold"), m_threshold);
    form->addRow(tr("CFAR kind"), enumField("cfar_kind", {tr("Cell averaging"), tr("Ordered statistic")}, [](RadarConfig &c, int v) {
                     c.detector.cfarKind = static_cast<CfarKind>(v);
                 }));
    form->addRow(tr("Guard cells"), intField("guard_cells", -1, 256, [](RadarConfig &c, int v) { c.detector.guardCells = v; }));
    form->addRow(tr("Training cells"), intField("training_cells", 0, 512, [](RadarConfig &c, int v) { c.detector.trainingCells = v; }));
    m_pfa = new QLineEdit(this);
    m_pfa->setToolTip(tr("False-alarm probability of the CFAR, e.g. 1e-4"));
    connect(m_pfa, &QLineEdit::textEdited, this, [this](const QString &text) {
        // The user's locale first ("1,5e-4" in Czech), then the C form that tooltips and files use.
        bool ok = false;
        double v = QLocale().toDouble(text.trimmed(), &ok);
        if (!ok)
            v = text.trimmed().toDouble(&ok);
        if (!ok) {
            m_parseErrors.insert("pfa", tr("false-alarm probability \"%1\" is not a number; use e.g. 1e-4").arg(text));
            modelChanged();
            return;
        }
        m_parseErrors.remove("pfa");
        m_model.edit([v](RadarConfig &c) { c.detector.falseAlarmProbability = v; });
        modelChanged();
    });
    m_fields.insert("pfa", m_pfa);
    form->addRow(tr("False-alarm prob."), m_pfa);
    auto *rank = intField("os_rank", -1, 1024, [](RadarConfig &c, int v) { c.detector.osRank = v; });
    rank->setToolTip(tr("k of the OS-CFAR; 0 = three quarters of the training cells"));
    form->addRow(tr("OS rank"), rank);
    m_bandOnly = new QCheckBox(tr("Search the 1-32 kHz band only"), this);
    connect(m_bandOnly, &QCheckBox::toggled, this, [this](bool on) {
        if (!m_loading)
            m_model.edit([on](RadarConfig &c) { c.detector.bandOnly = on; });
    });
    m_fields.insert("band_only", m_bandOnly);
    form->addRow(m_bandOnly); // the whole row: its text is long
    return group;
}

void ParameterPanel::addDerived(QFormLayout *form, const QString &key, const QString &label)
{
    auto *value = new QLabel(this);
    value->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_derived.insert(key, value);
    form->addRow(label, value);
}

QWidget *ParameterPanel::buildDerived()
{
    auto *group = new QGroupBox(tr("Derived"), this);
    auto *form = new QFormLayout(group);
    addDerived(form, "resolution_m", tr("Range resolution c/2B"));
    addDerived(form, "bin_m", tr("Range per FFT bin"));
    addDerived(form, "range_min_m", tr("Minimum range (1 kHz)"));
    addDerived(form, "range_max_m", tr("Maximum range"));
    addDerived(form, "sweep_s", tr("Sweep time"));
    addDerived(form, "bandwidth_hz", tr("Real bandwidth (STEP)"));
    addDerived(form, "carrier_hz", tr("Carrier"));
    addDerived(form, "sample_rate_hz", tr("Sample rate"));
    addDerived(form, "fft_length", tr("FFT length"));
    addDerived(form, "capture_s", tr("Capture time"));
    addDerived(form, "ramps_per_capture", tr("Ramps per capture"));
    addDerived(form, "frame_rate_hz", tr("Expected frame rate"));
    addDerived(form, "warnings", tr("Notes"));
    m_derived.value("warnings")->setWordWrap(true);
    return group;
}

QWidget *ParameterPanel::buildPresets()
{
    auto *box = new QWidget(this);
    auto *rows = new QVBoxLayout(box);
    rows->setContentsMargins(0, 0, 0, 0);
    auto *top = new QHBoxLayout;
    auto *row = new FlowLayout(4); // wraps in a narrow dock instead of widening it
    rows->addLayout(top);
    rows->addLayout(row);
    m_presetBox = new QComboBox(box);
    m_presetBox->setToolTip(tr("Presets: built-in ones first, then yours"));
    m_presetBox->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_presetBox->setMinimumContentsLength(10);
    auto *load = new QPushButton(tr("Load"), box);
    auto *save = new QPushButton(tr("Save..."), box);
    auto *import = new QPushButton(tr("Import..."), box);
    auto *exportButton = new QPushButton(tr("Export..."), box);
    load->setToolTip(tr("Put the preset's values into the fields; Apply sends them"));
    save->setToolTip(tr("Save the fields as a user preset"));
    import->setToolTip(tr("Load a preset from a JSON file"));
    exportButton->setToolTip(tr("Write the fields to a JSON file"));
    top->addWidget(new QLabel(tr("Preset"), box));
    top->addWidget(m_presetBox, 1);
    top->addWidget(load);
    row->addWidget(save);
    row->addWidget(import);
    row->addWidget(exportButton);
    connect(load, &QPushButton::clicked, this, [this] { applyPreset(m_presetBox->currentIndex()); });
    connect(save, &QPushButton::clicked, this, &ParameterPanel::savePreset);
    connect(import, &QPushButton::clicked, this, &ParameterPanel::importPreset);
    connect(exportButton, &QPushButton::clicked, this, &ParameterPanel::exportPreset);
    return box;
}

void ParameterPanel::loadFields()
{
    m_loading = true;
    const RadarConfig &c = m_model.config();
    auto spin = [this](const char *f) { return static_cast<QSpinBox *>(m_fields.value(f)); };
    auto combo = [this](const char *f) { return static_cast<QComboBox *>(m_fields.value(f)); };
    combo("pattern")->setCurrentIndex(static_cast<int>(c.dds.pattern));
    spin("fstart")->setValue(static_cast<int>(std::clamp<std::int64_t>(c.dds.fstart, 0, std::numeric_limits<int>::max())));
    spin("slope")->setValue(c.dds.slope);
    spin("nincr")->setValue(c.dds.nincr);
    m_bandwidth->setValue(c.dds.bandwidthHz / 1e6);
    spin("divider")->setValue(c.adc.divider);
    spin("samples")->setValue(c.adc.samples);
    combo("window")->setCurrentIndex(static_cast<int>(c.processing.window));
    spin("padding")->setValue(c.processing.padding);
    combo("ramps")->setCurrentIndex(static_cast<int>(c.processing.ramps));
    combo("detector_mode")->setCurrentIndex(static_cast<int>(c.detector.mode));
    m_threshold->setValue(c.detector.thresholdDb);
    combo("cfar_kind")->setCurrentIndex(static_cast<int>(c.detector.cfarKind));
    spin("guard_cells")->setValue(c.detector.guardCells);
    spin("training_cells")->setValue(c.detector.trainingCells);
    m_pfa->setText(QString::number(c.detector.falseAlarmProbability, 'g', 6));
    spin("os_rank")->setValue(c.detector.osRank);
    m_bandOnly->setChecked(c.detector.bandOnly);
    m_loading = false;
}

void ParameterPanel::modelChanged()
{
    markFields();
    updateDerived();
    QStringList lines;
    for (const QString &message : m_parseErrors)
        lines << message;
    if (!m_model.valid())
        lines << m_model.allMessages();
    m_errors->setText(lines.join(QLatin1Char('\n')));
    m_errors->setVisible(!lines.isEmpty());
    m_apply->setEnabled(applyEnabled());
    m_apply->setToolTip(!m_connected ? tr("Apply needs a connected radar")
                                     : (applyEnabled() ? tr("Send the configuration to the radar (Ctrl+Return)")
                                                       : tr("Fix the fields marked red first")));
    m_revert->setEnabled(m_model.pending() || !m_parseErrors.isEmpty());
}

void ParameterPanel::markFields()
{
    for (auto it = m_fields.cbegin(); it != m_fields.cend(); ++it) {
        QString error = m_model.errorFor(it.key());
        if (m_parseErrors.contains(it.key()))
            error = m_parseErrors.value(it.key());
        QWidget *w = it.value();
        if (!w->property("baseToolTipSet").toBool()) {
            w->setProperty("baseToolTip", w->toolTip());
            w->setProperty("baseToolTipSet", true);
        }
        if (!error.isEmpty()) {
            w->setStyleSheet(QString::fromLatin1(kErrorStyle));
            w->setToolTip(error);
        } else {
            w->setStyleSheet(m_model.differsFromDefault(it.key()) ? QString::fromLatin1(kChangedStyle) : QString());
            w->setToolTip(w->property("baseToolTip").toString());
        }
    }
}

void ParameterPanel::updateDerived()
{
    const DerivedParams &d = m_model.derived();
    const bool stale = !m_model.valid();
    auto set = [this, stale](const char *key, const QString &text) {
        QLabel *label = m_derived.value(key);
        label->setText(text);
        // While the fields are invalid the numbers belong to the last valid configuration.
        label->setStyleSheet(stale ? QStringLiteral("color: gray;") : QString());
    };
    set("resolution_m", tr("%1 cm").arg(number(100.0 * d.rangeResolutionM, 2)));
    set("bin_m", tr("%1 cm").arg(number(100.0 * d.binM, 2)));
    set("range_min_m", tr("%1 m").arg(number(d.rangeMinM, 3)));
    set("range_max_m", tr("%1 m").arg(number(d.rangeMaxM, 2)));
    set("sweep_s", tr("%1 ms").arg(number(d.sweepS * 1e3, 4)));
    set("bandwidth_hz", tr("%1 MHz (STEP %2)").arg(number(d.bandwidthHz / 1e6, 3)).arg(d.step));
    set("carrier_hz", tr("%1 GHz").arg(number(d.carrierHz / 1e9, 4)));
    set("sample_rate_hz", tr("%1 kHz").arg(number(d.sampleRateHz / 1e3, 3)));
    set("fft_length", tr("%1 (%2 bins)").arg(d.fftLength).arg(d.binCount));
    set("capture_s", tr("%1 ms").arg(number(d.captureS * 1e3, 3)));
    set("ramps_per_capture", number(d.rampsPerCapture, 2));
    set("frame_rate_hz", tr("%1 frames/s").arg(number(d.frameRateHz, 1)));
    QStringList notes;
    for (const std::string &w : d.warnings)
        notes << QString::fromStdString(w);
    set("warnings", notes.isEmpty() ? tr("none") : notes.join(QLatin1Char('\n')));
}

bool ParameterPanel::applyEnabled() const
{
    return m_connected && m_model.valid() && m_parseErrors.isEmpty();
}

QString ParameterPanel::serverAnswer() const { return m_answer->text(); }
QString ParameterPanel::errorText() const { return m_errors->text(); }
QString ParameterPanel::derivedText(const QString &key) const
{
    const QLabel *l = m_derived.value(key);
    return l ? l->text() : QString();
}

void ParameterPanel::setConnected(bool connected)
{
    m_connected = connected;
    modelChanged();
}

void ParameterPanel::setServerConfig(const RadarConfig &config, quint32 configId)
{
    const bool hadEdits = m_model.pending() || !m_parseErrors.isEmpty();
    m_model.setApplied(config);
    if (!hadEdits) {
        m_model.setConfig(config);
        loadFields();
    }
    m_configId->setText(tr("Radar runs config_id %1").arg(configId));
    modelChanged();
}

void ParameterPanel::setServerAnswer(bool ok, const QString &message)
{
    m_answer->setText(ok ? tr("Applied: %1").arg(message) : tr("Refused by the radar: %1").arg(message));
    m_answer->setStyleSheet(ok ? QStringLiteral("color: #006000;") : QStringLiteral("color: #b00000;"));
}

void ParameterPanel::setPresetStore(const PresetStore &store)
{
    m_store = store;
    reloadPresets();
}

void ParameterPanel::reloadPresets()
{
    m_presets = m_store.all();
    const QSignalBlocker block(m_presetBox);
    m_presetBox->clear();
    for (const Preset &p : m_presets)
        m_presetBox->addItem(p.builtIn ? p.name : tr("%1 (user)").arg(p.name));
    if (!m_store.problems().isEmpty())
        m_answer->setText(tr("Some presets could not be read: %1").arg(m_store.problems().join(QStringLiteral("; "))));
}

void ParameterPanel::applyPreset(int index)
{
    if (index < 0 || index >= static_cast<int>(m_presets.size()))
        return;
    m_parseErrors.clear();
    m_model.setConfig(m_presets[static_cast<std::size_t>(index)].config);
    loadFields();
}

void ParameterPanel::savePreset()
{
    bool ok = false;
    const QString name = QInputDialog::getText(this, tr("Save preset"), tr("Preset name:"), QLineEdit::Normal, QString(), &ok);
    if (!ok)
        return;
    QString error;
    if (!m_store.save(name, m_model.config(), error)) {
        m_answer->setText(error);
        return;
    }
    reloadPresets();
    m_answer->setText(tr("Preset \"%1\" saved in %2").arg(name, m_store.folder()));
}

void ParameterPanel::importPreset()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Import preset"), m_store.folder(), tr("JSON files (*.json)"));
    if (path.isEmpty())
        return;
    RadarConfig config;
    QString error;
    if (!PresetStore::loadFile(path, config, error)) {
        m_answer->setText(tr("Preset not loaded: %1").arg(error));
        return;
    }
    m_parseErrors.clear();
    m_model.setConfig(config);
    loadFields();
}

void ParameterPanel::exportPreset()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export preset"), m_store.folder(), tr("JSON files (*.json)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!PresetStore::saveFile(path, m_model.config(), error))
        m_answer->setText(error);
    else
        m_answer->setText(tr("Written to %1").arg(path));
}

} // namespace radar::widgets
