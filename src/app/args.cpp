// Command-line parsing (see args.h).
#include "app/args.h"

#include <cstdio>
#include <sstream>

#include "core/memory_budget.h"
#include "core/suggest.h"
#include "core/text_input.h"

namespace cglab {

ArgParser::ArgParser(std::string command, std::string usage, std::string description)
    : command_(std::move(command)), usage_(std::move(usage)), description_(std::move(description)) {
  // Every command has the one memory budget (core/memory_budget.h); help lists it last.
  option("--max-memory", "SIZE",
         "memory budget: work estimated to need more is refused, exit 2 (default: the smaller of 4G and half of "
         "physical memory, or CGLAB_MAX_MEMORY; e.g. 512M, 16G)");
}

ArgParser& ArgParser::flag(const std::string& name, const std::string& help) {
  options_.push_back({name, {}, help, false, false});
  return *this;
}
ArgParser& ArgParser::option(const std::string& name, const std::string& value_name, const std::string& help,
                             bool repeatable) {
  options_.push_back({name, value_name, help, true, repeatable});
  return *this;
}
ArgParser& ArgParser::positional(const std::string& name, const std::string& help, bool required) {
  positionals_.push_back({name, help, required});
  return *this;
}

const ArgParser::Option* ArgParser::find(const std::string& name) const {
  for (const auto& o : options_)
    if (o.name == name) return &o;
  // The long spelling of the output option, which every writing command declares as -o.
  if (name == "--output") return find("-o");
  if (name == "--quiet") return find("-q");
  return nullptr;
}

void ArgParser::fail(const std::string& message) const {
  throw UsageError(command_ + ": " + message + " (see 'cglab " + command_ + " --help')");
}

bool ArgParser::parse(std::span<const std::string> args) {
  std::size_t next_positional = 0;
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string arg = args[i];
    if (arg == "--help" || arg == "-h") {
      std::fputs(help_text().c_str(), stdout);
      return false;
    }
    if (arg.size() > 1 && arg[0] == '-' && !parse_double(arg)) {
      std::string value;
      bool inline_value = false;
      if (const auto eq = arg.find('='); eq != std::string::npos && arg.rfind("--", 0) == 0) {
        value = arg.substr(eq + 1);
        arg = arg.substr(0, eq);
        inline_value = true;
      }
      const Option* o = find(arg);
      if (!o) {
        std::vector<std::string> names = {"--help"};
        for (const auto& option : options_) names.push_back(option.name);
        fail("unknown option " + quote_token(arg) + did_you_mean(arg, names));
      }
      if (!o->takes_value) {
        if (inline_value) fail("option " + quote_token(arg) + " takes no value");
        values_[o->name].push_back("");
        continue;
      }
      if (!inline_value) {
        if (i + 1 >= args.size()) fail("option " + quote_token(arg) + " needs a value " + o->value_name);
        value = args[++i];
      }
      auto& list = values_[o->name];
      if (!o->repeatable && !list.empty()) fail("option " + quote_token(arg) + " given twice");
      list.push_back(value);
      continue;
    }
    if (next_positional >= positionals_.size()) fail("unexpected argument " + quote_token(arg));
    positional_values_[positionals_[next_positional++].name] = arg;
  }
  for (std::size_t p = next_positional; p < positionals_.size(); ++p)
    if (positionals_[p].required) fail("missing " + positionals_[p].name);
  if (has("--max-memory")) {
    const auto bytes = parse_memory_size(get("--max-memory"));
    if (!bytes) fail("--max-memory expects a size such as 512M or 8G, found " + quote_token(get("--max-memory")));
    set_memory_budget(*bytes);
  }
  return true;
}

bool ArgParser::has(const std::string& name) const { return values_.count(name) > 0; }
std::string ArgParser::get(const std::string& name, const std::string& fallback) const {
  const auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second.back();
}
const std::vector<std::string>& ArgParser::all(const std::string& name) const {
  static const std::vector<std::string> none;
  const auto it = values_.find(name);
  return it == values_.end() ? none : it->second;
}
std::optional<std::string> ArgParser::positional_value(const std::string& name) const {
  const auto it = positional_values_.find(name);
  if (it == positional_values_.end()) return std::nullopt;
  return it->second;
}

int ArgParser::get_int(const std::string& name, int fallback, int min, int max) const {
  if (!has(name)) return fallback;
  const auto v = parse_integer(get(name), min, max);
  if (!v)
    fail(name + " expects an integer from " + std::to_string(min) + " to " + std::to_string(max) + ", found " +
         quote_token(get(name)));
  return static_cast<int>(*v);
}
double ArgParser::get_double(const std::string& name, double fallback) const {
  if (!has(name)) return fallback;
  const auto v = parse_double(get(name));
  if (!v) fail(name + " expects a finite number, found " + quote_token(get(name)));
  return *v;
}
std::pair<int, int> ArgParser::get_size(const std::string& name, std::pair<int, int> fallback, int min, int max) const {
  if (!has(name)) return fallback;
  const std::string s = get(name);
  const auto x = s.find_first_of("xX");
  std::optional<long long> w, h;
  if (x != std::string::npos) {
    w = parse_integer(s.substr(0, x), min, max);
    h = parse_integer(s.substr(x + 1), min, max);
  }
  if (!w || !h)
    fail(name + " expects WxH with each from " + std::to_string(min) + " to " + std::to_string(max) + ", found " +
         quote_token(s));
  return {static_cast<int>(*w), static_cast<int>(*h)};
}

std::string ArgParser::help_text() const {
  std::ostringstream os;
  os << "usage: cglab " << usage_ << "\n\n" << description_ << "\n";
  if (!positionals_.empty()) {
    os << "\narguments:\n";
    for (const auto& p : positionals_)
      os << "  " << p.name << std::string(p.name.size() < 22 ? 22 - p.name.size() : 1, ' ') << p.help << "\n";
  }
  os << "\noptions:\n";
  const auto print = [&os](const Option& o) {
    std::string left = (o.name == "-o"   ? "-o, --output"
                        : o.name == "-q" ? "-q, --quiet"
                                         : o.name) +
                       (o.takes_value ? " " + o.value_name : "");
    os << "  " << left << std::string(left.size() < 22 ? 22 - left.size() : 1, ' ') << o.help
       << (o.repeatable ? " (repeatable)" : "") << "\n";
  };
  for (const auto& o : options_)
    if (o.name != "--max-memory") print(o);
  print(*find("--max-memory"));
  os << "  --help                show this help\n";
  return os.str();
}

}  // namespace cglab

namespace cglab {

void add_quiet_option(ArgParser& parser) { parser.flag("-q", "do not say where the output was written"); }

void report_written(const ArgParser& parser, const std::vector<std::string>& paths) {
  if (parser.has("-q")) return;
  std::string list;
  for (const auto& path : paths) list += (list.empty() ? "" : ", ") + path;
  std::fprintf(stderr, "cglab: wrote %s\n", escape_for_message(list).c_str());
}

}  // namespace cglab
