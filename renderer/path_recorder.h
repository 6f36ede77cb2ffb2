// The observer that fills a PathRecord for the path inspector, from the very
// numbers the estimate used.
#pragma once
#include "path_class.h"
#include "light_vertex_store.h"
#include "path_record.h"
#include "sample_observer.h"
#include "scene.h"

namespace pl {

class PathRecorder final : public SampleObserver {
public:
    // scene, classifier (optional): the names of materials and lights, the path classes.
    PathRecorder(PathRecord& record, int px, int py, uint64_t sampleIndex, const Scene* scene = nullptr,
                 const PathClassifier* classifier = nullptr);
    void technique(const TechniqueSample& sample, const Contribution& added, double weight,
                   double weightExplicit) override;
    void merge(const MergeSample& m, const Contribution& added, const VertexMerging& merging,
               const std::vector<PathVertex>& eye) override;
    void subpaths(const std::vector<PathVertex>& light, const std::vector<PathVertex>& eye) override;

private:
    void name(VertexRecord& v) const;
    PathRecord& record_;
    const Scene* scene_;
    const PathClassifier* classifier_;
};

VertexRecord vertexRecord(const PathVertex& v, char side, int index);
VertexRecord vertexRecord(const StoredLightVertex& v, int index);  // y_index of a stored subpath
// "beta(y1)", "fs(z2)", "G(y1,z2)", "Le", ... for technique st.
std::string factorName(FactorKind kind, const Technique& st);

}  // namespace pl
