#pragma once
// A file format's round trip, as the profile and recording tests check it: the value written,
// read back and written again keeps every field (`expectSame`) and the text, bit for bit.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace fa::testing_support {

template <class T, class Format, class Parse, class ExpectSame>
void expectRoundTripBitForBit(const T& original, Format format, Parse parse, ExpectSame expectSame,
                              const std::string& fileName) {
    const std::string text = format(original);
    const T reread = parse(text, fileName);
    expectSame(original, reread);
    EXPECT_EQ(format(reread), text);
}

// The same through a file: written to `path`, read back.
template <class T, class Write, class Read, class ExpectSame>
void expectFileRoundTrip(const T& original, const std::filesystem::path& path, Write write, Read read,
                         ExpectSame expectSame) {
    write(path, original);
    expectSame(original, read(path));
}

}  // namespace fa::testing_support
