#include "recording_io.h"

#include <fcntl.h>
#include <stdio.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <stdexcept>
#include <unordered_map>

#include "atomic_file.h"
#include "error.h"
#include "text_fields.h"

namespace fa {
namespace {

constexpr std::string_view kFirstLine = "# fitted-avatars recording v1";
constexpr std::string_view kHeader = "time,device,kind,px,py,pz,qx,qy,qz,qw,trigger";
constexpr std::string_view kEventPrefix = "# event:";
constexpr size_t kFieldCount = 11;
constexpr double kRowNormTolerance = 1e-3;  // recording-v1.md

using Triple = std::array<double, 3>;
using Metadata = std::vector<std::pair<std::string, std::string>>;
constexpr std::array<const char*, 3> kXyz = {"x", "y", "z"};
constexpr std::array<const char*, 3> kSpotParts = {"x", "z", "yaw_deg"};

struct MetadataEntry {
    std::string_view key;
    std::string_view value;
};

// `# key: value` (or `# key:` with an empty value). The key is returned unchecked so that
// the caller can say what is wrong with it.
std::optional<MetadataEntry> splitMetadata(std::string_view line) {
    if (!line.starts_with("# ")) return std::nullopt;
    std::string_view rest = line.substr(2);
    size_t colon = rest.find(':');
    if (colon == std::string_view::npos) return std::nullopt;
    std::string_view afterColon = rest.substr(colon + 1);
    if (!afterColon.empty() && afterColon[0] != ' ') return std::nullopt;
    return MetadataEntry{rest.substr(0, colon), trimBlanks(afterColon)};
}

bool isKnownKey(std::string_view key) {
    return key == "wrist_offset" || key == "walkin_spot" || key == "source";
}

std::optional<DeviceKind> parseKind(std::string_view text) {
    if (text == "hmd") return DeviceKind::Hmd;
    if (text == "controller") return DeviceKind::Controller;
    if (text == "tracker") return DeviceKind::Tracker;
    return std::nullopt;
}

// Lines without their `\n` or `\r\n`; a final line end does not start another line.
std::vector<std::string_view> splitLines(std::string_view text) {
    std::vector<std::string_view> lines = splitFields(text, '\n');
    if (!text.empty() && text.back() == '\n') lines.pop_back();
    if (text.empty()) lines.clear();
    for (std::string_view& line : lines) {
        if (line.ends_with('\r')) line.remove_suffix(1);
    }
    return lines;
}

class RecordingParser {
public:
    explicit RecordingParser(const std::string& sourceName) : sourceName_(sourceName) {}

    Recording parse(std::string_view text) {
        std::vector<std::string_view> lines = splitLines(text);
        // Blank lines may only end the file.
        size_t contentLines = lines.size();
        while (contentLines > 0 && trimBlanks(lines[contentLines - 1]).empty()) --contentLines;

        line_ = 1;
        if (lines.empty()) fail("the file is empty; the first line must be '" + std::string(kFirstLine) + "'");
        if (lines[0] != kFirstLine)
            fail("the first line must be '" + std::string(kFirstLine) + "', found " + inQuotes(lines[0]));
        for (size_t i = 1; i < contentLines; ++i) {
            line_ = i + 1;
            std::string_view line = lines[i];
            if (!isValidUtf8(line)) fail("not valid UTF-8");
            if (trimBlanks(line).empty()) fail("blank line");
            if (inRows_) {
                rowsLine(line);
            } else if (line == kHeader) {
                inRows_ = true;
            } else if (line.starts_with('#')) {
                metadataLine(line);
            } else {
                fail("expected the header '" + std::string(kHeader) +
                     "' or a metadata line '# key: value', found " + inQuotes(line));
            }
        }
        line_ = std::max<size_t>(lines.size(), 1);
        finish();
        return std::move(recording_);
    }

private:
    [[noreturn]] void fail(const std::string& fault) const {
        throw InputError(sourceName_ + ": line " + std::to_string(line_) + ": " + fault);
    }

    double number(std::string_view field, const std::string& name) const {
        std::optional<double> value = parseFiniteNumber(field);
        if (!value) fail(notFiniteMessage(name, field));
        return *value;
    }

    Triple triple(std::string_view text, const std::string& what,
                  const std::array<const char*, 3>& names) const {
        std::string fault;
        std::optional<Triple> values = parseTriple(text, names, &fault);
        if (!values) fail(what + ": " + fault);
        return *values;
    }

