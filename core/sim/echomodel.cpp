#include "echomodel.h"

#include "moverpath.h"
#include "noisesource.h"
#include "receiver.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace radar::sim {
namespace {

constexpr double kReferenceRcsDbsm = 10.0;   // the reference corner reflector
constexpr double kSurfaceReferenceM = 3.0;   // a surface at 3 m echoes like the reference reflector at 3 m
constexpr double kStrongReflectorDbsm = 0.0; // multipath needs a strong primary...
constexpr double kMirrorReflectivityDb = -6.0; // ...and a reflective secondary
constexpr double kMinAmplitude = 1e-9;       // below the ADC's resolution by far
constexpr double kMinRangeM = 0.05;
constexpr double kSampleHalfWidthM = 50.0;   // "large enough to fill the beam"
constexpr double kSampleHeightM = 1000.0;

constexpr double kScatterSpacingM = 0.25;  // diffuse scatterers along a rough surface
constexpr double kScatterGainFloor = 0.05;  // beam gain below which a scatterer is left out (-13 dB; 96 % of the beam is inside)

// The fixed random phase of scatterer j of surface i: a rough surface's speckle, the same on
// every acquisition.
double scatterPhase(int surface, int j)
{
    std::uint64_t state = (static_cast<std::uint64_t>(surface) << 32) ^ static_cast<std::uint32_t>(j);
    return 2.0 * kPi * static_cast<double>(splitmix64(state) >> 11) * 0x1.0p-53;
}

double lobeK(double widthDeg)
{
    const double half = degToRad(widthDeg) / 2.0;
    return std::log(2.0) / (half * half);
}

} // namespace

EchoModel::EchoModel(const Scene &scene)
    : m_reflectors(scene.reflectors), m_movers(scene.movers), m_beam(scene.sensor), m_sampleDistanceM(scene.sampleDistanceM)
{
    for (const auto &[name, m] : scene.materials) {
        m_names.push_back(name);
        m_materials.push_back(m);
        // Two specular bounces (out and back) in multipath, each keeping 10^(reflectivity/10).
        const double mirror = m.reflectivityDb >= kMirrorReflectivityDb ? std::min(1.0, std::pow(10.0, m.reflectivityDb / 10.0)) : 0.0;
        m_responses.push_back({lobeK(m.visibilityDeg), std::pow(10.0, m.diffuseDb / 10.0), mirror});
    }
    for (std::size_t i = 0; i < scene.walls.size(); ++i) {
        const Wall &w = scene.walls[i];
        m_surfaces.push_back({Vec2(w.from), Vec2(w.to), w.height[0], w.height[1], materialIndex(w.material),
                              EchoKind::Surface, static_cast<int>(i)});
    }
    int source = static_cast<int>(scene.walls.size());
    for (const Polygon &p : scene.polygons) {
        for (std::size_t k = 0; k < p.points.size(); ++k)
            m_surfaces.push_back({Vec2(p.points[k]), Vec2(p.points[(k + 1) % p.points.size()]), p.height[0], p.height[1],
                                  materialIndex(p.material), EchoKind::Surface, source++});
    }
}

int EchoModel::materialIndex(const std::string &name) const
{
    const auto it = std::find(m_names.begin(), m_names.end(), name);
    return it == m_names.end() ? -1 : static_cast<int>(it - m_names.begin());
}

double EchoModel::pointAmplitude(double rcsDbsm, double rangeM)
{
    return Receiver::radarConstant() * std::pow(10.0, rcsDbsm / 20.0) / (rangeM * rangeM);
}

double EchoModel::surfaceAmplitude(double rangeM)
{
    return Receiver::radarConstant() * std::pow(10.0, kReferenceRcsDbsm / 20.0) / (kSurfaceReferenceM * rangeM);
}

EchoModel::Pose EchoModel::pose(const SensorState &s) const
{
    Pose p;
    p.boresight = degToRad(s.headingDeg + s.panDeg + s.sweeperDeg);
    p.tilt = degToRad(s.tiltDeg);
    p.p = Vec2(s.x, s.y) + Vec2(std::cos(p.boresight), std::sin(p.boresight)) * s.stageM;
    p.z = s.z;
    return p;
}

