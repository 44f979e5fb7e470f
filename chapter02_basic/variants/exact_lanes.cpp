#include "exact_lanes_kernel.h"

namespace cgfs {

FilterArrays::FilterArrays(const std::vector<ExactFilter::FilterSphere>& spheres,
                           const ExactNumbers& numbers) {
    for (const std::array<mpq_class, 4>& sphere : numbers.spheres)
        beyond.push_back(sphere[2] - sphere[3] > numbers.d);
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

using KernelFn = decltype(&TraceLanes128);

// The widest kernel the machine runs, chosen once.
KernelFn MachineKernel() {
#if defined(__x86_64__) && defined(__GNUC__)
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq"))
        return TraceLanesAvx512;
    if (__builtin_cpu_supports("avx2"))
        return TraceLanesAvx2;
#endif
    return TraceLanes128;
}

} // namespace

void TraceLanes(const FilterArrays& spheres, const int* candidates, int count,
                const double (&Dx)[kLanes], const double (&Dy)[kLanes], double d,
                int (&chosen)[kLanes]) {
    static const KernelFn kernel = MachineKernel();
    kernel(spheres, candidates, count, Dx, Dy, d, chosen);
}

} // namespace cgfs
