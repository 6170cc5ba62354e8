#pragma once
// The command line of one verb: positionals and `--flag value` options, checked against what
// the verb accepts, so a typo is an error (exit status 2) and never silently ignored.
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace fa {

class Arguments {
public:
    // valueOptions take a value; switches do not. Throws UsageError for unknown options or a
    // missing value.
    Arguments(const std::vector<std::string>& args, const std::set<std::string>& valueOptions,
              const std::set<std::string>& switches = {});

    const std::vector<std::string>& positionals() const { return positionals_; }
    std::optional<std::string> value(const std::string& option) const;
    std::string required(const std::string& option) const;  // UsageError when absent
    bool has(const std::string& option) const;
    // An `--option on|off` value; `fallback` where absent. UsageError for anything else.
    bool onOff(const std::string& option, bool fallback) const;
    bool help() const { return help_; }

private:
    std::vector<std::string> positionals_;
    std::map<std::string, std::string> values_;
    bool help_ = false;
};

}  // namespace fa
