// libFuzzer target for the file readers (recordings, profiles, JOINTS.csv). InputError is the normal answer to bad bytes;
// any other exception, a crash, a sanitizer report, or a file that does not read back as it
// was written is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>

#include "error.h"
#include "joints_csv.h"
#include "profile_io.h"
#include "recording_io.h"

namespace {

[[noreturn]] void roundTripBroken(const char* what, const std::string& detail) {
    std::fprintf(stderr, "%s does not round-trip: %s\n", what, detail.c_str());
    std::abort();
}

// format(parse(text)) must parse again, to a value that formats to the same text.
template <class Value, class Parse, class Format>
void checkRoundTrip(std::string_view text, const char* what, Parse parse, Format format) {
    std::optional<Value> value;
    try {
        value = parse(text, "input");
    } catch (const fa::InputError&) {
        return;  // refused: the expected outcome for most inputs
    }
    std::string once = format(*value);
    std::string twice;
    try {
        twice = format(parse(once, "formatted"));
    } catch (const fa::InputError& error) {
        roundTripBroken(what, error.what());
    }
    if (once != twice) roundTripBroken(what, "\n--- formatted once\n" + once + "\n--- twice\n" + twice);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string_view text(reinterpret_cast<const char*>(data), size);
    checkRoundTrip<fa::Recording>(text, "recording", fa::parseRecording, fa::formatRecording);
    checkRoundTrip<fa::Profile>(text, "profile", fa::parseProfile, fa::formatProfile);
    // JOINTS.csv (evaluate's truth files) has no writer of its own to round-trip with: a table
    // it accepts must hold what the reader promises.
    try {
        const fa::JointsTable t = fa::parseJointsCsv(text, "input");
        for (size_t k = 0; k < t.times.size(); ++k) {
            if (t.positions[k].size() != t.joints.size()) std::abort();
            if (k > 0 && !(t.times[k] > t.times[k - 1])) std::abort();
        }
    } catch (const fa::InputError&) {
    }
    return 0;
}
