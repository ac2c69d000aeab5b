// Compiled with -ffast-math -fopenmp-simd (CMakeLists.txt), which is what makes glibc declare the
// vector variants of sin and cos (libmvec) and lets the loop call them. Nothing else lives here:
// the flags must not reach code that tests for NaN or relies on strict IEEE semantics. A NaN angle
// still gives a NaN sine and cosine.
#include "common/scalar_eigen.hpp"  // every source of this library, first (scalar_eigen.hpp says why)
#include "algorithms/joint_trigonometry.hpp"

#include "common/multiversioning.hpp"

namespace coopdyn {

COOPDYN_MULTIVERSIONED void sinCos(const double* angle, double* sine, double* cosine, int n) {
#pragma omp simd
  for (int i = 0; i < n; ++i) {
    sine[i] = std::sin(angle[i]);
    cosine[i] = std::cos(angle[i]);
  }
}

}  // namespace coopdyn
