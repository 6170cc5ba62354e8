// The OSC 1.0 packer (engine/vmc/osc_packet.h), byte for byte against messages and a bundle written
// out by hand from the specification: big-endian, every field padded to 4 bytes, strings ended by
// at least one NUL.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "osc_packet.h"

namespace fa {
namespace {

std::vector<std::uint8_t> bytes(std::initializer_list<int> list) {
    std::vector<std::uint8_t> out;
    for (int b : list) out.push_back(static_cast<std::uint8_t>(b));
    return out;
}

std::vector<std::uint8_t> text(const std::string& s) { return {s.begin(), s.end()}; }

std::vector<std::uint8_t> operator+(std::vector<std::uint8_t> a, const std::vector<std::uint8_t>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

TEST(OscPacket, FloatMessageIsPaddedAndBigEndian) {
    // "/VMC/Ext/T" is 10 characters: a NUL and one of padding; 1.5f is 0x3FC00000.
    const auto expected = text("/VMC/Ext/T") + bytes({0, 0}) + text(",f") + bytes({0, 0}) + bytes({0x3F, 0xC0, 0, 0});
    EXPECT_EQ(OscMessage("/VMC/Ext/T").add(1.5f).bytes(), expected);
}

TEST(OscPacket, StringOfFourCharactersGetsFourNuls) {
    // A string that fills its 4 bytes still needs its NUL: four more bytes. -2 is 0xFFFFFFFE.
    const auto expected = text("/ab") + bytes({0}) + text(",sif") + bytes({0, 0, 0, 0}) + text("Hips") +
                          bytes({0, 0, 0, 0}) + bytes({0xFF, 0xFF, 0xFF, 0xFE}) + bytes({0xBF, 0x80, 0, 0});
    EXPECT_EQ(OscMessage("/ab").add(std::string_view("Hips")).add(std::int32_t{-2}).add(-1.0f).bytes(), expected);
}

TEST(OscPacket, BoneMessageAsVmcSendsIt) {
    // /VMC/Ext/Bone/Pos (17 characters, 20 bytes), ",sfffffff" (9, 12 bytes), "Head" (8 bytes),
    // seven floats: 68 bytes.
    OscMessage m("/VMC/Ext/Bone/Pos");
    m.add(std::string_view("Head")).add(0.0f).add(1.0f).add(-0.25f).add(0.0f).add(0.0f).add(0.0f).add(1.0f);
    const auto expected = text("/VMC/Ext/Bone/Pos") + bytes({0, 0, 0}) + text(",sfffffff") + bytes({0, 0, 0}) +
                          text("Head") + bytes({0, 0, 0, 0}) + bytes({0, 0, 0, 0, 0x3F, 0x80, 0, 0, 0xBE, 0x80, 0, 0}) +
                          bytes({0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0x3F, 0x80, 0, 0});
    EXPECT_EQ(m.bytes(), expected);
    EXPECT_EQ(m.bytes().size(), 68u);
}

TEST(OscPacket, BundleHasHeaderImmediateTimetagAndSizedElements) {
    const auto a = OscMessage("/a").add(std::int32_t{1}).bytes();  // 12 bytes
    const auto b = OscMessage("/VMC/Ext/T").add(0.5f).bytes();      // 20 bytes
    const auto expected = text("#bundle") + bytes({0}) + bytes({0, 0, 0, 0, 0, 0, 0, 1}) + bytes({0, 0, 0, 12}) +
                          text("/a") + bytes({0, 0}) + text(",i") + bytes({0, 0}) + bytes({0, 0, 0, 1}) +
                          bytes({0, 0, 0, 20}) + b;
    EXPECT_EQ(oscBundle({a, b}), expected);
    EXPECT_EQ(oscBundle({a, b}).size(), kOscBundleHeaderSize + oscBundleElementSize(a) + oscBundleElementSize(b));
}

TEST(OscPacket, MessageWithoutArgumentsHasTheCommaAlone) {
    EXPECT_EQ(OscMessage("/x").bytes(), text("/x") + bytes({0, 0}) + text(",") + bytes({0, 0, 0}));
}

}  // namespace
}  // namespace fa
