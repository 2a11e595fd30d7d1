// Worked text and JSON of the homework solution (see homework_report.h).
#include "homework/homework_report.h"

#include <cstdarg>
#include <cstdio>
#include <tuple>

#include "core/json.h"

namespace cglab::homework {

namespace {

// printf into a std::string, for the worked text.
[[gnu::format(printf, 2, 3)]] void say(std::string& out, const char* format, ...) {
  char buffer[1024];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buffer, sizeof buffer, format, args);
  va_end(args);
  out += buffer;
}

// Six significant digits for reading; round-off residue (|x| < 1e-9, e.g. 8.9e-16 where the exact
// answer is 0) prints as 0 so the text shows what the student would write. JSON keeps every digit.
std::string num(double x) {
  if (std::abs(x) < 1e-9) x = 0;
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", x);
  return buffer;
}
// A factor inside a written-out sum or product: negatives in parentheses, "(-6)²" not "-6²".
std::string term(double x) {
  const std::string t = num(x);
  return t[0] == '-' ? "(" + t + ")" : t;
}
std::string vec(const Vec3d& v) { return "(" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + ")"; }
std::string deg(double radians_value) { return num(degrees(radians_value)) + "°"; }

void matrix(std::string& out, const Mat4d& m, const char* indent) {
  for (int r = 0; r < 4; ++r) {
    say(out, "%s[", indent);
    for (int k = 0; k < 4; ++k) say(out, "%10s", num(m(r, k)).c_str());
    say(out, " ]\n");
  }
}

// <before>P0<after> = (x, y, z) for the three points, e.g. P0' or T*R*P0.
void points(std::string& out, const char* before, const char* after, const Points& p) {
  for (int i = 0; i < 3; ++i)
    say(out, "   %sP%d%s = %s\n", before, i, after, vec(p[static_cast<std::size_t>(i)]).c_str());
}

void question1(std::string& out, const Solution& s) {
  const auto& p = s.p;
  say(out, "1) Edge vectors and their lengths\n");
  say(out, "   vA = P1 - P0 = (%s - %s, %s - %s, %s - %s) = %s\n", num(p[1].x).c_str(), num(p[0].x).c_str(),
      num(p[1].y).c_str(), num(p[0].y).c_str(), num(p[1].z).c_str(), num(p[0].z).c_str(), vec(s.vA).c_str());
  say(out, "   |vA| = sqrt(%s² + %s² + %s²) = sqrt(%s) = %s\n", term(s.vA.x).c_str(), term(s.vA.y).c_str(),
      term(s.vA.z).c_str(), num(s.len2_vA).c_str(), num(s.len_vA).c_str());
  say(out, "   vB = P2 - P0 = (%s - %s, %s - %s, %s - %s) = %s\n", num(p[2].x).c_str(), num(p[0].x).c_str(),
      num(p[2].y).c_str(), num(p[0].y).c_str(), num(p[2].z).c_str(), num(p[0].z).c_str(), vec(s.vB).c_str());
  say(out, "   |vB| = sqrt(%s² + %s² + %s²) = sqrt(%s) = %s\n\n", term(s.vB.x).c_str(), term(s.vB.y).c_str(),
      term(s.vB.z).c_str(), num(s.len2_vB).c_str(), num(s.len_vB).c_str());
}

void question2(std::string& out, const Solution& s) {
  const Vec3d a = s.vA, b = s.vB, c = s.vA_cross_vB;
  say(out, "2) A normal pointing toward the reader\n");
  say(out, "   vA x vB = (yA*zB - zA*yB, zA*xB - xA*zB, xA*yB - yA*xB)\n");
  say(out, "           = (%s*%s - %s*%s, %s*%s - %s*%s, %s*%s - %s*%s) = %s\n", term(a.y).c_str(), term(b.z).c_str(),
      term(a.z).c_str(), term(b.y).c_str(), term(a.z).c_str(), term(b.x).c_str(), term(a.x).c_str(), term(b.z).c_str(),
      term(a.x).c_str(), term(b.y).c_str(), term(a.y).c_str(), term(b.x).c_str(), vec(c).c_str());
  say(out, "   vB x vA = -(vA x vB) = %s is the other candidate.\n", vec(-c).c_str());
  say(out,
      "   Which one points toward the reader? The homework's figure is not reproduced, so we assume the\n"
      "   conventional figure (and OpenGL's default view): x to the right, y up, z out of the page toward\n"
      "   the reader, who looks along -z. \"Toward the reader\" is then the direction %s, and the normal\n"
      "   we want is the one with a positive z.\n",
      vec(toward_reader).c_str());
  say(out,
      "   Seen from the reader, the z of vA x vB (%s) is the 2D cross product of the projected edges: it is\n"
      "   %s, so P0 -> P1 -> P2 runs %s on the page, and by the right-hand rule\n"
      "   vA x vB points %s the reader.\n",
      num(c.z).c_str(), c.z > 0 ? "positive" : "negative", c.z > 0 ? "counter-clockwise" : "clockwise",
      c.z > 0 ? "toward" : "away from");
  say(out, "   n = %s = %s\n", s.n_is_vA_cross_vB ? "vA x vB" : "vB x vA", vec(s.n).c_str());
  say(out, "   (Were the figure drawn with z into the page, the answer would be the other candidate.)\n\n");
}

void question3(std::string& out, const Solution& s) {
  say(out, "3) Perpendicularity\n");
  for (const auto& [name, v, d] : {std::tuple{"vA", s.vA, s.dot_n_vA}, std::tuple{"vB", s.vB, s.dot_n_vB}})
    say(out, "   n . %s = %s*%s + %s*%s + %s*%s = %s\n", name, term(s.n.x).c_str(), term(v.x).c_str(),
        term(s.n.y).c_str(), term(v.y).c_str(), term(s.n.z).c_str(), term(v.z).c_str(), num(d).c_str());
  say(out, "   Both dot products are %s, so n is perpendicular to vA and to vB (and to the triangle).\n\n",
      s.dot_n_vA == 0 && s.dot_n_vB == 0 ? "exactly 0" : "0 to rounding");
}

void question4(std::string& out, const Solution& s) {
  say(out, "4) Unit vectors (divide by the length)\n");
  say(out, "   |n| = sqrt(%s) = %s,  n/|n| = %s\n", num(s.len2_n).c_str(), num(s.len_n).c_str(), vec(s.n_unit).c_str());
  say(out, "   vA/|vA| = %s/%s = %s\n", vec(s.vA).c_str(), num(s.len_vA).c_str(), vec(s.vA_unit).c_str());
  say(out, "   vB/|vB| = %s/%s = %s\n\n", vec(s.vB).c_str(), num(s.len_vB).c_str(), vec(s.vB_unit).c_str());
}

void question5(std::string& out, const Solution& s) {
  say(out, "5) Translation taking P1 to the origin: translate by -P1 = %s\n", vec(-s.p[1]).c_str());
  say(out, "   T =\n");
  matrix(out, s.T, "     ");
  say(out, "   check: T * P1 = %s\n\n", vec(s.translated[1]).c_str());
}

void question6(std::string& out, const Solution& s) {
  say(out, "6) Translated points P' = T * P (W = 1)\n");
  points(out, "", "'", s.translated);
  out += "\n";
}

void question7(std::string& out, const Solution& s) {
  const Vec3d e = s.translated[0];
  say(out, "7) A rotation laying the bottom edge P0'-P1' on the Z axis\n");
  say(out,
      "   P1' is the origin and P0' = %s has y = 0: the edge lies in the y = 0 plane, so a rotation\n"
      "   about the y axis (which keeps y = 0 and the origin fixed) can swing it onto the z axis.\n",
      vec(e).c_str());
  say(out,
      "   Top view (y pointing at you): P0' sits at (x, z) = (%s, %s). Ry(t) maps (x, z) to\n"
      "   (x cos t + z sin t, -x sin t + z cos t); the new x is 0 when tan t = -x/z = %s.\n",
      num(e.x).c_str(), num(e.z).c_str(), num(s.edge_tangent).c_str());
  say(out,
      "   We choose t = atan2(-x, z) = atan2(%s, %s) = atan(%s) = %s = %s rad, counter-clockwise\n"
      "   looking down +y: the smallest turn, and it sends P0' to the POSITIVE z axis:\n",
      num(-e.x).c_str(), num(e.z).c_str(), num(s.edge_tangent).c_str(), deg(s.angle).c_str(), num(s.angle).c_str());
  say(out, "   R * P0' = %s (distance |vA| = %s from the origin, as it must be).\n", vec(s.rotated[0]).c_str(),
      num(s.len_vA).c_str());
  say(out,
      "   Alternatives: t = %s sends P0' to the negative z axis, %s; adding 360° to\n"
      "   either gives the same rotation; turns about other axes can lay the edge on Z too, but not as one\n"
      "   turn in this top view.\n",
      deg(s.alternative_angle).c_str(), vec(transform_point(rotation_y(s.alternative_angle), e)).c_str());
  say(out, "   a) homogeneous transform R = Ry(%s) =\n", deg(s.angle).c_str());
  matrix(out, s.R, "        ");
  const Vec3d f = degrees(s.xyz_fixed);
  say(out,
      "   b) X-Y-Z fixed angles (rotate about world X, then world Y, then world Z: R = Rz*Ry*Rx):\n"
      "      about X %s, about Y %s, about Z %s\n",
      (num(f.x) + "°").c_str(), (num(f.y) + "°").c_str(), (num(f.z) + "°").c_str());
  say(out, "   c) angle-axis: unit axis %s, angle %s\n", vec(s.axis_angle.axis).c_str(),
      deg(s.axis_angle.angle).c_str());
  say(out, "   d) exponential map: angle (radians) times unit axis = %s\n", vec(s.expmap.v).c_str());
  say(out, "   e) quaternion (w, x, y, z) = (cos(t/2), sin(t/2) * axis) = (%s, %s, %s, %s)\n\n",
      num(s.quaternion.w).c_str(), num(s.quaternion.x).c_str(), num(s.quaternion.y).c_str(),
      num(s.quaternion.z).c_str());
}

void question8(std::string& out, const Solution& s) {
  say(out, "8) The rotation applied to the translated points: P'' = R * P' = R * T * P\n");
  points(out, "", "''", s.rotated);
  say(out, "   P0'' and P1'' both lie on the z axis: the bottom edge now falls on Z.\n\n");
}

void question9(std::string& out, const Solution& s) {
  say(out, "9) Rotation applied before the translation: T * R * P\n");
  points(out, "T*R*", "", s.rotate_then_translate);
  const Vec3d offset = s.rotate_then_translate[1] - s.rotated[1];
  say(out,
      "   R now turns the triangle about the world y axis through the origin instead of about P1, and the\n"
      "   translation by -P1 afterwards no longer brings P1 to the origin (T*R*P1 = %s).\n",
      vec(s.rotate_then_translate[1]).c_str());
  say(out,
      "   The shape and its orientation are the same as in 8) (the edge is still parallel to z), but every\n"
      "   point is shifted by T*R*P - R*T*P = %s, so the edge does not lie on the z axis.\n",
      vec(offset).c_str());
}

}  // namespace

