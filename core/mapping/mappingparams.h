#pragma once
// Every parameter of the mapping engine in one place, with the thesis' values as defaults
// (chapter 5; values the thesis leaves open are marked "chosen" and explained in
// docs/mapping.md). Loadable from JSON: unknown keys and bad values are errors naming the key.

#include <nlohmann/json_fwd.hpp>

#include <string>

namespace radar::mapping {

struct MappingParams {
    // Map representation (5.3).
    double resolutionM = 0.05;      // cell edge length
    int tileCells = 64;             // the grid grows in whole tiles of tileCells x tileCells
    double maxMapMB = 4096;         // a measurement that would grow the map beyond is refused

    // Sensor model (4.4.1, 5.5.1).
    double beamWidthDeg = 26.0;     // horizontal half-power beam width
    double rangeMinM = 0.8;         // nearer bins are below the 1 kHz IF band edge (chosen)
    double rangeMaxM = 25.0;        // r_max of eq. 5.5: the 32 kHz band edge of Table 4.1
    bool exactArc = false;          // false: the thesis' straight-line approximation of the arc

    // Measurement interpretation (5.4).
    int sharpenWidth = 9;           // window of eq. 5.1 in bins (chosen: N/2 = 4 bins = band-pass edge)
    double thresholdDb = 8.0;       // T on the sharpened profile, dB above the local mean (chosen)
    double occupiedHitOffset = 0.3; // p(M|O) = 1/2 + 0.3 (N-n)/N above T     (eq. 5.2)
    double occupiedMissOffset = 0.1;// p(M|O) = 1/2 - 0.1 (N-n)/N below T     (eq. 5.2)
    double freeHitOffset = 0.15;    // p(M|F) = 1/2 - 0.15 (N-n)/N above T    (eq. 5.3)
    double freeMissOffset = 0.05;   // p(M|F) = 1/2 + 0.05 (N-n)/N below T    (eq. 5.3)
    double interpolationStepM = 0;  // range step of the interpolated profile; 0 = resolution / 2

    // Update weighting (5.5.2).
    bool useNormals = true;         // |cos phi|^k term
    double cosExponent = 10.0;      // k: weight ~1/3 at 26 deg
    bool normalsFromTargets = false;// true: only echoes above T set normals (free cells have none)
    bool useRangeWeight = true;     // linear falloff term
    double rangeFalloff = 3.0;      // r_falloff: weight 1 at range 0, 1/r_falloff at r_max (chosen)

    // Confidence limiting (5.1.2).
    bool useConfidenceLimit = true;
    double directionBinDeg = 26.0;  // wall visibility angle (6.2.2); at most 16 bins
    double pMinAllDirections = 0.02;// p_min once every direction bin has been scanned (chosen)

    // Baseline (plain Bayes filter in log-odds, clamped as OctoMap does).
    double clampMin = 0.12;
    double clampMax = 0.97;

