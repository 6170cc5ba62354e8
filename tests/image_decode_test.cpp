// engine/avatar/image_decode.h: the avatars' textures through libpng and libjpeg-turbo, and the
// bytes that made stb_image misbehave refused with a reason.
#include "image_decode.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb/stb_image_write.h>

#include <cstdio>
#include <cstdlib>
// jpeglib.h needs FILE and size_t declared before it.
#include <jpeglib.h>

namespace fa {
namespace {

using Bytes = std::vector<std::uint8_t>;

void append(void* context, void* data, int size) {
    auto* out = static_cast<Bytes*>(context);
    out->insert(out->end(), static_cast<std::uint8_t*>(data), static_cast<std::uint8_t*>(data) + size);
}

Bytes png(int width, int height, int channels, const std::vector<std::uint8_t>& pixels) {
    Bytes out;
    stbi_write_png_to_func(append, &out, width, height, channels, pixels.data(), width * channels);
    return out;
}

Bytes jpeg(int width, int height, int channels, const std::vector<std::uint8_t>& pixels) {
    Bytes out;
    stbi_write_jpg_to_func(append, &out, width, height, channels, pixels.data(), 100);
    return out;
}

DecodedImage decode(const Bytes& b) { return decodeImage(b.data(), b.size()); }

TEST(ImageDecode, PngRgbaComesBackExactly) {
    const std::vector<std::uint8_t> pixels = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 10, 20, 30, 40,
                                              1,   2, 3, 4,   5, 6,   7, 8,   9, 10, 11, 12,   13, 14, 15, 16};
    const DecodedImage d = decode(png(4, 2, 4, pixels));
    ASSERT_EQ(d.error, "");
    EXPECT_EQ(d.width, 4);
    EXPECT_EQ(d.height, 2);
    EXPECT_EQ(d.rgba, pixels);
}

TEST(ImageDecode, GreyPngBecomesOpaqueRgba) {
    const DecodedImage d = decode(png(2, 1, 1, {0, 200}));
    ASSERT_EQ(d.error, "");
    EXPECT_EQ(d.rgba, (std::vector<std::uint8_t>{0, 0, 0, 255, 200, 200, 200, 255}));
}

TEST(ImageDecode, JpegDecodesToItsColours) {
    // Two flat halves, 16 x 8 each: JPEG is lossy, but flat blocks come back within a few levels.
    const int w = 32, h = 8;
    std::vector<std::uint8_t> pixels;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const bool left = x < w / 2;
            pixels.insert(pixels.end(), {std::uint8_t(left ? 200 : 20), std::uint8_t(left ? 40 : 120), std::uint8_t(left ? 30 : 220)});
        }
    const DecodedImage d = decode(jpeg(w, h, 3, pixels));
    ASSERT_EQ(d.error, "");
    ASSERT_EQ(d.width, w);
    ASSERT_EQ(d.height, h);
    ASSERT_EQ(d.rgba.size(), size_t(w * h * 4));
    for (int y = 0; y < h; ++y)
        for (int x : {2, 28}) {
            const std::uint8_t* p = &d.rgba[size_t(y * w + x) * 4];
            const std::uint8_t* q = &pixels[size_t(y * w + x) * 3];
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(p[c], q[c], 6) << "x " << x << " y " << y << " channel " << c;
            EXPECT_EQ(p[3], 255);
        }
}

TEST(ImageDecode, TruncatedJpegIsRefusedNotInvented) {
    std::vector<std::uint8_t> pixels(64 * 64 * 3, 128);
    Bytes b = jpeg(64, 64, 3, pixels);
    ASSERT_EQ(decode(b).error, "");
    b.resize(b.size() / 2);
    const DecodedImage d = decode(b);
    EXPECT_EQ(d.error, "JPEG: Premature end of JPEG file");
    EXPECT_TRUE(d.rgba.empty());
}

TEST(ImageDecode, JpegLibraryErrorsComeBackAsTheReason) {
    // The start-of-image marker, then no marker at all: libjpeg's error_exit, jumped back from.
    const Bytes b = {0xff, 0xd8, 0xff, 0x00, 0x12, 0x34, 0x56, 0x78, 0x9a, 0xbc, 0xde, 0xf0};
    const DecodedImage d = decode(b);
    EXPECT_EQ(d.error.rfind("JPEG: ", 0), 0u) << d.error;
    EXPECT_GT(d.error.size(), 6u);
    EXPECT_TRUE(d.rgba.empty());
}

