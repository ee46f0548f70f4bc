#include "import/patient_frame.h"

namespace mirsplan::api {

std::optional<Eigen::Matrix3d> to_lps(const std::string& code) {
  if (code.size() != 3) return std::nullopt;
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  bool used[3] = {false, false, false};
  for (int k = 0; k < 3; ++k) {
    int axis;
    double sign;
    switch (code[k]) {
      case 'L':
        axis = 0, sign = 1;
        break;
      case 'R':
        axis = 0, sign = -1;
        break;
      case 'P':
        axis = 1, sign = 1;
        break;
      case 'A':
        axis = 1, sign = -1;
        break;
      case 'S':
        axis = 2, sign = 1;
        break;
      case 'I':
        axis = 2, sign = -1;
        break;
      default:
        return std::nullopt;
    }
    if (used[axis]) return std::nullopt;
    used[axis] = true;
    m(axis, k) = sign;
  }
  return m;
}

}  // namespace mirsplan::api
