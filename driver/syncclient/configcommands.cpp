#include "configcommands.h"

#include "numbertext.h"
#include "validation.h"

#include <functional>

namespace radar::client {

namespace {

struct Step {
    std::string command;
    std::function<void(RadarConfig &)> apply;
};

// The C locale's decimal point: the server reads "2.5e+08", never the "2,5e+08" of cs_CZ.
std::string number(double v)
{
    return numberText(v, 12);
}

std::vector<Step> differingSteps(const RadarConfig &from, const RadarConfig &to)
{
    static const char *patterns[] = {"SAW", "TRI"};
    static const char *windows[] = {"RECT", "HANN", "HAMM", "BLAC"};
    static const char *modes[] = {"MAX", "THR", "CFAR"};
    std::vector<Step> steps;
    auto add = [&](bool differs, std::string command, std::function<void(RadarConfig &)> apply) {
        if (differs)
            steps.push_back({std::move(command), std::move(apply)});
    };
    add(from.dds.pattern != to.dds.pattern, std::string("CONF:DDS:PATT ") + patterns[static_cast<int>(to.dds.pattern)],
        [&to](RadarConfig &c) { c.dds.pattern = to.dds.pattern; });
    add(from.dds.fstart != to.dds.fstart, "CONF:DDS:FST " + std::to_string(to.dds.fstart), [&to](RadarConfig &c) { c.dds.fstart = to.dds.fstart; });
    add(from.dds.slope != to.dds.slope, "CONF:DDS:SLOP " + std::to_string(to.dds.slope), [&to](RadarConfig &c) { c.dds.slope = to.dds.slope; });
    add(from.dds.nincr != to.dds.nincr, "CONF:DDS:NINC " + std::to_string(to.dds.nincr), [&to](RadarConfig &c) { c.dds.nincr = to.dds.nincr; });
    add(from.dds.bandwidthHz != to.dds.bandwidthHz, "CONF:DDS:BWID " + number(to.dds.bandwidthHz),
        [&to](RadarConfig &c) { c.dds.bandwidthHz = to.dds.bandwidthHz; });
    add(from.adc.divider != to.adc.divider, "CONF:ADC:DIV " + std::to_string(to.adc.divider), [&to](RadarConfig &c) { c.adc.divider = to.adc.divider; });
    add(from.adc.samples != to.adc.samples, "CONF:ADC:SAMP " + std::to_string(to.adc.samples), [&to](RadarConfig &c) { c.adc.samples = to.adc.samples; });
    add(from.processing.window != to.processing.window, std::string("CONF:PROC:WIND ") + windows[static_cast<int>(to.processing.window)],
        [&to](RadarConfig &c) { c.processing.window = to.processing.window; });
    add(from.processing.padding != to.processing.padding, "CONF:PROC:PAD " + std::to_string(to.processing.padding),
        [&to](RadarConfig &c) { c.processing.padding = to.processing.padding; });
    add(from.detector.mode != to.detector.mode, std::string("CONF:DET:MODE ") + modes[static_cast<int>(to.detector.mode)],
        [&to](RadarConfig &c) { c.detector.mode = to.detector.mode; });
    add(from.detector.thresholdDb != to.detector.thresholdDb, "CONF:DET:THR " + number(to.detector.thresholdDb),
        [&to](RadarConfig &c) { c.detector.thresholdDb = to.detector.thresholdDb; });
    return steps;
}

// Depth-first search over orders, pruned at the first invalid intermediate configuration.
bool search(const RadarConfig &current, std::vector<Step> &steps, std::vector<bool> &used, std::vector<std::string> &order)
{
    if (order.size() == steps.size())
        return true;
    for (std::size_t i = 0; i < steps.size(); ++i) {
        if (used[i])
            continue;
        RadarConfig next = current;
        steps[i].apply(next);
        if (!validate(next).empty())
            continue;
        used[i] = true;
        order.push_back(steps[i].command);
        if (search(next, steps, used, order))
            return true;
        order.pop_back();
        used[i] = false;
    }
    return false;
}

} // namespace

std::vector<std::string> configCommands(const RadarConfig &from, const RadarConfig &to)
{
    if (!validate(to).empty())
        return {};
    std::vector<Step> steps = differingSteps(from, to);
    std::vector<bool> used(steps.size(), false);
    std::vector<std::string> order;
    if (search(from, steps, used, order))
        return order;
    // No order keeps every step valid (the start itself may be invalid): send them as they are;
    // the server reports what it refuses.
    order.clear();
    for (const Step &s : steps)
        order.push_back(s.command);
    return order;
}

} // namespace radar::client
