#pragma once
#include "error.h"

namespace fa {

// Bad arguments on the command line: exit status 2 like any other bad input, but the message
// is followed by a pointer to --help.
class UsageError : public InputError {
public:
    using InputError::InputError;
};

}  // namespace fa
