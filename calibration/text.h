#pragma once
// The one way calibration words its messages: printf formatting into a string, and lengths in
// centimetres as people read them.
#include <cstdio>
#include <string>

namespace fa {

template <class... Args>
std::string formatText(const char* fmt, Args... args) {
    char text[512];
    std::snprintf(text, sizeof text, fmt, args...);
    return text;
}

inline std::string centimetres(double metres) { return formatText("%.1f cm", metres * 100.0); }

}  // namespace fa
