// NFF reader (see nff_parser.h). Polygons are triangulated (polygon_triangulation.h); every triangle of one
// polygon keeps the polygon's object id.
#include "raytrace/nff_parser.h"

#include <algorithm>
#include <cmath>

#include "core/image.h"
#include "raytrace/polygon_triangulation.h"
#include "raytrace/scene_parser.h"

namespace cglab::raytrace {

namespace {

class NffReader {
 public:
  // NFF is a stream of entities whose fields may share a line or spread over several (the SPD
  // generators write `c` and `p` both ways), so the reader walks tokens, keeping each one's line.
  // It streams: only the current line is held, and its tokens are found as they are taken.
  explicit NffReader(TextInput& input) : in_(input) { scene_.source = input.name(); }

  Scene read() {
    while (fetch()) entity();
    if (!have_view_) in_.fail(last_line(), "missing 'v' (viewpoint) entity");
    finish_lights();
    return std::move(scene_);
  }

 private:
  // A token is valid until the next take() or at_number(), which may read the next line.
  struct Token {
    std::string_view text;
    int line;
  };
  int last_line() const { return last_line_ == 0 ? 1 : last_line_; }
  // Moves to the next token, reading lines as needed; false at end of file.
  bool fetch() {
    for (;;) {
      if (line_) {
        const std::string_view rest = line_->text;
        while (column_ < rest.size() && is_blank(rest[column_])) ++column_;
        if (column_ < rest.size()) return true;
      }
      line_ = in_.next_text();
      column_ = 0;
      if (!line_) return false;
      last_line_ = line_->number;
    }
  }
  static bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }
  std::string_view peek() const {
    const std::string_view rest = line_->text;
    std::size_t end = column_;
    while (end < rest.size() && !is_blank(rest[end])) ++end;
    return rest.substr(column_, end - column_);
  }
  bool at_number() { return fetch() && parse_double(peek()).has_value(); }
  Token take(const char* what) {
    if (!fetch()) in_.fail(last_line(), std::string("unexpected end of file: expected ") + what);
    const Token t{peek(), line_->number};
    column_ += t.text.size();
    return t;
  }
  double number(const char* what) {
    const Token t = take(what);
    const auto v = parse_double(t.text);
    if (!v) in_.fail(t.line, std::string("expected ") + what + " (a finite number), found " + quote_token(t.text));
    return *v;
  }
  Vec3d vec(const char* what) {
    const double x = number(what), y = number(what);
    return {x, y, number(what)};
  }
  int current_line() { return fetch() ? line_->number : last_line(); }
  std::uint32_t material(int line) {
    if (scene_.materials.empty()) in_.fail(line, "object before any 'f' (fill color) entity");
    return static_cast<std::uint32_t>(scene_.materials.size() - 1);
  }

  void entity() {
    const Token t = take("an entity");
    const std::string_view key = t.text;  // compared before anything else is taken
    const int line = t.line;
    if (key == "v") return view(line);
    if (key == "b") {
      scene_.background = vec("background color");
      return;
    }
    if (key == "l") {
      Light l{vec("light position"), Vec3d(1.0)};
      if (at_number()) l.intensity = vec("light color");
      scene_.lights.push_back(l);
      return;
    }
    if (key == "f") return fill(line);
    if (key == "s") {
      const Vec3d c = vec("sphere center");
      const int radius_line = current_line();
      const double r = number("sphere radius");
      if (r == 0) in_.fail(radius_line, "sphere radius must not be zero");
      scene_.spheres.push_back({c, std::abs(r), ++scene_.object_count, material(line)});
      return;
    }
    if (key == "c") return cone(line);
    if (key == "p" || key == "pp") return polygon(line, key == "pp");
    in_.fail(line, "unknown NFF entity " + quote_token(key) + " (expected v, b, l, f, c, s, p or pp)");
  }

  void view(int line) {
    if (have_view_) in_.fail(line, "second 'v' (viewpoint) entity");
    Camera& c = scene_.camera;
    double angle = 0;
    for (const char* name : {"from", "at", "up", "angle", "hither", "resolution"}) {
      const Token t = take(name);
      const int l = t.line;
      if (t.text != name)
        in_.fail(l, std::string("expected '") + name + "' in the viewpoint entity, found " + quote_token(t.text));
      const std::string key = name;
      if (key == "from" || key == "at" || key == "up") {
        (key == "from" ? c.eye : key == "at" ? c.center : c.up) = vec(name);
        if (key == "up") validate_lookat(in_, l, c.eye, c.center, c.up);
      } else if (key == "angle") {
        angle = number("angle");
        if (!(angle > 0 && angle < 180)) in_.fail(l, "angle must be between 0 and 180 degrees");
      } else if (key == "hither") {
        number("hither");  // rays start at the eye; hither only matters to z-buffers
      } else {
        const double w = number("x resolution"), h = number("y resolution");
        if (w != std::floor(w) || h != std::floor(h) || w < 2 || h < 2 || w > kMaxImageSide || h > kMaxImageSide)
          in_.fail(l, "resolution must be two integers from 2 to " + std::to_string(kMaxImageSide));
        c.width = static_cast<int>(w);
        c.height = static_cast<int>(h);
      }
    }
    c.near = 1;
    c.top = std::tan(radians(angle) / 2);
    c.bottom = -c.top;
    c.right = c.top * (c.width - 1) / (c.height - 1);
    c.left = -c.right;
    have_view_ = true;
  }

