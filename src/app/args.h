// Command-line parsing for every subcommand: declared options, generated --help, and a one-line
// error (exit 2) for anything unknown. Only app/ parses arguments (ARCHITECTURE.md).
#pragma once

#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/error.h"

namespace cglab {

// Wrong usage (unknown flag, missing value): printed as `cglab: message`, exit status 2.
class UsageError : public Error {
 public:
  using Error::Error;
};

class ArgParser {
 public:
  ArgParser(std::string command, std::string usage, std::string description);
  ArgParser& flag(const std::string& name, const std::string& help);
  ArgParser& option(const std::string& name, const std::string& value_name, const std::string& help,
                    bool repeatable = false);
  ArgParser& positional(const std::string& name, const std::string& help, bool required = true);

  // Returns false when --help was given (help printed to stdout; the caller returns 0).
  bool parse(std::span<const std::string> args);

  bool has(const std::string& name) const;
  std::string get(const std::string& name, const std::string& fallback = {}) const;
  const std::vector<std::string>& all(const std::string& name) const;
  std::optional<std::string> positional_value(const std::string& name) const;
  std::string help_text() const;
  [[noreturn]] void fail(const std::string& message) const;

  // Typed accessors that fail with a usage error naming the option.
  int get_int(const std::string& name, int fallback, int min, int max) const;
  double get_double(const std::string& name, double fallback) const;
  // "WxH" with both in [min, max].
  std::pair<int, int> get_size(const std::string& name, std::pair<int, int> fallback, int min = 1,
                               int max = 16384) const;

 private:
  struct Option {
    std::string name, value_name, help;
    bool takes_value = false, repeatable = false;
  };
  struct Positional {
    std::string name, help;
    bool required = true;
  };
  const Option* find(const std::string& name) const;
  std::string command_, usage_, description_;
  std::vector<Option> options_;
  std::vector<Positional> positionals_;
  std::map<std::string, std::vector<std::string>> values_;
  std::map<std::string, std::string> positional_values_;
};

// Commands that write files say where, one line on stderr ("cglab: wrote OUT.png"), unless given
// -q / --quiet.
void add_quiet_option(ArgParser& parser);
void report_written(const ArgParser& parser, const std::vector<std::string>& paths);

}  // namespace cglab
