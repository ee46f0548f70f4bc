#include <cmath>
#include <map>
#include <utility>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <mirsplan/labelmap.h>

namespace mirsplan {
namespace {

Labelmap empty_map(std::int64_t nx, std::int64_t ny, std::int64_t nz) {
  Labelmap map;
  map.dims = {nx, ny, nz};
  map.labels.assign(static_cast<std::size_t>(nx * ny * nz), 0);
  return map;
}

void set(Labelmap& map, std::int64_t i, std::int64_t j, std::int64_t k, std::int32_t label) {
  map.labels[static_cast<std::size_t>(i + map.dims[0] * (j + map.dims[1] * k))] = label;
}

// Each directed edge used as often as its reverse: the surface is closed and
// its triangles are consistently oriented.
void expect_closed_and_consistent(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> uses;
  for (const auto& t : mesh.triangles) {
    for (int e = 0; e < 3; ++e) ++uses[{t[e], t[(e + 1) % 3]}];
  }
  for (const auto& [edge, count] : uses) {
    const auto reverse = uses.find({edge.second, edge.first});
    ASSERT_NE(reverse, uses.end()) << "open edge " << edge.first << "-" << edge.second;
    EXPECT_EQ(reverse->second, count);
  }
}

// Scaled, rotated and translated, with det > 0.
Eigen::Matrix4d sform() {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).matrix() *
                            Eigen::Vector3d(0.8, 0.9, 2.5).asDiagonal();
  m.topRightCorner<3, 1>() = Eigen::Vector3d(-120.0, 35.5, 400.25);
  return m;
}

TEST(Labelmap, CountsTheVoxelsOfALabel) {
  Labelmap map = empty_map(4, 3, 2);
  set(map, 0, 0, 0, 5);
  set(map, 3, 2, 1, 5);
  set(map, 1, 1, 1, 7);
  EXPECT_EQ(label_voxel_count(map, 5), 2);
  EXPECT_EQ(label_voxel_count(map, 7), 1);
  EXPECT_EQ(label_voxel_count(map, 9), 0);
  EXPECT_EQ(label_voxel_count(map, 0), 21);
}

TEST(Labelmap, OneVoxelIsACubeOfHalfAVoxelAroundItsCentre) {
  Labelmap map = empty_map(3, 3, 3);
  set(map, 1, 2, 0, 4);
  const TriangleMesh mesh = label_surface(map, 4);
  EXPECT_EQ(mesh.vertices.size(), 8u);
  EXPECT_EQ(mesh.triangles.size(), 12u);
  EXPECT_DOUBLE_EQ(signed_volume(mesh), 1.0);
  const Box box = bounds(mesh);
  EXPECT_EQ(box.min, Vec3(0.5, 1.5, -0.5));
  EXPECT_EQ(box.max, Vec3(1.5, 2.5, 0.5));
  expect_closed_and_consistent(mesh);
}

TEST(Labelmap, ABlockSharesItsCornersAndShowsOnlyItsOuterFaces) {
  Labelmap map = empty_map(5, 5, 5);
  for (int k = 1; k <= 3; ++k)
    for (int j = 1; j <= 3; ++j)
      for (int i = 1; i <= 3; ++i) set(map, i, j, k, 2);
  map.voxel_to_world = sform();
  const TriangleMesh mesh = label_surface(map, 2);
  // The 4x4x4 corner lattice less its 2x2x2 interior corners; 6 x 9 faces.
  EXPECT_EQ(mesh.vertices.size(), 64u - 8u);
  EXPECT_EQ(mesh.triangles.size(), 6u * 9u * 2u);
  const double voxel_volume = sform().topLeftCorner<3, 3>().determinant();
  EXPECT_NEAR(signed_volume(mesh), 27.0 * voxel_volume, 1e-9 * 27.0 * voxel_volume);
  expect_closed_and_consistent(mesh);
  // The corners of the block are where the sform puts index (0.5 .. 3.5)^3.
  Box expected = Box::empty();
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector4d index(c & 1 ? 3.5 : 0.5, c & 2 ? 3.5 : 0.5, c & 4 ? 3.5 : 0.5, 1.0);
    expected.extend(Vec3((sform() * index).head<3>()));
  }
  const Box box = bounds(mesh);
  EXPECT_TRUE(box.min.isApprox(expected.min, 1e-12)) << box.min.transpose();
  EXPECT_TRUE(box.max.isApprox(expected.max, 1e-12)) << box.max.transpose();
}