  void fill(int line) {
    const Vec3d rgb = vec("fill color");
    const double kd = number("Kd"), ks = number("Ks"), shine = number("Shine");
    const double t = number("T"), ior = number("index of refraction");
    if (rgb.x < 0 || rgb.y < 0 || rgb.z < 0 || kd < 0 || ks < 0 || t < 0)
      in_.fail(line, "colors and coefficients must not be negative");
    if (shine < 0) in_.fail(line, "Shine must not be negative");
    if (t > 0 && !(ior > 0)) in_.fail(line, "index of refraction must be > 0 for a transmitter");
    Material m;
    m.name = "f@" + std::to_string(line);
    m.ka = rgb * kd;  // ambient reflectance follows the diffuse one (a glass with Kd 0.1 stays clear)
    m.kd = rgb * kd;
    m.ks = Vec3d(ks);
    m.shininess = shine;
    m.reflect = ks;
    m.transmit = t;
    m.ior = ior > 0 ? ior : 1;
    scene_.materials.push_back(m);
  }

  void cone(int line) {
    const Vec3d base = vec("cone base point");
    const double rb = number("cone base radius");
    const Vec3d apex = vec("cone apex point");
    const double ra = number("cone apex radius");
    Cone c{base, std::abs(rb), apex, std::abs(ra), 0, 0};
    if (!(length_squared(c.apex - c.base) > 0)) in_.fail(line, "cone base and apex must not coincide");
    if (c.base_radius == 0 && c.apex_radius == 0) in_.fail(line, "cone radii must not both be zero");
    c.object = ++scene_.object_count;
    c.material = material(line);
    scene_.cones.push_back(c);
  }

  void polygon(int line, bool patch) {
    const Token t = take("vertex count");
    const auto count = parse_integer(t.text, 3, 1000000);
    if (!count)
      in_.fail(t.line, "expected a vertex count (an integer from 3 to 1000000), found " + quote_token(t.text));
    const auto n = static_cast<std::size_t>(*count);
    // Grown as the vertices are read, not sized from the count: a file claiming a million vertices
    // and holding three costs what it holds before its error is reported.
    std::vector<Vec3d> v, nv;
    v.reserve(std::min<std::size_t>(n, 4096));
    for (std::size_t i = 0; i < n; ++i) {
      v.push_back(vec("vertex coordinate"));
      if (patch) {
        const int l = current_line();
        nv.push_back(normalize(vec("vertex normal")));
        if (!(length_squared(nv.back()) > 0)) in_.fail(l, "vertex normal must not be zero");
      } else {
        nv.emplace_back();
      }
    }
    const std::uint32_t object = ++scene_.object_count, mat = material(line);
    std::vector<std::array<int, 3>> triangles;
    try {
      triangles = triangulate_polygon(v);
    } catch (const InputError&) {
      throw;
    } catch (const Error& e) {
      in_.fail(line, e.what());
    }
    if (triangles.empty())
      scene_.warnings.push_back(in_.name() + ":" + std::to_string(line) +
                                ": degenerate polygon (zero area) is never hit");
    for (const auto& tri_index : triangles) {
      Triangle tri{};
      for (std::size_t k = 0; k < 3; ++k) {
        tri.v[k] = v[static_cast<std::size_t>(tri_index[k])];
        tri.n[k] = nv[static_cast<std::size_t>(tri_index[k])];
      }
      tri.smooth = patch;
      tri.object = object;
      tri.material = mat;
      scene_.triangles.push_back(tri);
    }
  }

  void finish_lights() {
    if (scene_.lights.empty()) return;
    const double n = static_cast<double>(scene_.lights.size());
    const double level = std::sqrt(n) / (2 * n);
    for (auto& l : scene_.lights) l.intensity = l.intensity * level;
    scene_.ambient = Vec3d(level);
  }

  TextInput& in_;
  Scene scene_;
  const InputLine* line_ = nullptr;  // the line being read, nullptr before the first
  std::size_t column_ = 0;           // where its next token starts
  int last_line_ = 0;
  bool have_view_ = false;
};

}  // namespace

Scene parse_nff(TextInput& input) { return NffReader(input).read(); }

namespace {

TextLimits nff_limits() {
  TextLimits limits;
  limits.max_bytes = std::size_t(512) << 20;
  // An entity may sit on one line (a polygon of 10^6 vertices takes some 50 MB); the reader never
  // splits a line into a token list, so a long line costs only its own bytes.
  limits.max_line_bytes = std::size_t(64) << 20;
  return limits;
}

}  // namespace

Scene read_nff_file(const std::string& path) {
  TextInput input = TextInput::open(path, nff_limits());
  return parse_nff(input);
}

Scene parse_nff_text(const std::string& name, std::string text) {
  TextInput input = TextInput::from_string(name, std::move(text), nff_limits());
  return parse_nff(input);
}

}  // namespace cglab::raytrace
