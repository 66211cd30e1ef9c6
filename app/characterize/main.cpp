// radar-characterize (cli.md): the workbench's characterization procedures without a GUI, on the
// same core code (core/characterization). Every run is a recording, annotated with its steps,
// from which `radar-characterize analyse` rebuilds the report exactly.
// Exit 0 on success, 1 on a runtime failure (the recording keeps what was measured), 2 on bad
// usage; one sentence per failure on stderr.

#include "characterizeoptions.h"
#include "characterizerun.h"
#include "recordedrun.h"
#include "reportfiles.h"
#include "stopsignal.h"

#include "radar/version.h"
#include "reportjson.h"

#include <cstdio>
#include <string>

namespace {

int usageError(const std::string &message)
{
    std::fprintf(stderr, "radar-characterize: %s (see radar-characterize --help)\n", message.c_str());
    return 2;
}

int failure(const std::string &message)
{
    std::fprintf(stderr, "radar-characterize: %s\n", message.c_str());
    return 1;
}

int analyse(const radar::characterize::CharacterizeOptions &o)
{
    radar::characterization::AnyRun run;
    std::string error;
    if (!radar::characterize::loadRecordedRun(o.recording, run, error))
        return failure(error);
    const auto report = radar::characterization::reportJson(run, radar::characterize::reportPathOf(o.recording));
    if (!radar::characterize::writeReportFiles(o, report, radar::characterization::reportCsv(run), error))
        return failure(error);
    return 0;
}

} // namespace

int main(int argc, char **argv)
{
    radar::characterize::CharacterizeOptions o;
    const auto parsed = radar::characterize::parseOptions(argc, argv, o);
    switch (parsed.action) {
    case radar::characterize::ParseResult::Action::Help:
        std::fputs(radar::characterize::usageText(), stdout);
        return 0;
    case radar::characterize::ParseResult::Action::Version:
        std::printf("radar-characterize %s\n", radar::kVersion);
        return 0;
    case radar::characterize::ParseResult::Action::BadUsage:
        return usageError(parsed.message);
    case radar::characterize::ParseResult::Action::Run:
        break;
    }
    if (!o.pdf.empty() && !radar::characterize::pdfSupported())
        return usageError("--pdf: this radar-characterize was built without PDF export (it needs Qt); use --out and --csv");
    if (o.procedure == "analyse")
        return analyse(o);
    radar::cli::startStopSignalThread();
    radar::characterize::CharacterizeRun run(o);
    const auto outcome = run.execute();
    if (outcome.code == 2)
        return usageError(outcome.message);
    if (outcome.code != 0)
        return failure(outcome.message);
    return 0;
}
