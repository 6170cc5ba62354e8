#include "cpu_dispatch.h"

#include <atomic>

namespace fa::cpu {
namespace {

Path detect() {
#if FA_HAS_X86_64_V3
    __builtin_cpu_init();
    if (!__builtin_cpu_supports("x86-64-v3")) return Path::Portable;
    return __builtin_cpu_supports("avx512f") ? Path::Avx512 : Path::Avx2;
#else
    return Path::Portable;
#endif
}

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
