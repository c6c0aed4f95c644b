#include "cli/options.h"

#include <cstdio>

#include "scene/diagnostic.h"

namespace geofig::cli {

bool Options::has(const std::string& name) const {
  for (const auto& [n, v] : given) {
    if (n == name) return true;
  }
  return false;
}

std::optional<std::string> Options::value(const std::string& name) const {
  std::optional<std::string> last;
  for (const auto& [n, v] : given) {
    if (n == name) last = v;
  }
  return last;
}

std::vector<std::string> Options::values(const std::string& name) const {
  std::vector<std::string> out;
  for (const auto& [n, v] : given) {
    if (n == name) out.push_back(v);
  }
  return out;
}

void report_error(const std::string& command, const std::string& message) {
  std::fprintf(stderr, "geofig %s: error: %s\n", command.c_str(), message.c_str());
}

ParseResult parse_options(const std::string& command, const std::vector<OptionSpec>& specs, const Args& args,
                          const char* help, Options& out) {
  auto find = [&](const std::string& name) -> const OptionSpec* {
    for (const auto& s : specs) {
      if (s.name == name || (!s.short_name.empty() && s.short_name == name)) return &s;
    }
    return nullptr;
  };
  auto unknown = [&](const std::string& name) {
    std::vector<std::string> known{"--help"};
    for (const auto& s : specs) known.push_back(s.name);
    const std::string guess = scene::closest(name, known);
    report_error(command, "unknown option '" + name + "'" + (guess.empty() ? "" : "; did you mean '" + guess + "'?") +
                              " (geofig " + command + " --help lists them)");
    return ParseResult::bad;
  };
  bool options_ended = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (options_ended || a.size() < 2 || a[0] != '-') {
      out.operands.push_back(a);  // an operand, "-" (standard input) among them
      continue;
    }
    if (a == "--") {
      options_ended = true;
      continue;
    }
    if (a == "--help" || a == "-h") {
      std::fputs(help, stdout);
      return ParseResult::help;
    }
    const auto eq = a.rfind("--", 0) == 0 ? a.find('=') : (a.size() > 2 && a[2] == '=' ? size_t(2) : std::string::npos);
    const std::string name = eq == std::string::npos ? a : a.substr(0, eq);
    const OptionSpec* spec = find(name);
    if (!spec) return unknown(name);
    std::string value;
    if (spec->value.empty()) {
      if (eq != std::string::npos) {
        report_error(command, spec->name + " takes no value");
        return ParseResult::bad;
      }
    } else if (eq != std::string::npos) {
      value = a.substr(eq + 1);
    } else if (i + 1 < args.size()) {
      value = args[++i];
    } else {
      report_error(command, spec->name + " needs a value (" + spec->value + ")");
      return ParseResult::bad;
    }
    out.given.emplace_back(spec->name, value);
  }
  return ParseResult::ok;
}

}  // namespace geofig::cli
