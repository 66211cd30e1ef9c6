#include "characterizemenu.h"

#include "characterizewizard.h"

#include <QCoreApplication>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>

namespace radar::wizards {

void installCharacterizeMenu(QMainWindow *window, client::RadarClient *client, bool builtInSimulator)
{
    QMenu *menu = window->menuBar()->addMenu(QCoreApplication::translate("radar::wizards::Menu", "&Characterize"));
    const struct {
        ProcedureKind kind;
        const char *text;
    } entries[] = {{ProcedureKind::Beam, QT_TRANSLATE_NOOP("radar::wizards::Menu", "&Beam pattern...")},
                   {ProcedureKind::Range, QT_TRANSLATE_NOOP("radar::wizards::Menu", "&Range accuracy...")},
                   {ProcedureKind::Materials, QT_TRANSLATE_NOOP("radar::wizards::Menu", "&Materials...")},
                   {ProcedureKind::Visibility, QT_TRANSLATE_NOOP("radar::wizards::Menu", "&Visibility...")}};
    for (const auto &e : entries) {
        const ProcedureKind kind = e.kind;
        menu->addAction(QCoreApplication::translate("radar::wizards::Menu", e.text), window,
                        [window, client, builtInSimulator, kind] { openCharacterizeWizard(kind, window, client, builtInSimulator); });
    }
}

CharacterizeWizard *openCharacterizeWizard(ProcedureKind kind, QMainWindow *window, client::RadarClient *client, bool builtInSimulator)
{
    auto *wizard = new CharacterizeWizard(kind, client, builtInSimulator, window);
    wizard->setAttribute(Qt::WA_DeleteOnClose);
    wizard->show();
    return wizard;
}

bool startCharacterize(const QString &name, const QString &arguments, QMainWindow *window, client::RadarClient *client,
                       bool builtInSimulator, QString &error)
{
    const auto kind = procedureKindFromName(name);
    if (!kind) {
        error = QStringLiteral("--characterize \"%1\" is not a procedure; use beam, range, materials or visibility").arg(name);
        return false;
    }
    CharacterizeWizard *wizard = openCharacterizeWizard(*kind, window, client, builtInSimulator);
    if (!wizard->startAutomatically(arguments, error)) {
        wizard->close();
        return false;
    }
    return true;
}

QWidget *screenshotTarget(QWidget *fallback)
{
    QWidget *open = CharacterizeWizard::openWizard();
    return open ? open : fallback;
}

} // namespace radar::wizards
