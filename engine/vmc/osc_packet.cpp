#include "osc_packet.h"

#include <bit>
#include <cstring>

namespace fa {
namespace {

void appendBigEndian32(std::vector<std::uint8_t>& out, std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

// OSC-string: the characters, a NUL, then NULs up to a multiple of 4.
void appendString(std::vector<std::uint8_t>& out, std::string_view s) {
    out.insert(out.end(), s.begin(), s.end());
    out.push_back(0);
    while (out.size() % 4) out.push_back(0);
}

}  // namespace

OscMessage::OscMessage(std::string_view address) : address_(address) {}

OscMessage& OscMessage::add(std::string_view s) {
    tags_ += 's';
    appendString(args_, s);
    return *this;
}

OscMessage& OscMessage::add(float f) {
    tags_ += 'f';
    appendBigEndian32(args_, std::bit_cast<std::uint32_t>(f));
    return *this;
}

OscMessage& OscMessage::add(std::int32_t i) {
    tags_ += 'i';
    appendBigEndian32(args_, static_cast<std::uint32_t>(i));
    return *this;
}

std::vector<std::uint8_t> OscMessage::bytes() const {
    std::vector<std::uint8_t> out;
    out.reserve(address_.size() + tags_.size() + args_.size() + 8);
    appendString(out, address_);
    appendString(out, tags_);
    out.insert(out.end(), args_.begin(), args_.end());
    return out;
}

std::vector<std::uint8_t> oscBundle(const std::vector<std::vector<std::uint8_t>>& elements, std::uint64_t timetag) {
    std::vector<std::uint8_t> out;
    appendString(out, "#bundle");
    appendBigEndian32(out, static_cast<std::uint32_t>(timetag >> 32));
    appendBigEndian32(out, static_cast<std::uint32_t>(timetag));
    for (const auto& e : elements) {
        appendBigEndian32(out, static_cast<std::uint32_t>(e.size()));
        out.insert(out.end(), e.begin(), e.end());
    }
    return out;
}

}  // namespace fa
