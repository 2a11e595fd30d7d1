// `cglab bench ARGS`: runs the sibling program cglab-bench (bench/bench_registry.cpp) as
// `cglab-bench bench ARGS`, in this process's place, so its output and exit status are the
// command's. The benchmarks link their peers (Embree, llvmpipe's GL); cglab does not.
#include <cstdio>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#if defined(__unix__)
#include <unistd.h>
#endif

#include "core/error.h"

namespace cglab {

int run_bench_launcher(std::span<const std::string> args) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  const fs::path bench = (ec ? fs::path("cglab") : self).parent_path() / "cglab-bench";
  if (ec || !fs::exists(bench))
    throw Error("bench: the benchmarks are a separate program, and " + bench.string() +
                " is missing (build it: cmake --build --preset release --target cglab-bench)");
#if defined(__unix__)
  std::vector<std::string> words = {bench.string(), "bench"};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  std::fflush(stdout);
  std::fflush(stderr);
  execv(argv[0], argv.data());
  throw Error("bench: cannot run " + bench.string());
#else
  throw Error("bench: running cglab-bench is supported on Unix only");
#endif
}

}  // namespace cglab
