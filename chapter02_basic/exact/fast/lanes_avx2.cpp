// TraceLanes on 4 lanes at a time, this file compiled with -mavx2 (chapter02_basic/CMakeLists.txt).

#include "chapter02_basic/exact/fast/lanes_kernel.h"

#if defined(__x86_64__)
namespace cgfs {

void TraceLanesAvx2(const FilterArrays& spheres, const int* candidates, int count,
                    const double (&Dx)[kLanes], const double (&Dy)[kLanes], double d,
                    int (&chosen)[kLanes]) {
    Kernel<4>(spheres, candidates, count, Dx, Dy, d, chosen);
}

} // namespace cgfs
#endif
