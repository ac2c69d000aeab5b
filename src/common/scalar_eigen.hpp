// Eigen configured for the single-robot recursions; the first include of their source files.
//
// The recursions work on 3-vectors and 3 × 3 blocks, which Eigen's 2- and 4-wide packets fit
// badly: the packet loads of freshly stored scalars stall store forwarding, and the shuffles cost
// more than they save (a PUMA 560 RNEA kernel: 278 ns with packets, 228 ns without). Alignment
// must stay what the rest of the build uses, or the layout of fixed-size members (and the way
// dynamic storage is freed) would differ between translation units.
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
