// Patient coordinate frames named by three letters, one per axis, each the
// direction that axis points to: "LPS" (DICOM, 3D Slicer's model files: +x
// left, +y posterior, +z superior), "RAS" (NIfTI, 3D Slicer's world), or any
// other such code ("LSA": +x left, +y superior, +z anterior, the HuBMAP body
// frame). Scenes are in LPS millimetres.
#pragma once

#include <optional>
#include <string>

#include <Eigen/Core>

namespace mirsplan::api {

// The matrix taking coordinates in frame `code` to LPS (a signed axis
// permutation); nullopt when the code is not one letter of each of L/R, P/A,
// S/I.
std::optional<Eigen::Matrix3d> to_lps(const std::string& code);

}  // namespace mirsplan::api