std::array<std::string, kQuestionCount> worked_answers(const Solution& s) {
  using Writer = void (*)(std::string&, const Solution&);
  constexpr Writer writers[kQuestionCount] = {question1, question2, question3, question4, question5,
                                              question6, question7, question8, question9};
  std::array<std::string, kQuestionCount> answers;
  for (std::size_t k = 0; k < answers.size(); ++k) writers[k](answers[k], s);
  return answers;
}

std::string worked_text(const Solution& s) {
  std::string out;
  say(out, "Written homework: triangle P0 = %s, P1 = %s, P2 = %s\n", vec(s.p[0]).c_str(), vec(s.p[1]).c_str(),
      vec(s.p[2]).c_str());
  say(out, "(every number below is computed by cglab's math library at run time; angles in degrees)\n\n");
  for (const std::string& answer : worked_answers(s)) out += answer;
  return out;
}

namespace {

// −0 (e.g. the y of vA × vB, (−6)·0 − 12·0) prints as "-0"; adding +0 turns it into 0 and changes
// nothing else.
double tidy(double x) { return x + 0.0; }
Vec3d tidy(const Vec3d& v) { return {tidy(v.x), tidy(v.y), tidy(v.z)}; }
Quatd tidy(const Quatd& q) { return {tidy(q.w), tidy(q.x), tidy(q.y), tidy(q.z)}; }
Mat4d tidy(Mat4d m) {
  for (double& x : m.c) x = tidy(x);
  return m;
}

}  // namespace

