#pragma once
// PNG and JPEG bytes decoded to RGBA8, for the avatars' base-colour textures. An avatar file
// comes from anywhere (a download, a converter's output), so its images are untrusted input:
// they are decoded by libpng and libjpeg-turbo, the libraries built and fuzzed for that, not
// by stb_image, whose author warns it is not (and whose PNG reader the avatar fuzzer caught
// passing a null pointer to memcpy and asking for 2 GiB for a 70-byte file).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace fa {

// Each side at most this many texels: four times what avatars ship with.
constexpr int kMaxImageSide = 8192;

struct DecodedImage {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;  // width * height * 4, rows top to bottom
    std::string error;               // non-empty: not decoded, and why
};

// The PNG signature, or a JPEG's start-of-image marker.
bool isPng(const std::uint8_t* bytes, size_t size);
bool isJpeg(const std::uint8_t* bytes, size_t size);

// Decodes a PNG or a JPEG (isPng/isJpeg say which), in 8-bit sRGB RGBA whatever its own
// format (palette, grey, 16-bit; JPEG's grey, YCbCr, CMYK and YCCK, Adobe's inverted inks
// too). Never throws for bad bytes: `error` says what is wrong. A JPEG corrupt in places
// decodes as libjpeg fills it, as image viewers show it; one whose data ends early is refused
// (the rest would be invented), and so is one with more than 500 progressive scans (a
// decoder's time, not a picture).
DecodedImage decodeImage(const std::uint8_t* bytes, size_t size);

}  // namespace fa
