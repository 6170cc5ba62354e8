#pragma once
// Small pieces of strict text parsing shared by the file readers: fields, blanks, numbers.
// Internal to engine/; header-only so that it needs no build entry of its own.
#include <array>
#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace fa {

// Space, tab, \v, \f and \r: what trimming removes and what ids and keys may not hold. \r is
// in the set so that a value ending in a stray \r cannot read back differently once written.
inline bool isBlankChar(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

inline std::string_view trimBlanks(std::string_view s) {
    while (!s.empty() && isBlankChar(s.front())) s.remove_prefix(1);
    while (!s.empty() && isBlankChar(s.back())) s.remove_suffix(1);
    return s;
}

inline bool containsBlank(std::string_view s) {
    for (char c : s) {
        if (isBlankChar(c)) return true;
    }
    return false;
}

inline std::vector<std::string_view> splitFields(std::string_view s, char separator) {
    std::vector<std::string_view> fields;
    for (;;) {
        size_t at = s.find(separator);
        fields.push_back(s.substr(0, at));
        if (at == std::string_view::npos) return fields;
        s.remove_prefix(at + 1);
    }
}

// The first blank-separated word and the trimmed rest.
inline std::pair<std::string_view, std::string_view> splitFirstWord(std::string_view s) {
    s = trimBlanks(s);
    size_t end = 0;
    while (end < s.size() && !isBlankChar(s[end])) ++end;
    return {s.substr(0, end), trimBlanks(s.substr(end))};
}

// For messages: the text as written, cut short so that one bad line cannot flood a log.
inline std::string inQuotes(std::string_view s) {
    constexpr size_t kMaxShown = 60;
    if (s.size() <= kMaxShown) return "'" + std::string(s) + "'";
    return "'" + std::string(s.substr(0, kMaxShown)) + "...'";
}

// The whole field as a finite double, or nothing: no blanks, no '+', no nan or inf, nothing
// left over, nothing out of range.
inline std::optional<double> parseFiniteNumber(std::string_view field) {
    double value = 0;
    const char* end = field.data() + field.size();
    auto [stop, error] = std::from_chars(field.data(), end, value);
    if (error != std::errc() || stop != end || !std::isfinite(value)) return std::nullopt;
    return value;
}

inline std::string notFiniteMessage(std::string_view name, std::string_view field) {
    return std::string(name) + " " + inQuotes(field) + " is not a finite number";
}

// Shortest text that reads back as the same double, bit for bit ("-0", "0.1", "1e-17").
inline std::string numberText(double value) {
    char buffer[32];
    auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
    (void)error;  // 32 characters hold any double
    return std::string(buffer, end);
}

// "a,b,c" as three finite numbers. On failure, `fault` (if given) says what is wrong, naming
// the part from `names` ("y 'nan' is not a finite number").
inline std::optional<std::array<double, 3>> parseTriple(std::string_view text,
                                                        const std::array<const char*, 3>& names,
                                                        std::string* fault) {
    std::vector<std::string_view> parts = splitFields(text, ',');
    if (parts.size() != 3) {
        if (fault)
            *fault = "expected " + std::string(names[0]) + "," + names[1] + "," + names[2] +
                     ", found " + inQuotes(text);
        return std::nullopt;
    }
    std::array<double, 3> values{};
    for (size_t i = 0; i < 3; ++i) {
        std::optional<double> value = parseFiniteNumber(parts[i]);
        if (!value) {
            if (fault) *fault = notFiniteMessage(names[i], parts[i]);
            return std::nullopt;
        }
        values[i] = *value;
    }
    return values;
}

// RFC 3629: no overlong forms, no surrogates, nothing above U+10FFFF.
inline bool isValidUtf8(std::string_view s) {
    for (size_t i = 0; i < s.size(); ++i) {
        unsigned char lead = static_cast<unsigned char>(s[i]);
        if (lead < 0x80) continue;
        size_t more;
        char32_t codePoint, smallest;
        if ((lead & 0xE0) == 0xC0) {
            more = 1, codePoint = lead & 0x1F, smallest = 0x80;
        } else if ((lead & 0xF0) == 0xE0) {
            more = 2, codePoint = lead & 0x0F, smallest = 0x800;
        } else if ((lead & 0xF8) == 0xF0) {
            more = 3, codePoint = lead & 0x07, smallest = 0x10000;
        } else {
            return false;
        }
        if (s.size() - i <= more) return false;
        for (size_t k = 1; k <= more; ++k) {
            unsigned char next = static_cast<unsigned char>(s[i + k]);
            if ((next & 0xC0) != 0x80) return false;
            codePoint = (codePoint << 6) | (next & 0x3F);
        }
        if (codePoint < smallest || codePoint > 0x10FFFF || (codePoint >= 0xD800 && codePoint <= 0xDFFF))
            return false;
        i += more;
    }
    return true;
}

}  // namespace fa