std::string to_json(const Solution& s) {
  JsonWriter j;
  auto points = [&j](const Points& p) {
    j.begin_array();
    for (const Vec3d& v : p) j.value(tidy(v));
    j.end_array();
  };
  j.begin_object();
  j.key("vA").value(tidy(s.vA)).key("vB").value(tidy(s.vB));
  j.key("len_vA").value(tidy(s.len_vA)).key("len_vB").value(tidy(s.len_vB));
  j.key("n").value(tidy(s.n)).key("dot_n_vA").value(tidy(s.dot_n_vA)).key("dot_n_vB").value(tidy(s.dot_n_vB));
  j.key("n_unit").value(tidy(s.n_unit)).key("vA_unit").value(tidy(s.vA_unit)).key("vB_unit").value(tidy(s.vB_unit));
  j.key("T").value(tidy(s.T));
  j.key("translated");
  points(s.translated);
  j.key("rotation").begin_object();
  j.key("matrix").value(tidy(s.R));
  j.key("xyz_fixed_deg").value(tidy(degrees(s.xyz_fixed)));
  j.key("axis").value(tidy(s.axis_angle.axis));
  j.key("angle_deg").value(tidy(degrees(s.axis_angle.angle)));
  j.key("expmap").value(tidy(s.expmap.v));
  j.key("quaternion").value(tidy(s.quaternion));
  j.end_object();
  j.key("rotated");
  points(s.rotated);
  j.key("rotate_then_translate");
  points(s.rotate_then_translate);
  j.end_object();
  return j.str();
}

}  // namespace cglab::homework
