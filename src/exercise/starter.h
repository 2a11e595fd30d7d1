// `cglab exercise init LAB DIR` (docs/exercises.md): the starter project a student begins from —
// CMakeLists.txt building one shared library against the installed SDK (find_package(cglab)),
// one C source with every function of the lab's table as a stub that returns "not implemented"
// under the spec's task text, and a README (build, run, grade). It holds no algorithm.
#pragma once

#include <string>

#include "exercise/exercise_catalog.h"

namespace cglab::exercise {

struct StarterFile {
  std::string name;  // relative to the project folder
  std::string contents;
};

// The starter's files for one lab.
std::vector<StarterFile> starter_files(Lab lab);
// Writes them into `folder`, creating it; throws cglab::Error if it exists and is not empty.
void write_starter(Lab lab, const std::string& folder);

}  // namespace cglab::exercise
