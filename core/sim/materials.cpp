#include "scene.h"

namespace radar::sim {

const std::map<std::string, Material> &builtinMaterials()
{
    // scene.md: transmittance and reflectivity from thesis Table 6.1, visibility from 6.2.2
    // (26 deg for walls, 18 deg for glass), diffuse floors so that walls fade at high angles.
    static const std::map<std::string, Material> table = {
        {"paper", {-0.139, -5.742, 26, -25}},
        {"polystyrene", {-0.124, -5.993, 26, -25}},
        {"cotton", {-1.001, -4.331, 26, -20}},
        {"cardboard", {-2.779, -2.875, 26, -18}},
        {"glass", {-2.688, -2.768, 18, -35}},
        {"spruce", {-3.893, -5.073, 26, -15}},
        {"aluminium", {-6.370, -1.703, 10, -35}},
        {"ytong", {-6.530, -0.371, 26, -15}},
        {"brick", {-8.347, -0.558, 26, -15}},
    };
    return table;
}

} // namespace radar::sim
