#include "chapter02_basic/exact/fast/lanes_kernel.h"

#include <algorithm>

namespace cgfs {

FilterArrays::FilterArrays(const std::vector<ExactFilter::FilterSphere>& spheres,
                           const ExactNumbers& numbers) {
    for (const std::array<mpq_class, 4>& sphere : numbers.spheres)
        beyond.push_back(sphere[2] - abs(sphere[3]) > numbers.d);
    for (const ExactFilter::FilterSphere& f : spheres) {
        cx.push_back(f.cx);
        cy.push_back(f.cy);
        cz.push_back(f.cz);
        abs_cx.push_back(f.abs_cx);
        abs_cy.push_back(f.abs_cy);
        abs_cz.push_back(f.abs_cz);
        r2.push_back(f.r2);
        c.push_back(f.c);
        abs_c.push_back(f.abs_c);
    }
}

namespace {

void TraceLanes128(const FilterArrays& s, const int* candidates, int count,
                   const double (&Dx)[kLanes], const double (&Dy)[kLanes], double d,
                   int (&chosen)[kLanes]) {
    Kernel<2>(s, candidates, count, Dx, Dy, d, chosen); // SSE2 on x86-64, NEON on arm64
}

bool Runs(int width) {
#if defined(__x86_64__) && defined(__GNUC__)
    __builtin_cpu_init();
    if (width == 8)
        return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq");
    if (width == 4)
        return __builtin_cpu_supports("avx2");
#endif
    return width == 2;
}

} // namespace

int LaneWidth(int requested) {
    static const int widest = Runs(8) ? 8 : Runs(4) ? 4 : 2;
    return requested <= 0 ? widest : std::max(2, std::min(requested, widest));
}

void TraceLanes(int width, const FilterArrays& spheres, const int* candidates, int count,
                const double (&Dx)[kLanes], const double (&Dy)[kLanes], double d,
                int (&chosen)[kLanes]) {
#if defined(__x86_64__) && defined(__GNUC__)
    if (width == 8)
        return TraceLanesAvx512(spheres, candidates, count, Dx, Dy, d, chosen);
    if (width == 4)
        return TraceLanesAvx2(spheres, candidates, count, Dx, Dy, d, chosen);
#endif
    (void)width; // only 2 lanes where no wider kernel is built
    TraceLanes128(spheres, candidates, count, Dx, Dy, d, chosen);
}

} // namespace cgfs
