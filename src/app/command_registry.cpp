// The list of subcommands (one file each in commands/).
#include "app/commands.h"

namespace cglab {

int run_launch_command(std::span<const std::string> args);
int run_gui_command(std::span<const std::string> args);
int run_shot_command(std::span<const std::string> args);
int run_bench_launcher(std::span<const std::string> args);
int run_flight_command(std::span<const std::string> args);
int run_raytrace_command(std::span<const std::string> args);
int run_rotations_command(std::span<const std::string> args);
int run_curve_command(std::span<const std::string> args);
int run_particles_command(std::span<const std::string> args);
int run_raster_command(std::span<const std::string> args);
int run_homework_command(std::span<const std::string> args);
int run_spd_command(std::span<const std::string> args);
int run_paths_command(std::span<const std::string> args);
int run_labs_command(std::span<const std::string> args);
int run_exercise_command(std::span<const std::string> args);
int run_grade_command(std::span<const std::string> args);

const std::vector<Command>& commands() {
  static const std::vector<Command> list = {
      {"launch", "open the launcher window (the default with no arguments)", run_launch_command},
      {"gui", "open one lab in a window: cglab gui LAB", run_gui_command},
      {"shot", "render a lab headlessly to PNG: cglab shot LAB -o OUT.png", run_shot_command},
      {"raytrace", "ray trace a scene file or NFF scene: cglab raytrace render SCENE -o OUT.png", run_raytrace_command},
      {"flight", "Lab 3 read-back: cglab flight dump --input \"heli0.yaw+ camera.follow\"", run_flight_command},
      {"bench", "run a fixed benchmark workload: cglab bench raster|raytrace|particles (runs cglab-bench)",
       run_bench_launcher},
      {"rotations", "Lab 2 read-back: cglab rotations dump --input \"+X +Y -Z\"", run_rotations_command},
      {"curve", "sample a closed Bezier curve: cglab curve sample FILE --steps K", run_curve_command},
      {"raster", "scan-convert triangles to PNG: cglab raster render --size WxH --tri ... -o OUT.png",
       run_raster_command},
      {"particles", "run the particle simulation: cglab particles run [--config FILE] ...", run_particles_command},
      {"spd", "write a Standard Procedural Databases scene in NFF: cglab spd NAME [--size N] [-o FILE.nff]",
       run_spd_command},
      {"homework", "the written homework's worked answers: cglab homework [--json]", run_homework_command},
      {"paths", "where cglab finds its assets and scenes: cglab paths [--json]", run_paths_command},
      {"labs", "list the labs (name, title, one line): cglab labs [--json]", run_labs_command},
      {"exercise", "write a lab's starter project for students: cglab exercise init LAB DIR", run_exercise_command},
      {"grade", "grade a student's library: cglab grade LAB --student LIB.so [--json results.json]", run_grade_command},
  };
  return list;
}

}  // namespace cglab
