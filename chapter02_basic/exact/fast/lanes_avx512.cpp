// TraceLanes on 8 lanes at a time, this file compiled with -mavx512f -mavx512dq
// (chapter02_basic/CMakeLists.txt).

#include "chapter02_basic/exact/fast/lanes_kernel.h"

#if defined(__x86_64__)
namespace cgfs {

void TraceLanesAvx512(const FilterArrays& spheres, const int* candidates, int count,
                      const double (&Dx)[kLanes], const double (&Dy)[kLanes], double d,
                      int (&chosen)[kLanes]) {
    Kernel<8>(spheres, candidates, count, Dx, Dy, d, chosen);
}

} // namespace cgfs
#endif