    void metadataLine(std::string_view line) {
        if (line.starts_with(kEventPrefix)) fail("event line before the header");
        std::optional<MetadataEntry> entry = splitMetadata(line);
        if (!entry) fail("malformed metadata line, expected '# key: value', found " + inQuotes(line));
        if (entry->key.empty()) fail("metadata key is empty");
        if (containsBlank(entry->key)) fail("metadata key " + inQuotes(entry->key) + " contains a space");
        std::string key(entry->key);
        if (isKnownKey(key)) {
            for (const auto& [seen, value] : recording_.metadata) {
                if (seen == key) fail("metadata key '" + key + "' appears twice");
            }
        }
        if (key == "wrist_offset") {
            Triple offset = triple(entry->value, key, kXyz);
            recording_.wristOffset = Vec3(offset[0], offset[1], offset[2]);
        } else if (key == "walkin_spot") {
            Triple spot = triple(entry->value, key, kSpotParts);
            recording_.walkinSpot = WalkinSpot{spot[0], spot[1], spot[2]};
        }
        recording_.metadata.emplace_back(std::move(key), std::string(entry->value));
    }

    void rowsLine(std::string_view line) {
        if (line.starts_with(kEventPrefix)) return eventLine(line);
        if (line.starts_with('#')) {
            std::optional<MetadataEntry> entry = splitMetadata(line);
            if (entry && !entry->key.empty() && !containsBlank(entry->key))
                fail("metadata line '" + std::string(entry->key) + "' after the header");
            fail("a '#' line among the rows must be an event '# event: TIME NAME [ARGS]', found " +
                 inQuotes(line));
        }
        if (line == kHeader) fail("the header line appears twice");
        row(line);
    }

    void eventLine(std::string_view line) {
        std::string_view rest = line.substr(kEventPrefix.size());
        if (rest.empty() || !isBlankChar(rest[0]))
            fail("malformed event line, expected '# event: TIME NAME [ARGS]', found " + inQuotes(line));
        auto [timeText, afterTime] = splitFirstWord(rest);
        if (timeText.empty()) fail("event has no time");
        auto [name, args] = splitFirstWord(afterTime);

        double time = number(timeText, "event time");
        if (time < 0) fail("event time " + std::string(timeText) + " is negative");
        if (haveRow_ && time < lastRowTime_)
            fail("event time " + std::string(timeText) + " is before the row above's " +
                 std::string(lastRowTimeText_));
        if (haveEvent_ && time < lastEventTime_)
            fail("event time " + std::string(timeText) + " is before the previous event's " +
                 std::string(lastEventTimeText_));
        if (name.empty()) fail("event at time " + std::string(timeText) + " has no name");

        if (name == "skip" && args != "2b" && args != "2c")
            fail("skip step " + inQuotes(args) + " is not 2b or 2c");
        if (name == "walkin_spot") {
            Triple spot = triple(args, "walkin_spot", kSpotParts);
            recording_.walkinSpot = WalkinSpot{spot[0], spot[1], spot[2]};  // the latest wins
        }
        recording_.events.push_back(RecordingEvent{time, std::string(name), std::string(args)});
        haveEvent_ = true;
        lastEventTime_ = time;
        lastEventTimeText_ = timeText;
    }

