#pragma once
// What a recording holds beside its frames: the session, the configurations keyed by
// config_id, poses, device angles, gaps and annotations. Plain data shared by the Recorder,
// the RecordingReader, the ReplaySource and the exporters.

#include <cstdint>
#include <string>

namespace radar::recording {

struct SessionInfo {
    int formatVersion = 0;        // filled in by the recorder / reader
    std::string softwareVersion;  // radar::kVersion of the program that recorded
    std::string idn;              // the server's *IDN? answer
    std::string source;           // where the frames came from, e.g. "tcp://127.0.0.1:5025"
    std::uint64_t startNs = 0;    // recording start, ns since the Unix epoch
    std::string startUtc;         // the same as ISO 8601, for people reading the file
    std::string sceneJson;        // the simulator's scene when simulated, else empty (v2)
};

struct ConfigRecord {
    std::uint32_t configId = 0;
    std::string json;             // the CONFigure:ALL? answer
    std::string derivedJson;      // the CONFigure:DERived? answer
    std::uint64_t firstNs = 0;    // when the recorder first met it (v2; 0 in v1 files)
};

// seq values firstSeq..lastSeq (inclusive) were never received.
struct GapRecord {
    std::uint64_t firstSeq = 0;
    std::uint64_t lastSeq = 0;
    std::uint64_t tNs = 0;        // when the recorder noticed
    std::uint64_t missed() const { return lastSeq - firstSeq + 1; }
};

struct PoseRecord {
    std::uint64_t tNs = 0;
    double x = 0, y = 0, z = 0, headingDeg = 0;
    std::string source;           // "frame", "localisation", "wizard", ...
};

// Sweeper, pan and tilt in degrees; "stage" in metres (the linear stage has a position).
struct DeviceAngleRecord {
    std::uint64_t tNs = 0;
    std::string device;
    double value = 0;
};

struct AnnotationRecord {
    std::uint64_t tNs = 0;
    std::string kind;             // "note", "wizard_step", ...
    std::string text;
    std::int64_t seq = -1;        // frame it refers to, -1 when none
};

} // namespace radar::recording
