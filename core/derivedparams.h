#pragma once
// Physics derived from a configuration. One implementation, used by the server
// (CONFigure:DERived?), the GUI's parameter panel, the simulator and the processing chain.

#include "radarconfig.h"

#include <string>
#include <vector>

namespace radar {

struct DerivedParams {
    int step = 0;                  // DDS STEP register, round(BW / (NINCR * 6103.515625 Hz))
    double startHz = 0;            // RF start frequency
    double sweepS = 0;             // one ramp's duration T
    double bandwidthHz = 0;        // real bandwidth after STEP rounding
    double carrierHz = 0;          // centre of the sweep
    double wavelengthM = 0;
    double sampleRateHz = 0;       // after decimation
    int fftLength = 0;             // samples * padding
    int binCount = 0;              // fftLength / 2 + 1 (DC to Nyquist)
    double binHz = 0;
    double rangePerHzM = 0;        // c T / (2 BW)
    double binM = 0;
    double rangeResolutionM = 0;   // c / (2 BW): two targets closer than this merge
    double rangeMinM = 0;          // 1 kHz band edge
    double rangeMaxM = 0;          // lower of the 32 kHz edge and Nyquist
    double unambiguousRangeM = 0;  // c T / 2 (thesis eq. 3.4)
    double captureS = 0;
    double samplesPerRamp = 0;
    double rampsPerCapture = 0;
    bool wholeRamps = false;       // the capture holds a whole number of ramps (within 5 % of one)
    int transitionSamples = 0;     // invalid samples at the start of each ramp
    bool perRampFits = false;      // a whole ramp of at least 8 valid samples: per-ramp processing can run
    double framePeriodS = 0;       // capture plus the module's overhead
    double frameRateHz = 0;        // expected acquisitions per second
    std::vector<std::string> warnings;

    int binOfRange(double rangeM) const;    // nearest bin, clamped to [0, binCount-1]
    double rangeOfBin(double bin) const { return bin * binM; }
};

// Precondition: the configuration passed validate() (validation.h); the result of an invalid
// configuration is unspecified but never crashes.
DerivedParams derive(const RadarConfig &config);

} // namespace radar
