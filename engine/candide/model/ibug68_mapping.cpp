#include "candide/model/ibug68_mapping.h"

#include <string>

#include "candide/util/input_error.h"

namespace candide {
namespace {

constexpr int kCandideVertices = 113;

// A point that is a model vertex, and one on the edge a → b at fraction t.
constexpr Ibug68Point at(int v, const char* what) { return {v, v, 0.0, what}; }
constexpr Ibug68Point on_edge(int a, int b, double t, const char* what) { return {a, b, t, what}; }

// Found by reading the vertex coordinates of assets/candide3.wfm (x: the face's left, y up)
// and the vertices its MPEG-4 FAP units move, whose names say what a vertex is: FAP 6/7
// stretch_{l,r}_cornerlip move 88/89 (inner lip corners), FAP 53/54 the outer corners 31/64,
// FAP 4 lower_t_midlip 87, FAP 5 raise_b_midlip 40, FAP 51/52 the outer mid-lips 7/8, FAP 8–11
// and 55–58 the lip points 81–86 and 79/80/85/86, FAP 19–22 the eyelids (21/97/105 upper
// left, 22/99/107 lower left, mirrored 54/98/106, 55/100/108), FAP 31–36 the brows (inner
// 17/50, middle 16/49, outer 15/48), FAP 61/62 the nostril wings 26/59 with 111/112, FAP 63
// the nose tip 5, FAP 18 the chin boss 9. A left-side vertex i (x > 0) below 34 mirrors to
// i + 33, and above 66 to its neighbour (67↔69, 75↔76, …, 111↔112); the tests check that
// every pair of mirrored iBUG points lands on mirrored model points.
constexpr std::array<Ibug68Point, kIbug68Count> kTable = {{
    // Jaw, 0–16, from the subject's right ear round the chin to the left ear. Candide's outline
    // has five vertices a side at the jaw: 62/29 (temple, at eye height), 61/28 (cheek, nose
    // height), 63/30 (jaw angle, below the mouth), 65/32 (beside the chin), 10 (chin). iBUG
    // spaces 17 points evenly along the same curve, so the points between two outline vertices
    // lie on the mesh edge joining them (62–61 in thirds, 61–63 and 63–65 halved). A turned
    // face's iBUG jaw is its silhouette while these are fixed flesh points, so under a large
    // yaw the jaw residuals are the least exact; they still pin the face's lower extent.
    at(62, "jaw 0: right ear, eye height"),
    on_edge(62, 61, 1.0 / 3, "jaw 1"),
    on_edge(62, 61, 2.0 / 3, "jaw 2"),
    at(61, "jaw 3: right cheek, nose height"),
    on_edge(61, 63, 0.5, "jaw 4"),
    at(63, "jaw 5: right jaw angle"),
    on_edge(63, 65, 0.5, "jaw 6"),
    at(65, "jaw 7: right of the chin"),
    at(10, "jaw 8: chin (menton)"),
    at(32, "jaw 9: left of the chin"),
    on_edge(32, 30, 0.5, "jaw 10"),
    at(30, "jaw 11: left jaw angle"),
    on_edge(30, 28, 0.5, "jaw 12"),
    at(28, "jaw 13: left cheek, nose height"),
    on_edge(28, 29, 1.0 / 3, "jaw 14"),
    on_edge(28, 29, 2.0 / 3, "jaw 15"),
    at(29, "jaw 16: left ear, eye height"),
    // Brows, 17–21 right (outer to inner), 22–26 left (inner to outer). Candide has three
    // upper-brow vertices a side (outer 48/15, middle 49/16, inner 50/17); iBUG's second and
    // fourth points are the midpoints of the two edges between them.
    at(48, "right brow outer end"),
    on_edge(48, 49, 0.5, "right brow, outer half"),
    at(49, "right brow middle (top)"),
    on_edge(49, 50, 0.5, "right brow, inner half"),
    at(50, "right brow inner end"),
    at(17, "left brow inner end"),
    on_edge(17, 16, 0.5, "left brow, inner half"),
    at(16, "left brow middle (top)"),
    on_edge(16, 15, 0.5, "left brow, outer half"),
    at(15, "left brow outer end"),
    // Nose ridge, 27–30, from between the eyes to the tip: the top is the midpoint of the edge
    // 77–78 (the bridge at upper-eyelid height), 28 is vertex 94 (one third down the ridge),
    // 29 the midpoint of the edge 94–5, 30 the tip 5.
    on_edge(77, 78, 0.5, "nose bridge top, between the eyes"),
    at(94, "nose ridge, upper"),
    on_edge(94, 5, 0.5, "nose ridge, lower"),
    at(5, "nose tip"),
    // Nose base, 31–35, right to left: the nostril wings 59/26, the nostril bottoms 112/111,
    // the subnasale 6.
    at(59, "right nostril wing"),
    at(112, "right nostril bottom"),
    at(6, "subnasale (below the tip)"),
    at(111, "left nostril bottom"),
    at(26, "left nostril wing"),
    // Right eye, 36–41: outer corner 53, upper lid 98 (outer) and 106 (inner), inner corner 56,
    // lower lid 108 (inner) and 100 (outer): iBUG goes round the eye from the outer corner.
    at(53, "right eye outer corner"),
    at(98, "right upper lid, outer"),
    at(106, "right upper lid, inner"),
    at(56, "right eye inner corner"),
    at(108, "right lower lid, inner"),
    at(100, "right lower lid, outer"),
    // Left eye, 42–47: inner corner 23, upper lid 105 then 97, outer corner 20, lower lid 99
    // then 107.
    at(23, "left eye inner corner"),
    at(105, "left upper lid, inner"),
    at(97, "left upper lid, outer"),
    at(20, "left eye outer corner"),
    at(99, "left lower lid, outer"),
    at(107, "left lower lid, inner"),
    // Outer lips, 48–59, from the right corner over the upper lip and back under the lower:
    // corners 64/31, upper 80 and 66 (cupid's bow) right, 7 the middle, 33 and 79 left. The
    // lower lip has one vertex a side (86/85) and the middle 8, so iBUG's 56 and 58 are the
    // midpoints of the edges 85–8 and 86–8.
    at(64, "right mouth corner (outer)"),
    at(80, "upper lip, right"),
    at(66, "upper lip, right peak of the cupid's bow"),
    at(7, "upper lip middle (outer)"),
    at(33, "upper lip, left peak of the cupid's bow"),
    at(79, "upper lip, left"),
    at(31, "left mouth corner (outer)"),
    at(85, "lower lip, left"),
    on_edge(85, 8, 0.5, "lower lip, left of the middle"),
    at(8, "lower lip middle (outer)"),
    on_edge(86, 8, 0.5, "lower lip, right of the middle"),
    at(86, "lower lip, right"),
    // Inner lips, 60–67: corners 89/88, upper 82, 87, 81, lower 83, 40, 84. The closed mouth
    // of the rest shape puts the upper and lower inner points on the same spot (81/83, 82/84,
    // 87/40), as iBUG does for a closed mouth; the jaw drop separates them.
    at(89, "right mouth corner (inner)"),
    at(82, "upper inner lip, right"),
    at(87, "upper inner lip, middle"),
    at(81, "upper inner lip, left"),
    at(88, "left mouth corner (inner)"),
    at(83, "lower inner lip, left"),
    at(40, "lower inner lip, middle"),
    at(84, "lower inner lip, right"),
}};

}  // namespace

const std::array<Ibug68Point, kIbug68Count>& ibug68_points() { return kTable; }

Eigen::MatrixXd ibug68_blend_matrix(int vertex_count) {
  if (vertex_count != kCandideVertices)
    throw InputError("The iBUG-68 mapping is made for the Candide-3 model's 113 vertices, but this model has " +
                     std::to_string(vertex_count) + ".");
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(kIbug68Count, vertex_count);
  for (int k = 0; k < kIbug68Count; ++k) {
    B(k, kTable[k].a) += 1.0 - kTable[k].t;
    B(k, kTable[k].b) += kTable[k].t;
  }
  return B;
}

Eigen::Matrix2Xd ibug68_from_vertices(const Eigen::Matrix2Xd& vertices) {
  return vertices * ibug68_blend_matrix(static_cast<int>(vertices.cols())).transpose();
}

}  // namespace candide
