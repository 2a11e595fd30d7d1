// Particle parameters from text (CONTRACTS.md "Particles"): config files of `KEY VALUE…` lines
// (vectors as three numbers, `wind 0.5 0 0`) and `obstacle CX CY CZ R` lines — a config's obstacles
// replace the default ones — and `--set KEY=VALUE` assignments (vectors as `X,Y,Z`). One table of
// keys serves both, so they accept exactly the same names, ranges and errors.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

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
void apply_setting(ParticleParameters& parameters, std::string_view key, std::span<const std::string> values);
// `KEY=VALUE`, vectors as X,Y,Z.
void apply_assignment(ParticleParameters& parameters, std::string_view assignment);

// Reads a config file over `parameters`; errors are InputError(FILE, LINE).
void read_config(const std::string& path, ParticleParameters& parameters);
void parse_config_text(const std::string& name, const std::string& text, ParticleParameters& parameters);

// Checks what involves several keys (life_min <= life_max); throws cglab::Error.
void validate(const ParticleParameters& parameters);

// The parameters as a config file that read_config reads back to the same values.
std::string format_config(const ParticleParameters& parameters);

}  // namespace cglab::particles