double EchoModel::transmission(const std::vector<Surface> &surfaces, Vec2 from, double zFrom, Vec2 to, double zTo, int skip,
                               const MaterialFactors &f) const
{
    double t = 1.0;
    for (std::size_t i = 0; i < surfaces.size(); ++i) {
        if (static_cast<int>(i) == skip)
            continue;
        const Surface &s = surfaces[i];
        const auto u = crossing(from, to, s.a, s.b);
        if (!u)
            continue;
        const double z = zFrom + *u * (zTo - zFrom);
        if (z >= s.bottom && z <= s.top)
            t *= f.transmit[static_cast<std::size_t>(s.material)];
    }
    return t;
}

void EchoModel::pointEcho(const std::vector<Surface> &surfaces, const Pose &pose, Vec2 at, double z, double rcsDbsm,
                          const MaterialFactors &f, Echo echo, std::vector<Echo> &out) const
{
    const Vec2 d = at - pose.p;
    const double horizontal = d.norm();
    const double range = std::hypot(horizontal, z - pose.z);
    if (range < kMinRangeM)
        return;
    const double az = std::atan2(d.y, d.x) - pose.boresight;
    const double el = std::atan2(z - pose.z, horizontal) - pose.tilt;
    const double g = m_beam.gain(az, el);
    if (g <= 0)
        return;
    echo.amplitude = pointAmplitude(rcsDbsm, range) * std::sqrt(g) * transmission(surfaces, pose.p, pose.z, at, z, -1, f);
    if (echo.amplitude < kMinAmplitude)
        return;
    echo.rangeM = range;
    echo.x = at.x, echo.y = at.y, echo.z = z;
    out.push_back(echo);
}

void EchoModel::surfaceEcho(const std::vector<Surface> &surfaces, int index, const Pose &pose, const MaterialFactors &f,
                            std::vector<Echo> &out) const
{
    const Surface &s = surfaces[static_cast<std::size_t>(index)];
    const Response &m = m_responses[static_cast<std::size_t>(s.material)];
    // Both ends behind the antenna's plane: all of it is, and the shielded back sees nothing.
    const Vec2 ahead(std::cos(pose.boresight), std::sin(pose.boresight));
    if ((s.a - pose.p).dot(ahead) <= 0 && (s.b - pose.p).dot(ahead) <= 0)
        return;
    const Vec2 dir = s.b - s.a;
    const Vec2 foot = s.a + dir * ((pose.p - s.a).dot(dir) / dir.dot(dir));
    const double dPerp = (foot - pose.p).norm();
    if (dPerp < kMinRangeM)
        return;
    // Angles measured from the surface normal (= incidence angle), as seen from the sensor.
    const double normal = std::atan2(foot.y - pose.p.y, foot.x - pose.p.x);
    const double alphaA = wrapPi(std::atan2(s.a.y - pose.p.y, s.a.x - pose.p.x) - normal);
    const double alphaB = wrapPi(std::atan2(s.b.y - pose.p.y, s.b.x - pose.p.x) - normal);
    const double lo = std::min(alphaA, alphaB), hi = std::max(alphaA, alphaB);
    const double footOffset = wrapPi(normal - pose.boresight); // boresight angle of the normal
    const double kSpec = m.specularK, floor = m.floor;
    // A scene's surfaces are rough: their diffuse part comes from the whole strip the beam
    // lights (diffuseEchoes). The SIMulation:SAMPle stays one echo with the floor included, as
    // the materials procedure and its calibration assume a sample filling the beam head on.
    const bool rough = s.kind != EchoKind::Sample;
    const double diffuseHere = rough ? 0.0 : floor;
    auto response = [&](double alpha) {
        return m_beam.azimuthGain(footOffset + alpha) * (diffuseHere + (1.0 - floor) * std::exp(-kSpec * alpha * alpha));
    };
    // The surface answers from where the boresight meets it, at the material's response to the
    // boresight's incidence angle: exactly what the thesis' 6.2.2 procedure (the sensor aimed
    // at one spot from several angles) measures as visibility_deg and diffuse_db. When the
    // boresight misses the segment, from its end nearest the boresight, through the beam's edge.
    const double alpha = std::clamp(-footOffset, lo, hi);
    double g = response(alpha);
    const double horizontal = dPerp / std::cos(alpha);
    const Vec2 at = pose.p + Vec2(std::cos(normal + alpha), std::sin(normal + alpha)) * horizontal;
    // A vertical surface reflects specularly only a horizontal ray; a sensor above or below it
    // sees its nearest edge through the diffuse floor.
    double z = pose.z;
    if (pose.z < s.bottom || pose.z > s.top) {
        z = std::clamp(pose.z, s.bottom, s.top);
        g = rough ? 0.0 : g * floor; // a rough surface's diffuse strip still answers
    }
    const double el = std::atan2(z - pose.z, horizontal) - pose.tilt;
    g *= m_beam.elevationGain(el);
    const double range = std::hypot(horizontal, z - pose.z);
    Echo e;
    e.kind = s.kind;
    e.source = s.source;
    e.phaseRad = kPi;
    e.amplitude = surfaceAmplitude(range) * f.reflect[static_cast<std::size_t>(s.material)] * std::sqrt(g) *
                  transmission(surfaces, pose.p, pose.z, at, z, index, f);
    if (e.amplitude >= kMinAmplitude && g > 0) {
        e.rangeM = range;
        e.x = at.x, e.y = at.y, e.z = z;
        out.push_back(e);
    }
    if (rough)
        diffuseEchoes(surfaces, index, pose, f, out);
}

