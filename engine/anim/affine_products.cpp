#include "affine_products.h"

#include "cpu_dispatch.h"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define FA_AFFINE_AVX2 1
#endif

namespace fa {
namespace {

// Column k of a * b is a's columns weighted by b's column k; b affine, so a's translation
// enters only the last column and b's last row needs no work.
void portable(const glm::mat4* a, const std::uint16_t* aIndex, const glm::mat4* b, glm::mat4* out,
              const std::uint16_t* outIndex, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
        const glm::mat4& x = a[aIndex ? aIndex[i] : i];
        const glm::mat4& y = b[i];
        glm::mat4 r;
        for (int k = 0; k < 3; ++k) r[k] = x[0] * y[k][0] + x[1] * y[k][1] + x[2] * y[k][2];
        r[3] = x[0] * y[3][0] + x[1] * y[3][1] + x[2] * y[3][2] + x[3];
        out[outIndex ? outIndex[i] : i] = r;
    }
}

#ifdef FA_AFFINE_AVX2
// The same with two columns of the result per 8-wide register: each half of a register holds
// one of b's columns, and an in-lane shuffle spreads that column's k-th entry over its half, to
// multiply a's column k (the same in both halves). b's last row (0 0 0 1) lets a's translation
// ride along as a fourth term, which adds exactly zero to the first three columns.
__attribute__((target("avx2,fma"))) void avx2(const glm::mat4* a, const std::uint16_t* aIndex, const glm::mat4* b,
                                               glm::mat4* out, const std::uint16_t* outIndex, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
        const float* x = &a[aIndex ? aIndex[i] : i][0][0];
        const float* y = &b[i][0][0];
        const __m256 x0 = _mm256_broadcast_ps(reinterpret_cast<const __m128*>(x));
        const __m256 x1 = _mm256_broadcast_ps(reinterpret_cast<const __m128*>(x + 4));
        const __m256 x2 = _mm256_broadcast_ps(reinterpret_cast<const __m128*>(x + 8));
        const __m256 x3 = _mm256_broadcast_ps(reinterpret_cast<const __m128*>(x + 12));
        const __m256 y01 = _mm256_loadu_ps(y), y23 = _mm256_loadu_ps(y + 8);
        __m256 r01 = _mm256_mul_ps(x0, _mm256_shuffle_ps(y01, y01, 0x00));
        __m256 r23 = _mm256_mul_ps(x0, _mm256_shuffle_ps(y23, y23, 0x00));
        r01 = _mm256_fmadd_ps(x1, _mm256_shuffle_ps(y01, y01, 0x55), r01);
        r23 = _mm256_fmadd_ps(x1, _mm256_shuffle_ps(y23, y23, 0x55), r23);
        r01 = _mm256_fmadd_ps(x2, _mm256_shuffle_ps(y01, y01, 0xAA), r01);
        r23 = _mm256_fmadd_ps(x2, _mm256_shuffle_ps(y23, y23, 0xAA), r23);
        r23 = _mm256_fmadd_ps(x3, _mm256_shuffle_ps(y23, y23, 0xFF), r23);
        float* r = &out[outIndex ? outIndex[i] : i][0][0];
        _mm256_storeu_ps(r, r01);
        _mm256_storeu_ps(r + 8, r23);
    }
}

// The same with the whole product in one 16-wide register: each 128-bit lane holds one of b's
// columns, and the in-lane permutes spread its entries as above. (The zero-masked forms with
// every lane kept: GCC 12's plain ones start from an "undefined" register it then warns about.)
__attribute__((target("avx512f"))) void avx512(const glm::mat4* a, const std::uint16_t* aIndex, const glm::mat4* b,
                                                glm::mat4* out, const std::uint16_t* outIndex, std::size_t n) {
    constexpr __mmask16 all = 0xFFFF;
    for (std::size_t i = 0; i < n; ++i) {
        const float* x = &a[aIndex ? aIndex[i] : i][0][0];
        const __m512 y = _mm512_loadu_ps(&b[i][0][0]);
        const __m512 x0 = _mm512_maskz_broadcast_f32x4(all, _mm_loadu_ps(x));
        const __m512 x1 = _mm512_maskz_broadcast_f32x4(all, _mm_loadu_ps(x + 4));
        const __m512 x2 = _mm512_maskz_broadcast_f32x4(all, _mm_loadu_ps(x + 8));
        const __m512 x3 = _mm512_maskz_broadcast_f32x4(all, _mm_loadu_ps(x + 12));
        __m512 r = _mm512_mul_ps(x0, _mm512_maskz_permute_ps(all, y, 0x00));
        r = _mm512_fmadd_ps(x1, _mm512_maskz_permute_ps(all, y, 0x55), r);
        r = _mm512_fmadd_ps(x2, _mm512_maskz_permute_ps(all, y, 0xAA), r);
        r = _mm512_fmadd_ps(x3, _mm512_maskz_permute_ps(all, y, 0xFF), r);
        _mm512_storeu_ps(&out[outIndex ? outIndex[i] : i][0][0], r);
    }
}
#endif

}  // namespace

void multiplyAffine(const glm::mat4* a, const std::uint16_t* aIndex, const glm::mat4* b, glm::mat4* out,
                    const std::uint16_t* outIndex, std::size_t n) {
    switch (cpu::current()) {
#ifdef FA_AFFINE_AVX2
        case cpu::Path::Avx512: return avx512(a, aIndex, b, out, outIndex, n);
        case cpu::Path::Avx2: return avx2(a, aIndex, b, out, outIndex, n);
#endif
        default: return portable(a, aIndex, b, out, outIndex, n);
    }
}

}  // namespace fa
