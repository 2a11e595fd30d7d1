// See particle_config.h.
#include "particles/particle_config.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>

#include "core/controls.h"
#include "core/error.h"
#include "core/suggest.h"
#include "core/text_input.h"

namespace cglab::particles {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One key: its documentation, and how to store its value tokens.
struct Setting {
  SettingInfo info;
  std::function<void(ParticleParameters&, std::span<const std::string_view>)> apply;
  std::function<std::string(const ParticleParameters&)> format;
};

double number_in(const std::string& key, std::string_view token, double lo, double hi, bool lo_open) {
  const auto v = parse_double(token);
  if (!v) throw Error(key + ": expected a finite number, found " + quote_token(token));
  if (*v < lo || *v > hi || (lo_open && *v == lo)) {
    std::string range = lo_open ? "> " + format_number(lo) : ">= " + format_number(lo);
    if (hi != kInf) range += " and <= " + format_number(hi);
    throw Error(key + ": expected a number " + range + ", found " + quote_token(token));
  }
  return *v;
}

void expect_count(const std::string& key, std::span<const std::string_view> values, std::size_t n, const char* what) {
  if (values.size() != n)
    throw Error(key + ": expected " + what + ", found " + std::to_string(values.size()) + " value" +
                (values.size() == 1 ? "" : "s"));
}

Setting number(const char* key, const char* help, double ParticleParameters::*field, double lo, double hi,
               bool lo_open = false) {
  return {{key, "N", help},
          [=](ParticleParameters& p, std::span<const std::string_view> v) {
            expect_count(key, v, 1, "one number");
            p.*field = number_in(key, v[0], lo, hi, lo_open);
          },
          [=](const ParticleParameters& p) { return format_short_number(p.*field); }};
}

Setting vector(const char* key, const char* help, Vec3d ParticleParameters::*field) {
  return {{key, "X Y Z", help},
          [=](ParticleParameters& p, std::span<const std::string_view> v) {
            expect_count(key, v, 3, "three numbers X Y Z");
            Vec3d out;
            for (std::size_t i = 0; i < 3; ++i) out[i] = number_in(key, v[i], -kInf, kInf, false);
            p.*field = out;
          },
          [=](const ParticleParameters& p) {
            const Vec3d& v = p.*field;
            return format_short_number(v.x) + " " + format_short_number(v.y) + " " + format_short_number(v.z);
          }};
}

template <typename Int>
Setting integer(const char* key, const char* help, Int ParticleParameters::*field, long long lo, long long hi) {
  return {{key, "N", help},
          [=](ParticleParameters& p, std::span<const std::string_view> v) {
            expect_count(key, v, 1, "one integer");
            const auto n = parse_integer(v[0], lo, hi);
            if (!n)
              throw Error(std::string(key) + ": expected an integer from " + std::to_string(lo) + " to " +
                          std::to_string(hi) + ", found " + quote_token(v[0]));
            p.*field = static_cast<Int>(*n);
          },
          [=](const ParticleParameters& p) { return std::to_string(p.*field); }};
}

Setting boolean(const char* key, const char* help, bool ParticleParameters::*field) {
  return {{key, "true|false", help},
          [=](ParticleParameters& p, std::span<const std::string_view> v) {
            expect_count(key, v, 1, "true or false");
            if (v[0] == "true" || v[0] == "on" || v[0] == "1")
              p.*field = true;
            else if (v[0] == "false" || v[0] == "off" || v[0] == "0")
              p.*field = false;
            else
              throw Error(std::string(key) + ": expected true or false, found " + quote_token(v[0]));
          },
          [=](const ParticleParameters& p) { return std::string(p.*field ? "true" : "false"); }};
}

const std::vector<Setting>& settings() {
  using P = ParticleParameters;
  static const std::vector<Setting> table = {
      number("dt", "time step of explicit Euler (default 0.02)", &P::dt, 0, kInf),
      number("restitution", "restitution c of obstacle bounces, v <- v_t - c v_n (default 0.6)", &P::restitution, 0,
             1e6),
      number("k1", "attractor strength, a = k1 d / r^2 (default 30)", &P::k1, -kInf, kInf),
      number("k2", "viscous drag, a = -(k2/m)(v - wind) (default 0.3)", &P::k2, 0, kInf),
      vector("wind", "wind velocity (default 0 0 0)", &P::wind),
      vector("attractor", "attractor position (default 2 1.5 0)", &P::attractor),
      vector("emitter", "emitter position (default -2 0 0)", &P::emitter),
      integer("count", "particles at the start, ignored with --state-in (default 10000)", &P::count, 0,
              kMaxParticleCount),
      number("near", "re-emit closer than this to the attractor (default 0.25)", &P::near, 0, kInf),
      number("far", "re-emit farther than this from the origin (default 20)", &P::far, 0, kInf, true),
      vector("velocity", "mean ejection velocity (default 2.5 3 0)", &P::velocity),
      number("start_radius",
             "the initial particles start uniformly in a ball of this radius around the emitter; re-emission is at the "
             "emitter (default 1)",
             &P::start_radius, 0, kInf),
      number("velocity_spread", "ejection velocity = mean + uniform in a ball of this radius (default 1.2)",
             &P::velocity_spread, 0, kInf),
      number("mass", "mean mass of new particles (default 1)", &P::mass, 0, kInf, true),
      number("mass_spread", "mass uniform in mass*[1-s, 1+s) (default 0.5)", &P::mass_spread, 0, 0.999),
      integer("life_min", "shortest life of a re-emitted particle, in steps (default 150)", &P::life_min, 1,
              1000000000),
      integer("life_max", "longest life, in steps (default 450)", &P::life_max, 1, 1000000000),
      number("turbulence", "graduate feature: strength of the ABC-flow wind field added to wind (default 0 = off)",
             &P::turbulence, 0, kInf),
      number("turbulence_scale", "length scale of the turbulent eddies (default 0.8)", &P::turbulence_scale, 0, kInf,
             true),
      boolean("push_out", "also move a bouncing particle onto the sphere's surface (default false)", &P::push_out),
  };
  return table;
}

const Setting* find_setting(std::string_view key) {
  for (const auto& s : settings())
    if (key == s.info.key) return &s;
  return nullptr;
}

Obstacle parse_obstacle(std::span<const std::string_view> v) {
  expect_count("obstacle", v, 4, "four numbers CX CY CZ R");
  Obstacle o;
  for (std::size_t i = 0; i < 3; ++i) o.center[i] = number_in("obstacle", v[i], -kInf, kInf, false);
  o.radius = number_in("obstacle radius", v[3], 0, kInf, true);
  return o;
}

void record_origin(SettingOrigins* origins, std::string_view key, SettingOrigins::Origin origin) {
  if (!origins) return;
  origin.order = ++origins->settings_read;
  auto it = origins->by_key.find(key);
  if (it == origins->by_key.end())
    origins->by_key.emplace(std::string(key), std::move(origin));
  else
    it->second = std::move(origin);
}

void read_lines(TextInput& in, ParticleParameters& p, SettingOrigins* origins) {
  bool replaced_obstacles = false;
  while (auto line = in.next()) {
    const std::string_view key = line->tokens[0];
    const std::span<const std::string_view> values(line->tokens.data() + 1, line->tokens.size() - 1);
    try {
      if (key == "obstacle") {
        if (!replaced_obstacles) {
          p.obstacles.clear(), replaced_obstacles = true;
          if (origins) origins->obstacle_lines.clear();
        }
        p.obstacles.push_back(parse_obstacle(values));
        if (origins) origins->obstacle_lines.push_back(line->number);
      } else {
        apply_setting(p, key, values);
      }
    } catch (const InputError&) {
      throw;
    } catch (const Error& e) {
      in.fail(line->number, e.what());
    }
    record_origin(origins, key, {in.name(), line->number, {}, 0});
  }
}

// A config line holds a key and at most four values (obstacle CX CY CZ R).
TextLimits config_limits(InputFile::Stdin stdin_mode = InputFile::Stdin::refused) {
  return {.max_bytes = std::size_t(16) << 20,
          .max_line_bytes = std::size_t(64) << 10,
          .max_tokens = 8,
          .stdin_mode = stdin_mode};
}

}  // namespace

