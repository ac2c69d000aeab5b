// COOPDYN_MULTIVERSIONED marks a hot entry point.
#pragma once

// The hot entry points are compiled twice, for x86-64-v3 (AVX2, FMA) and for the baseline the
// build targets; the dynamic loader picks one for the CPU it runs on (GNU ifunc).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__) && \
    !defined(__AVX2__) && !defined(COOPDYN_NO_MULTIVERSIONING)
#define COOPDYN_MULTIVERSIONED __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define COOPDYN_MULTIVERSIONED
#endif

// Forces inlining of a helper into a multiversioned caller, so that it is compiled for the
// caller's target too (an out-of-line copy would be the baseline one).
#if defined(__GNUC__)
#define COOPDYN_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define COOPDYN_ALWAYS_INLINE inline
#endif
