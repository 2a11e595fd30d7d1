// Test helper: the names of the registered labs, in launcher order, as the built `cglab labs`
// prints them — so a test that goes through every lab follows the registry (app/lab_registry.cpp)
// without a list of its own.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "support/run_command.h"

namespace cglab::testing {

inline std::vector<std::string> registered_labs(const std::string& scratch) {
  const CommandResult r = run_cglab("labs", scratch);
  std::vector<std::string> names;
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);)
    if (!line.empty()) names.push_back(line.substr(0, line.find('\t')));
  return names;
}

}  // namespace cglab::testing
