#include "image_decode.h"

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>
#include <new>

#include <png.h>
// jpeglib.h needs FILE and size_t declared before it.
#include <jpeglib.h>
#include <jerror.h>  // the message codes (JWRN_JPEG_EOF)

namespace fa {
namespace {

std::string tooLarge(unsigned long width, unsigned long height) {
    char text[96];
    std::snprintf(text, sizeof text, "%lu x %lu texels, more than %d a side", width, height, kMaxImageSide);
    return text;
}

// The decoders write into memory that is not zeroed first: a 70-byte header may claim 8192 x
// 8192 texels, and the pages of a buffer it never fills then cost nothing before the decoder
// finds the data missing. Only a picture that decoded is copied into DecodedImage.
using Pixels = std::unique_ptr<std::uint8_t[]>;

Pixels allocatePixels(size_t bytes) { return Pixels(new (std::nothrow) std::uint8_t[bytes]); }

DecodedImage decoded(const Pixels& pixels, size_t width, size_t height) {
    DecodedImage out;
    out.width = int(width), out.height = int(height);
    out.rgba.assign(pixels.get(), pixels.get() + width * height * 4);
    return out;
}

DecodedImage refused(const std::string& why) {
    DecodedImage out;
    out.error = why;
    return out;
}

DecodedImage decodePng(const std::uint8_t* bytes, size_t size) {
    // libpng's simplified API: it keeps its longjmp to itself and reports through `message`.
    // The guard frees what it holds on every way out (png_image_free may run twice).
    struct Guard {
        png_image image;
        Guard() {
            std::memset(&image, 0, sizeof image);
            image.version = PNG_IMAGE_VERSION;
        }
        ~Guard() { png_image_free(&image); }
    } g;
    png_image& image = g.image;
    if (!png_image_begin_read_from_memory(&image, bytes, size)) return refused(std::string("PNG: ") + image.message);
    if (image.width > unsigned(kMaxImageSide) || image.height > unsigned(kMaxImageSide))
        return refused("PNG: " + tooLarge(image.width, image.height));
    image.format = PNG_FORMAT_RGBA;  // 8-bit sRGB, whatever the file's own format
    const Pixels pixels = allocatePixels(PNG_IMAGE_SIZE(image));
    if (!pixels) return refused("PNG: " + tooLarge(image.width, image.height) + ": out of memory");
    if (!png_image_finish_read(&image, nullptr, pixels.get(), 0, nullptr))
        return refused(std::string("PNG: ") + image.message);
    return decoded(pixels, image.width, image.height);
}

// A progressive JPEG may hold any number of scans, each a pass over the whole picture: a
// small file can keep the decoder busy for minutes. libjpeg-turbo's own tools stop at 500.
constexpr int kMaxJpegScans = 500;

// libjpeg reports a fatal error by calling error_exit, which must not return: it jumps back
// to decodeJpeg's setjmp. Everything it touches lives here, on the heap, so that the jump
// skips no C++ object's destructor and leaves nothing indeterminate (C++ [csetjmp.syn]).
struct JpegState {
    jpeg_decompress_struct info{};
    jpeg_error_mgr errors{};
    jpeg_progress_mgr progress{};
    std::jmp_buf jump;
    char message[JMSG_LENGTH_MAX] = {};
    Pixels pixels;
    bool created = false;
    ~JpegState() {
        if (created) jpeg_destroy_decompress(&info);
    }
};

JpegState& stateOf(j_common_ptr info) {
    // `errors` is not the first member, so reach the state through client_data.
    return *static_cast<JpegState*>(info->client_data);
}

[[noreturn]] void jpegFailed(j_common_ptr info) {
    JpegState& s = stateOf(info);
    (*info->err->format_message)(info, s.message);
    std::longjmp(s.jump, 1);
}

// Corrupt data in places decodes as libjpeg fills it, silently, as viewers show it. But data
// that ends early is refused: the rest of the picture would be invented (and a 200-byte file
// could claim 8192 x 8192 texels of it).
void jpegWarning(j_common_ptr info, int level) {
    if (level < 0 && info->err->msg_code == JWRN_JPEG_EOF) jpegFailed(info);
}

void jpegProgress(j_common_ptr info) {
    JpegState& s = stateOf(info);
    if (s.info.input_scan_number > kMaxJpegScans) {
        std::snprintf(s.message, sizeof s.message, "more than %d progressive scans", kMaxJpegScans);
        std::longjmp(s.jump, 1);
    }
}

// CMYK as libjpeg hands it over, to RGBA in place. Adobe's files (an APP14 marker) store the
// inks inverted, 255 for none; others 0 for none.
void cmykToRgba(std::uint8_t* row, size_t width, bool adobe) {
    for (size_t x = 0; x < width; ++x) {
        std::uint8_t* p = row + 4 * x;
        const unsigned c = adobe ? p[0] : 255u - p[0], m = adobe ? p[1] : 255u - p[1], y = adobe ? p[2] : 255u - p[2],
                       k = adobe ? p[3] : 255u - p[3];
        p[0] = std::uint8_t(c * k / 255), p[1] = std::uint8_t(m * k / 255), p[2] = std::uint8_t(y * k / 255);
        p[3] = 255;
    }
}

DecodedImage decodeJpeg(const std::uint8_t* bytes, size_t size) {
    const auto state = std::make_unique<JpegState>();
    JpegState& s = *state;
    s.info.err = jpeg_std_error(&s.errors);
    s.errors.error_exit = jpegFailed;
    s.errors.emit_message = jpegWarning;
    s.info.client_data = &s;  // kept by jpeg_create_decompress, which may fail already
    if (setjmp(s.jump)) return refused(std::string("JPEG: ") + s.message);  // ~JpegState destroys the decoder
    jpeg_create_decompress(&s.info);
    s.created = true;
    s.info.mem->max_memory_to_use = 512L * 1024 * 1024;
    s.progress.progress_monitor = jpegProgress;
    s.info.progress = &s.progress;
    jpeg_mem_src(&s.info, bytes, static_cast<unsigned long>(size));
    jpeg_read_header(&s.info, TRUE);
    if (s.info.image_width > unsigned(kMaxImageSide) || s.info.image_height > unsigned(kMaxImageSide)) {
        std::snprintf(s.message, sizeof s.message, "%s", tooLarge(s.info.image_width, s.info.image_height).c_str());
        std::longjmp(s.jump, 1);
    }
    // libjpeg-turbo turns grey and YCbCr into RGBA itself; CMYK and YCCK come out as CMYK.
    const bool inks = s.info.jpeg_color_space == JCS_CMYK || s.info.jpeg_color_space == JCS_YCCK;
    s.info.out_color_space = inks ? JCS_CMYK : JCS_EXT_RGBA;
    jpeg_start_decompress(&s.info);
    const size_t width = s.info.output_width, height = s.info.output_height;
    s.pixels = allocatePixels(width * height * 4);
    if (!s.pixels) {
        std::snprintf(s.message, sizeof s.message, "%s: out of memory", tooLarge(width, height).c_str());
        std::longjmp(s.jump, 1);
    }
    while (s.info.output_scanline < s.info.output_height) {
        JSAMPROW row = s.pixels.get() + size_t(s.info.output_scanline) * width * 4;
        if (jpeg_read_scanlines(&s.info, &row, 1) != 1) {  // the memory source never suspends; never spin
            std::snprintf(s.message, sizeof s.message, "no scanline %u", s.info.output_scanline);
            std::longjmp(s.jump, 1);
        }
        if (inks) cmykToRgba(row, width, s.info.saw_Adobe_marker);
    }
    jpeg_finish_decompress(&s.info);
    return decoded(s.pixels, width, height);
}

}  // namespace

bool isPng(const std::uint8_t* bytes, size_t size) {
    static const std::uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    return size >= 8 && std::memcmp(bytes, signature, 8) == 0;
}

bool isJpeg(const std::uint8_t* bytes, size_t size) {
    return size >= 3 && bytes[0] == 0xff && bytes[1] == 0xd8 && bytes[2] == 0xff;
}

DecodedImage decodeImage(const std::uint8_t* bytes, size_t size) {
    if (isPng(bytes, size)) return decodePng(bytes, size);
    if (isJpeg(bytes, size)) return decodeJpeg(bytes, size);
    return refused("neither PNG nor JPEG");
}

}  // namespace fa
