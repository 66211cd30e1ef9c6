#include "checkmodel.h"

#include "spectrumreading.h"

#include <algorithm>

namespace radar::wizards {

std::vector<CheckItem> CheckModel::evaluate(ProcedureKind kind, const CheckInputs &in)
{
    std::vector<CheckItem> items;
    CheckItem link{tr("Connected to the radar server"), CheckStatus::Ok, in.connectionReason};
    if (!in.connected)
        link = {link.title, CheckStatus::Failed, tr("not connected: %1").arg(in.connectionReason.isEmpty() ? tr("no server") : in.connectionReason)};
    items.push_back(link);

    CheckItem lock{tr("Exclusive control (lock) held"), CheckStatus::Pending, tr("asking the server")};
    if (!in.connected)
        lock = {lock.title, CheckStatus::Failed, tr("needs the connection")};
    else if (in.lockHeld)
        lock = *in.lockHeld ? CheckItem{lock.title, CheckStatus::Ok, tr("this workbench holds the lock")}
                            : CheckItem{lock.title, CheckStatus::Failed,
                                        tr("another connection holds the lock; close it or wait until it lets go, then check again")};
    items.push_back(lock);
    items.push_back(devicesItem(kind, in));
    items.push_back(targetItem(kind, in));
    return items;
}

CheckItem CheckModel::devicesItem(ProcedureKind kind, const CheckInputs &in)
{
    CheckItem item{tr("Devices present"), CheckStatus::Pending, tr("asking the server")};
    if (!in.devicesError.isEmpty())
        return {item.title, CheckStatus::Failed, in.devicesError};
    if (!in.connected)
        return {item.title, CheckStatus::Failed, tr("needs the connection")};
    if (!in.devices)
        return item;
    const client::DeviceInfo &d = *in.devices;
    const bool sim = d.simulation && in.autoHandSteps;
    switch (kind) {
    case ProcedureKind::Beam:
        if (d.panTilt)
            return {item.title, CheckStatus::Ok, tr("pan-tilt unit found (PTU:PAN, PTU:TILT)")};
        return {item.title, CheckStatus::Warning, tr("no pan-tilt unit (PTU:PAN answers -241): you turn the sensor by hand at every node")};
    case ProcedureKind::Range:
        if (d.stage)
            return {item.title, CheckStatus::Ok, tr("linear stage found (STAGe:POSition)")};
        if (sim)
            return {item.title, CheckStatus::Ok, tr("no linear stage; the simulator moves the sensor (SIMulation:SENSor)")};
        return {item.title, CheckStatus::Warning, tr("no linear stage (STAGe:POSition answers -241): you move the sensor by hand at every step")};
    case ProcedureKind::Materials:
        if (sim)
            return {item.title, CheckStatus::Ok, tr("the simulator places the samples (SIMulation:SAMPle)")};
        return {item.title, CheckStatus::Warning, tr("you put each sample across the beam by hand")};
    case ProcedureKind::Visibility:
        if (sim)
            return {item.title, CheckStatus::Ok, tr("the simulator places the sensor around the spot (SIMulation:SENSor)")};
        return {item.title, CheckStatus::Warning, tr("you place the sensor at every angle by hand")};
    }
    return item;
}

CheckItem CheckModel::targetItem(ProcedureKind kind, const CheckInputs &in)
{
    const QString title = kind == ProcedureKind::Visibility ? tr("Surface seen") : tr("Target found");
    if (!in.targetError.isEmpty())
        return {title, CheckStatus::Failed, in.targetError};
    if (!in.connected)
        return {title, CheckStatus::Failed, tr("needs the connection")};
    if (!in.target)
        return {title, CheckStatus::Pending, tr("measuring")};
    const TargetCheck &t = *in.target;
    if (!t.found)
        return {title, CheckStatus::Failed,
                tr("no echo stands %1 dB above the noise in the band (strongest %2 dB at %3 m); aim the sensor at the target")
                    .arg(kTargetMarginDb)
                    .arg(t.marginDb, 0, 'f', 1)
                    .arg(t.rangeM, 0, 'f', 2)};
    return {title, CheckStatus::Ok, tr("strongest echo at %1 m, %2 dB above the noise").arg(t.rangeM, 0, 'f', 2).arg(t.marginDb, 0, 'f', 1)};
}

bool CheckModel::passed(const std::vector<CheckItem> &items)
{
    return std::none_of(items.begin(), items.end(),
                        [](const CheckItem &i) { return i.status == CheckStatus::Failed || i.status == CheckStatus::Pending; });
}

TargetCheck CheckModel::findTarget(const std::vector<float> &spectrumDb, const RadarConfig &config)
{
    using namespace characterization;
    TargetCheck t;
    const SpectrumGeometry g = geometryOf(config);
    std::vector<double> db(spectrumDb.begin(), spectrumDb.end());
    const int bin = strongestBin(db, g.firstBandBin, g.lastBandBin);
    if (bin < 0)
        return t;
    t.rangeM = bin * g.binM;
    t.marginDb = db[static_cast<std::size_t>(bin)] - bandMedianDb(db, g);
    t.found = t.marginDb >= kTargetMarginDb;
    return t;
}

} // namespace radar::wizards
