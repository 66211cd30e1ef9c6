#pragma once
// The sensor's two-way (transmit x receive) antenna pattern, as power gains relative to the
// boresight, separable in azimuth and elevation offsets from the boresight.
//
// Azimuth: a Gaussian lobe whose two-way half-power width is the scene's azimuth_hpbw_deg
// (the thesis measured 26 deg and no sidelobes), down to a -50 dB floor, nothing behind.
// Elevation "lambda" (thesis 6.1.1, Fig. 6.3a): a main lobe (two-way half-power width 9 deg)
// with first sidelobes peaking at +-14.5 deg and -1 dB and second sidelobes peaking at +-25.5
// deg and -4.5 dB, each lobe a sin^2 arch so that there are true nulls between them (down to a
// -30 dB floor), about 62 deg in total. Or a Gaussian lobe of a given half-power width.

#include "scene.h"

namespace radar::sim {

class BeamPattern {
public:
    BeamPattern() = default;
    explicit BeamPattern(const SensorSpec &sensor);

    double azimuthGain(double offsetRad) const;   // two-way power gain, 0..1
    double elevationGain(double offsetRad) const; // two-way power gain, 0..1
    double gain(double azimuthOffsetRad, double elevationOffsetRad) const
    {
        return azimuthGain(azimuthOffsetRad) * elevationGain(elevationOffsetRad);
    }
    // Coefficient k of the azimuth lobe exp(-k a^2) (a in radians), used by the echo model to
    // find where a flat surface is seen best.
    double azimuthCoefficient() const { return m_azK; }

    struct Lobe {
        double fromDeg, toDeg, levelDb;
    };
    static const Lobe *lambdaLobes(int &count); // the lambda elevation lobes, for tests and docs

private:
    double m_azK = 0;   // ln-gain per rad^2
    double m_elK = 0;
    bool m_lambda = true;
};

} // namespace radar::sim
