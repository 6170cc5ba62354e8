#include "image_decode.h"

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>

#include <png.h>
// jpeglib.h needs FILE and size_t declared before it.
#include <jpeglib.h>

namespace fa {
namespace {

std::string tooLarge(unsigned long width, unsigned long height) {
    char text[96];
    std::snprintf(text, sizeof text, "%lu x %lu texels, more than %d a side", width, height, kMaxImageSide);
    return text;
}

DecodedImage decodePng(const std::uint8_t* bytes, size_t size) {
    DecodedImage out;
    // libpng's simplified API: it keeps its longjmp to itself and reports through `message`.
    png_image image;
    std::memset(&image, 0, sizeof image);
    image.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_memory(&image, bytes, size)) {
        out.error = std::string("PNG: ") + image.message;
        png_image_free(&image);
        return out;
    }
    if (image.width > unsigned(kMaxImageSide) || image.height > unsigned(kMaxImageSide)) {
        out.error = "PNG: " + tooLarge(image.width, image.height);
        png_image_free(&image);
        return out;
    }
    image.format = PNG_FORMAT_RGBA;  // 8-bit sRGB, whatever the file's own format
    out.rgba.resize(PNG_IMAGE_SIZE(image));
    if (!png_image_finish_read(&image, nullptr, out.rgba.data(), 0, nullptr)) {
        out.error = std::string("PNG: ") + image.message;
        out.rgba.clear();
        png_image_free(&image);
        return out;
    }
    out.width = int(image.width), out.height = int(image.height);
    return out;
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
    std::vector<std::uint8_t> rgba;
    bool created = false;
    ~JpegState() {
        if (created) jpeg_destroy_decompress(&info);
    }
};

JpegState& stateOf(j_common_ptr info) {
    // `errors` is not the first member, so reach the state through client_data.
    return *static_cast<JpegState*>(info->client_data);
}

void jpegFailed(j_common_ptr info) {
    JpegState& s = stateOf(info);
    (*info->err->format_message)(info, s.message);
    std::longjmp(s.jump, 1);
}

void jpegWarning(j_common_ptr, int) {}  // corrupt data is decoded as libjpeg fills it, silently

void jpegProgress(j_common_ptr info) {
    JpegState& s = stateOf(info);
    if (s.info.input_scan_number > kMaxJpegScans) {
        std::snprintf(s.message, sizeof s.message, "more than %d progressive scans", kMaxJpegScans);
        std::longjmp(s.jump, 1);
    }
}

DecodedImage decodeJpeg(const std::uint8_t* bytes, size_t size) {
    const auto state = std::make_unique<JpegState>();
    JpegState& s = *state;
    s.info.err = jpeg_std_error(&s.errors);
    s.errors.error_exit = jpegFailed;
    s.errors.emit_message = jpegWarning;
    if (setjmp(s.jump)) {
        DecodedImage failed;
        failed.error = std::string("JPEG: ") + s.message;
        return failed;  // ~JpegState destroys the decompressor
    }
    jpeg_create_decompress(&s.info);
    s.created = true;
    s.info.client_data = &s;
    s.info.mem->max_memory_to_use = 512L * 1024 * 1024;
    s.progress.progress_monitor = jpegProgress;
    s.info.progress = &s.progress;
    jpeg_mem_src(&s.info, bytes, static_cast<unsigned long>(size));
    jpeg_read_header(&s.info, TRUE);
    if (s.info.image_width > unsigned(kMaxImageSide) || s.info.image_height > unsigned(kMaxImageSide)) {
        std::snprintf(s.message, sizeof s.message, "%s", tooLarge(s.info.image_width, s.info.image_height).c_str());
        std::longjmp(s.jump, 1);
    }
    s.info.out_color_space = JCS_EXT_RGBA;  // libjpeg-turbo's: grey and YCbCr alike come out as RGBA
    jpeg_start_decompress(&s.info);
    const size_t width = s.info.output_width, height = s.info.output_height;
    s.rgba.resize(width * height * 4);
    while (s.info.output_scanline < s.info.output_height) {
        JSAMPROW row = s.rgba.data() + size_t(s.info.output_scanline) * width * 4;
        if (jpeg_read_scanlines(&s.info, &row, 1) != 1) {  // the memory source never suspends; never spin
            std::snprintf(s.message, sizeof s.message, "no scanline %u", s.info.output_scanline);
            std::longjmp(s.jump, 1);
        }
    }
    jpeg_finish_decompress(&s.info);
    DecodedImage out;
    out.width = int(width), out.height = int(height);
    out.rgba = std::move(s.rgba);
    return out;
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
    DecodedImage out;
    out.error = "neither PNG nor JPEG";
    return out;
}

}  // namespace fa
