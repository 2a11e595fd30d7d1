// See state_csv.h.
#include "particles/state_csv.h"

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <unordered_set>

#include "core/memory_budget.h"
#include "core/text_input.h"
#include "particles/particle_parameters.h"

namespace cglab::particles {

namespace {

// An id in the reader's duplicate check: the hash node and its bucket.
constexpr std::uint64_t kIdSetBytes = 48;

ParticleState read_state(TextInput& in, long long max_count) {
  ParticleState s;
  const auto header = in.next(',');
  if (!header) in.fail(1, std::string("missing header line '") + kStateCsvHeader + "'");
  {
    std::string joined;
    for (const auto& t : header->tokens) (joined += joined.empty() ? "" : ",") += t;
    if (joined != kStateCsvHeader)
      in.fail(header->number,
              std::string("expected the header '") + kStateCsvHeader + "', found " + quote_token(header->text));
  }
  std::unordered_set<std::int64_t> ids;
  std::size_t next_budget_check = std::size_t(1) << 16;
  while (auto line = in.next(',')) {
    if (s.id.size() >= static_cast<std::size_t>(max_count))
      in.fail(line->number, "more than " + std::to_string(max_count) + " particles (the count limit)");
    if (s.id.size() == next_budget_check) {
      // The arrays double as they grow: what the next doubling, the id set and the run need.
      check_memory(memory_product(2 * s.id.size(), kParticleBytes + kIdSetBytes + kParticleCsvBytes),
                   "a state of more than " + std::to_string(s.id.size()) + " particles (" + in.name() + ")");
      next_budget_check *= 2;
    }
    if (line->tokens.size() != 9)
      in.fail(line->number, "expected 9 comma-separated fields (" + std::string(kStateCsvHeader) + "), found " +
                                std::to_string(line->tokens.size()));
    const std::int64_t id = in.integer(*line, 0, "an integer id", std::numeric_limits<long long>::min(),
                                       std::numeric_limits<long long>::max());
    if (!ids.insert(id).second) in.fail(line->number, "particle id " + std::to_string(id) + " appears twice");
    const double px = in.number(*line, 1, "px"), py = in.number(*line, 2, "py"), pz = in.number(*line, 3, "pz");
    const double vx = in.number(*line, 4, "vx"), vy = in.number(*line, 5, "vy"), vz = in.number(*line, 6, "vz");
    const double mass = in.number(*line, 7, "mass");
    if (!(mass > 0)) in.fail(line->number, "mass must be > 0, found " + quote_token(line->tokens[7]));
    const auto life = in.integer(*line, 8, "life", 1, std::numeric_limits<std::int32_t>::max());
    s.id.push_back(id);
    s.px.push_back(px), s.py.push_back(py), s.pz.push_back(pz);
    s.vx.push_back(vx), s.vy.push_back(vy), s.vz.push_back(vz);
    s.mass.push_back(mass);
    s.life.push_back(static_cast<std::int32_t>(life));
  }
  return s;
}

// %.17g, as std::to_chars in general format with precision 17 is specified to produce.
void append_number(std::string& out, double v) {
  char buffer[40];
#ifdef __EMSCRIPTEN__
  // Emscripten 3.1.6's libc++ has no floating-point std::to_chars (the browser build).
  const int n = std::snprintf(buffer, sizeof buffer, "%.17g", v);
  out.append(buffer, static_cast<std::size_t>(n));
#else
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, 17);
  out.append(buffer, r.ptr);
#endif
}

// A line is nine numbers: a kilobyte is generous (%.17g takes at most 24 bytes a number), and ten
// fields are enough to say "expected 9".
TextLimits state_csv_limits() {
  return {.max_bytes = std::size_t(4) << 30, .max_line_bytes = 4096, .max_tokens = 10, .comment = '#'};
}

}  // namespace

ParticleState read_state_csv(const std::string& path, long long max_count) {
  TextInput in = TextInput::open(path, state_csv_limits());
  return read_state(in, max_count);
}

ParticleState parse_state_csv(const std::string& name, const std::string& text, long long max_count) {
  TextInput in = TextInput::from_string(name, text, state_csv_limits());
  return read_state(in, max_count);
}

std::string format_state_csv(const ParticleState& s) {
  std::string out = std::string(kStateCsvHeader) + "\n";
  out.reserve(out.size() + s.size() * 160);
  for (std::size_t i = 0; i < s.size(); ++i) {
    out += std::to_string(s.id[i]);
    for (const double v : {s.px[i], s.py[i], s.pz[i], s.vx[i], s.vy[i], s.vz[i], s.mass[i]}) {
      out += ',';
      append_number(out, v);
    }
    out += ',';
    out += std::to_string(s.life[i]);
    out += '\n';
  }
  return out;
}

}  // namespace cglab::particles