    // The focused algorithm (docs/mapping.md, "Focused"): each echo's bearing from the recent
    // views (amplitude comparison over the sweep and the drive), evidence in log-odds.
    int focusHistory = 48;             // recent views kept for the bearing fit
    double focusHistoryStepDeg = 1.0;  // a view is kept when the heading moved this much ...
    double focusHistoryStepM = 0.02;   // ... or the sensor this far since the last one kept
    double focusCandidateStepDeg = 1.0;// bearing candidates across the beam
    double focusSpan = 1.6;            // ... out to this many half widths (strong echoes show beyond it)
    double focusResidualDb = 4.0;      // level misfit expected of views that do not agree
    int focusMaxTargets = 6;           // strongest targets per measurement placed
    double focusMinViews = 4;          // views that had the echo in their beam before it is placed
    double focusAmbiguity = 0.3;       // bearings within this fraction of the best misfit share the echo
    double focusAngularSigmaDeg = 1.0; // smallest footprint of a placed echo across the beam
    double focusSharpDeg = 8.0;        // an echo placed over a wider span of bearings weighs less
    double focusHitLogOdds = 0.6;      // occupied evidence of one new view of an echo
    double focusFreeLogOdds = 0.25;    // free evidence of one new view in front of the first echo
    double focusFreeMarginM = 0.3;     // free space ends this far before the first echo
    double focusPassDb = -8.0;         // two-way loss through each echo (brick, Table 6.1)
    double focusNormalDeg = 13.0;      // a miss this far from a cell's normal counts half ...
    double focusNormalFalloff = 0.5;   // ... beyond focusRangeRefM that angle times (focusRangeRefM / r)
                                       // to this power: a far wall answers only nearer its normal (0 = off)
    double focusLevelSpanDb = 30.0;    // echoes this much above the profile's median count fully
    double focusStrongDb = 25.0;       // a bin this much above the median ends the free carve
    double focusNoveltyM = 0.02;       // a view counts fully when the sensor moved this far ...
    double focusNoveltyDeg = 2.0;      // ... or turned this much since the last one
    double focusNoveltyAlong = 0.2;    // an echo's weight counts a step along the boresight this
                                       // much of one across it (1 = the same) ...
    double focusNoveltyAlongDeg = 30.0;// ... if the step is within this of the boresight's line (90 = any)
    double focusClampMin = 0.12;       // log-odds bounds (as probabilities)
    double focusClampMax = 0.97;
    double focusBoresightShare = 1.0;  // an echo also counts this much where the boresight meets it
    double focusBoresightMaxDeg = 20.0;// ... if its fitted bearing is within this of the boresight
    bool focusFreeMapWalls = true;     // behind a wall the map holds (p > focusShadowP), the free
                                       // bound is that behind one echo, even where the profile missed it
    double focusFreeRayDeg = 1.0;      // ... walls found along rays this far apart
    double focusBridgeM = 1.1;         // wall gaps up to this wide between agreeing cells are filled (0 = off)
    double focusBridgeDeg = 12.0;      // ... when their normals agree within this
    double focusBridgeFreeP = 0.125;   // ... and no gap cell is this free (at the free bound: a real gap)
    double focusRangeRefM = 8.0;       // echoes beyond this range weigh focusRangeRefM / r (0 = off)
    double focusShadowP = 0.65;        // no echo is placed behind a cell above this p (1 = off)
    double focusShadowMarginM = 0.3;   // ... nearer than the echo by more than this
    int focusShadowWidthCells = 1;     // ... on the line of sight or this many cells beside it
    double focusShadowClipDeg = 1.0;   // the part of an echo's footprint behind such a cell is not
                                       // drawn, found along rays this far apart (0 = off) ...
    double focusShadowClipDepthM = 2.5;// ... up to this far behind the wall's line (0 = any depth)
    double focusFreeThroughExp = 0.5;  // a miss behind k echoes weighs (10^(focusPassDb/10))^(k exp)
    double focusFreeBeyondScale = 2.5; // behind the last echo, times this (at most a full miss) ...
    double focusFreeBeyondM = 6.0;     // ... up to this far behind it
    double focusMissRangeM = 2.0;      // the misses of a profile without any echo show as free only
                                       // this close (a wall along the beam answers nothing)
    double focusMissArcDeg = 30.0;     // a cell's first echo keeps the misses before it by the angle
                                       // to their nearest direction: half at this (0 = all kept)
    double focusFlankMissDeg = 12.0;   // misses only this far or more off the boresight before a cell's
    double focusFlankMissShare = 0.5;  // first echo: it keeps this share of them (0 deg or 1 = off)
    double focusOtherFaceDeg = 26.0;   // an echo this far or more from a cell's normal is another face:
                                       // it keeps the free evidence by the normal's lobe (0 = off)
    double focusStartSpanShare = 1.0;  // before focusMinViews views had an echo, the wall square to the
                                       // boresight counts this much across its strip of the beam (0 = off)

    int directionBins() const;      // ceil(360 / directionBinDeg)
    double stepM() const { return interpolationStepM > 0 ? interpolationStepM : resolutionM / 2; }
};

// Empty string when the parameters are usable, else one sentence naming the field and the
// allowed values.
std::string validate(const MappingParams &p);

// Reads the keys present in `json` (an object; names as the fields above) over `out`'s values.
// On any error returns false, `error` names the key and what is allowed, `out` is untouched.
bool paramsFromJson(const nlohmann::json &json, MappingParams &out, std::string &error);
bool loadParamsFile(const std::string &path, MappingParams &out, std::string &error);
nlohmann::json paramsToJson(const MappingParams &p);

} // namespace radar::mapping
