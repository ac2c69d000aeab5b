// Eigen configured for the single-robot recursions; the first include of their source files.
//
// The recursions work on 3-vectors and 3 × 3 blocks, which Eigen's 2- and 4-wide packets fit
// badly: the packet loads of freshly stored scalars stall store forwarding, and the shuffles cost
// more than they save (docs/performance.md has the measurement). Alignment
// must stay what the rest of the build uses, or the layout of fixed-size members (and the way
// dynamic storage is freed) would differ between translation units.
//
// Every source of coopdyn::algorithms includes it first (tests/check_eigen_configuration.cmake
// checks): an inline function or template compiled with packets in one source of the library and
// without in another would be two definitions of one entity, of which the linker keeps either.
#pragma once

#ifdef EIGEN_WORLD_VERSION
#error "scalar_eigen.hpp must be included before any Eigen header"
#endif

#ifndef EIGEN_MAX_ALIGN_BYTES
#if defined(__AVX512F__)
#define EIGEN_MAX_ALIGN_BYTES 64
#elif defined(__AVX__)
#define EIGEN_MAX_ALIGN_BYTES 32
#else
#define EIGEN_MAX_ALIGN_BYTES 16
#endif
#endif
#ifndef EIGEN_MAX_STATIC_ALIGN_BYTES
#define EIGEN_MAX_STATIC_ALIGN_BYTES EIGEN_MAX_ALIGN_BYTES
#endif
#define EIGEN_DONT_VECTORIZE

#include "common/multiversioning.hpp"
