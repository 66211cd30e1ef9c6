#include "installpaths.h"

#include <filesystem>
#include <system_error>

namespace radar::server {

namespace fs = std::filesystem;

std::string programDir()
{
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    return ec ? std::string() : exe.parent_path().string();
}

std::string defaultScenePath(const std::string &programDir, const std::string &sourceDir)
{
    // The installed copy wins: a source tree named at build time may since have moved on.
    if (!programDir.empty()) {
        const fs::path installed = fs::path(programDir) / ".." / "share" / "radar-workbench" / "scenes" / "default.json";
        std::error_code ec;
        if (fs::is_regular_file(installed, ec))
            return installed.lexically_normal().string();
    }
    if (sourceDir.empty())
        return {};
    return (fs::path(sourceDir) / "resources" / "scenes" / "default.json").string();
}

} // namespace radar::server
