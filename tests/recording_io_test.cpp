// recording_io (recording-v1.md) and the atomic file writes it goes through.
#include "recording_io.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "atomic_file.h"
#include "error.h"
#include "round_trip.h"
#include "scratch_dir.h"
#include "test_support.h"

namespace fa {
namespace {

using namespace testing_support;

void expectSameBits(double expected, double actual, const std::string& what) {
    EXPECT_TRUE(sameBits(expected, actual)) << what << ": expected " << expected << " got " << actual;
}

void expectSameRecording(const Recording& expected, const Recording& actual) {
    EXPECT_EQ(expected.metadata, actual.metadata);
    for (int i = 0; i < 3; ++i) expectSameBits(expected.wristOffset[i], actual.wristOffset[i], "wristOffset");
    expectSameBits(expected.walkinSpot.x, actual.walkinSpot.x, "walkinSpot.x");
    expectSameBits(expected.walkinSpot.z, actual.walkinSpot.z, "walkinSpot.z");
    expectSameBits(expected.walkinSpot.yawDeg, actual.walkinSpot.yawDeg, "walkinSpot.yawDeg");
    ASSERT_EQ(expected.devices.size(), actual.devices.size());
    for (size_t i = 0; i < expected.devices.size(); ++i) {
        EXPECT_EQ(expected.devices[i].id, actual.devices[i].id);
        EXPECT_EQ(expected.devices[i].kind, actual.devices[i].kind);
    }
    ASSERT_EQ(expected.frames.size(), actual.frames.size());
    for (size_t f = 0; f < expected.frames.size(); ++f) {
        const Frame& e = expected.frames[f];
        const Frame& a = actual.frames[f];
        expectSameBits(e.time, a.time, "frame time");
        ASSERT_EQ(e.samples.size(), a.samples.size());
        for (size_t s = 0; s < e.samples.size(); ++s) {
            EXPECT_EQ(e.samples[s].device, a.samples[s].device);
            EXPECT_EQ(e.samples[s].trigger, a.samples[s].trigger);
            for (int i = 0; i < 3; ++i)
                expectSameBits(e.samples[s].pose.position[i], a.samples[s].pose.position[i], "position");
            for (int i = 0; i < 4; ++i)
                expectSameBits(e.samples[s].pose.rotation[i], a.samples[s].pose.rotation[i], "rotation");
        }
    }
    ASSERT_EQ(expected.events.size(), actual.events.size());
    for (size_t i = 0; i < expected.events.size(); ++i) {
        expectSameBits(expected.events[i].time, actual.events[i].time, "event time");
        EXPECT_EQ(expected.events[i].name, actual.events[i].name);
        EXPECT_EQ(expected.events[i].args, actual.events[i].args);
    }
}

// A small valid file; the broken cases (tests/fixtures/broken_recordings.txt) change it.
std::vector<std::string> validLines() {
    return {
        "# fitted-avatars recording v1",                 // 1
        "# source: unit test",                           // 2
        "# wrist_offset: 0,-0.02,0.05",                  // 3
        "time,device,kind,px,py,pz,qx,qy,qz,qw,trigger", // 4
        "0,hmd-1,hmd,0,1.6,0,0,0,0,1,0",                 // 5
        "0,ctrl-1,controller,0.3,1,0,0,0,0,1,1",         // 6
        "0,ctrl-2,controller,-0.3,1,0,0,0,0,1,0",        // 7
        "0,trk-1,tracker,0,1,0,0,0,0,1,0",               // 8
        "0,trk-2,tracker,0.1,0.1,0,0,0,0,1,0",           // 9
        "0,trk-3,tracker,-0.1,0.1,0,0,0,0,1,0",          // 10
        "# event: 0.5 skip 2b",                          // 11
        "1,hmd-1,hmd,0,1.6,0,0,0,0.6,0.8,0",             // 12
        "1,trk-1,tracker,0,1,0,0,0,0,1,0",               // 13
    };
}

std::string joined(const std::vector<std::string>& lines) {
    std::string text;
    for (const std::string& line : lines) text += line + "\n";
    return text;
}

std::string validText() { return joined(validLines()); }

// Line `number` (1-based) replaced.
std::string withLine(int number, const std::string& line) {
    std::vector<std::string> lines = validLines();
    lines.at(number - 1) = line;
    return joined(lines);
}

TEST(ParseRecording, ReadsTheValidFile) {
    Recording recording = parseRecording(validText(), "test.csv");
    ASSERT_EQ(recording.metadata.size(), 2u);
    EXPECT_EQ(recording.metadata[0], (std::pair<std::string, std::string>("source", "unit test")));
    EXPECT_EQ(recording.wristOffset, Vec3(0, -0.02, 0.05));
    ASSERT_EQ(recording.devices.size(), 6u);
    EXPECT_EQ(recording.devices[0].id, "hmd-1");
    EXPECT_EQ(recording.devices[1].kind, DeviceKind::Controller);
    EXPECT_EQ(recording.devices[5].id, "trk-3");
    ASSERT_EQ(recording.frames.size(), 2u);
    EXPECT_EQ(recording.frames[0].samples.size(), 6u);
    EXPECT_TRUE(recording.frames[0].samples[1].trigger);
    EXPECT_FALSE(recording.frames[0].samples[2].trigger);
    const DeviceSample& hmdLater = recording.frames[1].samples[0];
    EXPECT_EQ(hmdLater.device, 0);
    EXPECT_EQ(hmdLater.pose.position, Vec3(0, 1.6, 0));
    // The file's qx,qy,qz,qw = 0,0,0.6,0.8 is glm's (w, x, y, z) = (0.8, 0, 0, 0.6).
    EXPECT_EQ(hmdLater.pose.rotation.w, 0.8);
    EXPECT_EQ(hmdLater.pose.rotation.z, 0.6);
    EXPECT_EQ(recording.frames[1].samples[1].device, 3);  // trk-1
    ASSERT_EQ(recording.events.size(), 1u);
    EXPECT_EQ(recording.events[0].time, 0.5);
    EXPECT_EQ(recording.events[0].name, "skip");
    EXPECT_EQ(recording.events[0].args, "2b");
}

TEST(ParseRecording, AcceptsCrlfLineEnds) {
    std::string crlf;
    for (const std::string& line : validLines()) crlf += line + "\r\n";
    expectSameRecording(parseRecording(validText(), "lf.csv"), parseRecording(crlf, "crlf.csv"));
}

TEST(ParseRecording, AcceptsBlankLinesAtTheEndAndNoFinalLineEnd) {
    Recording expected = parseRecording(validText(), "a.csv");
    expectSameRecording(expected, parseRecording(validText() + "\n\n", "b.csv"));
    std::string noFinalNewline = validText();
    noFinalNewline.pop_back();
    expectSameRecording(expected, parseRecording(noFinalNewline, "c.csv"));
}

TEST(ParseRecording, NormalisesQuaternionsWithinTheTolerance) {
    // Norm 1.0009: inside recording-v1.md's 1e-3, so accepted and stored as a unit quaternion.
    Recording recording = parseRecording(withLine(5, "0,hmd-1,hmd,0,1.6,0,0,0,0,1.0009,0"), "t.csv");
    const Quat& q = recording.frames[0].samples[0].pose.rotation;
    EXPECT_NEAR(glm::length(q), 1.0, 1e-15);
    EXPECT_EQ(q.w, 1.0);
}

TEST(ParseRecording, WalkinSpotEventsOverrideTheMetadataTheLatestWinning) {
    std::vector<std::string> lines = validLines();
    lines.insert(lines.begin() + 3, "# walkin_spot: 1,2,30");
    EXPECT_EQ(parseRecording(joined(lines), "t.csv").walkinSpot.yawDeg, 30.0);
    lines.insert(lines.begin() + 12, "# event: 0.5 walkin_spot 0.5,-1,90");
    lines.push_back("# event: 2 walkin_spot 0.25,-2,-45");
    Recording recording = parseRecording(joined(lines), "t.csv");
    EXPECT_EQ(recording.walkinSpot.x, 0.25);
    EXPECT_EQ(recording.walkinSpot.z, -2.0);
    EXPECT_EQ(recording.walkinSpot.yawDeg, -45.0);
    EXPECT_EQ(recording.metadata[2].second, "1,2,30");  // the metadata still says what it said
    EXPECT_EQ(recording.events.size(), 3u);
}

TEST(ParseRecording, KeepsUnknownKeysAndEvents) {
    std::vector<std::string> lines = validLines();
    lines.insert(lines.begin() + 1, "# operator:   Ada   ");
    lines.insert(lines.begin() + 12, "# event: 0.5   button_a   pressed  twice  ");
    Recording recording = parseRecording(joined(lines), "t.csv");
    EXPECT_EQ(recording.metadata[0], (std::pair<std::string, std::string>("operator", "Ada")));
    ASSERT_EQ(recording.events.size(), 2u);
    EXPECT_EQ(recording.events[1].name, "button_a");
    EXPECT_EQ(recording.events[1].args, "pressed  twice");
}

struct BrokenCase {
    std::string name;
    std::string text;
    int line = 0;
    std::string fault;     // a distinctive part of the message after "line N: "
    std::string rowError;  // what is wrong with its row of broken_recordings.txt, if anything
};

void PrintTo(const BrokenCase& broken, std::ostream* out) { *out << broken.name; }

std::string trimmed(const std::string& s) {
    const size_t first = s.find_first_not_of(' ');
    return first == std::string::npos ? "" : s.substr(first, s.find_last_not_of(' ') - first + 1);
}

std::vector<std::string> splitAt(const std::string& s, char separator) {
    std::vector<std::string> parts(1);
    for (char c : s)
        if (c == separator) parts.emplace_back();
        else parts.back() += c;
    for (std::string& part : parts) part = trimmed(part);
    return parts;
}

int wholeNumber(const std::string& s, const std::string& what) {
    if (s.empty() || s.size() > 6 || s.find_first_not_of("0123456789") != std::string::npos)
        throw std::runtime_error(what + " '" + s + "' is not a whole number");
    return std::stoi(s);
}

// TEXT with its \xHH escapes made bytes.
std::string unescaped(const std::string& text) {
    std::string out;
    for (size_t i = 0; i < text.size(); ++i) {
        if (text.compare(i, 2, "\\x") != 0) {
            out += text[i];
            continue;
        }
        const std::string hex = text.substr(i + 2, 2);
        if (hex.size() != 2 || hex.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos)
            throw std::runtime_error("'\\x" + hex + "' is not \\x and two hex digits");
        out += static_cast<char>(std::stoi(hex, nullptr, 16));
        i += 3;
    }
    return out;
}

// One CHANGE of broken_recordings.txt made to `lines`.
void makeChange(const std::string& change, std::vector<std::string>& lines) {
    const size_t colon = change.find(':');
    const std::string head = change.substr(0, colon);
    const size_t space = head.find(' ');
    const std::string verb = head.substr(0, space);
    const auto refuse = [&](const std::string& why) { throw std::runtime_error("change '" + change + "': " + why); };
    if (verb != "line" && verb != "insert" && verb != "delete" && verb != "first" && verb != "append")
        refuse("not line, insert, delete, first or append");
    const bool takesText = verb == "line" || verb == "insert" || verb == "append";
    if (takesText != (colon != std::string::npos)) refuse(verb + (takesText ? " needs" : " takes no") + " ': TEXT'");
    const std::string text = takesText ? unescaped(trimmed(change.substr(colon + 1))) : "";
    if (verb == "append") {
        if (space != std::string::npos) refuse("append takes no line number");
        lines.push_back(text);
        return;
    }
    const int n = wholeNumber(space == std::string::npos ? "" : trimmed(head.substr(space + 1)), "line number");
    const int size = static_cast<int>(lines.size());
    const int lowest = verb == "first" ? 0 : 1;           // first 0: nothing kept
    const int highest = verb == "insert" ? size + 1 : size;  // insert may add after the last line
    if (n < lowest || n > highest)
        refuse(std::to_string(n) + " is outside " + std::to_string(lowest) + ".." + std::to_string(highest));
    if (verb == "line") lines[n - 1] = text;
    else if (verb == "insert") lines.insert(lines.begin() + (n - 1), text);
    else if (verb == "delete") lines.erase(lines.begin() + (n - 1));
    else lines.resize(n);  // first
}

// One row: NAME | CHANGE | LINE | FAULT (the file's header says more).
BrokenCase brokenCase(const std::string& row) {
    const std::vector<std::string> fields = splitAt(row, '|');
    if (fields.size() != 4)
        throw std::runtime_error("expected NAME | CHANGE | LINE | FAULT, found " + std::to_string(fields.size()) +
                                 " fields");
    BrokenCase broken;
    broken.name = fields[0];
    const auto isAlnum = [](unsigned char c) { return std::isalnum(c) != 0; };
    if (broken.name.empty() || !std::all_of(broken.name.begin(), broken.name.end(), isAlnum))
        throw std::runtime_error("name '" + broken.name + "' is not letters and digits");
    std::vector<std::string> lines = validLines();
    for (const std::string& change : splitAt(fields[1], ';')) makeChange(change, lines);
    broken.text = joined(lines);
    broken.line = wholeNumber(fields[2], "LINE");
    broken.fault = fields[3];
    if (broken.fault.empty()) throw std::runtime_error("FAULT is empty");
    return broken;
}

// The cases of tests/fixtures/broken_recordings.txt. A row that does not parse, or a file that
// cannot be read, becomes a case that fails saying so (named with a "_", which no row's name
// has): no case is lost unseen.
std::vector<BrokenCase> brokenCases() {
    const std::string file = std::string(FA_SOURCE_DIR) + "/tests/fixtures/broken_recordings.txt";
    const auto failing = [](const std::string& name, const std::string& error) {
        BrokenCase broken;
        broken.name = name;
        broken.rowError = error;
        return broken;
    };
    std::ifstream in(file);
    if (!in) return {failing("File_unreadable", file + ": cannot be read")};
    std::vector<BrokenCase> cases;
    std::set<std::string> names;
    std::string row;
    for (int number = 1; std::getline(in, row); ++number) {
        if (trimmed(row).empty() || row[0] == '#') continue;
        const std::string where = "Row_" + std::to_string(number);
        try {
            cases.push_back(brokenCase(row));
            if (!names.insert(cases.back().name).second)
                cases.back() = failing(where, file + ":" + std::to_string(number) + ": name '" + cases.back().name +
                                                  "' appears twice");
        } catch (const std::runtime_error& e) {
            cases.push_back(failing(where, file + ":" + std::to_string(number) + ": " + e.what()));
        }
    }
    if (cases.empty()) cases.push_back(failing("No_cases", file + ": no cases"));
    return cases;
}

class BrokenRecording : public testing::TestWithParam<BrokenCase> {};

TEST_P(BrokenRecording, IsRefusedNamingTheLineAndTheFault) {
    const BrokenCase& broken = GetParam();
    ASSERT_TRUE(broken.rowError.empty()) << broken.rowError;
    const std::string message = inputErrorOf([&] { parseRecording(broken.text, "test.csv"); });
    const std::string prefix = "test.csv: line " + std::to_string(broken.line) + ": ";
    EXPECT_EQ(message.substr(0, prefix.size()), prefix) << message;
    EXPECT_NE(message.find(broken.fault), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(EveryRule, BrokenRecording, testing::ValuesIn(brokenCases()),
                         [](const testing::TestParamInfo<BrokenCase>& info) { return info.param.name; });

TEST(ParseRecording, MessageHasTheDocumentedForm) {
    EXPECT_EQ(inputErrorOf([] { parseRecording(withLine(8, "0,trk-1,trackr,0,1,0,0,0,0,1,0"), "rec.csv"); }),
              "rec.csv: line 8: kind 'trackr' is not hmd, controller or tracker");
}

// Doubles that a printf-style writer would not bring back bit for bit.
Recording awkwardRecording() {
    Recording recording;
    recording.metadata = {{"source", "simulated: user 3, seed 7"},
                          {"operator", "Ada: the first"},
                          {"wrist_offset", "0.1,1e-17,-0"},
                          {"empty", ""}};
    recording.wristOffset = Vec3(0.1, 1e-17, -0.0);
    const char* ids[] = {"hmd-A", "ctrl-L", "ctrl-R", "trk-1", "trk-2", "trk-3"};
    const DeviceKind kinds[] = {DeviceKind::Hmd, DeviceKind::Controller, DeviceKind::Controller,
                                DeviceKind::Tracker, DeviceKind::Tracker, DeviceKind::Tracker};
    for (int i = 0; i < 6; ++i) recording.devices.push_back({ids[i], kinds[i]});
    const double awkward[] = {0.1, 1e-17, -0.0, 123456.789012345, 5e-324, 1.7976931348623157e308,
                              -2.2250738585072014e-308, 0.30000000000000004};
    const double times[] = {0.0, 1e-17, 0.1, 0.30000000000000004, 123456.789012345};
    int n = 0;
    for (double time : times) {
        Frame frame{time, {}};
        for (int device = 0; device < 6; ++device, ++n) {
            if (n >= 6 && n % 7 == 3) continue;  // lost tracking, after all were seen once
            Quat q = normalizedFromFile(Quat(awkward[n % 8] + 0.3, awkward[(n + 1) % 8] * 1e-309,
                                             awkward[(n + 2) % 8] * 1e-308, -0.7));
            Vec3 p(awkward[n % 8], awkward[(n + 3) % 8], awkward[(n + 5) % 8]);
            frame.samples.push_back({device, Pose{p, q}, kinds[device] == DeviceKind::Controller && n % 2});
        }
        recording.frames.push_back(frame);
    }
    recording.events = {{0.0, "start", ""},
                        {1e-17, "skip", "2c"},
                        {0.15000000000000002, "button_a", "pressed hard"},
                        {0.30000000000000004, "walkin_spot", "0.1,-0,123456.789012345"},
                        {200000.0, "end", "at last"}};
    recording.walkinSpot = WalkinSpot{0.1, -0.0, 123456.789012345};
    return recording;
}

TEST(FormatRecording, RoundTripKeepsEveryValueBitForBit) {
    expectRoundTripBitForBit(awkwardRecording(), formatRecording, parseRecording, expectSameRecording,
                             "round.csv");
}

TEST(FormatRecording, PlacesEventsAfterTheFramesTheyFollow) {
    std::string text = formatRecording(awkwardRecording());
    // 0.15... lies between the frames at 0.1 and 0.3...; an event at a frame's time follows it.
    size_t frameAt01 = text.find("\n0.1,hmd-A");
    size_t button = text.find("# event: 0.15000000000000002 button_a pressed hard\n");
    size_t frameAt03 = text.find("\n0.30000000000000004,");
    size_t spot = text.find("# event: 0.30000000000000004 walkin_spot");
    size_t lastFrame = text.rfind("\n123456.789012345,");
    size_t end = text.find("# event: 200000 end at last\n");
    ASSERT_NE(button, std::string::npos);
    EXPECT_LT(frameAt01, button);
    EXPECT_LT(button, frameAt03);
    EXPECT_LT(text.rfind("\n0.30000000000000004,"), spot);
    EXPECT_LT(spot, lastFrame);
    EXPECT_LT(lastFrame, end);
    size_t start = text.find("# event: 0 start\n");
    EXPECT_LT(text.find("\n0,hmd-A"), start);
    EXPECT_LT(start, text.find("\n1e-17,hmd-A"));
}

TEST(FormatRecording, WritesTheStructWhereItDisagreesWithTheMetadata) {
    Recording recording = parseRecording(validText(), "t.csv");
    recording.wristOffset = Vec3(0.25, 0, -0.0);
    recording.walkinSpot = WalkinSpot{1, 2, 45};
    std::string text = formatRecording(recording);
    EXPECT_NE(text.find("# source: unit test\n# wrist_offset: 0.25,0,-0\n# walkin_spot: 1,2,45\ntime,"),
              std::string::npos)
        << text;
    Recording reread = parseRecording(text, "t.csv");
    EXPECT_EQ(reread.wristOffset, recording.wristOffset);
    EXPECT_EQ(reread.walkinSpot.yawDeg, 45.0);
}

TEST(FormatRecording, KeepsMetadataTextThatAlreadyMatches) {
    std::string text = withLine(3, "# wrist_offset: 0.050,0,0");
    EXPECT_EQ(formatRecording(parseRecording(text, "t.csv")), text);
}

TEST(FormatRecording, RewritesTheLastWalkinSpotEventFromTheStruct) {
    Recording recording = parseRecording(withLine(11, "# event: 0.5 walkin_spot 1,2,3"), "t.csv");
    recording.walkinSpot = WalkinSpot{4, 5, 6};
    std::string text = formatRecording(recording);
    EXPECT_NE(text.find("# event: 0.5 walkin_spot 4,5,6\n"), std::string::npos) << text;
    EXPECT_EQ(text.find("# walkin_spot"), std::string::npos);  // the event carries it
    EXPECT_EQ(parseRecording(text, "t.csv").walkinSpot.z, 5.0);
}

// A scratch folder, and the names in it.
class TemporaryDirectory : public ScratchDirTest {
protected:
    std::vector<std::string> entries() const {
        std::vector<std::string> names;
        for (const auto& entry : std::filesystem::directory_iterator(dir))
            names.push_back(entry.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }
};

std::string contentsOf(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

using AtomicFile = TemporaryDirectory;

TEST_F(AtomicFile, WritingIntoAMissingDirectoryThrowsAndLeavesNothing) {
    std::filesystem::path target = dir / "missing" / "x.csv";
    EXPECT_EQ(inputErrorOf([&] { writeFileAtomically(target, "data"); }),
              "cannot write '" + target.string() + "': No such file or directory");
    EXPECT_TRUE(entries().empty());
}

// Asked before a long computation: the same message as the write would give, nothing written.
TEST_F(AtomicFile, AMissingOrReadOnlyFolderIsSaidBeforeWriting) {
    const std::filesystem::path missing = dir / "missing" / "x.glb";
    EXPECT_EQ(inputErrorOf([&] { checkWritableFolder(missing); }),
              "cannot write '" + missing.string() + "': No such file or directory");
    std::ofstream(dir / "plain") << "a file, not a folder";
    EXPECT_THAT(inputErrorOf([&] { checkWritableFolder(dir / "plain" / "x.glb"); }), HasSubstr("Not a directory"));
    EXPECT_NO_THROW(checkWritableFolder(dir / "x.glb"));
    EXPECT_EQ(entries(), std::vector<std::string>{"plain"});
}

TEST_F(AtomicFile, OverwritingReplacesTheContentAndLeavesNoTemporaryFile) {
    std::filesystem::path target = dir / "x.csv";
    writeFileAtomically(target, "a much longer first version\n");
    writeFileAtomically(target, "second\n");
    EXPECT_EQ(contentsOf(target), "second\n");
    EXPECT_EQ(entries(), std::vector<std::string>{"x.csv"});
}

TEST_F(AtomicFile, AFailedRenameRemovesTheTemporaryFile) {
    // The temporary file is written, but a directory cannot be replaced by a file.
    std::filesystem::create_directory(dir / "taken");
    std::ofstream(dir / "taken" / "inside") << "keep";
    EXPECT_THROW(writeFileAtomically(dir / "taken", "data"), InputError);
    EXPECT_EQ(entries(), std::vector<std::string>{"taken"});
    EXPECT_EQ(contentsOf(dir / "taken" / "inside"), "keep");
}

TEST_F(AtomicFile, ReadingAMissingFileNamesIt) {
    std::filesystem::path path = dir / "nope.csv";
    EXPECT_EQ(inputErrorOf([&] { readRecording(path); }),
              "cannot read '" + path.string() + "': No such file or directory");
}

using RecordingFile = TemporaryDirectory;

TEST_F(RecordingFile, WriteThenReadGivesTheSameRecording) {
    expectFileRoundTrip(awkwardRecording(), dir / "r.csv", writeRecording, readRecording, expectSameRecording);
}

TEST_F(RecordingFile, ErrorsNameThePath) {
    std::filesystem::path path = dir / "bad.csv";
    writeFileAtomically(path, withLine(8, "0,trk-1,trackr,0,1,0,0,0,0,1,0"));
    const std::string message = inputErrorOf([&] { readRecording(path); });
    EXPECT_EQ(message.rfind(path.string() + ": line 8: kind", 0), 0u) << message;
}

TEST_F(RecordingFile, StreamingWriterMatchesFormatRecording) {
    Recording original = awkwardRecording();
    std::filesystem::path path = dir / "live.csv";
    RecordingWriter writer(path, original.metadata, original.wristOffset);
    const std::string expected = formatRecording(original);
    size_t next = 0;
    for (const Frame& frame : original.frames) {
        for (; next < original.events.size() && original.events[next].time < frame.time; ++next)
            writer.writeEvent(original.events[next]);
        writer.writeFrame(frame, original.devices);
        // Flushed as it goes: what is on disk is the whole file up to this frame's last row.
        std::string soFar = contentsOf(writer.partialPath());
        EXPECT_TRUE(expected.starts_with(soFar));
        EXPECT_TRUE(soFar.ends_with(",0\n") || soFar.ends_with(",1\n"));
    }
    for (; next < original.events.size(); ++next) writer.writeEvent(original.events[next]);
    EXPECT_FALSE(std::filesystem::exists(path));
    EXPECT_EQ(contentsOf(writer.partialPath()), expected);
    writer.close();
    EXPECT_FALSE(std::filesystem::exists(writer.partialPath()));
    EXPECT_EQ(contentsOf(path), formatRecording(original));
}

TEST_F(RecordingFile, StreamingWriterRefusesFramesOutOfOrder) {
    Recording original = awkwardRecording();
    RecordingWriter writer(dir / "live.csv", {}, Vec3(0.0));
    writer.writeFrame(original.frames[1], original.devices);
    EXPECT_THROW(writer.writeFrame(original.frames[1], original.devices), std::invalid_argument);
    EXPECT_THROW(writer.writeEvent(RecordingEvent{0.0, "late", ""}), std::invalid_argument);
}

// A session that crashed leaves its .partial file: the next session in the same folder starts,
// and the crashed one's lines are kept, moved aside, never overwritten.
TEST_F(RecordingFile, AnEarlierSessionsPartialFileIsKeptAsideAndTheNextSessionStarts) {
    Recording original = awkwardRecording();
    std::filesystem::path path = dir / "live.csv";
    std::string crashed;
    {
        RecordingWriter writer(path, {{"source", "the crashed one"}}, Vec3(0.0));
        writer.writeFrame(original.frames[1], original.devices);
        EXPECT_TRUE(writer.keptEarlier().empty());
        crashed = contentsOf(writer.partialPath());
    }  // no close(): as after a crash, the .partial file stays
    {
        RecordingWriter second(path, {{"source", "the second, also crashed"}}, Vec3(0.0));
        EXPECT_EQ(second.keptEarlier(), dir / "live.csv.partial.1");
    }
    RecordingWriter third(path, {}, Vec3(0.0));
    EXPECT_EQ(third.keptEarlier(), dir / "live.csv.partial.2");
    EXPECT_EQ(contentsOf(dir / "live.csv.partial.1"), crashed);  // kept, not replaced by the second
    EXPECT_NE(contentsOf(dir / "live.csv.partial.2").find("the second, also crashed"), std::string::npos);
    third.writeFrame(original.frames[1], original.devices);
    third.close();
    EXPECT_TRUE(std::filesystem::exists(path));
    EXPECT_EQ(contentsOf(path).find("crashed"), std::string::npos);
    EXPECT_FALSE(std::filesystem::exists(dir / "live.csv.partial"));
}

}  // namespace
}  // namespace fa
