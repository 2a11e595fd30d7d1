// The starter project of a lab (starter.h), written from the catalogue of its functions.
#include "exercise/starter.h"

#include <filesystem>

#include "core/error.h"
#include "core/output_file.h"

namespace cglab::exercise {
namespace {

// "const cglab_vertex vertices[3]" -> "vertices".
std::vector<std::string> parameter_names(const std::string& parameters) {
  std::vector<std::string> names;
  std::size_t begin = 0;
  while (begin < parameters.size()) {
    std::size_t end = parameters.find(',', begin);
    if (end == std::string::npos) end = parameters.size();
    std::string p = parameters.substr(begin, end - begin);
    if (const auto bracket = p.find('['); bracket != std::string::npos) p.resize(bracket);
    const auto last = p.find_last_not_of(' ');
    const auto first = p.find_last_of(" *", last);
    names.push_back(p.substr(first + 1, last - first));
    begin = end + 1;
  }
  return names;
}

std::string comment_block(const std::string& text) {
  std::string out = "/* ";
  for (char c : text) out += c == '\n' ? std::string("\n * ") : std::string(1, c);
  return out + " */\n";
}

std::string source(Lab lab) {
  const std::string name = lab_name(lab), table = "cglab_" + name + "_table";
  std::string out = "/* cglab " + name + " exercises: " + lab_assignment(lab) +
                    ".\n"
                    " * Written by `cglab exercise init " +
                    name +
                    "`. Replace each stub's body with your code. A function that still\n"
                    " * returns \"not implemented\" fails its grading cases, and the lab uses cglab's own\n"
                    " * version of it (and says so). Return NULL when your function has done its work.\n"
                    " * The types are in cglab/exercise.h. See README.md to build, run and grade. */\n"
                    "#include <cglab/exercise.h>\n#include <math.h>\n#include <stddef.h>\n\n";
  for (const auto& f : exercise_functions(lab)) {
    out += comment_block(f.task);
    out += "static cglab_status " + std::string(f.name) + "(" + f.parameters + ") {\n";
    for (const auto& parameter : parameter_names(f.parameters)) out += "  (void)" + parameter + ";\n";
    out += "  return \"not implemented\";\n}\n\n";
  }
  out += "static const " + table + " exercises = {\n";
  for (const auto& f : exercise_functions(lab)) out += "    " + std::string(f.name) + ",\n";
  out += "};\n\n";
  out += "CGLAB_EXPORT const " + table + "* cglab_" + name + "_exercises(int abi_version) {\n";
  out += "  return abi_version == CGLAB_EXERCISE_ABI_VERSION ? &exercises : NULL;\n}\n";
  return out;
}

std::string cmake_lists(Lab lab) {
  const std::string name = lab_name(lab);
  return "# cglab " + name + " exercises (" + lab_assignment(lab) +
         "): one shared library for cglab to load.\n"
         "#   cmake -S . -B build -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build\n"
         "# PREFIX: where cglab is installed (or its build folder).\n"
         "cmake_minimum_required(VERSION 3.16)\n"
         "project(" +
         name +
         "_exercise C)\n"
         "find_package(cglab REQUIRED)\n"
         "cglab_add_exercise(" +
         name + "_exercise " + name + "_exercise.c)\n";
}

std::string readme(Lab lab) {
  const std::string name = lab_name(lab), library = "build/lib" + name + "_exercise.so";
  return "# cglab " + name + " exercises — " + lab_assignment(lab) +
         "\n\n"
         "Write the functions of `" +
         name +
         "_exercise.c`; the comment above each is its task. A\n"
         "function that still returns \"not implemented\" fails its grading cases, and the lab runs\n"
         "cglab's own version of it instead (the panel says whose is whose).\n\n"
         "## Build\n\n"
         "```sh\n"
         "cmake -S . -B build -DCMAKE_PREFIX_PATH=PREFIX   # PREFIX: where cglab is installed\n"
         "cmake --build build                              # writes " +
         library +
         "\n"
         "```\n\n"
         "## Run the lab with your functions\n\n"
         "```sh\n"
         "cglab gui " +
         name + " --student " + library +
         "\n"
         "cglab shot " +
         name + " --student " + library +
         " -o mine.png\n"
         "```\n\n"
         "## Grade\n\n"
         "```sh\n"
         "cglab grade " +
         name + " --student " + library +
         "            # one line per case, exit 0 when all pass\n"
         "cglab grade " +
         name + " --student " + library +
         " --seed 7   # other random cases\n"
         "```\n\n"
         "Your code runs in a separate process with a time limit: a crash, an endless loop or a NaN\n"
         "fails that case and the grader goes on.\n";
}

}  // namespace

std::vector<StarterFile> starter_files(Lab lab) {
  const std::string name = lab_name(lab);
  return {{"CMakeLists.txt", cmake_lists(lab)}, {name + "_exercise.c", source(lab)}, {"README.md", readme(lab)}};
}

void write_starter(Lab lab, const std::string& folder) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path path(folder);
  if (fs::exists(path, error)) {
    if (!fs::is_directory(path, error)) throw Error(folder + ": exists and is not a folder");
    if (!fs::is_empty(path, error))
      throw Error(folder + ": exists and is not empty (the starter is written only into a new or empty folder)");
  }
  fs::create_directories(path, error);
  if (error) throw Error(folder + ": cannot create the folder: " + error.message());
  for (const auto& file : starter_files(lab)) write_output_file((path / file.name).string(), file.contents);
}

}  // namespace cglab::exercise