    void row(std::string_view line) {
        std::vector<std::string_view> fields = splitFields(line, ',');
        if (fields.size() != kFieldCount)
            fail("expected " + std::to_string(kFieldCount) + " comma-separated fields (" +
                 std::string(kHeader) + "), found " + std::to_string(fields.size()));

        double time = number(fields[0], "time");
        if (time < 0) fail("time " + std::string(fields[0]) + " is negative");
        if (haveRow_ && time < lastRowTime_)
            fail("time " + std::string(fields[0]) + " is before the previous row's " +
                 std::string(lastRowTimeText_));

        std::string_view id = fields[1];
        if (id.empty()) fail("device id is empty");
        if (containsBlank(id)) fail("device id " + inQuotes(id) + " contains a space");
        std::optional<DeviceKind> kind = parseKind(fields[2]);
        if (!kind) fail("kind " + inQuotes(fields[2]) + " is not hmd, controller or tracker");

        Vec3 position(number(fields[3], "px"), number(fields[4], "py"), number(fields[5], "pz"));
        double qx = number(fields[6], "qx");
        double qy = number(fields[7], "qy");
        double qz = number(fields[8], "qz");
        double qw = number(fields[9], "qw");
        Quat rotation(qw, qx, qy, qz);  // glm takes w first; the file has it last
        double norm = glm::length(rotation);
        if (!(std::abs(norm - 1.0) <= kRowNormTolerance))
            fail("quaternion norm " + numberText(norm) + " is not 1 (within 1e-3)");

        bool trigger = false;
        if (fields[10] == "1") {
            trigger = true;
        } else if (fields[10] != "0") {
            fail("trigger " + inQuotes(fields[10]) + " is not 0 or 1");
        }
        if (trigger && *kind != DeviceKind::Controller)
            fail("trigger is 1 for " + std::string(deviceKindName(*kind)) + " '" + std::string(id) +
                 "'; only controllers have a trigger");

        int device = deviceIndex(id, *kind);
        std::vector<Frame>& frames = recording_.frames;
        if (frames.empty() || time != frames.back().time) frames.push_back(Frame{time, {}});
        if (lastFrameOf_[device] == frames.size())
            fail("device '" + std::string(id) + "' appears twice at time " + std::string(fields[0]));
        lastFrameOf_[device] = frames.size();
        frames.back().samples.push_back(
            DeviceSample{device, Pose{position, normalizedFromFile(rotation)}, trigger});

        haveRow_ = true;
        lastRowTime_ = time;
        lastRowTimeText_ = fields[0];
    }

    // Devices are numbered in order of first appearance; a device never changes kind.
    int deviceIndex(std::string_view id, DeviceKind kind) {
        auto [it, added] = indexById_.try_emplace(std::string(id), static_cast<int>(recording_.devices.size()));
        if (added) {
            recording_.devices.push_back(RecordedDevice{std::string(id), kind});
            firstLineOf_.push_back(line_);
            lastFrameOf_.push_back(0);
        }
        const RecordedDevice& device = recording_.devices[it->second];
        if (device.kind != kind)
            fail("device '" + device.id + "' was a " + deviceKindName(device.kind) + " on line " +
                 std::to_string(firstLineOf_[it->second]) + ", here it is a " + deviceKindName(kind));
        return it->second;
    }

    void finish() const {
        if (!inRows_) fail("ended before the header line");
        int counts[3] = {0, 0, 0};
        for (const RecordedDevice& device : recording_.devices) ++counts[static_cast<int>(device.kind)];
        if (counts[0] != 1 || counts[1] != 2 || counts[2] != 3)
            fail("expected exactly 1 hmd, 2 controller and 3 tracker devices, found " +
                 std::to_string(counts[0]) + " hmd, " + std::to_string(counts[1]) + " controller, " +
                 std::to_string(counts[2]) + " tracker");
    }

