// Parameters and actions: the one declaration from which every way of driving a lab is made —
// the ImGui panel, key bindings, `--set KEY=VALUE`, `--input "ACTION ..."`, `--list-actions`,
// input record/replay, and the tests. A lab declares each parameter (bound to its own variable)
// and each action once; nothing else lists them again.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "core/math/vec.h"

namespace cglab {

enum class ParameterKind { Number, Integer, Boolean, Vector3, Color, Choice };

struct Parameter {
  std::string key;   // as typed on the command line: "dt", "light.ambient"
  std::string help;  // one line, shown as the panel tooltip and in --help
  ParameterKind kind = ParameterKind::Number;
  // The lab's own variable; exactly the member matching `kind` is set.
  double* number = nullptr;
  int* integer = nullptr;
  bool* boolean = nullptr;
  Vec3d* vector = nullptr;
  Vec3f* color = nullptr;  // linear RGB in [0, 1]
  int* choice = nullptr;   // index into options
  std::vector<std::string> options;
  double min = 0, max = 0;          // range for numbers, integers and vector components
  bool logarithmic = false;         // slider hint for ranges spanning decades
  std::string default_value;        // formatted at declaration time; reset() restores it
  std::function<void()> on_change;  // called after any change made through Controls
  std::string label;                // the panel's label; empty: readable_name(key)
  std::function<bool()> shown;      // the panel shows the row only while this says so (null: always)

  Parameter& with_log_scale() {
    logarithmic = true;
    return *this;
  }
  Parameter& changed(std::function<void()> f) {
    on_change = std::move(f);
    return *this;
  }
  Parameter& labelled(std::string text) {
    label = std::move(text);
    return *this;
  }
  // A row that means nothing now (obstacle 4's radius while there are 3) is hidden in the panel;
  // --set still reaches it.
  Parameter& shown_when(std::function<bool()> f) {
    shown = std::move(f);
    return *this;
  }
  std::string value() const;  // formatted as `--set` accepts it
};

struct Action {
  std::string name;  // "+X", "heli0.pitch+", "clear"
  std::string help;
  std::string key;       // default key: one printable character ("x", "X", "+") or a named key
                         // ("Left", "Right", "Up", "Down", "PageUp", "PageDown", "Space", "Enter",
                         // "Tab", "Backspace", "Delete", "Home", "End", "F2" … "F11"); empty for none
  std::string argument;  // non-empty if the action takes one, describing it: "X,Y"
  std::function<void(std::string_view argument)> run;
  // What the action does outside the lab, declared with it: a replay may not write files unless
  // the user allows it (--allow-writes), and the file an action reads must be a regular one.
  bool file_output = false;  // its argument names a file it writes
  bool file_input = false;   // its argument names a file it reads
  std::string label;         // the panel's label; empty: readable_name(name)
  // A file action the panel offers through its file chooser ("Open curve…"): the file name
  // extensions it lists (".txt"); the chooser calls the action with the path chosen, so the
  // window, --input NAME:PATH and replays all go through run().
  std::vector<std::string> extensions;
  // A chooser action (Controls::chooser): the file action whose chooser it opens. It takes no
  // argument and changes nothing itself, so a key can open a file dialog.
  std::string opens_chooser_of;

  Action& writes_file() {
    file_output = true;
    return *this;
  }
  Action& reads_file() {
    file_input = true;
    return *this;
  }
  Action& labelled(std::string text) {
    label = std::move(text);
    return *this;
  }
  // Declares the action (taking a PATH argument) as the panel's Open… (reads_file) or Save As…
  // (writes_file) for files ending in one of `file_extensions`.
  Action& file_chooser(std::vector<std::string> file_extensions) {
    extensions = std::move(file_extensions);
    return *this;
  }
};

// What a mouse gesture does in the lab's view ("left-drag", "orbit the camera"), for the help
// overlay and docs/controls.md; the lab's mouse() implements it.
struct MouseBinding {
  std::string gesture, help;
};

class Controls {
 public:
  // Declaring. The variable's current value becomes the default.
  Parameter& number(std::string key, double* value, double min, double max, std::string help);
  Parameter& integer(std::string key, int* value, int min, int max, std::string help);
  Parameter& boolean(std::string key, bool* value, std::string help);
  Parameter& vector3(std::string key, Vec3d* value, double min, double max, std::string help);
  Parameter& color(std::string key, Vec3f* value, std::string help);
  Parameter& choice(std::string key, int* value, std::vector<std::string> options, std::string help);
  Action& action(std::string name, std::string key, std::string help, std::function<void()> run);
  Action& action_with_argument(std::string name, std::string argument, std::string help,
                               std::function<void(std::string_view)> run);

