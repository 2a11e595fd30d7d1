// `cglab bench WORKLOAD`: fixed, documented workloads that print throughput. Each workload is one
// function (in bench/bench_<workload>.cpp) listed in bench/bench_command.cpp.
#pragma once

#include <string>
#include <vector>

namespace cglab {

struct BenchResult {
  std::string name;  // "large-triangles", "peer-llvmpipe-large-triangles"
  int threads = 1;
  double value = 0;
  std::string unit;        // "pixels/s"
  std::string note;        // free text for the human-readable table (ratio to a peer, …)
  long long objects = -1;  // the scene's object count, for rows over scene sizes (JSON "objects"); −1: none
};

struct BenchOptions {
  int threads = 0;     // --threads N; 0 = the workload's default (usually: 1 and all cores)
  bool quick = false;  // --quick: a smaller workload for tests (documented per workload)
  std::string only;    // --only SUBSTRING: just the rows whose name contains it ("": all)
  // Whether the row `name` is wanted; a workload skips the work of rows nobody asked for.
  bool wants(const std::string& name) const { return only.empty() || name.find(only) != std::string::npos; }
};

using BenchFunction = std::vector<BenchResult> (*)(const BenchOptions& options);

}  // namespace cglab
