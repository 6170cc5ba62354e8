#pragma once
// Many products of float affine matrices, the per-frame work of placing the joints off the
// solved chains and of the skinning palette. On a processor with AVX-512 the four columns are
// made per instruction, with AVX2 and FMA two; elsewhere the portable loop runs. Which one is
// engine/anim/cpu_dispatch.h's choice, so the same program runs on any x86-64 (and any other) processor.
#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>

namespace fa {

// out[outIndex[i]] = a[aIndex[i]] * b[i] for i < n; a null index array means i itself. Every
// b[i] must be affine (last row 0 0 0 1); a and out may be the same array when no product
// reads an entry another writes.
void multiplyAffine(const glm::mat4* a, const std::uint16_t* aIndex, const glm::mat4* b, glm::mat4* out,
                    const std::uint16_t* outIndex, std::size_t n);

}  // namespace fa
