// Hot kernels are compiled twice, for AVX2 and for baseline x86-64, and the loader picks the
// one the CPU runs (GCC function multi-versioning). Both compile the same integer arithmetic,
// so the output bits do not depend on the machine; only the speed does.
#pragma once

#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
#define ORBVP_SIMD_CLONES __attribute__((target_clones("avx2", "default")))
// Where GCC can also compile a function for a target of its own (target("avx2")) and pick it at
// run time (__builtin_cpu_supports): for kernels written with intrinsics.
#define ORBVP_TARGET_DISPATCH 1
#else
#define ORBVP_SIMD_CLONES
#endif
