// Sines and cosines of all joint positions at once.
#pragma once

#include <cmath>

namespace coopdyn {

/// sine[i] = sin(angle[i]), cosine[i] = cos(angle[i]) for i < n. For double, glibc's vector
/// math library evaluates two or four angles per call (≤ 4 ulp; scalar calls would take about
/// twice as long for a six-joint arm); other scalar types use std::sin and std::cos.
void sinCos(const double* angle, double* sine, double* cosine, int n);

template <typename Scalar>
void sinCos(const Scalar* angle, Scalar* sine, Scalar* cosine, int n) {
  using std::cos;
  using std::sin;
  for (int i = 0; i < n; ++i) {
    sine[i] = sin(angle[i]);
    cosine[i] = cos(angle[i]);
  }
}

}  // namespace coopdyn
