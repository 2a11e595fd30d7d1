// Subcommands of cglab. Each lives in its own file under app/commands/ and is listed once in
// app/command_registry.cpp; main dispatches to it.
#pragma once

#include <span>
#include <string>
#include <vector>

namespace cglab {

struct Command {
  const char* name;                               // "shot", "raster"
  const char* summary;                            // one line for `cglab --help`
  int (*run)(std::span<const std::string> args);  // args after the name; returns the exit status
};

const std::vector<Command>& commands();

}  // namespace cglab
