#pragma once
// The text form of a Recording (recording-v1.md): a strict reader, a writer that round-trips
// every double bit for bit, and a streaming writer for live sessions.
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "pose.h"
#include "recording.h"

namespace fa {

// Reads a whole recording or throws InputError "<sourceName>: line N: <fault>" (N 1-based);
// nothing is half-read. Beyond recording-v1.md's rules it also refuses text that is not
// UTF-8, a known metadata key given twice, an event line before the header, and an event
// before the previous event (events are a time-ordered stream like the rows; without this,
// which `walkin_spot` is "the latest" would be ambiguous). Quaternions are stored normalised.
Recording parseRecording(std::string_view text, const std::string& sourceName);

// parseRecording on the file's contents, sourceName = the path; InputError if unreadable.
Recording readRecording(const std::filesystem::path& path);

// The file text. Numbers in shortest round-trip form, so parseRecording(formatRecording(r))
// gives back every double bit for bit. Metadata keeps Recording::metadata's order; where
// wristOffset or walkinSpot disagree with their metadata entries the struct wins (the entry
// is rewritten in place, or appended when missing and the value is not the default); where
// `walkin_spot` events exist the last one must carry walkinSpot, and is rewritten if not.
// Each event goes after every frame whose time <= its own, events in their original order.
// Metadata values, event names and args must not hold line breaks. A reader numbers devices
// in order of first appearance, so `devices` should be in that order to come back as is.
std::string formatRecording(const Recording& recording);

// formatRecording, written atomically (atomic_file.h).
void writeRecording(const std::filesystem::path& path, const Recording& recording);

// Both file formats store unit quaternions as text. Reading normalises them, but one that is
// already unit to within 1e-12 keeps its exact bits: dividing by a norm of 1 +- 1 ulp would
// move the last bit on every write-read cycle. `q` must be finite and non-zero.
Quat normalizedFromFile(const Quat& q);

// Writes a recording while a session runs, to "<path>.partial", flushing after every frame
// and event so that a crash of the program loses at most the line being written: the
// .partial file then holds everything but the last line(s), possibly ending in a torn line
// that the reader refuses (cut it off to salvage the rest). Only close() renames it to
// `path`. A .partial file left by an earlier crash is never overwritten: the constructor moves
// it aside to "<path>.partial.N" (keptEarlier() says where). File errors are InputError; calls
// out of time order are std::invalid_argument.
class RecordingWriter {
public:
    RecordingWriter(const std::filesystem::path& path,
                    const std::vector<std::pair<std::string, std::string>>& metadata,
                    const Vec3& wristOffset, const WalkinSpot& walkinSpot = {});
    RecordingWriter(const RecordingWriter&) = delete;
    RecordingWriter& operator=(const RecordingWriter&) = delete;
    ~RecordingWriter();  // without close(): the .partial file stays as it is

    // Frame times strictly increase; `devices` is what frame.samples index into.
    void writeFrame(const Frame& frame, const std::vector<RecordedDevice>& devices);
    // Not before the last frame or the last event.
    void writeEvent(const RecordingEvent& event);
    // Flushes, fsyncs and renames "<path>.partial" to `path`. Nothing may be written after.
    void close();

    const std::filesystem::path& partialPath() const { return partialPath_; }
    // Where an earlier session's .partial file was moved; empty where there was none.
    const std::filesystem::path& keptEarlier() const { return keptEarlier_; }

private:
    void keepEarlierPartial();
    void write(const std::string& text);

    std::filesystem::path path_;
    std::filesystem::path partialPath_;
    std::filesystem::path keptEarlier_;
    std::FILE* file_ = nullptr;
    bool haveFrame_ = false;
    double lastFrameTime_ = 0;
    bool haveEvent_ = false;
    double lastEventTime_ = 0;
};

}  // namespace fa
