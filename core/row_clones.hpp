#pragma once
// The target clones of the loops over a row or a block of points (the per-point physics,
// solve/materials/solid_rows.hpp says why and what they measured; the CE/SE march's row
// kernels, solve/cese/row_kernels.hpp): AVX-512, AVX2 and the baseline x86-64, one chosen
// at load time, with the same results on each (only +, -, *, /, sqrt and selects, and no
// FMA contraction: -ffp-contract=off).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define CRATER_ROW_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define CRATER_ROW_CLONES
#endif
#define CRATER_ROW_INLINE __attribute__((always_inline)) inline