TEST(Labelmap, VoxelsTouchingAtAnEdgeShareItsTwoCorners) {
  Labelmap map = empty_map(2, 2, 1);
  set(map, 0, 0, 0, 1);
  set(map, 1, 1, 0, 1);
  set(map, 1, 0, 0, 3);  // another label: not part of the surface
  const TriangleMesh mesh = label_surface(map, 1);
  EXPECT_EQ(mesh.vertices.size(), 14u);
  EXPECT_EQ(mesh.triangles.size(), 24u);
  EXPECT_DOUBLE_EQ(signed_volume(mesh), 2.0);
  expect_closed_and_consistent(mesh);
}

TEST(Labelmap, AMirroringAffineStillGivesAnOutwardSurface) {
  Labelmap map = empty_map(4, 4, 4);
  set(map, 1, 1, 1, 6);
  set(map, 2, 1, 1, 6);
  set(map, 2, 2, 1, 6);
  // RAS from a LPS-ordered volume: x and y mirrored, 1.5 mm voxels.
  map.voxel_to_world = Eigen::Matrix4d::Identity();
  map.voxel_to_world.topLeftCorner<3, 3>() = Eigen::Vector3d(-1.5, 1.5, 1.5).asDiagonal();
  map.voxel_to_world.topRightCorner<3, 1>() = Eigen::Vector3d(100, -50, 10);
  const TriangleMesh mesh = label_surface(map, 6);
  EXPECT_NEAR(signed_volume(mesh), 3.0 * 1.5 * 1.5 * 1.5, 1e-12);
  expect_closed_and_consistent(mesh);
  const Box box = bounds(mesh);
  EXPECT_EQ(box.min, Vec3(100 - 1.5 * 2.5, -50 + 1.5 * 0.5, 10 + 1.5 * 0.5));
  EXPECT_EQ(box.max, Vec3(100 - 1.5 * 0.5, -50 + 1.5 * 2.5, 10 + 1.5 * 1.5));
}

TEST(Labelmap, AVoxelisedBallHasTheVolumeOfItsVoxels) {
  Labelmap map = empty_map(24, 20, 16);
  std::int64_t count = 0;
  for (int k = 0; k < 16; ++k)
    for (int j = 0; j < 20; ++j)
      for (int i = 0; i < 24; ++i) {
        const double r = std::hypot(i - 11.5, j - 9.5, (k - 7.5) * 1.3);
        if (r < 7.0) {
          set(map, i, j, k, 9);
          ++count;
        }
      }
  map.voxel_to_world = sform();
  const TriangleMesh mesh = label_surface(map, 9);
  const double voxel_volume = sform().topLeftCorner<3, 3>().determinant();
  EXPECT_EQ(label_voxel_count(map, 9), count);
  EXPECT_NEAR(signed_volume(mesh), count * voxel_volume, 1e-9 * count * voxel_volume);
  expect_closed_and_consistent(mesh);
}

TEST(Labelmap, ALabelNoVoxelCarriesGivesAnEmptySurface) {
  const Labelmap map = empty_map(3, 3, 3);
  const TriangleMesh mesh = label_surface(map, 1);
  EXPECT_TRUE(mesh.vertices.empty());
  EXPECT_TRUE(mesh.triangles.empty());
}

TEST(Labelmap, LabelsThatDoNotFillTheDimsAreRejected) {
  Labelmap map = empty_map(3, 3, 3);
  map.labels.pop_back();
  EXPECT_THROW(label_surface(map, 0), std::invalid_argument);
  EXPECT_THROW(label_voxel_count(map, 0), std::invalid_argument);
}

}  // namespace
}  // namespace mirsplan
