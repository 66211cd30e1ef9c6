#pragma once
// Spins the Qt event loop until `done` holds or the time is up: the tests wait on real servers
// and timers, never on fixed sleeps.

#include <QElapsedTimer>
#include <QTest>

#include <functional>

namespace radar::test {

inline bool waitFor(const std::function<bool()> &done, int timeoutMs)
{
    QElapsedTimer t;
    t.start();
    while (!done()) {
        if (t.elapsed() > timeoutMs)
            return false;
        QTest::qWait(10);
    }
    return true;
}

} // namespace radar::test
