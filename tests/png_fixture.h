#pragma once
// The tests' PNG pictures and the simulator's eyes. A picture written by the program (a step's
// PNG, an eye image the simulator runtime was handed) read back as 8-bit RGB; and the
// simulator's eye camera (sim_spaces.cpp, README "OpenXR and the simulator runtime"): 32 mm
// either side of the HMD, with its field of view's tangents. Each test is one executable of
// one source file, so stb_image's implementation is here, once per test.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>

#include "atomic_file.h"
#include "pose.h"

namespace fa::testing_support {

struct Picture {
    int width = 0, height = 0;
    std::vector<unsigned char> rgb;
    const unsigned char* at(int x, int y) const { return &rgb[(size_t(y) * width + x) * 3]; }
};

// An empty picture, and a test failure naming the file, where it is not a PNG.
inline Picture loadPicture(const std::filesystem::path& file) {
    const std::string png = readWholeFile(file);
    Picture p;
    int channels = 0;
    unsigned char* data = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(png.data()), int(png.size()),
                                                &p.width, &p.height, &channels, 3);
    if (!data) ADD_FAILURE() << file << " is not a PNG";
    if (data) p.rgb.assign(data, data + size_t(p.width) * p.height * 3);
    stbi_image_free(data);
    return p;
}

// The simulator's eyes: half the interpupillary distance, and the tangents of the field of view.
constexpr double kSimHalfIpd = 0.032;
inline const double kSimTanLeft = std::tan(-0.87), kSimTanRight = std::tan(0.87), kSimTanUp = std::tan(0.96),
                    kSimTanDown = std::tan(-0.96);

// The eye's pose (stage space) for the HMD at `head`: eye 0 the left, 1 the right.
inline Pose simEyePose(const Pose& head, int eye) {
    return compose(head, Pose{Vec3(eye == 0 ? -kSimHalfIpd : kSimHalfIpd, 0, 0), Quat(1, 0, 0, 0)});
}

// Where the ray through pixel (x, y) of a width x height eye image at `eye` goes (stage space).
inline Vec3 simPixelRay(const Pose& eye, double x, double y, int width, int height) {
    const double tx = kSimTanLeft + x / width * (kSimTanRight - kSimTanLeft);
    const double ty = kSimTanUp - y / height * (kSimTanUp - kSimTanDown);
    return eye.rotation * Vec3(tx, ty, -1.0);
}

}  // namespace fa::testing_support
