#pragma once
/// \file Function multi-versioning (GCC target_clones) for the vectorised loops: the loader
/// picks the best version the CPU has; elsewhere the macros are no-ops.
///
/// RISER_SIMD_CLONES: x86-64-v3 (AVX2 + FMA, 4 doubles wide) beside the baseline (SSE2).
/// RISER_SIMD_CLONES_WIDE: also x86-64-v4 (AVX-512, 8 wide), for the particle loops, where it
/// was measured to pay (the base-case particle step 17 % faster on an AVX-512 EPYC). The gas
/// solver's rows are 40 cells long and keep the first.
///
/// Within one machine the same version always runs, so results stay bit-identical across
/// thread counts and restarts. Across machines they are bit-identical within each class:
/// AVX-512, AVX2 without AVX-512, neither. Between classes they differ at round-off, because
/// a vector loop's body and its scalar remainder can round differently (GCC if-converts the
/// selects, and so fuses multiply-adds across them, only in the vector body), and where the
/// remainder starts depends on the width. Measured: quickstart checkpoints of the AVX2 and
/// AVX-512 versions differ after 10 steps by up to 4e-15 relative in parcel velocities.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define RISER_SIMD_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#define RISER_SIMD_CLONES_WIDE __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define RISER_SIMD_CLONES
#define RISER_SIMD_CLONES_WIDE
#endif
