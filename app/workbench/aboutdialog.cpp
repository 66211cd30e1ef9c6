#include "aboutdialog.h"

#include "radar/version.h"

#include <QDialogButtonBox>
#include <QLabel>
#include <QVBoxLayout>

#include <fftw3.h>
#include <qcustomplot.h>

namespace radar::workbench {

QString AboutDialog::versionText(const QString &serverIdentity)
{
    return tr("<h3>Radar workbench %1</h3>"
              "<p>Live lab tuning of the IGEP Radar Lambda 24 GHz FMCW sensor.</p>"
              "<p>Qt %2 (built with %3), QCustomPlot %4, %5</p>"
              "<p>Radar server: %6</p>")
        .arg(QLatin1String(radar::kVersion), QLatin1String(qVersion()), QLatin1String(QT_VERSION_STR),
             QLatin1String(QCUSTOMPLOT_VERSION_STR), QLatin1String(fftwf_version),
             serverIdentity.isEmpty() ? tr("not connected") : serverIdentity.toHtmlEscaped());
}

AboutDialog::AboutDialog(const QString &serverIdentity, QWidget *parent)
    : QDialog(parent)
{
    setWindowTitle(tr("About the radar workbench"));
    auto *layout = new QVBoxLayout(this);
    auto *text = new QLabel(versionText(serverIdentity), this);
    text->setTextFormat(Qt::RichText);
    text->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(text);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
}

} // namespace radar::workbench
