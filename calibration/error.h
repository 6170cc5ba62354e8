#pragma once
// One way to report bad input: an InputError names the file, the line, the field or the
// exercise that is wrong. The command line turns it into exit status 2; anything else that
// escapes is a bug (exit status 1).
#include <stdexcept>
#include <string>

namespace fa {

class InputError : public std::runtime_error {
public:
    explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace fa
