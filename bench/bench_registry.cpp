// cglab-bench's one subcommand: the benchmarks are their own program, so that the shipped cglab
// links neither Embree nor any other peer. It shares cglab's main (src/app/main.cpp) and argument
// parser; `cglab bench ARGS` runs `cglab-bench bench ARGS` (src/app/commands/benchmark_launcher.cpp).
#include "app/commands.h"

namespace cglab {

int run_bench_command(std::span<const std::string> args);

const std::vector<Command>& commands() {
  static const std::vector<Command> list = {
      {"bench", "run a fixed benchmark workload: cglab-bench bench raster|raytrace|particles|flight",
       run_bench_command},
  };
  return list;
}

}  // namespace cglab