    const std::string& sourceName_;
    size_t line_ = 0;
    bool inRows_ = false;
    Recording recording_;
    std::unordered_map<std::string, int> indexById_;
    std::vector<size_t> firstLineOf_;  // per device: the line it first appeared on
    std::vector<size_t> lastFrameOf_;  // per device: 1 + index of the last frame it is in
    bool haveRow_ = false;
    double lastRowTime_ = 0;
    std::string_view lastRowTimeText_;  // as written, for messages
    bool haveEvent_ = false;
    double lastEventTime_ = 0;
    std::string_view lastEventTimeText_;
};

bool sameBits(const Triple& a, const Triple& b) {
    for (int i = 0; i < 3; ++i) {
        if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
    }
    return true;
}

std::string formatTriple(const Triple& values) {
    return numberText(values[0]) + "," + numberText(values[1]) + "," + numberText(values[2]);
}

// The text to write for a value the struct holds: the text it had if that already reads
// as `truth` bit for bit, so that rewriting a file does not churn it.
std::string syncedText(std::string_view text, const Triple& truth) {
    std::optional<Triple> parsed = parseTriple(text, kXyz, nullptr);
    if (parsed && sameBits(*parsed, truth)) return std::string(text);
    return formatTriple(truth);
}

Triple toTriple(const Vec3& v) { return {v.x, v.y, v.z}; }
Triple toTriple(const WalkinSpot& spot) { return {spot.x, spot.z, spot.yawDeg}; }

void appendMetadataLine(std::string& out, std::string_view key, std::string_view value) {
    out += "# ";
    out += key;
    out += value.empty() ? ":" : ": ";
    out += value;
    out += '\n';
}

// The first line, the metadata and the header. `walkinSpot` is empty where `walkin_spot`
// events carry the spot: the metadata entry then only says where it was before them.
std::string formatHead(const Metadata& metadata, const Vec3& wristOffset,
                       const std::optional<WalkinSpot>& walkinSpot) {
    std::string out(kFirstLine);
    out += '\n';
    std::vector<std::string_view> knownKeysWritten;  // the reader refuses a known key twice
    auto written = [&](std::string_view key) {
        return std::find(knownKeysWritten.begin(), knownKeysWritten.end(), key) != knownKeysWritten.end();
    };
    for (const auto& [key, value] : metadata) {
        if (isKnownKey(key)) {
            if (written(key)) continue;
            knownKeysWritten.push_back(key);
        }
        if (key == "wrist_offset") {
            appendMetadataLine(out, key, syncedText(value, toTriple(wristOffset)));
        } else if (key == "walkin_spot" && walkinSpot) {
            appendMetadataLine(out, key, syncedText(value, toTriple(*walkinSpot)));
        } else {
            appendMetadataLine(out, key, value);
        }
    }
    const Triple zero = {0.0, 0.0, 0.0};
    if (!written("wrist_offset") && !sameBits(toTriple(wristOffset), zero))
        appendMetadataLine(out, "wrist_offset", formatTriple(toTriple(wristOffset)));
    if (!written("walkin_spot") && walkinSpot && !sameBits(toTriple(*walkinSpot), zero))
        appendMetadataLine(out, "walkin_spot", formatTriple(toTriple(*walkinSpot)));
    out += kHeader;
    out += '\n';
    return out;
}

void appendRow(std::string& out, double time, const DeviceSample& sample,
               const std::vector<RecordedDevice>& devices) {
    const RecordedDevice& device = devices.at(static_cast<size_t>(sample.device));
    const Pose& pose = sample.pose;
    out += numberText(time) + ',' + device.id + ',' + deviceKindName(device.kind);
    for (double value : {pose.position.x, pose.position.y, pose.position.z, pose.rotation.x,
                         pose.rotation.y, pose.rotation.z, pose.rotation.w}) {
        out += ',';
        out += numberText(value);
    }
    out += sample.trigger ? ",1\n" : ",0\n";
}

void appendEvent(std::string& out, const RecordingEvent& event, std::string_view args) {
    out += "# event: " + numberText(event.time) + ' ' + event.name;
    if (!args.empty()) {
        out += ' ';
        out += args;
    }
    out += '\n';
}

}  // namespace

Quat normalizedFromFile(const Quat& q) {
    constexpr double kUnitTolerance = 1e-12;
    if (std::abs(glm::length(q) - 1.0) <= kUnitTolerance) return q;
    // Scale by the largest component first so that squaring neither overflows nor underflows.
    double largest = std::max({std::abs(q.w), std::abs(q.x), std::abs(q.y), std::abs(q.z)});
    Quat scaled = q / largest;
    return scaled / glm::length(scaled);
}

Recording parseRecording(std::string_view text, const std::string& sourceName) {
    return RecordingParser(sourceName).parse(text);
}

Recording readRecording(const std::filesystem::path& path) {
    return parseRecording(readWholeFile(path), path.string());
}

std::string formatRecording(const Recording& recording) {
    const std::vector<RecordingEvent>& events = recording.events;
    std::optional<size_t> lastSpotEvent;
    for (size_t i = 0; i < events.size(); ++i) {
        if (events[i].name == "walkin_spot") lastSpotEvent = i;
    }
    std::optional<WalkinSpot> spotInMetadata;
    if (!lastSpotEvent) spotInMetadata = recording.walkinSpot;
    std::string out = formatHead(recording.metadata, recording.wristOffset, spotInMetadata);

    size_t next = 0;
    auto appendEventsBefore = [&](double time) {
        for (; next < events.size() && events[next].time < time; ++next) {
            const RecordingEvent& event = events[next];
            // The last walkin_spot event is what a reader takes as walkinSpot.
            appendEvent(out, event,
                        next == lastSpotEvent ? syncedText(event.args, toTriple(recording.walkinSpot))
                                              : event.args);
        }
    };
    for (const Frame& frame : recording.frames) {
        appendEventsBefore(frame.time);
        for (const DeviceSample& sample : frame.samples) appendRow(out, frame.time, sample, recording.devices);
    }
    appendEventsBefore(std::numeric_limits<double>::infinity());
    return out;
}

void writeRecording(const std::filesystem::path& path, const Recording& recording) {
    writeFileAtomically(path, formatRecording(recording));
}

RecordingWriter::RecordingWriter(const std::filesystem::path& path, const Metadata& metadata,
                                 const Vec3& wristOffset, const WalkinSpot& walkinSpot)
    : path_(path), partialPath_(path) {
    partialPath_ += ".partial";
    keepEarlierPartial();
    // "x": never truncate a .partial file; another writer may have just made one.
    file_ = std::fopen(partialPath_.c_str(), "wx");
    if (!file_) throw InputError("cannot write '" + partialPath_.string() + "': " + std::strerror(errno));
    write(formatHead(metadata, wristOffset, walkinSpot));
}

// The .partial file of a session that crashed may be all there is of it, so it is never
// overwritten; nor should it stop the next session from starting in the same folder. It is moved
// to "<path>.partial.1", or the first such number free (RENAME_NOREPLACE: no other file is ever
// replaced, even by a writer racing this one).
void RecordingWriter::keepEarlierPartial() {
    for (int n = 1; n <= 999; ++n) {
        std::string aside = partialPath_.string();
        aside += '.';
        aside += std::to_string(n);
        if (::renameat2(AT_FDCWD, partialPath_.c_str(), AT_FDCWD, aside.c_str(), RENAME_NOREPLACE) == 0) {
            keptEarlier_ = aside;
            return;
        }
        if (errno == ENOENT) return;  // none left over: the usual case
        if (errno != EEXIST)
            throw InputError("cannot move an earlier session's '" + partialPath_.string() + "' aside to '" +
                             aside + "': " + std::strerror(errno));
    }
    throw InputError("'" + partialPath_.string() + "' is left from an earlier session and " + partialPath_.string() +
                     ".1 to .999 are taken: move them out of the way");
}

RecordingWriter::~RecordingWriter() {
    if (file_) std::fclose(file_);
}

void RecordingWriter::write(const std::string& text) {
    if (!file_) throw std::logic_error("RecordingWriter: written after close()");
    if (std::fwrite(text.data(), 1, text.size(), file_) != text.size() || std::fflush(file_) != 0)
        throw InputError("cannot write '" + partialPath_.string() + "': " + std::strerror(errno));
}

namespace {
// What the reader would refuse as a time, whatever came before.
bool isBadTime(double time) { return !std::isfinite(time) || time < 0; }
}  // namespace

void RecordingWriter::writeFrame(const Frame& frame, const std::vector<RecordedDevice>& devices) {
    if (isBadTime(frame.time))
        throw std::invalid_argument("RecordingWriter: frame time " + numberText(frame.time));
    if (haveFrame_ && !(frame.time > lastFrameTime_))
        throw std::invalid_argument("RecordingWriter: frame time " + numberText(frame.time) +
                                    " does not follow " + numberText(lastFrameTime_));
    std::string text;
    for (const DeviceSample& sample : frame.samples) appendRow(text, frame.time, sample, devices);
    write(text);
    haveFrame_ = true;
    lastFrameTime_ = frame.time;
}

void RecordingWriter::writeEvent(const RecordingEvent& event) {
    if (isBadTime(event.time))
        throw std::invalid_argument("RecordingWriter: event time " + numberText(event.time));
    if ((haveFrame_ && event.time < lastFrameTime_) || (haveEvent_ && event.time < lastEventTime_))
        throw std::invalid_argument("RecordingWriter: event time " + numberText(event.time) +
                                    " is before the last frame or event");
    std::string text;
    appendEvent(text, event, event.args);
    write(text);
    haveEvent_ = true;
    lastEventTime_ = event.time;
}

void RecordingWriter::close() {
    if (!file_) throw std::logic_error("RecordingWriter: closed twice");
    std::FILE* file = std::exchange(file_, nullptr);
    bool ok = std::fflush(file) == 0 && ::fsync(fileno(file)) == 0;
    int error = errno;
    if (std::fclose(file) != 0 && ok) {
        ok = false;
        error = errno;
    }
    if (ok && std::rename(partialPath_.c_str(), path_.c_str()) != 0) {
        ok = false;
        error = errno;
    }
    if (!ok) throw InputError("cannot write '" + path_.string() + "': " + std::strerror(error));
}

}  // namespace fa
