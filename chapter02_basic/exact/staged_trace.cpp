#include "chapter02_basic/exact/staged_trace.h"

#include <set>

namespace cgfs {

ExactStagedTracer::ExactStagedTracer(const Scene& scene, const ExactNumbers& numbers, int Cw,
                                     int Ch)
    : spheres_(scene.spheres.size()), exact_(numbers, Cw, Ch), filter_(scene, numbers, Cw, Ch),
      filtered_(filter_.Applies()), double_double_(scene, numbers, Cw, Ch) {}

ExactStagedTracer::ExactStagedTracer(const Scene& scene, int Cw, int Ch)
    : ExactStagedTracer(scene, NumbersOf(scene), Cw, Ch) {}

int ExactStagedTracer::Settle(int x, int y) {
    if (!filtered_) {
        ++stats_.by_rationals;
        stats_.spheres_in_rationals += spheres_;
        return exact_.Trace(x, y);
    }
    // Some decision was too close for the one pass: decide sphere by sphere instead.
    filter_.Sift(x, y, contenders_);
    if (const int sphere = SettledBy(contenders_); sphere != kUnsettled) {
        ++stats_.by_sifting;
        return sphere;
    }
    stats_.spheres_in_double_double += contenders_.size();
    double_double_.Refine(x, y, contenders_);
    if (const int sphere = SettledBy(contenders_); sphere != kUnsettled) {
        ++stats_.by_double_double;
        return sphere;
    }
    ++stats_.by_rationals;
    stats_.spheres_in_rationals += contenders_.size();
    return exact_.Trace(x, y, contenders_);
}

ExactNumbers NumbersWithoutRepeats(const WrittenScene& written, Scene& scene,
                                   std::vector<int>* original) {
    ExactNumbers numbers = NumbersOf(written);
    scene = written.scene;
    std::set<std::array<mpq_class, 4>> seen;
    std::size_t kept = 0;
    if (original != nullptr)
        original->clear();
    for (std::size_t i = 0; i < scene.spheres.size(); ++i)
        if (seen.insert(numbers.spheres[i]).second) {
            scene.spheres[kept] = scene.spheres[i];
            numbers.spheres[kept++] = numbers.spheres[i];
            if (original != nullptr)
                original->push_back(static_cast<int>(i));
        }
    scene.spheres.resize(kept);
    numbers.spheres.resize(kept);
    return numbers;
}

} // namespace cgfs
