#pragma once
// A view the main window drives without naming it: refreshed from the display timer, reset by
// View > Reset plot views, its settings saved and restored with the window's. Plots, the
// waterfall and the map register one each; a new view adds one registration, not edits
// scattered through the window.

#include <QSettings>
#include <QString>

#include <cstdint>
#include <functional>

namespace radar::workbench {

struct RegisteredView {
    QString name;                              // settings group and object name
    std::function<void()> refresh;             // ~60 Hz; repaint only if something changed
    std::function<void()> reset;               // back to the default view (zoom, pan)
    std::function<void(QSettings &)> save;     // inside the view's settings group
    std::function<void(QSettings &)> load;
    std::function<std::uint64_t()> paints;     // repaints so far (benchmark, tests)
};

} // namespace radar::workbench
