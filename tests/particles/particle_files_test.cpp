// Config files, --set assignments and state CSV: values read, defaults replaced as the contract
// says, round trips exact, and every bad input refused with FILE:LINE.
#include <gtest/gtest.h>

#include "core/error.h"
#include "particles/particle_config.h"
#include "particles/state_csv.h"

namespace cglab::particles {
namespace {

std::string config_error(const std::string& text) {
  ParticleParameters q;
  try {
    parse_config_text("p.cfg", text, q);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

std::string state_error(const std::string& text) {
  try {
    parse_state_csv("s.csv", text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ParticlesConfig, ReadsKeysVectorsAndReplacesTheDefaultObstacles) {
  ParticleParameters q;
  parse_config_text(
      "p.cfg",
      "# scene\ndt 0.5\nwind 0.5 0 -1\n\ncount 7\nobstacle 1 2 3 4\nobstacle 0 0 0 0.5 # small\npush_out true\n", q);
  EXPECT_EQ(q.dt, 0.5);
  EXPECT_EQ(q.wind, Vec3d(0.5, 0, -1));
  EXPECT_EQ(q.count, 7);
  EXPECT_TRUE(q.push_out);
  ASSERT_EQ(q.obstacles.size(), 2u);
  EXPECT_EQ(q.obstacles[0].center, Vec3d(1, 2, 3));
  EXPECT_EQ(q.obstacles[0].radius, 4);
  ParticleParameters untouched;
  parse_config_text("p.cfg", "k1 3\n", untouched);
  EXPECT_EQ(untouched.obstacles.size(), default_obstacles().size());
}

TEST(ParticlesConfig, SetAssignmentsUseCommaVectors) {
  ParticleParameters q;
  apply_assignment(q, "attractor=1,-2,3.5");
  apply_assignment(q, "near=0.25");
  EXPECT_EQ(q.attractor, Vec3d(1, -2, 3.5));
  EXPECT_EQ(q.near, 0.25);
  EXPECT_THROW(apply_assignment(q, "attractor=1,2"), Error);
  EXPECT_THROW(apply_assignment(q, "attractor=1,,2"), Error);
  EXPECT_THROW(apply_assignment(q, "dt"), Error);
  EXPECT_THROW(apply_assignment(q, "dt=-1"), Error);
  EXPECT_THROW(apply_assignment(q, "count=1.5"), Error);
  EXPECT_THROW(apply_assignment(q, "gravity=1"), Error);
  EXPECT_THROW(apply_assignment(q, "far=0"), Error);
}

TEST(ParticlesConfig, RefusesBadLinesWithFileAndLine) {
  EXPECT_EQ(config_error("dt 0.1\n\nwind 1 2\n"), "p.cfg:3: wind: expected three numbers X Y Z, found 2 values");
  EXPECT_EQ(config_error("# c\nk1 nan\n"), "p.cfg:2: k1: expected a finite number, found 'nan'");
  EXPECT_EQ(config_error("k2 1e999\n"), "p.cfg:1: k2: expected a finite number, found '1e999'");
  EXPECT_EQ(config_error("dt 1\nobstacle 0 0 0 0\n"), "p.cfg:2: obstacle radius: expected a number > 0, found '0'");
  EXPECT_EQ(config_error("obstacle 0 0 0\n"), "p.cfg:1: obstacle: expected four numbers CX CY CZ R, found 3 values");
  EXPECT_NE(config_error("\n\nbogus 1\n").find("p.cfg:3: unknown key 'bogus'"), std::string::npos);
  EXPECT_EQ(config_error("count -3\n"), "p.cfg:1: count: expected an integer from 0 to 50000000, found '-3'");
}

TEST(ParticlesConfig, FormatReadsBackToTheSameParameters) {
  ParticleParameters q;
  q.dt = 1.0 / 3, q.wind = {0.1, 0.2, 0.3}, q.obstacles = {{{1, 1, 1}, 0.1}}, q.push_out = true;
  ParticleParameters r;
  r.obstacles.clear();
  parse_config_text("f", format_config(q), r);
  EXPECT_EQ(format_config(r), format_config(q));
  EXPECT_EQ(r.dt, q.dt);
}

TEST(ParticlesStateCsv, RoundTripsExactly) {
  ParticleState s;
  s.resize(2);
  s.id = {5, -2};
  s.px = {0.1, 1e-300}, s.py = {1.0 / 3, -2}, s.pz = {3, 4};
  s.vx = {1e300, 0}, s.vy = {-0.0, 7}, s.vz = {2.5, 8};
  s.mass = {0.7, 1e-9};
  s.life = {1, 2147483647};
  const std::string text = format_state_csv(s);
  EXPECT_EQ(text.substr(0, text.find('\n')), "id,px,py,pz,vx,vy,vz,mass,life");
  const ParticleState r = parse_state_csv("s.csv", text);
  EXPECT_EQ(r.id, s.id);
  EXPECT_EQ(r.px, s.px);
  EXPECT_EQ(r.py, s.py);
  EXPECT_EQ(r.vx, s.vx);
  EXPECT_EQ(r.mass, s.mass);
  EXPECT_EQ(r.life, s.life);
  EXPECT_EQ(format_state_csv(r), text);
}

TEST(ParticlesStateCsv, RefusesBadFilesWithFileAndLine) {
  const std::string h = "id,px,py,pz,vx,vy,vz,mass,life\n";
  EXPECT_EQ(state_error(""), "s.csv:1: missing header line 'id,px,py,pz,vx,vy,vz,mass,life'");
  EXPECT_EQ(state_error("id,px,py\n"),
            "s.csv:1: expected the header 'id,px,py,pz,vx,vy,vz,mass,life', found 'id,px,py'");
  EXPECT_EQ(state_error(h + "0,0,0,0,0,0,0,1,5\n1,0,0,0,0,0,0,0,5\n"), "s.csv:3: mass must be > 0, found '0'");
  EXPECT_EQ(state_error(h + "0,0,0,0,0,0,0,-1,5\n"), "s.csv:2: mass must be > 0, found '-1'");
  EXPECT_NE(state_error(h + "0,0,0,0,0,0,0,1,0\n").find("s.csv:2: expected life (an integer from 1"),
            std::string::npos);
  EXPECT_NE(state_error(h + "0,0,0,0,0,0,0,1,2.5\n").find("s.csv:2: expected life"), std::string::npos);
  EXPECT_EQ(state_error(h + "# note\n0,0,inf,0,0,0,0,1,5\n"), "s.csv:3: expected py (a finite number), found 'inf'");
  EXPECT_EQ(state_error(h + "0,0,0,0,nan,0,0,1,5\n"), "s.csv:2: expected vx (a finite number), found 'nan'");
  EXPECT_EQ(state_error(h + "0,0,0,0,0,0,1,5\n"),
            "s.csv:2: expected 9 comma-separated fields (id,px,py,pz,vx,vy,vz,mass,life), found 8");
  EXPECT_EQ(state_error(h + "3,0,0,0,0,0,0,1,5\n\n3,0,0,0,0,0,0,1,5\n"), "s.csv:4: particle id 3 appears twice");
  EXPECT_NE(state_error(h + "x,0,0,0,0,0,0,1,5\n").find("s.csv:2: expected an integer id"), std::string::npos);
  // An empty field is a missing value, not a separator to skip (fields must not shift).
  EXPECT_EQ(state_error(h + "0,1,2,3,,4,5,6,1,5\n"),
            "s.csv:2: expected 9 comma-separated fields (id,px,py,pz,vx,vy,vz,mass,life), found 10");
  EXPECT_EQ(state_error(h + "0,1,2,,4,5,6,1,5\n"), "s.csv:2: expected pz (a finite number), found ''");
  EXPECT_EQ(state_error(h + "0,1 2,3,4,5,6,7,1,5\n"), "s.csv:2: expected px (a finite number), found '1 2'");
}

TEST(ParticlesConfig, ShippedDefaultConfigSpellsOutTheDefaults) {
  ParticleParameters read;
  read.obstacles.clear();
  read_config(std::string(CGLAB_SOURCE_DIR) + "/assets/particles/default.config", read);
  EXPECT_EQ(format_config(read), format_config(ParticleParameters{}));
}

TEST(ParticlesStateCsv, RowsOverTheCountLimitAreRefusedAtTheFirstRowOverIt) {
  // The limit `count` has (5·10^7) also bounds --state-in: 67.5 million rows were read before. Its
  // rule is tested at a small limit; a file of 5·10^7 rows (900 MB) is beyond a test's means.
  EXPECT_EQ(kMaxParticleCount, 50000000);
  std::string text = std::string(kStateCsvHeader) + "\n";
  for (int id = 0; id < 5; ++id) text += std::to_string(id) + ",0,0,0,0,0,0,1,5\n";
  EXPECT_EQ(parse_state_csv("s.csv", text, 5).id.size(), 5u);
  text += "5,0,0,0,0,0,0,1,5\n";
  try {
    parse_state_csv("s.csv", text, 5);
    ADD_FAILURE() << "six rows accepted under a limit of five";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "s.csv:7: more than 5 particles (the count limit)");
  }
  EXPECT_EQ(parse_state_csv("s.csv", text).id.size(), 6u);  // the real limit is far away
}

}  // namespace
}  // namespace cglab::particles