  // The action NAME on KEY that opens the file chooser of `file_action` (declared before it with
  // file_chooser()): "o" in the ray-tracing lab opens its Open scene… dialog. It runs like any
  // action (window key path, --input, replays); the panel then shows the chooser, and the path
  // chosen there runs `file_action`.
  Action& chooser(std::string name, std::string key, std::string file_action);
  // The file action whose chooser a chooser action asked for since the last call, once (the
  // panel opens it); empty when none did.
  std::string take_chooser_request() { return std::exchange(chooser_request_, {}); }

  void mouse(std::string gesture, std::string help) { mouse_.push_back({std::move(gesture), std::move(help)}); }

  const std::vector<Parameter>& parameters() const { return parameters_; }
  const std::vector<MouseBinding>& mouse_bindings() const { return mouse_; }
  const std::vector<Action>& actions() const { return actions_; }
  const Parameter* find_parameter(std::string_view key) const;
  const Action* find_action(std::string_view name) const;
  const Action* find_action_by_key(std::string_view key) const;
  // The chooser action that opens `file_action`'s chooser, or null.
  const Action* find_chooser_of(std::string_view file_action) const;
  // A choice whose options grow while the lab runs (the ray-tracing lab's scene list after an
  // Open scene…): replaces the options of choice `key`; its value keeps its index.
  void set_choice_options(std::string_view key, std::vector<std::string> options);

  // Driving. Both throw cglab::Error with a one-line message on an unknown name or bad value.
  // `assignment` is "KEY=VALUE"; vectors and colors as "X,Y,Z", booleans as true/false/on/off/1/0,
  // choices by option name or index.
  void set(std::string_view assignment);
  void set(std::string_view key, std::string_view value);
  // `spec` is "NAME" or "NAME:ARGUMENT".
  void invoke(std::string_view spec);
  // Invokes each whitespace-separated action of a list in order ("+X +Y -Z").
  void invoke_all(std::string_view list);
  // The same checks as set() and invoke(), changing nothing and running nothing (replay
  // validation): throw the same errors; check_invoke returns the action that would run.
  void check_set(std::string_view assignment) const;
  const Action& check_invoke(std::string_view spec) const;
  // Tells the observer (the recorder) about a change made outside set() — by a panel widget.
  void notify_changed(const Parameter& parameter);
  void reset_parameters();

  // Every successful set/invoke the user made is reported as it would be written in a replay
  // file: "set KEY=VALUE" or "action NAME[:ARG]". A change made while another set or invoke runs
  // (an action that sets a parameter, an on_change that runs an action) is part of that outer
  // event and is not reported: replaying the outer event makes it again, so it happens once.
  void set_observer(std::function<void(const std::string& event)> observer) { observer_ = std::move(observer); }

  // Muted, set(), invoke() and notify_changed() check what they are given as always, but change,
  // run and report nothing: a replay that carries the panel's recorded changes feeds the panel
  // its recorded clicks for their look alone (app/lab_host.h).
  void set_muted(bool muted) { muted_ = muted; }
  bool muted() const { return muted_; }
  // Every parameter's value() in declaration order, and the silent way back to them (no on_change,
  // nothing reported): what a muted panel's widgets wrote into the variables is undone with it.
  std::vector<std::string> values() const;
  void restore_values(const std::vector<std::string>& values);

 private:
  Parameter& add(Parameter p);
  const Parameter& parameter_named(std::string_view key) const;
  // Parses `value` for `p`; stores it only when `store` (check_set parses alone).
  static void assign(const Parameter& p, std::string_view value, bool store);
  // on_change, then the observer for an outermost change.
  void changed(const Parameter& parameter, bool outermost);
  // Counts the sets and invokes running now; `outermost` for the one that began at depth 0.
  struct Nesting {
    explicit Nesting(int& depth) : depth_(depth), outermost(depth == 0) { ++depth_; }
    ~Nesting() { --depth_; }
    Nesting(const Nesting&) = delete;
    Nesting& operator=(const Nesting&) = delete;
    int& depth_;
    const bool outermost;
  };
  int depth_ = 0;
  bool muted_ = false;
  std::vector<Parameter> parameters_;
  std::vector<Action> actions_;
  std::vector<MouseBinding> mouse_;
  std::function<void(const std::string&)> observer_;
  std::string chooser_request_;
};

// A key or action name as people read it: "camera.azimuth+" -> "Camera azimuth", "curve.load" ->
// "Curve load", "start_radius" -> "Start radius" (the sign of a +/- pair is the panel's arrows).
std::string readable_name(std::string_view name);

// "%.17g"-formatting used everywhere a number is printed for a machine (docs/reference.md).
std::string format_number(double value);
// Short for people but exact: "%.9g" when that reads back to `value`, else "%.17g" (0.6, not
// 0.59999999999999998) — for what people read and a program reads back (Parameter::value(),
// particle configs).
std::string format_short_number(double value);

}  // namespace cglab