void EchoModel::diffuseEchoes(const std::vector<Surface> &surfaces, int index, const Pose &pose, const MaterialFactors &f,
                              std::vector<Echo> &out) const
{
    // Scatterers every 25 cm along the surface (less than a range bin apart in range, so an
    // oblique wall is a plateau, not a comb), each with its own range, beam gain and fixed
    // random phase; each carries the diffuse floor times its share of the beam (the angle it
    // subtends, weighted by the two-way gain, over the beam's integral), so a surface filling
    // the beam returns the floor in total, spread over the ranges the beam lights. Seen at a
    // high angle that is a low, wide plateau rather than a peak: the walls fade as in 6.2.2.
    const Surface &s = surfaces[static_cast<std::size_t>(index)];
    const double floor = m_responses[static_cast<std::size_t>(s.material)].floor;
    const Vec2 along = s.b - s.a;
    const double length = along.norm();
    const Vec2 u = along * (1.0 / length);
    const Vec2 normal(-u.y, u.x);
    const double k = m_beam.azimuthCoefficient();
    const double cosMax = std::cos(std::sqrt(std::log(1.0 / kScatterGainFloor) / k));
    const Vec2 ahead(std::cos(pose.boresight), std::sin(pose.boresight));
    const double beamIntegral = std::sqrt(kPi / k); // of exp(-k theta^2)
    const int count = std::max(1, static_cast<int>(std::ceil(length / kScatterSpacingM)));
    const double step = length / count;
    const double z = std::clamp(pose.z, s.bottom, s.top);
    const double reflect = f.reflect[static_cast<std::size_t>(s.material)];
    for (int j = 0; j < count; ++j) {
        const Vec2 q = s.a + u * ((j + 0.5) * step);
        const Vec2 d = q - pose.p;
        const double rho = d.norm();
        if (rho < kMinRangeM)
            continue;
        // Outside the beam's cone by a dot product first: most of a scene's surface is.
        const double forward = d.dot(ahead), across = ahead.cross(d);
        if (forward < rho * cosMax)
            continue;
        const double theta = std::atan2(across, forward);
        const double subtended = step * std::abs(normal.dot(d)) / (rho * rho);
        const double el = std::atan2(z - pose.z, rho) - pose.tilt;
        const double g = floor * m_beam.azimuthGain(theta) * subtended / beamIntegral * m_beam.elevationGain(el);
        const double range = std::hypot(rho, z - pose.z);
        Echo e;
        e.kind = s.kind;
        e.source = s.source;
        e.phaseRad = scatterPhase(index, j);
        e.amplitude = surfaceAmplitude(range) * reflect * std::sqrt(g) * transmission(surfaces, pose.p, pose.z, q, z, index, f);
        if (e.amplitude < kMinAmplitude)
            continue;
        e.rangeM = range;
        e.x = q.x, e.y = q.y, e.z = z;
        out.push_back(e);
    }
}

