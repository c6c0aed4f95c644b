// One parser for the options of every geofig command, as git, ripgrep and
// clang take them: `--name value` and `--name=value`, short `-o value`,
// `--help`/`-h` on every command (help on stdout, exit 0), `--` ending the
// options, a lone `-` as an operand (standard input), and for a misspelt
// option an error with a did-you-mean. Errors read `geofig COMMAND: error: …`.
//
// Ours rather than CLI11: the commands need exactly this, with the did-you-mean
// CLI11 does not offer and the error style the rest of geofig uses; the table
// of a command's options is its whole definition (tests/cli checks each).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cli/commands.h"

namespace geofig::cli {

enum class ParseResult { ok, help, bad };

struct OptionSpec {
  std::string name;        // "--size"
  std::string short_name;  // "-o", or empty
  std::string value;       // what its value is ("WxH"), or empty for a flag
};

// What a command was given: its options by long name, in order (a flag's value
// is empty), and its operands.
struct Options {
  std::vector<std::pair<std::string, std::string>> given;
  std::vector<std::string> operands;

  bool has(const std::string& name) const;
  // The last value given for `name` (an option given twice: the last wins).
  std::optional<std::string> value(const std::string& name) const;
  std::vector<std::string> values(const std::string& name) const;  // every value, in order
};

// Parses `args` of `command` against its option table. `help` is printed for
// --help; on a bad option the error (and where to find the list) is printed.
ParseResult parse_options(const std::string& command, const std::vector<OptionSpec>& specs, const Args& args,
                          const char* help, Options& out);

// The exit status for a result that is not ok: 0 for help, 1 for a bad option.
inline int exit_status(ParseResult r) { return r == ParseResult::help ? 0 : 1; }

// "geofig COMMAND: error: MESSAGE" on stderr.
void report_error(const std::string& command, const std::string& message);

}  // namespace geofig::cli
