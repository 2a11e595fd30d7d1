// Scene-file reader (see scene_parser.h). The grammar is docs/reference.md's; checks are strict because
// a grader edits these files by hand and a silent misreading is worse than a refusal.
#include "raytrace/scene_parser.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/image.h"
#include "raytrace/nff_parser.h"

namespace cglab::raytrace {

namespace {

class SceneReader {
 public:
  explicit SceneReader(TextInput& input) : in_(input) { scene_.source = input.name(); }

  Scene read() {
    int last_line = 0;
    while (auto line = in_.next()) {
      last_line = line->number;
      statement(*line);
    }
    if (image_line_ == 0) in_.fail(std::max(last_line, 1), "missing required 'image W H' statement");
    if (frustum_line_ == 0) in_.fail(std::max(last_line, 1), "missing required 'frustum L R B T N' statement");
    return std::move(scene_);
  }

 private:
  // A statement allowed once: `seen` is the line it was first given on (0: not yet).
  void once(const InputLine& line, const char* keyword, int& seen) {
    if (seen != 0)
      in_.fail(line.number, std::string("second '") + keyword + "' statement (" + keyword + " was given on line " +
                                std::to_string(seen) + ")");
    seen = line.number;
  }

  void expect_count(const InputLine& line, std::size_t numbers, const char* form) {
    if (line.tokens.size() != numbers + 1)
      in_.fail(line.number, quote_token(line.tokens[0]) + " takes " + std::to_string(numbers) + " values (" + form +
                                "), found " + std::to_string(line.tokens.size() - 1));
  }
  double num(const InputLine& line, std::size_t index, const char* what) { return in_.number(line, index, what); }
  Vec3d vec(const InputLine& line, std::size_t index, const char* what) {
    return {num(line, index, what), num(line, index + 1, what), num(line, index + 2, what)};
  }
  Vec3d color(const InputLine& line, std::size_t index, const char* what) {
    const Vec3d c = vec(line, index, what);
    if (c.x < 0 || c.y < 0 || c.z < 0) in_.fail(line.number, std::string(what) + " must not be negative");
    return c;
  }
  std::uint32_t material(const InputLine& line, std::size_t index) {
    const auto it = material_index_.find(line.tokens[index]);
    if (it == material_index_.end())
      in_.fail(line.number,
               "undefined material " + quote_token(line.tokens[index]) + " (define it with 'material' first)");
    return it->second;
  }
  std::uint32_t next_object(const InputLine& line) {
    if (scene_.object_count == UINT32_MAX - 1) in_.fail(line.number, "too many objects");
    return ++scene_.object_count;
  }

  void statement(const InputLine& line) {
    const std::string_view key = line.tokens[0];
    if (key == "image") return image(line);
    if (key == "frustum") return frustum(line);
    if (key == "lookat") return lookat(line);
    if (key == "background") {
      expect_count(line, 3, "R G B");
      scene_.background = color(line, 1, "background color");
      return;
    }
    if (key == "ambient") {
      expect_count(line, 3, "R G B");
      scene_.ambient = color(line, 1, "ambient intensity");
      return;
    }
    if (key == "light") {
      expect_count(line, 6, "X Y Z R G B");
      scene_.lights.push_back({vec(line, 1, "light position"), color(line, 4, "light intensity")});
      return;
    }
    if (key == "material") return material_statement(line);
    if (key == "sphere") {
      expect_count(line, 5, "CX CY CZ RADIUS MATERIAL");
      const Vec3d c = vec(line, 1, "sphere center");
      const double r = num(line, 4, "sphere radius");
      if (!(r > 0)) in_.fail(line.number, "sphere radius must be > 0");
      scene_.spheres.push_back({c, r, next_object(line), material(line, 5)});
      return;
    }
    if (key == "plane") {
      expect_count(line, 5, "NX NY NZ D MATERIAL");
      const Vec3d n = vec(line, 1, "plane normal");
      const double d = num(line, 4, "plane offset D");
      const double len = length(n);
      if (!(len > 0) || !std::isfinite(len)) in_.fail(line.number, "plane normal must not be zero");
      // n and D are scaled together; a tiny normal can push D/|n| past the largest double.
      if (!std::isfinite(d / len)) in_.fail(line.number, "plane offset D divided by |n| is not a finite number");
      scene_.planes.push_back({n / len, d / len, next_object(line), material(line, 5)});
      return;
    }
    if (key == "triangle") {
      expect_count(line, 10, "X0 Y0 Z0 X1 Y1 Z1 X2 Y2 Z2 MATERIAL");
      Triangle t{};
      for (int k = 0; k < 3; ++k) t.v[k] = vec(line, 1 + 3 * k, "triangle vertex coordinate");
      t.object = next_object(line);
      t.material = material(line, 10);
      const Vec3d n = cross(t.v[1] - t.v[0], t.v[2] - t.v[0]);
      if (!(length_squared(n) > 0))
        scene_.warnings.push_back(in_.name() + ":" + std::to_string(line.number) +
                                  ": degenerate triangle (zero area) is never hit");
      scene_.triangles.push_back(t);
      return;
    }
    in_.fail(line.number,
             "unknown keyword " + quote_token(key) +
                 " (expected image, frustum, lookat, background, ambient, light, material, sphere, plane or triangle)");
  }

  void image(const InputLine& line) {
    once(line, "image", image_line_);
    expect_count(line, 2, "W H");
    scene_.camera.width = static_cast<int>(in_.integer(line, 1, "image width W", 2, kMaxImageSide));
    scene_.camera.height = static_cast<int>(in_.integer(line, 2, "image height H", 2, kMaxImageSide));
  }

