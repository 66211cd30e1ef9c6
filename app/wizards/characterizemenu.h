#pragma once
// The workbench's Characterize menu and its --characterize option: each procedure opens its
// wizard on the connected source.

#include "procedurekind.h"

#include <QString>

class QMainWindow;
class QWidget;

namespace radar::client {
class RadarClient;
}

namespace radar::wizards {

class CharacterizeWizard;

// Adds "Characterize" with the four procedures to the window's menu bar.
void installCharacterizeMenu(QMainWindow *window, client::RadarClient *client, bool builtInSimulator);
CharacterizeWizard *openCharacterizeWizard(ProcedureKind kind, QMainWindow *window, client::RadarClient *client, bool builtInSimulator);
// --characterize NAME: opens that wizard and starts it with its defaults (and `arguments`, in
// radar-characterize's option names). False with `error` for an unknown name or argument.
bool startCharacterize(const QString &name, const QString &arguments, QMainWindow *window, client::RadarClient *client,
                       bool builtInSimulator, QString &error);
// The window --screenshot should take: the open wizard, else `fallback`.
QWidget *screenshotTarget(QWidget *fallback);

} // namespace radar::wizards
