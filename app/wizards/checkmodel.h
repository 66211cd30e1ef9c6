#pragma once
// The check page's logic: what must hold before a run (connected, lock held, devices present,
// target found), each with its status and, when not fine, the reason in one sentence. Pure: the
// page gathers the inputs, this says what they mean for the procedure.

#include "procedurekind.h"

#include "radardevices.h"

#include "radarconfig.h"

#include <QCoreApplication>
#include <QString>

#include <optional>
#include <vector>

namespace radar::wizards {

enum class CheckStatus { Pending, Ok, Warning, Failed };

struct CheckItem {
    QString title;
    CheckStatus status = CheckStatus::Pending;
    QString reason;   // what was found, or why not
};

// The strongest echo of the band in a spectrum, against the band's median.
struct TargetCheck {
    bool found = false;
    double rangeM = 0;
    double marginDb = 0;  // peak above the band's median level
};

struct CheckInputs {
    bool connected = false;
    QString connectionReason;            // the client's state reason
    std::optional<bool> lockHeld;        // nullopt: not asked yet
    std::optional<client::DeviceInfo> devices;
    QString devicesError;
    bool autoHandSteps = false;          // the simulator stands in for the hands
    std::optional<TargetCheck> target;
    QString targetError;
};

class CheckModel {
    Q_DECLARE_TR_FUNCTIONS(radar::wizards::CheckModel)
public:
    static constexpr double kTargetMarginDb = 10.0;

    static std::vector<CheckItem> evaluate(ProcedureKind kind, const CheckInputs &in);
    // Nothing failed and nothing pending (warnings allowed: hand steps are possible).
    static bool passed(const std::vector<CheckItem> &items);
    static TargetCheck findTarget(const std::vector<float> &spectrumDb, const RadarConfig &config);

private:
    static CheckItem devicesItem(ProcedureKind kind, const CheckInputs &in);
    static CheckItem targetItem(ProcedureKind kind, const CheckInputs &in);
};

} // namespace radar::wizards
