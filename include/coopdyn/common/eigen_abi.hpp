// The Eigen configuration the layout of coopdyn's types depends on, checked when a program links.
//
// The size and alignment of fixed-size Eigen members — and so of coopdyn's models, data objects
// and results — follow EIGEN_MAX_ALIGN_BYTES and EIGEN_MAX_STATIC_ALIGN_BYTES, and the way Eigen
// allocates and frees the storage of dynamic-size matrices follows EIGEN_MALLOC_ALREADY_ALIGNED:
// their defaults follow the instruction set a translation unit is compiled for. (Eigen 3.4 aligns
// heap storage to the instruction set's ideal alignment even when EIGEN_MAX_ALIGN_BYTES is set
// lower, through its own allocator, whose free() of a block from plain malloc() crashes.) A
// program compiled with other values than the library would pass objects of another layout, or
// free them another way, across the boundary. coopdyn is built with EIGEN_MAX_ALIGN_BYTES=16,
// EIGEN_MAX_STATIC_ALIGN_BYTES=16 and EIGEN_MALLOC_ALREADY_ALIGNED=1 (glibc's malloc aligns to
// 16), and its CMake package and pkg-config file give them to consumers (docs/conventions.md,
// "Using coopdyn from another project"). Every translation unit that includes a coopdyn header
// refers to a symbol named after the values it sees, and the library defines only the one of its
// own: a mismatch fails at link time with an undefined reference to
// coopdyn::abi::compiled_with_EIGEN_MAX_ALIGN_BYTES_<a>_and_EIGEN_MAX_STATIC_ALIGN_BYTES_<b>_and_EIGEN_MALLOC_ALREADY_ALIGNED_<c>.
#pragma once

#include <Eigen/Core>

#define COOPDYN_ABI_CONCAT_(a, b) a##b
#define COOPDYN_ABI_CONCAT(a, b) COOPDYN_ABI_CONCAT_(a, b)
#define COOPDYN_ABI_SYMBOL                                                                                \
  COOPDYN_ABI_CONCAT(                                                                                     \
      COOPDYN_ABI_CONCAT(COOPDYN_ABI_CONCAT(compiled_with_EIGEN_MAX_ALIGN_BYTES_, EIGEN_MAX_ALIGN_BYTES), \
                         COOPDYN_ABI_CONCAT(_and_EIGEN_MAX_STATIC_ALIGN_BYTES_, EIGEN_MAX_STATIC_ALIGN_BYTES)), \
      COOPDYN_ABI_CONCAT(_and_EIGEN_MALLOC_ALREADY_ALIGNED_, EIGEN_MALLOC_ALREADY_ALIGNED))

namespace coopdyn::abi {

extern const int COOPDYN_ABI_SYMBOL;

namespace {
// One reference per translation unit, kept by the compiler even though nothing reads it.
[[gnu::used]] const int* const configuration_check = &COOPDYN_ABI_SYMBOL;
}  // namespace

}  // namespace coopdyn::abi
