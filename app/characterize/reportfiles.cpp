#include "reportfiles.h"

#include "rangecalibration.h"

#ifdef RADAR_CHARACTERIZE_PDF
#include "pdfreport.h"
#endif

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace radar::characterize {

bool writeFileAtomically(const std::string &path, const std::string &text, std::string &error)
{
    const std::string temporary = path + ".tmp-" + std::to_string(::getpid());
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out << text;
        out.flush();
        if (!out) {
            error = "cannot write " + path + ": " + std::strerror(errno);
            std::error_code ignored;
            std::filesystem::remove(temporary, ignored);
            return false;
        }
    }
    std::error_code ec;
    std::filesystem::rename(temporary, path, ec);
    if (ec) {
        error = "cannot write " + path + ": " + ec.message();
        std::filesystem::remove(temporary, ec);
        return false;
    }
    return true;
}

bool pdfSupported()
{
#ifdef RADAR_CHARACTERIZE_PDF
    return true;
#else
    return false;
#endif
}

bool writeReportFiles(const CharacterizeOptions &o, const nlohmann::json &report, const std::string &csv,
                      std::string &error)
{
    // Numbers as nlohmann writes them: the shortest text that reads back equal, in any locale.
    if (!writeFileAtomically(o.out, report.dump(2) + "\n", error))
        return false;
    if (!o.csv.empty() && !writeFileAtomically(o.csv, csv, error))
        return false;
#ifdef RADAR_CHARACTERIZE_PDF
    if (!o.pdf.empty()) {
        const std::string temporary = o.pdf + ".tmp-" + std::to_string(::getpid());
        std::error_code ec;
        if (!writePdfReport(report, temporary, error)) {
            std::filesystem::remove(temporary, ec);
            return false;
        }
        std::filesystem::rename(temporary, o.pdf, ec);
        if (ec) {
            error = "cannot write " + o.pdf + ": " + ec.message();
            std::filesystem::remove(temporary, ec);
            return false;
        }
    }
#endif
    // Last: a run without a usable fit still leaves its whole report.
    if (!o.saveCalibration.empty()) {
        RangeCalibration calibration;
        if (!rangeCalibrationFromReport(report, utcTimestampNow(), calibration, error)) {
            error = "--save-calibration " + o.saveCalibration + ": " + error;
            return false;
        }
        if (!saveRangeCalibration(o.saveCalibration, calibration, error))
            return false;
    }
    return true;
}

} // namespace radar::characterize
