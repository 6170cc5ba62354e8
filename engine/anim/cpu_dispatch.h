#pragma once
// Which instruction set the per-frame kernels (the pose solver, the two-bone IK, the affine
// products) run with. The program is built for any x86-64 (and any other) processor; where the
// processor has AVX2 and FMA (x86-64-v3) the kernels' second copies, compiled for it, run
// instead, and AVX-512 adds a wider affine product. The choice is made from the processor at
// the first call; tests force the portable path to check that it gives the same joints.
namespace fa::cpu {

enum class Path {
    Portable,  // the baseline instruction set, every processor
    Avx2,      // x86-64-v3: AVX2, FMA, BMI
    Avx512,    // the same plus AVX-512F (only the affine products use it)
};

// The best path this processor runs.
Path best();
// The path the kernels take now: best() unless use() chose another.
Path current();
// Makes the kernels take `path`, or best() if the processor lacks it; returns the path taken.
// For tests and benchmarks; not meant to be changed while a solve runs on another thread.
Path use(Path path);
const char* name(Path path);

}  // namespace fa::cpu

// A function compiled for x86-64-v3, its body the same source as the portable copy's. Both
// copies are FA_KERNEL: every call in them is inlined (GCC's flatten), so the helpers they share
// are compiled into each with that copy's instruction set, and no out-of-line helper built for
// AVX2 can be reached from the portable copy. The large shared bodies (the solver's chains,
// the IK) are also FA_INLINE: GCC 12's flatten alone left them out of line, and always_inline
// alone left glm's helpers out of line once the function grew past the inliner's limits.
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define FA_HAS_X86_64_V3 1
#define FA_TARGET_X86_64_V3 __attribute__((target("avx2,fma,bmi,bmi2,f16c,lzcnt,movbe")))
#else
#define FA_HAS_X86_64_V3 0
#define FA_TARGET_X86_64_V3
#endif
#if defined(__GNUC__) || defined(__clang__)
#define FA_KERNEL __attribute__((flatten))
#define FA_INLINE inline __attribute__((always_inline))
#else
#define FA_KERNEL
#define FA_INLINE inline
#endif
