#pragma once
// The CONFigure commands that take the server from one configuration to another. The server
// validates every command on its own against its current configuration, and some limits depend
// on other fields (SAMP * DIV <= 16384, FSTART + bandwidth inside the band, STEP >= 1), so the
// order matters: this finds one in which every intermediate configuration is valid.

#include "radarconfig.h"

#include <string>
#include <vector>

namespace radar::client {

// Only the fields that differ; empty when `from == to` or `to` itself is invalid (check with
// validate() first). Commands use the short forms, e.g. "CONF:ADC:SAMP 1024".
std::vector<std::string> configCommands(const RadarConfig &from, const RadarConfig &to);

} // namespace radar::client
