#include "candide/model/ibug68_mapping.h"

#include <string>

#include "candide/util/input_error.h"

namespace candide {
namespace {

constexpr int kCandideVertices = 113;

// The anchors, found by reading the vertex coordinates of assets/candide3.wfm (x: the face's
// left, y up) and the vertices its MPEG-4 FAP units move, whose names say what a vertex is:
// FAP 6/7 stretch_{l,r}_cornerlip move 88/89 (inner lip corners), FAP 53/54 the outer corners
// 31/64, FAP 4 lower_t_midlip 87, FAP 5 raise_b_midlip 40, FAP 51/52 the outer mid-lips 7/8,
// FAP 8–11 and 55–58 the lip points 81–86 and 79/80/85/86, FAP 19–22 the eyelids (21/97/105
// upper left, 22/99/107 lower left, mirrored 54/98/106, 55/100/108), FAP 31–36 the brows
// (inner 17/50, middle 16/49, outer 15/48), FAP 61/62 the nostril wings 26/59 with 111/112,
// FAP 63 the nose tip 5, FAP 18 the chin boss 9. The jaw contour runs over the outline
// vertices 62/29 (temple, eye height), 61/28 (cheek), 63/30 (jaw angle), 65/32 (beside the
// chin) and 10 (chin); the nose ridge from the bridge 77–78 over 94 to the tip 5; the inner
// lips close on one place at jaw 0 (upper 82, 87, 81 over lower 84, 40, 83), as iBUG's do on a
// closed mouth. A left-side vertex i (x > 0) below 34 mirrors to i + 33, and above 66 to its
// neighbour (67↔69, 75↔76, …, 111↔112).
//
// Where the anchors alone put the points, the mean shape disagrees with where dlib puts them
// on real frontal faces by up to 0.16 eye-centre distances (d): dlib's eye corners sit 0.16 d
// (outer) and 0.06 d (inner) nearer the eye's middle, its jaw points 3 and 13 0.10 d lower
// (iBUG spaces its 17 jaw points evenly from ear to chin, below the cheek vertex 61),
// its nose tip 0.08 d higher, its brows' middle 0.1 d nearer the nose, its lower lip 0.04 d
// lower. A fit then bends the pose and the units to reach them: upright faces read pitched by
// −10° to −25°, closed mouths open (jaw drop 0.2–0.5) and the upper lip raiser sits on its
// bound. So each point is moved, on the rest shape, to dlib's mean face and written as the
// blend of its anchor and two vertices within two mesh rings of it that reaches that place
// with the smallest weights, at the depth of that blend's plane; the blend's vertices move with
// the jaw drop as the anchor does (an upper lip point never takes a lower lip vertex), and
// none is the cheek vertex 27/60 (so the 68 points still leave "Cheeks z" unseen).
// dlib's mean face: its 68 points on the 14 frontal stills franck_*.jpg, audrey.jpg, cage.jpg
// and SeanConnery.jpg of assets/media, each aligned to the mean shape's mapped points by a
// similarity (the start's weights), averaged per person then over the four people, mirrored
// pairs averaged and each upper inner lip point met with its lower one. Made by
// `candide_start_terms calibrate` (tests/bench/start_terms) from the anchors alone (this
// table before the calibration); run on this table it puts every point at the same x and y,
// through other vertices at a depth up to 0.04 model units apart.
constexpr std::array<Ibug68Point, kIbug68Count> kTable = {{
    {{62, 59, 63}, {1.068619, -0.016463, -0.052155}, "jaw 0: right ear, eye height"},
    {{62, 45, 63}, {1.019627, -0.092556, 0.072930}, "jaw 1"},
    {{61, 45, 64}, {1.088473, 0.063378, -0.151851}, "jaw 2"},
    {{61, 47, 57}, {1.117372, -0.048198, -0.069174}, "jaw 3: right cheek, nose height"},
    {{63, 47, 59}, {0.949631, 0.137776, -0.087407}, "jaw 4"},
    {{63, 59, 62}, {0.965469, 0.114823, -0.080292}, "jaw 5: right jaw angle"},
    {{65, 63, 85}, {0.669438, 0.387409, -0.056847}, "jaw 6"},
    {{65, 32, 89}, {1.075517, 0.019290, -0.094807}, "jaw 7: right of the chin"},
    {{10, 8, 8}, {1.057282, -0.057282, 0.000000}, "jaw 8: chin (menton)"},
    {{32, 65, 88}, {1.075517, 0.019290, -0.094807}, "jaw 9: left of the chin"},
    {{32, 30, 86}, {0.669438, 0.387409, -0.056847}, "jaw 10"},
    {{30, 26, 29}, {0.965469, 0.114823, -0.080292}, "jaw 11: left jaw angle"},
    {{30, 14, 26}, {0.949631, 0.137776, -0.087407}, "jaw 12"},
    {{28, 14, 24}, {1.117372, -0.048198, -0.069174}, "jaw 13: left cheek, nose height"},
    {{28, 12, 31}, {1.088473, 0.063378, -0.151851}, "jaw 14"},
    {{29, 12, 30}, {1.019627, -0.092556, 0.072930}, "jaw 15"},
    {{29, 26, 30}, {1.068619, -0.016463, -0.052155}, "jaw 16: left ear, eye height"},
    {{48, 45, 50}, {1.010503, -0.018796, 0.008293}, "right brow outer end"},
    {{49, 1, 13}, {1.078896, -0.048599, -0.030297}, "right brow, outer half"},
    {{49, 16, 45}, {0.928830, 0.080757, -0.009587}, "right brow middle (top)"},
    {{50, 45, 47}, {0.812927, 0.067740, 0.119333}, "right brow, inner half"},
    {{50, 1, 13}, {0.924621, 0.023469, 0.051910}, "right brow inner end"},
    {{17, 34, 46}, {0.924621, 0.023469, 0.051910}, "left brow inner end"},
    {{17, 12, 14}, {0.812927, 0.067740, 0.119333}, "left brow, inner half"},
    {{16, 49, 12}, {0.928830, 0.080757, -0.009587}, "left brow middle (top)"},
    {{16, 34, 46}, {1.078896, -0.048599, -0.030297}, "left brow, outer half"},
    {{15, 12, 17}, {1.010503, -0.018796, 0.008293}, "left brow outer end"},
    {{78, 77, 5}, {0.466005, 0.466005, 0.067990}, "nose bridge top, between the eyes"},
    {{94, 6, 6}, {0.996852, 0.003148, 0.000000}, "nose ridge, upper"},
    {{94, 7, 7}, {0.749294, 0.250706, 0.000000}, "nose ridge, lower"},
    {{5, 94, 94}, {0.837264, 0.162736, 0.000000}, "nose tip"},
    {{59, 61, 63}, {1.145265, -0.117155, -0.028109}, "right nostril wing"},
    {{112, 91, 111}, {0.819569, -0.028535, 0.208965}, "right nostril bottom"},
    {{6, 94, 94}, {1.048043, -0.048043, 0.000000}, "subnasale (below the tip)"},
    {{111, 90, 112}, {0.819569, -0.028535, 0.208965}, "left nostril bottom"},
    {{26, 28, 30}, {1.145265, -0.117155, -0.028109}, "left nostril wing"},
    {{53, 59, 73}, {0.536996, 0.004981, 0.458023}, "right eye outer corner"},
    {{98, 48, 62}, {1.319216, 0.057189, -0.376405}, "right upper lid, outer"},
    {{106, 78, 93}, {1.103411, -0.000292, -0.103119}, "right upper lid, inner"},
    {{56, 51, 70}, {0.860880, 0.058573, 0.080547}, "right eye inner corner"},
    {{108, 78, 93}, {1.130517, -0.007675, -0.122843}, "right lower lid, inner"},
    {{100, 62, 73}, {0.968483, -0.197869, 0.229385}, "right lower lid, outer"},
    {{23, 18, 68}, {0.860880, 0.058573, 0.080547}, "left eye inner corner"},
    {{105, 77, 92}, {1.103411, -0.000292, -0.103119}, "left upper lid, inner"},
    {{97, 15, 29}, {1.319216, 0.057189, -0.376405}, "left upper lid, outer"},
    {{20, 26, 71}, {0.536996, 0.004981, 0.458023}, "left eye outer corner"},
    {{99, 29, 71}, {0.968483, -0.197869, 0.229385}, "left lower lid, outer"},
    {{107, 77, 92}, {1.130517, -0.007675, -0.122843}, "left lower lid, inner"},
    {{64, 58, 63}, {0.927564, 0.077435, -0.004999}, "right mouth corner (outer)"},
    {{80, 79, 91}, {1.076791, -0.096776, 0.019985}, "upper lip, right"},
    {{66, 57, 91}, {0.915898, 0.004245, 0.079857}, "upper lip, right peak of the cupid's bow"},
    {{7, 5, 5}, {1.011964, -0.011964, 0.000000}, "upper lip middle (outer)"},
    {{33, 24, 90}, {0.915898, 0.004245, 0.079857}, "upper lip, left peak of the cupid's bow"},
    {{79, 80, 90}, {1.076791, -0.096776, 0.019985}, "upper lip, left"},
    {{31, 25, 30}, {0.927564, 0.077435, -0.004999}, "left mouth corner (outer)"},
    {{85, 65, 86}, {1.130193, -0.006543, -0.123650}, "lower lip, left"},
    {{85, 65, 89}, {0.841868, 0.118307, 0.039824}, "lower lip, left of the middle"},
    {{8, 10, 10}, {0.926113, 0.073887, 0.000000}, "lower lip middle (outer)"},
    {{86, 32, 88}, {0.841868, 0.118307, 0.039824}, "lower lip, right of the middle"},
    {{86, 32, 85}, {1.130193, -0.006543, -0.123650}, "lower lip, right"},
    {{89, 40, 65}, {1.035956, 0.017546, -0.053502}, "right mouth corner (inner)"},
    {{82, 79, 81}, {0.873964, 0.124483, 0.001552}, "upper inner lip, right"},
    {{87, 6, 6}, {1.020462, -0.020462, 0.000000}, "upper inner lip, middle"},
    {{81, 80, 82}, {0.873964, 0.124483, 0.001552}, "upper inner lip, left"},
    {{88, 40, 32}, {1.035956, 0.017546, -0.053502}, "left mouth corner (inner)"},
    {{83, 32, 86}, {0.919050, -0.033732, 0.114682}, "lower inner lip, left"},
    {{40, 9, 9}, {0.969150, 0.030850, 0.000000}, "lower inner lip, middle"},
    {{84, 65, 85}, {0.919050, -0.033732, 0.114682}, "lower inner lip, right"},
}};

}  // namespace

const std::array<Ibug68Point, kIbug68Count>& ibug68_points() { return kTable; }

Eigen::MatrixXd ibug68_blend_matrix(int vertex_count) {
  if (vertex_count != kCandideVertices)
    throw InputError("The iBUG-68 mapping is made for the Candide-3 model's 113 vertices, but this model has " +
                     std::to_string(vertex_count) + ".");
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(kIbug68Count, vertex_count);
  for (int k = 0; k < kIbug68Count; ++k)
    for (int j = 0; j < 3; ++j) B(k, kTable[k].v[j]) += kTable[k].w[j];
  return B;
}

Eigen::Matrix2Xd ibug68_from_vertices(const Eigen::Matrix2Xd& vertices) {
  return vertices * ibug68_blend_matrix(static_cast<int>(vertices.cols())).transpose();
}

}  // namespace candide
