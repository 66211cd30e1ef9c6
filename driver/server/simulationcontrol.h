#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace radar::server {

// SIMulation:* commands (sim backend only). Thread-safe: called from the network thread while
// the acquisition thread acquires.
class SimulationControl {
public:
    virtual ~SimulationControl() = default;
    virtual bool setSceneText(const std::string &json, std::string &error) = 0;
    virtual std::string sceneName() const = 0;
    virtual void setSensor(double x, double y, double z, double headingDeg) = 0;
    // Where the scene or SIMulation:SENSor put the sensor (x, y, z, heading_deg; before the
    // motion devices and a drive); none when the backend does not place one (SIM:SENS? ext).
    virtual std::optional<std::array<double, 4>> sensor() const { return std::nullopt; }
    virtual bool setSample(const std::optional<std::string> &material, std::string &error) = 0;
    virtual bool setDrive(bool on, double nowS, std::string &error) = 0;
    virtual bool drive() const = 0;
    virtual void setSeed(std::uint64_t seed) = 0;
};

} // namespace radar::server
