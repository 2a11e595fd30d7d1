// The exercises of each lab (include/cglab/exercise.h): for every function of a lab's table, in
// the table's order, its name, its C parameters and the spec's task text. The starter project
// (starter.h) is written from this list and the child process (runner_main.cpp) and the grader
// number the functions by it, so the three cannot disagree on which function is which.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cglab::exercise {

enum class Lab { raster, rotations, flight, raytrace, particles };

struct ExerciseFunction {
  const char* name;        // the table's field: "scan_convert_triangle"
  const char* parameters;  // C parameter list: "cglab_frame_buffer* frame, const cglab_vertex vertices[3]"
  const char* task;        // what to write, from the spec (the stub's comment)
};

const std::vector<Lab>& all_labs();
const char* lab_name(Lab lab);        // "raster"
const char* lab_assignment(Lab lab);  // "Assignment 1: scan conversion"
std::optional<Lab> parse_lab(std::string_view name);
// "raster rotations flight raytrace particles"
std::string lab_names();

const std::vector<ExerciseFunction>& exercise_functions(Lab lab);
// The function's index in its lab's table; throws cglab::Error for an unknown name.
int function_index(Lab lab, std::string_view name);

}  // namespace cglab::exercise
