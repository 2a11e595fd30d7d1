// Parameter parsing/formatting and action dispatch (see controls.h).
#include "core/controls.h"

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <utility>

#include "core/error.h"
#include "core/suggest.h"
#include "core/text_input.h"
#include "core/user_folders.h"

namespace cglab {

std::string format_number(double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

std::string readable_name(std::string_view name) {
  std::string out;
  for (char c : name) {
    if (c == '.' || c == '_' || c == '-') {
      if (!out.empty() && out.back() != ' ') out += ' ';
    } else if (c != '+') {
      out += c;
    }
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  if (!out.empty()) out[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(out[0])));
  return out.empty() ? std::string(name) : out;
}

std::string format_short_number(double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.9g", value);
  // Exact: a value nine digits do not give back is printed in full, so that a recorded
  // "set KEY=VALUE" replays to the same value and a value on a range's bound (1/3, say) is not
  // formatted just outside the range and then refused.
  if (std::strtod(buffer, nullptr) != value) std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

[[noreturn]] void bad_value(const Parameter& p, std::string_view value, const std::string& expected) {
  throw Error("parameter '" + p.key + "': expected " + expected + ", found " + quote_token(value));
}

double parse_in_range(const Parameter& p, std::string_view token, std::string_view whole) {
  const auto v = parse_double(token);
  if (!v) bad_value(p, whole, "a finite number");
  if (*v < p.min || *v > p.max)
    bad_value(p, whole, "a value from " + format_short_number(p.min) + " to " + format_short_number(p.max));
  return *v;
}

Vec3d parse_vector(const Parameter& p, std::string_view value) {
  const auto parts = split_tokens(value, ',');
  if (parts.size() != 3) bad_value(p, value, "three numbers X,Y,Z");
  return {parse_in_range(p, parts[0], value), parse_in_range(p, parts[1], value), parse_in_range(p, parts[2], value)};
}

}  // namespace

std::string Parameter::value() const {
  switch (kind) {
    case ParameterKind::Number:
      return format_short_number(*number);
    case ParameterKind::Integer:
      return std::to_string(*integer);
    case ParameterKind::Boolean:
      return *boolean ? "true" : "false";
    case ParameterKind::Vector3:
      return format_short_number(vector->x) + "," + format_short_number(vector->y) + "," +
             format_short_number(vector->z);
    case ParameterKind::Color:
      return format_short_number(color->x) + "," + format_short_number(color->y) + "," + format_short_number(color->z);
    case ParameterKind::Choice:
      return options.at(static_cast<std::size_t>(*choice));
  }
  return {};
}

Parameter& Controls::add(Parameter p) {
  if (find_parameter(p.key)) throw Error("parameter '" + p.key + "' declared twice");
  p.default_value = p.value();
  parameters_.push_back(std::move(p));
  return parameters_.back();
}

Parameter& Controls::number(std::string key, double* value, double min, double max, std::string help) {
  Parameter p;
  p.key = std::move(key), p.help = std::move(help), p.kind = ParameterKind::Number, p.number = value, p.min = min,
  p.max = max;
  return add(std::move(p));
}
Parameter& Controls::integer(std::string key, int* value, int min, int max, std::string help) {
  Parameter p;
  p.key = std::move(key), p.help = std::move(help), p.kind = ParameterKind::Integer, p.integer = value, p.min = min,
  p.max = max;
  return add(std::move(p));
}
Parameter& Controls::boolean(std::string key, bool* value, std::string help) {
  Parameter p;
  p.key = std::move(key), p.help = std::move(help), p.kind = ParameterKind::Boolean, p.boolean = value;
  return add(std::move(p));
}
Parameter& Controls::vector3(std::string key, Vec3d* value, double min, double max, std::string help) {
  Parameter p;
  p.key = std::move(key), p.help = std::move(help), p.kind = ParameterKind::Vector3, p.vector = value, p.min = min,
  p.max = max;
  return add(std::move(p));
}
Parameter& Controls::color(std::string key, Vec3f* value, std::string help) {
  Parameter p;
  p.key = std::move(key), p.help = std::move(help), p.kind = ParameterKind::Color, p.color = value, p.min = 0,
  p.max = 1;
  return add(std::move(p));
}
Parameter& Controls::choice(std::string key, int* value, std::vector<std::string> options, std::string help) {
  Parameter p;
  p.key = std::move(key), p.help = std::move(help), p.kind = ParameterKind::Choice, p.choice = value,
  p.options = std::move(options);
  return add(std::move(p));
}

Action& Controls::action(std::string name, std::string key, std::string help, std::function<void()> run) {
  if (find_action(name)) throw Error("action '" + name + "' declared twice");
  actions_.push_back(Action{std::move(name),
                            std::move(help),
                            std::move(key),
                            {},
                            [run = std::move(run)](std::string_view) { run(); },
                            false,
                            false,
                            {},
                            {},
                            {}});
  return actions_.back();
}

Action& Controls::action_with_argument(std::string name, std::string argument, std::string help,
                                       std::function<void(std::string_view)> run) {
  if (find_action(name)) throw Error("action '" + name + "' declared twice");
  actions_.push_back(
      Action{std::move(name), std::move(help), {}, std::move(argument), std::move(run), false, false, {}, {}, {}});
  return actions_.back();
}

Action& Controls::chooser(std::string name, std::string key, std::string file_action) {
  const Action* target = find_action(file_action);
  if (!target || target->extensions.empty())
    throw Error("action '" + name + "': '" + file_action + "' is not a file action with a chooser");
  // Copied before the new action is added: adding may move `target`.
  std::string label = target->label;
  std::string help = (label.empty() ? readable_name(file_action) + "..." : label) +
                     " (a file chooser; the file chosen runs " + file_action + ":" + target->argument + ")";
  Action& a = action(std::move(name), std::move(key), std::move(help), [] {});
  a.label = std::move(label);
  a.opens_chooser_of = std::move(file_action);
  return a;
}

const Action* Controls::find_chooser_of(std::string_view file_action) const {
  for (const auto& a : actions_)
    if (a.opens_chooser_of == file_action) return &a;
  return nullptr;
}

void Controls::set_choice_options(std::string_view key, std::vector<std::string> options) {
  const Parameter& found = parameter_named(key);  // unknown: the usual error
  Parameter& p = parameters_[static_cast<std::size_t>(&found - parameters_.data())];
  if (p.kind != ParameterKind::Choice || options.empty())
    throw Error("parameter '" + p.key + "': not a choice, or no options");
  p.options = std::move(options);
  if (*p.choice >= static_cast<int>(p.options.size())) *p.choice = 0;
}

const Parameter* Controls::find_parameter(std::string_view key) const {
  for (const auto& p : parameters_)
    if (p.key == key) return &p;
  return nullptr;
}
const Action* Controls::find_action(std::string_view name) const {
  for (const auto& a : actions_)
    if (a.name == name) return &a;
  return nullptr;
}
const Action* Controls::find_action_by_key(std::string_view key) const {
  for (const auto& a : actions_)
    if (!a.key.empty() && a.key == key) return &a;
  return nullptr;
}

namespace {

std::pair<std::string_view, std::string_view> split_assignment(std::string_view assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0) throw Error("expected KEY=VALUE, found " + quote_token(assignment));
  return {assignment.substr(0, eq), assignment.substr(eq + 1)};
}

}  // namespace

void Controls::set(std::string_view assignment) {
  const auto [key, value] = split_assignment(assignment);
  set(key, value);
}

void Controls::check_set(std::string_view assignment) const {
  const auto [key, value] = split_assignment(assignment);
  assign(parameter_named(key), value, false);
}

const Parameter& Controls::parameter_named(std::string_view key) const {
  const Parameter* found = find_parameter(key);
  if (!found) {
    std::string known;
    std::vector<std::string> keys;
    for (const auto& p : parameters_) known += (known.empty() ? "" : ", ") + p.key, keys.push_back(p.key);
    throw Error("unknown parameter " + quote_token(key) + did_you_mean(key, keys) +
                (known.empty() ? "" : " (known: " + known + ")"));
  }
  return *found;
}

void Controls::set(std::string_view key, std::string_view value) {
  const Parameter& p = parameter_named(key);
  assign(p, value, true);
  notify_changed(p);
}

void Controls::assign(const Parameter& p, std::string_view value, bool store) {
  switch (p.kind) {
    case ParameterKind::Number: {
      const double v = parse_in_range(p, value, value);
      if (store) *p.number = v;
      break;
    }
    case ParameterKind::Integer: {
      const auto v = parse_integer(value, static_cast<long long>(p.min), static_cast<long long>(p.max));
      if (!v)
        bad_value(p, value, "an integer from " + format_short_number(p.min) + " to " + format_short_number(p.max));
      if (store) *p.integer = static_cast<int>(*v);
      break;
    }
    case ParameterKind::Boolean: {
      const std::string v = lower(value);
      bool b = false;
      if (v == "true" || v == "on" || v == "1" || v == "yes")
        b = true;
      else if (v == "false" || v == "off" || v == "0" || v == "no")
        b = false;
      else
        bad_value(p, value, "true or false");
      if (store) *p.boolean = b;
      break;
    }
    case ParameterKind::Vector3: {
      const Vec3d v = parse_vector(p, value);
      if (store) *p.vector = v;
      break;
    }
    case ParameterKind::Color: {
      const Vec3d c = parse_vector(p, value);
      if (store) *p.color = Vec3f(c);
      break;
    }
    case ParameterKind::Choice: {
      int index = -1;
      for (std::size_t i = 0; i < p.options.size(); ++i)
        if (p.options[i] == value) index = static_cast<int>(i);
      if (index < 0) {
        const auto v = parse_integer(value, 0, static_cast<long long>(p.options.size()) - 1);
        if (v) index = static_cast<int>(*v);
      }
      if (index < 0) {
        std::string names;
        for (const auto& o : p.options) names += (names.empty() ? "" : "|") + o;
        bad_value(p, value, "one of " + names);
      }
      if (store) *p.choice = index;
      break;
    }
  }
}

void Controls::notify_changed(const Parameter& parameter) {
  if (parameter.on_change) parameter.on_change();
  if (observer_) observer_("set " + parameter.key + "=" + parameter.value());
}

const Action& Controls::check_invoke(std::string_view spec) const {
  const auto colon = spec.find(':');
  const std::string_view name = spec.substr(0, colon);
  const Action* action = find_action(name);
  if (!action) {
    std::vector<std::string> names;
    for (const auto& a : actions_) names.push_back(a.name);
    throw Error("unknown action " + quote_token(name) + did_you_mean(name, names) + " (see --list-actions)");
  }
  if (!action->argument.empty() && colon == std::string_view::npos)
    throw Error("action '" + action->name + "' needs an argument: " + action->name + ":" + action->argument);
  if (action->argument.empty() && colon != std::string_view::npos)
    throw Error("action '" + action->name + "' takes no argument");
  return *action;
}

void Controls::invoke(std::string_view spec) {
  const Action& action = check_invoke(spec);
  const auto colon = spec.find(':');
  const std::string_view argument = colon == std::string_view::npos ? std::string_view{} : spec.substr(colon + 1);
  // What cglab ships is never overwritten, whoever asks (the panel's Save As…, --input, a replay).
  if (action.file_output) refuse_shipped_target(std::string(argument));
  if (!action.opens_chooser_of.empty()) chooser_request_ = action.opens_chooser_of;
  action.run(argument);
  if (observer_) observer_("action " + std::string(spec));
}

void Controls::invoke_all(std::string_view list) {
  for (std::string_view spec : split_tokens(list)) invoke(spec);
}

void Controls::reset_parameters() {
  for (const auto& p : parameters_) {
    set(p.key, p.default_value);
  }
}

}  // namespace cglab
