#include "arguments.h"

#include "usage_error.h"

namespace fa {

Arguments::Arguments(const std::vector<std::string>& args, const std::set<std::string>& valueOptions,
                     const std::set<std::string>& switches) {
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--help" || a == "-h") {
            help_ = true;
        } else if (a.rfind("--", 0) == 0) {
            if (switches.count(a)) {
                values_[a] = "";
            } else if (valueOptions.count(a)) {
                if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
                if (values_.count(a)) throw UsageError(a + " given twice");
                values_[a] = args[++i];
            } else {
                throw UsageError("unknown option '" + a + "'");
            }
        } else {
            positionals_.push_back(a);
        }
    }
}

std::optional<std::string> Arguments::value(const std::string& option) const {
    auto it = values_.find(option);
    if (it == values_.end()) return std::nullopt;
    return it->second;
}

std::string Arguments::required(const std::string& option) const {
    auto v = value(option);
    if (!v) throw UsageError(option + " is required");
    return *v;
}

bool Arguments::has(const std::string& option) const { return values_.count(option) > 0; }

bool Arguments::onOff(const std::string& option, bool fallback) const {
    const std::optional<std::string> v = value(option);
    if (!v) return fallback;
    if (*v == "on") return true;
    if (*v == "off") return false;
    throw UsageError(option + " '" + *v + "' is neither on nor off");
}

}  // namespace fa