void EchoModel::multipathEchoes(const std::vector<Surface> &surfaces, const Pose &pose, const MaterialFactors &f,
                                std::vector<Echo> &out) const
{
    for (std::size_t r = 0; r < m_reflectors.size(); ++r) {
        const Reflector &ref = m_reflectors[r];
        if (ref.rcsDbsm < kStrongReflectorDbsm)
            continue;
        const Vec2 target(ref.position[0], ref.position[1]);
        for (std::size_t i = 0; i < surfaces.size(); ++i) {
            const Surface &s = surfaces[i];
            const double mirrorPower = m_responses[static_cast<std::size_t>(s.material)].mirrorPower;
            if (mirrorPower <= 0 || side(pose.p, s.a, s.b) * side(target, s.a, s.b) <= 0)
                continue;
            const Vec2 image = mirror(target, s.a, s.b);
            const auto u = crossing(pose.p, image, s.a, s.b);
            if (!u)
                continue;
            const double zBounce = pose.z + *u * (ref.position[2] - pose.z);
            if (zBounce < s.bottom || zBounce > s.top)
                continue;
            const Vec2 bounce = pose.p + (image - pose.p) * *u;
            const std::size_t before = out.size();
            Echo e;
            e.kind = EchoKind::Multipath;
            e.source = static_cast<int>(r);
            pointEcho({}, pose, image, ref.position[2], ref.rcsDbsm, f, e, out);
            if (out.size() == before)
                continue;
            Echo &x = out.back();
            x.amplitude *= mirrorPower * transmission(surfaces, pose.p, pose.z, bounce, zBounce, static_cast<int>(i), f) *
                           transmission(surfaces, bounce, zBounce, target, ref.position[2], static_cast<int>(i), f);
            if (x.amplitude < kMinAmplitude)
                out.pop_back();
        }
    }
}

void EchoModel::echoes(const SensorState &state, double tS, const MaterialFactors &f, std::vector<Echo> &out) const
{
    out.clear();
    const double numbers[] = {state.x, state.y, state.z, state.headingDeg, state.panDeg, state.tiltDeg, state.sweeperDeg,
                              state.stageM, tS};
    for (double v : numbers)
        if (!std::isfinite(v))
            return; // a sensor nowhere sees nothing (and no NaN reaches the ADC)
    const Pose p = pose(state);
    std::vector<Surface> local;
    const std::vector<Surface> *surfaces = &m_surfaces;
    if (state.sampleMaterial) {
        // The sample stands across the beam at the scene's sample distance, filling it.
        const int mat = materialIndex(*state.sampleMaterial);
        if (mat >= 0) {
            local = m_surfaces;
            const Vec2 ahead(std::cos(p.boresight), std::sin(p.boresight));
            const Vec2 across(-ahead.y, ahead.x);
            const Vec2 centre = p.p + ahead * m_sampleDistanceM;
            local.push_back({centre - across * kSampleHalfWidthM, centre + across * kSampleHalfWidthM, -kSampleHeightM,
                             kSampleHeightM, mat, EchoKind::Sample, -1});
            surfaces = &local;
        }
    }
    for (std::size_t i = 0; i < surfaces->size(); ++i)
        surfaceEcho(*surfaces, static_cast<int>(i), p, f, out);
    for (std::size_t i = 0; i < m_reflectors.size(); ++i) {
        const Reflector &r = m_reflectors[i];
        Echo e;
        e.kind = EchoKind::Reflector;
        e.source = static_cast<int>(i);
        pointEcho(*surfaces, p, Vec2(r.position[0], r.position[1]), r.position[2], r.rcsDbsm, f, e, out);
    }
    for (std::size_t i = 0; i < m_movers.size(); ++i) {
        const Mover &m = m_movers[i];
        const MoverState ms = moverState(m, tS);
        Echo e;
        e.kind = EchoKind::Mover;
        e.source = static_cast<int>(i);
        const Vec2 los = ms.position - p.p;
        const double dist = los.norm();
        e.radialSpeedMps = dist > 0 ? -ms.velocity.dot(los) / dist : 0.0;
        pointEcho(*surfaces, p, ms.position, m.z < 0 ? p.z : m.z, m.rcsDbsm, f, e, out);
    }
    multipathEchoes(*surfaces, p, f, out);
}

} // namespace radar::sim