  void frustum(const InputLine& line) {
    once(line, "frustum", frustum_line_);
    expect_count(line, 5, "L R B T N");
    Camera& c = scene_.camera;
    c.left = num(line, 1, "frustum L");
    c.right = num(line, 2, "frustum R");
    c.bottom = num(line, 3, "frustum B");
    c.top = num(line, 4, "frustum T");
    c.near = num(line, 5, "frustum N");
    if (!(c.left != c.right)) in_.fail(line.number, "frustum L and R must differ");
    if (!(c.bottom != c.top)) in_.fail(line.number, "frustum B and T must differ");
    if (!(c.near > 0)) in_.fail(line.number, "frustum N (near distance) must be > 0");
  }

  void lookat(const InputLine& line) {
    once(line, "lookat", lookat_line_);
    expect_count(line, 9, "EX EY EZ CX CY CZ UX UY UZ");
    Camera& c = scene_.camera;
    c.eye = vec(line, 1, "lookat eye");
    c.center = vec(line, 4, "lookat center");
    c.up = vec(line, 7, "lookat up");
    validate_lookat(in_, line.number, c.eye, c.center, c.up);
  }

  void material_statement(const InputLine& line) {
    if (line.tokens.size() < 2) in_.fail(line.number, "'material' needs a NAME");
    const std::string name(line.tokens[1]);
    if (const auto it = defined_line_.find(name); it != defined_line_.end())
      in_.fail(line.number, "material " + quote_token(name) + " redefined (first defined on line " +
                                std::to_string(it->second) + ")");
    Material m;
    m.name = name;
    std::map<std::string, bool> seen;
    std::size_t i = 2;
    auto take = [&](std::size_t count, const std::string& k) {
      if (seen[k]) in_.fail(line.number, "material key '" + k + "' given twice");
      seen[k] = true;
      if (i + count >= line.tokens.size())
        in_.fail(line.number,
                 "material key '" + k + "' takes " + std::to_string(count) + " value" + (count > 1 ? "s" : ""));
      for (std::size_t j = 1; j <= count; ++j)
        if (!parse_double(line.tokens[i + j]))
          in_.fail(line.number, "material key '" + k + "' takes " + std::to_string(count) + " number" +
                                    (count > 1 ? "s" : "") + ", found " + quote_token(line.tokens[i + j]));
    };
    while (i < line.tokens.size()) {
      const std::string k(line.tokens[i]);
      if (k == "ka" || k == "kd" || k == "ks") {
        take(3, k);
        const Vec3d c = color(line, i + 1, ("material " + k).c_str());
        (k == "ka" ? m.ka : k == "kd" ? m.kd : m.ks) = c;
        i += 4;
      } else if (k == "shininess") {
        take(1, k);
        m.shininess = num(line, i + 1, "shininess");
        if (m.shininess < 0) in_.fail(line.number, "shininess must not be negative");
        i += 2;
      } else if (k == "reflect") {
        take(1, k);
        m.reflect = num(line, i + 1, "reflect K");
        if (m.reflect < 0) in_.fail(line.number, "reflect K must not be negative");
        i += 2;
      } else if (k == "transmit") {
        take(2, k);
        m.transmit = num(line, i + 1, "transmit K");
        m.ior = num(line, i + 2, "transmit IOR");
        if (m.transmit < 0) in_.fail(line.number, "transmit K must not be negative");
        if (!(m.ior > 0)) in_.fail(line.number, "index of refraction must be > 0");
        i += 3;
      } else {
        in_.fail(line.number,
                 "unknown material key " + quote_token(k) + " (expected ka, kd, ks, shininess, reflect or transmit)");
      }
    }
    defined_line_[name] = line.number;
    material_index_[name] = static_cast<std::uint32_t>(scene_.materials.size());
    scene_.materials.push_back(m);
  }

  TextInput& in_;
  Scene scene_;
  int image_line_ = 0, frustum_line_ = 0, lookat_line_ = 0;  // where each was given; 0: not yet
  std::map<std::string, std::uint32_t, std::less<>> material_index_;
  std::map<std::string, int> defined_line_;
};

bool ends_with(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  return std::equal(suffix.rbegin(), suffix.rend(), s.rbegin(),
                    [](char a, char b) { return std::tolower(a) == std::tolower(b); });
}

}  // namespace

void validate_lookat(const TextInput& input, int line, const Vec3d& eye, const Vec3d& center, const Vec3d& up) {
  const Vec3d f = center - eye;
  if (!(length_squared(f) > 0)) input.fail(line, "eye and center (look-at point) must differ");
  const Vec3d s = cross(normalize(f), normalize(up));
  if (!(length(s) > 1e-12)) input.fail(line, "up vector must be non-zero and not parallel to the viewing direction");
}

Scene parse_scene(TextInput& input) { return SceneReader(input).read(); }

namespace {

TextLimits scene_file_limits(InputFile::Stdin stdin_mode) {
  // The longest statement, a material with every key, has 21 tokens.
  return {.max_bytes = std::size_t(256) << 20,
          .max_line_bytes = std::size_t(1) << 20,
          .max_tokens = 64,
          .stdin_mode = stdin_mode};
}

}  // namespace

Scene read_scene_file(const std::string& path, InputFile::Stdin stdin_mode) {
  TextInput input = TextInput::open(path, scene_file_limits(stdin_mode));
  return parse_scene(input);
}

Scene load_scene(const std::string& path, InputFile::Stdin stdin_mode) {
  return ends_with(path, ".nff") ? read_nff_file(path) : read_scene_file(path, stdin_mode);
}

}  // namespace cglab::raytrace
