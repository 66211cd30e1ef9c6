#include "intropage.h"

#include "setupdiagram.h"
#include "wizardcontext.h"

#include <QCheckBox>
#include <QFileInfo>
#include <QLabel>
#include <QVBoxLayout>

namespace radar::wizards {

namespace {
QString setupText(ProcedureKind kind)
{
    switch (kind) {
    case ProcedureKind::Beam:
        return IntroPage::tr("<p>Measures the antenna's beam pattern (thesis 6.1.1): the pan-tilt unit turns the sensor "
                             "node by node while it looks at a corner reflector, and each node's level is averaged over "
                             "its frames.</p><p><b>You need</b> the sensor on a pan-tilt unit and a corner reflector 2-6 m "
                             "ahead at the sensor's height, with nothing else strong in the beam. Point the sensor at the "
                             "reflector before you start: the check finds the reflector's range by itself.</p>"
                             "<p><b>Results:</b> the pan x tilt map, the horizontal and vertical cross-sections (polar), "
                             "the half-power widths and the sidelobes.</p>");
    case ProcedureKind::Range:
        return IntroPage::tr("<p>Measures range accuracy (thesis 6.1.2): the sensor moves along its boresight towards a "
                             "fixed target, and at each true range the frames are measured with the thesis' maximum-bin "
                             "estimator and the refined one.</p><p><b>You need</b> a corner reflector straight ahead and "
                             "the distance from the sensor's start to it, measured with a tape. A linear stage moves the "
                             "sensor where its travel allows; otherwise you move it by hand at each step.</p>"
                             "<p><b>Results:</b> the response image, estimated against true range, the error histogram, "
                             "mean, std and RMS error and the calibration fit.</p>");
    case ProcedureKind::Materials:
        return IntroPage::tr("<p>Measures materials (thesis 6.2.1): first the reflector alone (air), then each sample put "
                             "across the beam between the sensor and the reflector.</p><p><b>You need</b> a corner "
                             "reflector 5 m ahead and the samples, each large enough to cover the beam at 3 m.</p>"
                             "<p><b>Results:</b> transmittance and reflectivity of each sample (thesis Table 6.1) and the "
                             "mean spectra overlaid.</p>");
    case ProcedureKind::Visibility:
        return IntroPage::tr("<p>Measures how visible a flat surface is from oblique angles (thesis 6.2.2): the sensor "
                             "stays aimed at one spot of the surface and is placed at each angle around it, always at "
                             "the same distance.</p><p><b>You need</b> a flat wall or board of the material, and room to "
                             "place the sensor on a circle around the spot.</p><p><b>Results:</b> level against angle, "
                             "the full -3 dB visibility angle and the diffuse floor.</p>");
    }
    return {};
}
} // namespace

IntroPage::IntroPage(WizardContext *context, QWidget *parent) : QWizardPage(parent), m_context(context)
{
    setTitle(procedureTitle(context->kind));
    setSubTitle(tr("What you need and how to set it up"));
    auto *layout = new QVBoxLayout(this);
    auto *text = new QLabel(setupText(context->kind));
    text->setWordWrap(true);
    text->setTextFormat(Qt::RichText);
    layout->addWidget(text);
    layout->addWidget(new SetupDiagram(context->kind), 1);
    if (context->builtInSimulator) {
        const QString scene = QFileInfo(context->sceneResource()).completeBaseName();
        m_useScene = new QCheckBox(tr("Built-in simulator: load the scene \"%1\" for this procedure and let the simulator do "
                                      "the hand steps (SIMulation:SAMPle, SIMulation:SENSor)").arg(scene));
        m_useScene->setChecked(context->useSimulatorScene);
        layout->addWidget(m_useScene);
    }
}

bool IntroPage::validatePage()
{
    if (m_useScene)
        m_context->useSimulatorScene = m_useScene->isChecked();
    return true;
}

} // namespace radar::wizards
