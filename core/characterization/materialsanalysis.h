#pragma once
// Materials analysis (thesis 6.2.1, Table 6.1) of a run: the power mean of each step, the
// reference from the first step ("air"), each sample's transmittance and reflectivity by the
// rules of materialsrule.h.

#include "reports.h"
#include "stepannotation.h"

namespace radar::characterization {

MaterialsReport analyseMaterials(const MaterialsRun &run);

} // namespace radar::characterization
