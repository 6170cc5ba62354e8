#include "cpu_dispatch.h"

#include <atomic>

#if FA_HAS_X86_64_V3
#include <cpuid.h>
#endif

namespace fa::cpu {
namespace {

#if FA_HAS_X86_64_V3
bool bit(unsigned word, int b) { return (word >> b) & 1u; }

// The features FA_TARGET_X86_64_V3 compiles for, read from cpuid itself: GCC's
// __builtin_cpu_supports("x86-64-v3") does not exist in clang 14 (the sanitizer build), and
// clang's list lacks f16c, lzcnt and movbe. The AVX registers must also be saved by the
// operating system (OSXSAVE, and XCR0's SSE and AVX state; its opmask and ZMM state for AVX-512).
Path detect() {
    unsigned a = 0, b = 0, c = 0, d = 0;
    if (!__get_cpuid(1, &a, &b, &c, &d)) return Path::Portable;
    const bool fma = bit(c, 12), movbe = bit(c, 22), osxsave = bit(c, 27), avx = bit(c, 28), f16c = bit(c, 29);
    if (!(fma && movbe && osxsave && avx && f16c)) return Path::Portable;
    unsigned xcr0Low = 0, xcr0High = 0;
    __asm__("xgetbv" : "=a"(xcr0Low), "=d"(xcr0High) : "c"(0));
    if ((xcr0Low & 0x6u) != 0x6u) return Path::Portable;
    if (!__get_cpuid(0x80000001, &a, &b, &c, &d) || !bit(c, 5)) return Path::Portable;  // lzcnt
    if (__get_cpuid_max(0, nullptr) < 7) return Path::Portable;
    __cpuid_count(7, 0, a, b, c, d);
    const bool bmi1 = bit(b, 3), avx2 = bit(b, 5), bmi2 = bit(b, 8), avx512f = bit(b, 16);
    if (!(bmi1 && avx2 && bmi2)) return Path::Portable;
    return avx512f && (xcr0Low & 0xe6u) == 0xe6u ? Path::Avx512 : Path::Avx2;
}
#else
Path detect() { return Path::Portable; }
#endif

// -1: not chosen yet.
std::atomic<int> chosen{-1};

}  // namespace

Path best() {
    static const Path path = detect();
    return path;
}

Path current() {
    const int c = chosen.load(std::memory_order_relaxed);
    return c < 0 ? best() : static_cast<Path>(c);
}

Path use(Path path) {
    const Path taken = static_cast<int>(path) <= static_cast<int>(best()) ? path : best();
    chosen.store(static_cast<int>(taken), std::memory_order_relaxed);
    return taken;
}

const char* name(Path path) {
    switch (path) {
        case Path::Portable: return "portable";
        case Path::Avx2: return "x86-64-v3 (AVX2, FMA)";
        case Path::Avx512: return "x86-64-v3 + AVX-512";
    }
    return "?";
}

}  // namespace fa::cpu
