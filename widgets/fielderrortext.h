#pragma once
// Core's validation errors in the user's language: core (no Qt) says them in English for the
// protocol and the tools, and gives the rule and its arguments; this says the same through tr().

#include "validation.h"

#include <QCoreApplication>
#include <QString>

#include <vector>

namespace radar::widgets {

class FieldErrorText {
    Q_DECLARE_TR_FUNCTIONS(FieldErrorText)

public:
    // The error in the current language; core's English message for a rule it does not know.
    static QString text(const FieldError &error);
    // All of them joined with "; ".
    static QString join(const std::vector<FieldError> &errors);

private:
    static QString label(const std::string &field, const QString &fallback);
};

} // namespace radar::widgets