// CMYK, as print workflows save it: libjpeg writes it with Adobe's marker, whose inks are
// stored inverted (255: no ink). Full magenta and yellow, no cyan, no black: red.
TEST(ImageDecode, CmykJpegBecomesRgb) {
    jpeg_compress_struct info{};
    jpeg_error_mgr errors{};
    info.err = jpeg_std_error(&errors);
    jpeg_create_compress(&info);
    unsigned char* out = nullptr;
    unsigned long size = 0;
    jpeg_mem_dest(&info, &out, &size);
    info.image_width = 16, info.image_height = 8, info.input_components = 4, info.in_color_space = JCS_CMYK;
    jpeg_set_defaults(&info);
    jpeg_set_quality(&info, 100, TRUE);
    jpeg_start_compress(&info, TRUE);
    std::vector<std::uint8_t> row;
    for (int x = 0; x < 16; ++x) row.insert(row.end(), {255, 0, 0, 255});  // inverted: C 0, M 255, Y 255, K 0
    while (info.next_scanline < info.image_height) {
        JSAMPROW r = row.data();
        jpeg_write_scanlines(&info, &r, 1);
    }
    jpeg_finish_compress(&info);
    jpeg_destroy_compress(&info);
    const Bytes b(out, out + size);
    free(out);
    const DecodedImage d = decode(b);
    ASSERT_EQ(d.error, "");
    ASSERT_EQ(d.width, 16);
    const std::uint8_t* p = &d.rgba[(4 * 16 + 8) * 4];
    EXPECT_NEAR(p[0], 255, 6);
    EXPECT_NEAR(p[1], 0, 6);
    EXPECT_NEAR(p[2], 0, 6);
    EXPECT_EQ(p[3], 255);
}

// A PNG's checksums are those of zlib's CRC-32 (ISO 3309): computed here for the made-up header.
std::uint32_t crc32(const std::uint8_t* p, size_t n) {
    std::uint32_t c = 0xffffffffu;
    for (size_t i = 0; i < n; ++i) {
        c ^= p[i];
        for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
    }
    return c ^ 0xffffffffu;
}

TEST(ImageDecode, PngWiderThanTheLimitIsRefusedBeforeDecoding) {
    Bytes b = png(1, 1, 4, {1, 2, 3, 4});
    // IHDR's width (bytes 16-19), then its CRC over type and data (bytes 12-28) made good again.
    const std::uint32_t width = 9000;
    for (int i = 0; i < 4; ++i) b[16 + i] = std::uint8_t(width >> (24 - 8 * i));
    const std::uint32_t crc = crc32(&b[12], 17);
    for (int i = 0; i < 4; ++i) b[29 + i] = std::uint8_t(crc >> (24 - 8 * i));
    const DecodedImage d = decode(b);
    EXPECT_EQ(d.error, "PNG: 9000 x 1 texels, more than 8192 a side");
}

TEST(ImageDecode, PictureWiderThanTheLimitIsRefusedBeforeDecoding) {
    // A JPEG header that claims 9000 x 8 texels: refused by its size, not decoded.
    std::vector<std::uint8_t> pixels(16 * 8 * 3, 90);
    Bytes b = jpeg(16, 8, 3, pixels);
    bool patched = false;
    for (size_t i = 0; i + 8 < b.size(); ++i)
        if (b[i] == 0xff && b[i + 1] == 0xc0) {  // SOF0: length(2) precision(1) height(2) width(2)
            b[i + 7] = 9000 >> 8, b[i + 8] = 9000 & 0xff;
            patched = true;
            break;
        }
    ASSERT_TRUE(patched);
    const DecodedImage d = decode(b);
    EXPECT_NE(d.error.find("9000 x 8 texels, more than 8192 a side"), std::string::npos) << d.error;
}

// The two PNGs (70 bytes each) the fuzzer made from the corpus's texture, on which stb_image
// passed a null pointer to memcpy, and asked for 2 GiB.
const Bytes kStbNullMemcpy = {0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x06, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x49, 0x44, 0x41, 0x54, 0x41, 0x9c, 0x63, 0x39, 0xd0, 0xe0, 0xf0, 0x1f, 0x00, 0x06, 0x04, 0x02, 0x80, 0x7b, 0xfd, 0x1b, 0xe9, 0xff, 0xfa, 0xff, 0x07, 0xb6, 0xba, 0xb1, 0xbb, 0x51, 0x42, 0x60, 0x82};
const Bytes kStbTwoGigabytes = {0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x06, 0x00, 0x00, 0x00, 0x1f, 0x15, 0xc4, 0x89, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x44, 0x41, 0x54, 0x78, 0x52, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52, 0x00, 0x06, 0x00, 0x00, 0x0d, 0x49, 0x44, 0x41, 0x54, 0x78, 0x00, 0x00, 0x0d, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0x82};

TEST(ImageDecode, FuzzedPngsAreRefusedWithTheReason) {
    for (const Bytes* b : {&kStbNullMemcpy, &kStbTwoGigabytes}) {
        const DecodedImage d = decode(*b);
        EXPECT_EQ(d.error.rfind("PNG: ", 0), 0u) << d.error;
        EXPECT_TRUE(d.rgba.empty());
    }
}

TEST(ImageDecode, NeitherPngNorJpeg) {
    const Bytes gif = {'G', 'I', 'F', '8', '9', 'a', 1, 0, 1, 0};
    EXPECT_EQ(decode(gif).error, "neither PNG nor JPEG");
    EXPECT_EQ(decodeImage(nullptr, 0).error, "neither PNG nor JPEG");
}

}  // namespace
}  // namespace fa
