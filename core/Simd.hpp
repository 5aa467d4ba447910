#pragma once
/// \file RISER_SIMD_CLONES compiles the function it marks once for x86-64-v3 (AVX2 + FMA)
/// beside the baseline, the loader picking the best the CPU has (GCC function
/// multi-versioning); elsewhere a no-op. Vectorised loops then run 4 doubles wide instead of
/// 2. Within one machine the same version always runs, so results stay bit-identical across
/// thread counts and restarts, and on every CPU with AVX2; a CPU without it runs the
/// baseline and may differ by round-off (FMA contraction, which only the clone has).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define RISER_SIMD_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define RISER_SIMD_CLONES
#endif
