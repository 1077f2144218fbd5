// Hot loops of the bake are compiled for AVX-512, AVX2 and baseline x86-64 and picked when the
// program loads (GCC/Clang target_clones). Their files are compiled with floating-point contraction
// off (engine/CMakeLists.txt), so every version performs the same IEEE operations on each element and
// a bake has the same bits whichever version runs: shards baked on different machines still merge
// into the unsharded file. Sanitizer builds take the baseline version only: the clones' ifunc
// resolvers run before the sanitizer runtime is set up.
#pragma once

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__SANITIZE_ADDRESS__)
#define PHANTOM_SIMD_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define PHANTOM_SIMD_CLONES
#endif
