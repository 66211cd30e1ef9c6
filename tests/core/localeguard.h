#pragma once
// Runs a test under the Czech locale (decimal comma), as the workbench's built-in server runs
// under QApplication's locale: setlocale() for the C library and std::locale::global() for
// streams. The destructor restores the C locale whatever the test did.

#include <clocale>
#include <locale>
#include <stdexcept>

namespace radar::test {

class CzechLocale {
public:
    CzechLocale()
    {
        m_active = std::setlocale(LC_ALL, "cs_CZ.UTF-8") != nullptr;
        if (!m_active)
            return;
        try {
            std::locale::global(std::locale("cs_CZ.UTF-8"));
        } catch (const std::runtime_error &) {
            m_active = false;
        }
    }
    ~CzechLocale()
    {
        std::setlocale(LC_ALL, "C");
        std::locale::global(std::locale::classic());
    }
    CzechLocale(const CzechLocale &) = delete;
    CzechLocale &operator=(const CzechLocale &) = delete;

    bool active() const { return m_active; }

private:
    bool m_active = false;
};

} // namespace radar::test
