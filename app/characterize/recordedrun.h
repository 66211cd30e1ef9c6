#pragma once
// `radar-characterize analyse`: a run rebuilt from its recording alone, through the step
// annotations (core/characterization/stepannotation.h), the recorded IF frames and their
// recorded configurations, turned into spectra the way the live run did (core's SpectrumPipeline).

#include "stepannotation.h"

#include <string>

namespace radar::characterize {

bool loadRecordedRun(const std::string &recordingPath, characterization::AnyRun &run, std::string &error);

// The path as reports name it: absolute and normalised, so the live run and `analyse` (given
// the file by another relative path) write the same "recording".
std::string reportPathOf(const std::string &path);

} // namespace radar::characterize
