#pragma once
// OSC 1.0 packets (opensoundcontrol.org's 1.0 specification), written by hand: the VMC stream
// (vmc_sender.h) needs only strings, 32-bit floats and ints, messages and bundles, which is
// far less than a library; every field is big-endian and padded to 4 bytes, and a string ends
// in at least one NUL. app/README.md says why this and not liblo.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace fa {

// One message: an address, then arguments in order; the type tag string is built as they come.
class OscMessage {
public:
    explicit OscMessage(std::string_view address);
    OscMessage& add(std::string_view s);  // 's'
    OscMessage& add(float f);             // 'f'
    OscMessage& add(std::int32_t i);      // 'i'
    // The message's bytes: address, type tags (",sfff..."), arguments, each 4-byte aligned.
    std::vector<std::uint8_t> bytes() const;

private:
    std::string address_;
    std::string tags_ = ",";
    std::vector<std::uint8_t> args_;
};

// The timetag OSC 1.0 reserves for "immediately": 63 zero bits and a one.
constexpr std::uint64_t kOscImmediately = 1;

// "#bundle", the timetag, then each element as its size (int32) and its bytes.
std::vector<std::uint8_t> oscBundle(const std::vector<std::vector<std::uint8_t>>& elements,
                                    std::uint64_t timetag = kOscImmediately);

// The size a message takes inside a bundle: its bytes and the 4-byte size before them.
inline size_t oscBundleElementSize(const std::vector<std::uint8_t>& message) { return message.size() + 4; }
constexpr size_t kOscBundleHeaderSize = 16;  // "#bundle\0" and the timetag

}  // namespace fa
