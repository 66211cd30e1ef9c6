#pragma once
// The geometric and electromagnetic model of a scene: which echoes reach the sensor in a given
// state, with what path length, amplitude, phase and radial speed.
//
//  - Point targets (reflectors, movers): radar equation, amplitude K sqrt(rcs) sqrt(g) / R^2
//    (R^-4 power), g the two-way beam gain in their direction.
//  - Flat surfaces (walls, polygon edges, the SIMulation:SAMPle sample): a specular part and a
//    diffuse part. The specular part answers from the point where the boresight meets the
//    surface (or, when the boresight misses it, from its end nearest the boresight, through the
//    beam's edge) with the material's lobe exp(-k a^2) at the incidence angle a there, half
//    power at a = visibility_deg/2: the thesis' 6.2.2 measurement (sensor aimed at one spot from
//    several angles) by construction, and for walls, whose visibility equals the beam width, the
//    same level as pure specular reflection off the normal's foot seen through the beam. The
//    diffuse part (floor diffuse_db) comes from scatterers every 25 cm along the surface, each
//    at its own range with its share of the beam and a fixed random phase (speckle): a wall seen
//    at a high angle is a low plateau over the ranges the beam lights, not a peak, so it fades
//    as the thesis observed. The sample keeps its floor in its single echo.
//    Power falls as R^-2 (image theory: a large flat surface returns the source's mirror image
//    at 2R), scaled by the material's calibrated reflection factor.
//  - Transmission: every surface a path crosses (within its height) multiplies the echo by the
//    material's calibrated transmission factor (two-way); this is also the occlusion model.
//  - First-order multipath: a strong reflector (>= 0 dBsm) seen through the mirror of a
//    reflective surface (reflectivity >= -6 dB) gives a false target at the image's range
//    (thesis 6.3.2: sensor - surface - reflector - surface - sensor).

#include "beampattern.h"
#include "echo.h"
#include "geometry.h"
#include "scene.h"
#include "simulator.h"

#include <string>
#include <vector>

namespace radar::sim {

// Calibrated per configuration (see calibration.h), by material index.
struct MaterialFactors {
    std::vector<double> reflect;  // amplitude factor of a surface's normal-incidence echo
    std::vector<double> transmit; // two-way amplitude factor of what is seen through it
};

class EchoModel {
public:
    EchoModel() = default;
    explicit EchoModel(const Scene &scene);

    int materialIndex(const std::string &name) const; // -1 when unknown
    int materialCount() const { return static_cast<int>(m_materials.size()); }
    const Material &material(int index) const { return m_materials[static_cast<std::size_t>(index)]; }
    const BeamPattern &beam() const { return m_beam; }

    void echoes(const SensorState &state, double tS, const MaterialFactors &factors, std::vector<Echo> &out) const;

    // Amplitudes shared with the calibration: a point target and a flat surface at normal
    // incidence before any beam, material or transmission factor.
    static double pointAmplitude(double rcsDbsm, double rangeM);
    static double surfaceAmplitude(double rangeM);

private:
    struct Surface {
        Vec2 a, b;
        double bottom = 0, top = 0;
        int material = 0;
        EchoKind kind = EchoKind::Surface;
        int source = 0;
    };
    struct Pose {
        Vec2 p;
        double z = 0;
        double boresight = 0; // world azimuth, rad
        double tilt = 0;
    };

    Pose pose(const SensorState &state) const;
    double transmission(const std::vector<Surface> &surfaces, Vec2 from, double zFrom, Vec2 to, double zTo, int skip,
                        const MaterialFactors &f) const;
    void pointEcho(const std::vector<Surface> &surfaces, const Pose &pose, Vec2 at, double z, double rcsDbsm,
                   const MaterialFactors &f, Echo echo, std::vector<Echo> &out) const;
    void surfaceEcho(const std::vector<Surface> &surfaces, int index, const Pose &pose, const MaterialFactors &f,
                     std::vector<Echo> &out) const;
    void diffuseEchoes(const std::vector<Surface> &surfaces, int index, const Pose &pose, const MaterialFactors &f,
                       std::vector<Echo> &out) const;
    void multipathEchoes(const std::vector<Surface> &surfaces, const Pose &pose, const MaterialFactors &f,
                         std::vector<Echo> &out) const;

    struct Response {
        double specularK = 0;   // exp(-k a^2) lobe of the incidence response
        double floor = 0;       // diffuse floor, linear power
        double mirrorPower = 0; // power kept per specular bounce (multipath), 0 = not a mirror
    };

    std::vector<Material> m_materials;
    std::vector<Response> m_responses;
    std::vector<std::string> m_names;
    std::vector<Surface> m_surfaces;
    std::vector<Reflector> m_reflectors;
    std::vector<Mover> m_movers;
    BeamPattern m_beam;
    double m_sampleDistanceM = 3.0;
};

} // namespace radar::sim
