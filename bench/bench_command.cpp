// `cglab bench raster|raytrace|particles [--json] [--threads N] [--quick]` (docs/reference.md).
#include <cstdio>
#include <thread>

#include "app/args.h"
#include "bench/bench.h"
#include "core/json.h"

namespace cglab {

std::vector<BenchResult> bench_raster(const BenchOptions& options);
std::vector<BenchResult> bench_raytrace(const BenchOptions& options);

std::vector<BenchResult> bench_particles(const BenchOptions& options);
std::vector<BenchResult> bench_flight(const BenchOptions& options);

namespace {

struct Workload {
  const char* name;
  const char* description;
  BenchFunction run;
};

// One line per workload, defined in bench/bench_<name>.cpp.
const std::vector<Workload>& workloads() {
  static const std::vector<Workload> list = {
      {"flight", "Lab 3 frame at 1280x720 on the GL driver: lighting, textures, stencil shadows (frames/s)",
       bench_flight},
      {"raster", "Assignment 1 scan conversion, 1000 large and 1M small triangles, vs llvmpipe on one thread",
       bench_raster},
      {"particles", "1M-particle update (4 obstacles) vs STREAM triad bandwidth", bench_particles},
      {"raytrace",
       "primary rays on 10k random spheres (1 thread, all threads), Embree 3 peer, 1k vs 1M spheres; SPD balls sizes "
       "2-5 (rays/s vs objects)",
       bench_raytrace},
  };
  return list;
}

}  // namespace

int run_bench_command(std::span<const std::string> args) {
  std::string names;
  for (const auto& w : workloads()) names += (names.empty() ? "" : "|") + std::string(w.name);
  ArgParser parser("bench",
                   "bench " + (names.empty() ? std::string("WORKLOAD") : names) +
                       " [--json] [--threads N] [--quick] [--only SUBSTRING]",
                   "Run a fixed, documented workload and print its throughput (README, 'Benchmarks').");
  parser.positional("WORKLOAD", "which workload to run")
      .flag("--json", "print {\"results\": [...]} instead of a table")
      .option("--threads", "N", "worker threads for the multi-threaded rows (default: all cores)")
      .flag("--quick", "a small version of the workload (for tests; numbers are not comparable)")
      .option("--only", "SUBSTRING", "just the rows whose name contains SUBSTRING (and their peers' rows)");
  if (!parser.parse(args)) return 0;
  const std::string name = *parser.positional_value("WORKLOAD");
  const Workload* workload = nullptr;
  for (const auto& w : workloads())
    if (name == w.name) workload = &w;
  if (!workload)
    parser.fail("unknown workload " + quote_token(name) + " (workloads: " + (names.empty() ? "none yet" : names) + ")");
  BenchOptions options;
  options.threads = parser.get_int("--threads", 0, 1, 1024);
  options.quick = parser.has("--quick");
  if (parser.has("--only")) options.only = parser.get("--only");
  auto results = workload->run(options);
  // Workloads skip the rows they can; the rest are dropped here (a peer's row goes with its own).
  std::erase_if(results, [&](const BenchResult& r) {
    return !options.wants(r.name.starts_with("peer-") ? r.name.substr(r.name.find('-', 5) + 1) : r.name);
  });
  if (parser.has("--json")) {
    JsonWriter json;
    json.begin_object().key("results").begin_array();
    for (const auto& r : results) {
      json.begin_object()
          .key("name")
          .value(r.name)
          .key("threads")
          .value(r.threads)
          .key("value")
          .value(r.value)
          .key("unit")
          .value(r.unit);
      if (r.objects >= 0) json.key("objects").value(r.objects);
      json.end_object();
    }
    json.end_array().end_object();
    std::printf("%s\n", json.str().c_str());
  } else {
    std::printf("%-40s %7s %16s  %s\n", "workload", "threads", "value", "unit");
    for (const auto& r : results)
      std::printf("%-40s %7d %16.6g  %s%s%s\n", r.name.c_str(), r.threads, r.value, r.unit.c_str(),
                  r.note.empty() ? "" : "   ", r.note.c_str());
  }
  return 0;
}

}  // namespace cglab
