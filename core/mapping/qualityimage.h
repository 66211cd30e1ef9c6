#pragma once
// A picture of where a map is right and wrong against a scene's true geometry (radar-map
// --evaluate-image): the numbers of evaluateMap say how good a map is, this says where to look.

#include "groundtruth.h"
#include "mapquality.h"
#include "mapsnapshot.h"
#include "pngwriter.h"

namespace radar::mapping {

// Colours of the error image (also named in radar-map's help and docs/mapping.md).
inline constexpr std::uint8_t kTrueCell[3] = {20, 150, 60};   // occupied, within tolerance of the truth
inline constexpr std::uint8_t kFalseCell[3] = {225, 30, 30};  // occupied, no true surface near
inline constexpr std::uint8_t kMissedPoint[3] = {40, 70, 230}; // seeable surface point left unmapped
inline constexpr std::uint8_t kTruthLine[3] = {90, 90, 90};   // the true surfaces
inline constexpr std::uint8_t kSeenCell[3] = {235, 232, 224}; // seen, not occupied
inline constexpr std::uint8_t kUnseenCell[3] = {150, 150, 150};

// The map's cells (never seen mid grey, seen and not occupied light), the true surfaces as thin
// lines, occupied cells green where a true surface or reflector is within the tolerance and
// red elsewhere, and the seeable points of `quality.missedPoints` as blue dots. First row north.
RgbImage qualityImage(const MapSnapshot &map, const GroundTruth &truth, const MapQuality &quality,
                      const QualityOptions &options, int scale = 1);

} // namespace radar::mapping
