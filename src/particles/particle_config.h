// Particle parameters from text (docs/reference.md, "Particles"): config files of `KEY VALUE…` lines
// (vectors as three numbers, `wind 0.5 0 0`) and `obstacle CX CY CZ R` lines — a config's obstacles
// replace the default ones — and `--set KEY=VALUE` assignments (vectors as `X,Y,Z`). One table of
// keys serves both, so they accept exactly the same names, ranges and errors.
#pragma once

#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/input_file.h"
#include "particles/particle_parameters.h"

namespace cglab::particles {

struct SettingInfo {
  const char* key;
  const char* value;  // "N", "X Y Z", "true|false"
  const char* help;
};
// Every key, in documentation order (the contract's first, then the emission and mode keys).
std::span<const SettingInfo> setting_keys();

// Applies `key` with its value tokens; throws cglab::Error with a one-line message if the key is
// unknown or a value is missing, extra, not finite or out of range.
void apply_setting(ParticleParameters& parameters, std::string_view key, std::span<const std::string_view> values);

// Where each key got its value (a config's FILE:LINE or a --set assignment), so that an error
// involving several keys names the one given last (`life_min > life_max` in a config says FILE:LINE
// of the later key).
struct SettingOrigins {
  struct Origin {
    std::string file;  // empty: from --set
    int line = 0;
    std::string assignment;  // the --set KEY=VALUE
    long long order = 0;     // when it was set, counting every setting read
  };
  std::map<std::string, Origin, std::less<>> by_key;
  long long settings_read = 0;
  std::vector<int> obstacle_lines;  // a config's obstacle lines, one per obstacle it gave, in order
};

// `KEY=VALUE`, vectors as X,Y,Z.
void apply_assignment(ParticleParameters& parameters, std::string_view assignment, SettingOrigins* origins = nullptr);

// Reads a config file over `parameters`; errors are InputError(FILE, LINE). With
// InputFile::Stdin::allowed (the command line's choice), "-" is standard input.
void read_config(const std::string& path, ParticleParameters& parameters, SettingOrigins* origins = nullptr,
                 InputFile::Stdin stdin_mode = InputFile::Stdin::refused);
void parse_config_text(const std::string& name, const std::string& text, ParticleParameters& parameters,
                       SettingOrigins* origins = nullptr);

// Checks what involves several keys: life_min <= life_max, and that emission cannot overflow
// (|velocity| + velocity_spread and mass·(1 + mass_spread) finite, so no particle is ever born with
// an infinite velocity or mass). Throws InputError at the FILE:LINE of the key given last when
// that came from a config, else cglab::Error naming the --set assignment.
void validate(const ParticleParameters& parameters, const SettingOrigins* origins = nullptr);

// The parameters as a config file that read_config reads back to the same values.
std::string format_config(const ParticleParameters& parameters);
// KEY's value in `parameters` as --set spells it (vectors X,Y,Z, numbers %.17g); throws
// cglab::Error for an unknown key.
std::string format_setting(const ParticleParameters& parameters, std::string_view key);

}  // namespace cglab::particles
