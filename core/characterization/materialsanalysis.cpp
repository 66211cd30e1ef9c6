#include "materialsanalysis.h"

#include "materialsrule.h"
#include "spectrumreading.h"

namespace radar::characterization {

MaterialsReport analyseMaterials(const MaterialsRun &run)
{
    MaterialsReport r;
    const DerivedParams d = derive(run.context.config);
    r.binM = d.binM;
    r.reflectorM = run.params.reflectorM;
    r.sampleM = run.params.sampleM;
    if (run.steps.empty())
        return r;
    std::vector<std::vector<double>> means;
    for (const MaterialsRun::Step &s : run.steps) {
        means.push_back(meanPowerDb(s.frames));
        r.spectrumNames.push_back(s.sample);
        r.meanSpectraDb.emplace_back(means.back().begin(), means.back().end());
    }
    const MaterialsReference ref = materialsReference(means.front(), d, r.reflectorM, r.sampleM);
    r.referenceDb = ref.referenceDb;
    r.airReflectivityDb = ref.airAtSampleDb - ref.referenceDb;
    r.reflectorBin = ref.reflectorBin;
    r.sampleBin = ref.sampleBin;
    for (std::size_t i = 1; i < run.steps.size(); ++i)
        r.samples.push_back({run.steps[i].sample, transmittanceDb(ref, means[i]), reflectivityDb(ref, means[i])});
    return r;
}

} // namespace radar::characterization