std::span<const SettingInfo> setting_keys() {
  static const std::vector<SettingInfo> infos = [] {
    std::vector<SettingInfo> out;
    for (const auto& s : settings()) out.push_back(s.info);
    return out;
  }();
  return infos;
}

void apply_setting(ParticleParameters& p, std::string_view key, std::span<const std::string_view> values) {
  const Setting* s = find_setting(key);
  if (!s) {
    std::string keys;
    std::vector<std::string> names;
    for (const auto& k : settings())
      keys += (keys.empty() ? "" : ", ") + std::string(k.info.key), names.push_back(k.info.key);
    names.push_back("obstacle");
    throw Error("unknown key " + quote_token(key) + did_you_mean(key, names) + " (keys: " + keys + ", obstacle)");
  }
  s->apply(p, values);
}

std::string format_setting(const ParticleParameters& p, std::string_view key) {
  const Setting* s = find_setting(key);
  if (!s) throw Error("unknown key " + quote_token(key));
  std::string text = s->format(p);
  for (char& c : text)
    if (c == ' ') c = ',';
  return text;
}

void apply_assignment(ParticleParameters& p, std::string_view assignment, SettingOrigins* origins) {
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos) throw Error("--set: expected KEY=VALUE, found " + quote_token(assignment));
  std::vector<std::string_view> values;
  const std::string_view value = assignment.substr(eq + 1);
  // Split on commas keeping empty fields, so "1,,2" is refused rather than read as two numbers.
  std::size_t start = 0;
  for (;;) {
    const auto comma = value.find(',', start);
    values.emplace_back(value.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  try {
    apply_setting(p, assignment.substr(0, eq), values);
  } catch (const Error& e) {
    throw Error(std::string("--set ") + std::string(assignment) + ": " + e.what());
  }
  record_origin(origins, assignment.substr(0, eq), {{}, 0, std::string(assignment), 0});
}

void read_config(const std::string& path, ParticleParameters& p, SettingOrigins* origins, InputFile::Stdin stdin_mode) {
  TextInput in = TextInput::open(path, config_limits(stdin_mode));
  read_lines(in, p, origins);
}

void parse_config_text(const std::string& name, const std::string& text, ParticleParameters& p,
                       SettingOrigins* origins) {
  TextInput in = TextInput::from_string(name, text, config_limits());
  read_lines(in, p, origins);
}

void validate(const ParticleParameters& p, const SettingOrigins* origins) {
  // Refuses `message`, about keys a and b, where the one given last was given.
  const auto refuse = [&](const char* a, const char* b, const std::string& message) {
    const SettingOrigins::Origin* last = nullptr;
    if (origins) {
      for (const char* key : {a, b}) {
        const auto it = origins->by_key.find(std::string_view(key));
        if (it != origins->by_key.end() && (!last || it->second.order > last->order)) last = &it->second;
      }
    }
    if (last && !last->file.empty()) throw InputError(last->file, last->line, message);
    if (last) throw Error("--set " + last->assignment + ": " + message);
    throw Error(message);
  };
  if (p.life_min > p.life_max)
    refuse(
        "life_min", "life_max",
        "life_min (" + std::to_string(p.life_min) + ") must not exceed life_max (" + std::to_string(p.life_max) + ")");
  for (std::size_t k = 0; k < 3; ++k)
    if (!std::isfinite(std::abs(p.velocity[k]) + p.velocity_spread))
      refuse("velocity", "velocity_spread",
             "velocity (" + format_number(p.velocity[k]) + ") plus velocity_spread (" +
                 format_number(p.velocity_spread) +
                 ") overflows: a particle would be emitted with an infinite velocity");
  if (!std::isfinite(p.mass * (1 + p.mass_spread)))
    refuse("mass", "mass_spread",
           "mass (" + format_number(p.mass) + ") times 1 + mass_spread (" + format_number(p.mass_spread) +
               ") overflows: a particle would be emitted with an infinite mass");
}

std::string format_config(const ParticleParameters& p) {
  std::string out = "# cglab particles config: KEY VALUE... lines and obstacle CX CY CZ R lines\n";
  for (const auto& s : settings()) out += std::string(s.info.key) + " " + s.format(p) + "\n";
  for (const auto& o : p.obstacles)
    out += "obstacle " + format_short_number(o.center.x) + " " + format_short_number(o.center.y) + " " +
           format_short_number(o.center.z) + " " + format_short_number(o.radius) + "\n";
  return out;
}

}  // namespace cglab::particles
