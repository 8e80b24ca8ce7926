// The .wfm reader on the real Candide-3 file: counts, names, quirks.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <set>
#include <sstream>

#include "candide/model/shape_basis.h"
#include "candide/io/wfm_reader.h"
#include "test_support.h"

using namespace candide;

TEST(ModelReader, RealFileCounts) {
  const Model& m = test::real_model();
  EXPECT_EQ(m.vertex_count(), 113);
  EXPECT_EQ(m.triangles.size(), 184u);
  EXPECT_EQ(m.animation_units.size(), 65u);
  EXPECT_EQ(m.shape_units.size(), 14u);
}

TEST(ModelReader, UnitNamesAndCodes) {
  const Model& m = test::real_model();
  // File order: AUV0, AUV11, AUV2, AUV3, AUV14, AUV5 … then the FAPs.
  EXPECT_EQ(m.animation_units[0].code, "AUV0");
  EXPECT_EQ(m.animation_units[0].name, "Upper lip raiser");
  EXPECT_EQ(m.animation_units[1].code, "AUV11");
  EXPECT_EQ(m.animation_units[1].name, "Jaw drop");
  EXPECT_EQ(m.animation_units[1].label, "AUV11 Jaw drop (AU26/27)");
  EXPECT_EQ(m.animation_units[4].code, "AUV14");
  EXPECT_EQ(m.animation_units[11].code, "FAP3");
  EXPECT_EQ(m.animation_units[11].name, "open_jaw");
  EXPECT_EQ(m.animation_units[11].mpeg4_unit, "MNS");  // the second comment line
  EXPECT_EQ(m.shape_units[0].code, "");
  // Lookup by code, by name, by label, ignoring case.
  EXPECT_EQ(m.find_animation_unit("AUV11"), 1);
  EXPECT_EQ(m.find_animation_unit("jaw drop"), 1);
  EXPECT_EQ(m.find_animation_unit("AUV11 Jaw drop (AU26/27)"), 1);
  EXPECT_FALSE(m.find_animation_unit("no such unit").has_value());
  EXPECT_TRUE(m.find_shape_unit("Head height").has_value());
  EXPECT_TRUE(m.find_shape_unit("Chin width").has_value());
  // Names are unique among the AUVs, so addressing by name is safe.
  std::set<std::string> names;
  for (const auto& u : m.animation_units) names.insert(u.code);
  EXPECT_EQ(names.size(), m.animation_units.size());
}

TEST(ModelReader, JawDropMovesTwelveVerticesAndLowersTheChin) {
  const Model& m = test::real_model();
  const DeformationUnit& jaw = m.animation_units[*m.find_animation_unit("Jaw drop")];
  EXPECT_EQ(jaw.vertices.size(), 12u);
  ShapeBasis basis(m, {"Jaw drop"});
  Eigen::VectorXd open = basis.shape(Eigen::VectorXd::Constant(1, 1.0));
  // Vertex 10 is the chin's lowest point; it moves down (−y) when the jaw drops.
  EXPECT_LT(open[3 * 10 + 1], m.mean[3 * 10 + 1] - 0.1);
  EXPECT_DOUBLE_EQ(open[3 * 10 + 1] - m.mean[3 * 10 + 1], -0.13);
}

TEST(ModelReader, NineUnusedVertices) {
  EXPECT_EQ(test::real_model().unused_vertices(), (std::vector<int>{4, 35, 36, 37, 38, 39, 41, 42, 43}));
}

TEST(ModelReader, TrianglesFaceTheViewer) {
  const Model& m = test::real_model();
  for (const auto& t : m.triangles) {
    Eigen::Vector3d n = (m.vertex(t[1]) - m.vertex(t[0])).cross(m.vertex(t[2]) - m.vertex(t[0]));
    EXPECT_GE(n.z(), 0.0);
  }
}

TEST(ModelReader, DuplicateEntriesAreSummed) {
  // The real file lists no vertex twice in one unit today, but older versions did; the
  // reader must add the deltas, not keep the last.
  const std::string text =
      "# VERTEX LIST:\n3\n0 0 0\n1 0 0\n0 1 0\n# FACE LIST:\n1\n0 1 2\n"
      "# ANIMATION UNITS LIST:\n1\n# AUV1 Test unit (AU1)\n# MNS\n3\n1 0.1 0 0\n1 0.2 0 0\n2 0 0.5 0\n"
      "# SHAPE UNITS LIST:\n0\n";
  std::istringstream in(text);
  Model m = parse_model(in, "dup.wfm");
  const auto& u = m.animation_units[0];
  EXPECT_EQ(u.entry_count, 3);
  EXPECT_EQ(u.vertices, (std::vector<int>{1, 2}));
  EXPECT_NEAR(u.delta[3 * 1 + 0], 0.3, 1e-12);
  EXPECT_NEAR(u.delta[3 * 2 + 1], 0.5, 1e-12);
  EXPECT_EQ(u.code, "AUV1");
  EXPECT_EQ(u.name, "Test unit");
}

TEST(ModelReader, Latin1CommentsBecomeValidUtf8) {
  const std::string text =
      "# J\xF6rgen (Latin-1)\n# VERTEX LIST:\n3\n0 0 0\n1 0 0\n0 1 0\n# FACE LIST:\n1\n0 1 2\n"
      "# ANIMATION UNITS LIST:\n1\n# Br\xE4u unit\n1\n0 0 0 1\n# SHAPE UNITS LIST:\n0\n";
  std::istringstream in(text);
  Model m = parse_model(in, "latin1.wfm");
  EXPECT_EQ(m.animation_units[0].name, "Br\xC3\xA4u unit");
}
