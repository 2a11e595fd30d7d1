// Test helper for the SPD generators: reads NFF text into its statements (a second, minimal reader
// written for the tests, independent of raytrace/nff_parser, which triangulates polygons away) so
// tests can count `l f s p pp c` and look at every surface, sphere, cone, polygon and patch.
#pragma once

#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/math/vec.h"
#include "spd/generators.h"

namespace cglab::testing {

struct NffSphere {
  Vec3d center;
  double radius;
};
struct NffCone {
  Vec3d base;
  double base_radius;
  Vec3d apex;
  double apex_radius;
};

struct NffPolygon {
  std::vector<Vec3d> vertices, normals;  // normals only for pp
  int surface = -1;                      // index into NffStatements::surfaces (the last f before it)
};

struct NffStatements {
  std::map<std::string, int> counts;          // "l" → 3, "s" → 7381, …
  std::string view;                           // the "v" line and the six lines after it, verbatim
  std::vector<std::vector<double>> surfaces;  // each f line's numbers
  std::vector<NffSphere> spheres;
  std::vector<NffCone> cones;
  std::vector<NffPolygon> polygons, patches;  // p, pp
  int count(const std::string& keyword) const {
    const auto it = counts.find(keyword);
    return it == counts.end() ? 0 : it->second;
  }
};

inline NffStatements read_statements(const std::string& text) {
  NffStatements r;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword.empty()) continue;
    ++r.counts[keyword];
    if (keyword == "v") {
      r.view = line + "\n";
      for (int k = 0; k < 6 && std::getline(in, line); ++k) r.view += line + "\n";
    } else if (keyword == "s") {
      NffSphere s{};
      words >> s.center.x >> s.center.y >> s.center.z >> s.radius;
      r.spheres.push_back(s);
    } else if (keyword == "c") {
      NffCone c{};
      words >> c.base.x >> c.base.y >> c.base.z >> c.base_radius >> c.apex.x >> c.apex.y >> c.apex.z >> c.apex_radius;
      r.cones.push_back(c);
    } else if (keyword == "f") {
      std::vector<double> values;
      for (double v; words >> v;) values.push_back(v);
      r.surfaces.push_back(values);
    } else if (keyword == "p" || keyword == "pp") {
      int n = 0;
      words >> n;
      NffPolygon polygon;
      polygon.surface = static_cast<int>(r.surfaces.size()) - 1;
      for (int k = 0; k < n && std::getline(in, line); ++k) {
        std::istringstream v(line);
        Vec3d p, normal;
        v >> p.x >> p.y >> p.z;
        polygon.vertices.push_back(p);
        if (keyword == "pp") {
          v >> normal.x >> normal.y >> normal.z;
          polygon.normals.push_back(normal);
        }
      }
      (keyword == "p" ? r.polygons : r.patches).push_back(polygon);
    }
  }
  return r;
}

// The scene as `cglab spd NAME --size N` writes it, generated in memory.
inline std::string generate_spd(std::string_view name, int size) {
  std::ostringstream text;
  spd::NffWriter writer(text);
  spd::find_generator(name)->write(writer, size);
  return text.str();
}

}  // namespace cglab::testing
