#include "candide/export/set_landmarks.h"

#include "candide/io/pts_file.h"
#include "candide/model/mesh_edges.h"

namespace candide {

const char* landmark_extension(LandmarkFormat format) { return format == LandmarkFormat::pts ? ".pts" : ".ljson"; }

LjsonLandmarks set_ljson(const PointSet& set, const Eigen::Matrix2Xd& vertices) {
  LjsonLandmarks l;
  l.group = set.name;
  l.points = set_points(set, vertices);
  l.connectivity = mesh_edges(set.triangles);
  LjsonLabel all{set.name, {}};
  for (int i = 0; i < l.points.cols(); ++i) all.mask.push_back(i);
  l.labels.push_back(std::move(all));
  return l;
}

void write_set_landmarks(const std::string& path, const PointSet& set, const Eigen::Matrix2Xd& vertices,
                         LandmarkFormat format) {
  if (format == LandmarkFormat::pts)
    write_pts(path, set_points(set, vertices));
  else
    write_ljson(path, set_ljson(set, vertices));
}

}  // namespace candide
