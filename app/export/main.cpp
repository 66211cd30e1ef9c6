// radar-export --recording FILE --format hdf5|csv|npy --out PATH (cli.md).
// Exit 0 on success, 1 when the recording cannot be read or the output cannot be written,
// 2 on bad usage; one sentence on stderr per failure.

#include "csvexporter.h"
#include "hdf5exporter.h"
#include "npyexporter.h"

#include "radar/version.h"
#include "recordingreader.h"

#include <cstdio>
#include <cstring>
#include <string>

namespace {

constexpr const char *kUsage =
    "Usage: radar-export --recording FILE --format hdf5|csv|npy --out PATH\n"
    "Exports a radar recording (docs/recording-format.md).\n"
    "  --recording FILE  the recording (.radrec, SQLite)\n"
    "  --format FORMAT   hdf5: one HDF5 file for MATLAB h5read / h5py (datasets one row per frame,\n"
    "                    configuration as attributes)\n"
    "                    csv:  range profiles, one row per frame (IF frames processed for their\n"
    "                    configuration), columns seq,t_ns,...,bin_m,db_0,db_1,...\n"
    "                    npy:  a directory of NumPy .npy arrays plus configs.json and session.json\n"
    "  --out PATH        output file (hdf5, csv) or directory (npy)\n"
    "  --help            this text\n"
    "  --version         the version\n";

int usageError(const std::string &message)
{
    std::fprintf(stderr, "radar-export: %s (see radar-export --help)\n", message.c_str());
    return 2;
}

int failure(const std::string &message)
{
    std::fprintf(stderr, "radar-export: %s\n", message.c_str());
    return 1;
}

} // namespace

int main(int argc, char **argv)
{
    std::string recording, format, out;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--help" || arg == "-h") {
            std::fputs(kUsage, stdout);
            return 0;
        }
        if (arg == "--version") {
            std::printf("radar-export %s\n", radar::kVersion);
            return 0;
        }
        std::string *target = arg == "--recording" ? &recording : arg == "--format" ? &format : arg == "--out" ? &out : nullptr;
        if (!target)
            return usageError("unknown option '" + arg + "'");
        if (i + 1 >= argc)
            return usageError(arg + " needs a value");
        *target = argv[++i];
    }
    if (recording.empty() || format.empty() || out.empty())
        return usageError(std::string("missing ") +
                          (recording.empty() ? "--recording FILE" : format.empty() ? "--format hdf5|csv|npy" : "--out PATH"));
    if (format != "hdf5" && format != "csv" && format != "npy")
        return usageError("unknown format '" + format + "' (allowed: hdf5, csv, npy)");

    radar::recording::RecordingReader reader;
    std::string error;
    if (!reader.open(recording, error))
        return failure(error);
    std::uint64_t frames = 0;
    bool ok = false;
    if (format == "hdf5") {
        radar::exporting::Hdf5Exporter e;
        ok = e.run(reader, out, error);
        frames = e.framesExported();
    } else if (format == "csv") {
        radar::exporting::CsvExporter e;
        ok = e.run(reader, out, error);
        frames = e.framesExported();
    } else {
        radar::exporting::NpyExporter e;
        ok = e.run(reader, out, error);
        frames = e.framesExported();
    }
    if (!ok)
        return failure("export of " + recording + " failed: " + error);
    std::printf("exported %llu frames to %s\n", static_cast<unsigned long long>(frames), out.c_str());
    return 0;
}
