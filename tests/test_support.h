// What the tests share: the unit constants, one deterministic random number generator, one way to
// capture an InputError's message (and gmock's HasSubstr to read it), one bit-for-bit comparison
// of doubles and one scoped environment override, so that every test draws the same streams the
// same way and reads a refusal the same way, instead of each file keeping its own copy.
#pragma once

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <initializer_list>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <gmock/gmock.h>

#include "error.h"
#include "pose.h"

namespace fa::testing_support {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadians = kPi / 180.0;  // degrees -> radians
constexpr double kDegrees = 180.0 / kPi;  // radians -> degrees
constexpr double kMm = 1e-3;              // millimetres -> metres

// gmock's matcher for a message's distinctive part, which the refusal tests all use.
using ::testing::HasSubstr;

// Deterministic on every standard library: raw mt19937_64 output, our own transforms (the
// std:: distributions differ between libraries). Tests depend on the exact streams, so the
// number of draws each method makes and the expressions below must not change.
class Rng {
public:
    explicit Rng(std::uint64_t seed) : engine_(seed) {}
    std::uint64_t next() { return engine_(); }
    double uniform() { return (static_cast<double>(engine_() >> 11) + 0.5) * 0x1.0p-53; }  // (0, 1)
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    // Box-Muller, one value per two uniforms.
    double gaussian() { return std::sqrt(-2.0 * std::log(uniform())) * std::cos(2.0 * kPi * uniform()); }
    Vec3 gaussian3(double sigma) { return sigma * Vec3(gaussian(), gaussian(), gaussian()); }
    Vec3 direction() { return glm::normalize(Vec3(gaussian(), gaussian(), gaussian())); }  // uniform on S^2
    Quat rotation() { return glm::normalize(Quat(gaussian(), gaussian(), gaussian(), gaussian())); }  // over SO(3)
    template <class T>
    void shuffle(std::vector<T>& v) {  // Fisher-Yates on raw output: the same on every library
        for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[next() % i]);
    }

private:
    std::mt19937_64 engine_;
};

// The message of the InputError that f() throws, or a note that it threw none.
template <class F>
std::string inputErrorOf(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no InputError was thrown)";
}

// Whether a and b are the same double to the bit (-0 is not 0, a NaN is itself): what a
// round trip through a file must keep.
inline bool sameBits(double a, double b) {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

// Sets environment variables (for the programs a test runs) for as long as it lives, then puts
// back the values they had, or unsets them again, last set first: an override cannot outlive
// its test, even when an ASSERT returns early. A value of std::nullopt unsets the variable for
// the while (a test without DISPLAY).
class ScopedEnv {
public:
    using Value = std::optional<std::string>;
    ScopedEnv() = default;  // nothing yet: set() adds
    ScopedEnv(std::string name, Value value) { set(std::move(name), std::move(value)); }
    ScopedEnv(std::initializer_list<std::pair<std::string, Value>> vars) {
        for (const auto& [name, value] : vars) set(name, value);
    }
    ~ScopedEnv() {
        for (auto it = saved_.rbegin(); it != saved_.rend(); ++it) {
            if (it->second) setenv(it->first.c_str(), it->second->c_str(), 1);
            else unsetenv(it->first.c_str());
        }
    }
    ScopedEnv(const ScopedEnv&) = delete;
    ScopedEnv& operator=(const ScopedEnv&) = delete;

    // One more, restored with the others.
    void set(std::string name, const Value& value) {
        const char* old = std::getenv(name.c_str());
        saved_.push_back({name, old ? Value(old) : std::nullopt});
        if (value) setenv(name.c_str(), value->c_str(), 1);
        else unsetenv(name.c_str());
    }

private:
    std::vector<std::pair<std::string, Value>> saved_;  // each name and what it was
};

}  // namespace fa::testing_support
