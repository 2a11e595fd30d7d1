// See memory_budget.h.
#include "core/memory_budget.h"

#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace cglab {

namespace {

constexpr std::uint64_t kGiB = std::uint64_t(1) << 30;
constexpr const char* kHowToRaise = "raise it with --max-memory SIZE or CGLAB_MAX_MEMORY";

std::atomic<std::uint64_t> g_budget{0};  // 0: not decided yet

std::uint64_t default_budget() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  const std::uint64_t physical =
      pages > 0 && page > 0 ? memory_product(static_cast<std::uint64_t>(pages), static_cast<std::uint64_t>(page)) : 0;
  return physical > 0 ? std::min(4 * kGiB, physical / 2) : 4 * kGiB;
}

}  // namespace

std::optional<std::uint64_t> parse_memory_size(std::string_view text) {
  std::size_t end = 0;
  while (end < text.size() && (std::isdigit(static_cast<unsigned char>(text[end])) || text[end] == '.')) ++end;
  if (end == 0) return std::nullopt;
  const std::string number(text.substr(0, end));
  char* stop = nullptr;
  const double value = std::strtod(number.c_str(), &stop);
  if (stop != number.c_str() + number.size() || !std::isfinite(value)) return std::nullopt;
  std::string unit(text.substr(end));
  for (char& c : unit) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  double scale = 1;
  if (!unit.empty() && std::string_view("KMGT").find(unit[0]) != std::string_view::npos) {
    scale = std::ldexp(1.0, 10 * (1 + static_cast<int>(std::string_view("KMGT").find(unit[0]))));
    unit.erase(0, 1);
    if (unit == "IB" || unit == "B") unit.clear();
  } else if (unit == "B") {
    unit.clear();
  }
  if (!unit.empty()) return std::nullopt;
  const double bytes = std::floor(value * scale);
  if (!(bytes >= 1) || bytes >= std::ldexp(1.0, 63)) return std::nullopt;
  return static_cast<std::uint64_t>(bytes);
}

std::string format_memory_size(std::uint64_t bytes) {
  static const char* const kUnits[] = {"KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  if (bytes < 1024) return std::to_string(bytes) + " bytes";
  double value = static_cast<double>(bytes) / 1024;
  int unit = 0;
  while (value >= 1024 && unit < 5) value /= 1024, ++unit;
  char text[32];
  std::snprintf(text, sizeof text, value < 10 ? "%.1f %s" : "%.0f %s", value, kUnits[unit]);
  return text;
}

std::uint64_t memory_budget() {
  if (const std::uint64_t set = g_budget.load()) return set;
  std::uint64_t budget = default_budget();
  if (const char* env = std::getenv("CGLAB_MAX_MEMORY"); env && *env) {
    const auto parsed = parse_memory_size(env);
    if (!parsed)
      throw MemoryBudgetError("CGLAB_MAX_MEMORY: expected a size such as 512M or 8G, found " + quote_token(env));
    budget = *parsed;
  }
  g_budget.store(budget);
  return budget;
}

void set_memory_budget(std::uint64_t bytes) { g_budget.store(bytes); }

void set_memory_budget_from_flag(std::string_view text) {
  const auto parsed = parse_memory_size(text);
  if (!parsed) throw MemoryBudgetError("--max-memory: expected a size such as 512M or 8G, found " + quote_token(text));
  set_memory_budget(*parsed);
}

std::uint64_t memory_product(std::uint64_t a, std::uint64_t b) {
  if (a != 0 && b > std::numeric_limits<std::uint64_t>::max() / a) return std::numeric_limits<std::uint64_t>::max();
  return a * b;
}

void check_memory(std::uint64_t estimate, const std::string& what) {
  const std::uint64_t budget = memory_budget();
  if (estimate <= budget) return;
  throw MemoryBudgetError(what + " needs about " + format_memory_size(estimate) + ", over the memory budget of " +
                          format_memory_size(budget) + " (" + kHowToRaise + ")");
}

std::uint64_t memory_budget_count(std::uint64_t bytes_each, std::uint64_t fixed) {
  const std::uint64_t budget = memory_budget();
  return budget > fixed ? (budget - fixed) / std::max<std::uint64_t>(1, bytes_each) : 0;
}

}  // namespace cglab
