// See homework_questions.h. The wording follows the spec's written homework question by question.
#include "homework/homework_questions.h"

#include "homework/homework.h"

namespace cglab::homework {

namespace {

// "(8, 3, 3)": the homework's coordinates are small integers; printed as such.
std::string point(const Vec3d& p) {
  const auto whole = [](double x) { return std::to_string(static_cast<long long>(x)); };
  return "(" + whole(p.x) + ", " + whole(p.y) + ", " + whole(p.z) + ")";
}

}  // namespace

std::array<std::string, kQuestionCount> questions() {
  return {
      "1) Compute the vectors vA = P1 - P0 and vB = P2 - P0 and their lengths.\n",
      "2) Use a cross product of these to find a vector n that is normal (perpendicular) to the triangle\n"
      "   surface. Specifically, find the normal pointing toward the reader.\n",
      "3) Show that n is perpendicular to both vA and vB by computing dot products.\n",
      "4) Normalize n, vA, and vB.\n",
      "5) Assume coordinates are extended to homogeneous coordinates by adding the fourth coordinate W = 1.\n"
      "   Give a homogeneous transform T for translating the triangle so the point (T * P1) lies on the origin.\n",
      "6) Apply the transform to all three points (compute three translated points).\n",
      "7) Describe a rotation that would make the bottom edge of the translated triangle fall on the Z axis,\n"
      "   including exact rotation angle. If you are having difficulty, it may help to draw a top view of the\n"
      "   environment (y pointed at you) and plot translated P0 and P1 on it, then find the angle between the\n"
      "   Z axis and a line passing through the translated points (using trigonometry or linear algebra).\n"
      "   Express the rotation as:\n"
      "   a) a homogeneous transform (16 numbers),\n"
      "   b) X-Y-Z fixed axis angles (3 numbers),\n"
      "   c) an equivalent angle-axis description consisting of a unit rotation axis and an angle,\n"
      "   d) an exponential map (3 numbers), and\n"
      "   e) a quaternion (4 numbers).\n",
      "8) Apply the rotation to the three translated points from question 6 and give the new coordinates.\n",
      "9) What would have happened if the rotation had been applied before the translation? Give the exact\n"
      "   coordinates that would have resulted.\n",
  };
}

std::string questions_text() {
  const Points p = homework_triangle();
  std::string text =
      "CMPS 415/515, Written Homework\n"
      "\n"
      "Consider the triangle with vertices P0 = " +
      point(p[0]) + ", P1 = " + point(p[1]) + ", P2 = " + point(p[2]) +
      ".\n"
      "\n";
  for (const std::string& question : questions()) text += question;
  return text;
}

}  // namespace cglab::homework
