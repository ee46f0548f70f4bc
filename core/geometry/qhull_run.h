// One qhull run on a point set, shared by the scene's hulls and the
// decomposition's: the points copied into qhull's layout, its errors caught
// in memory, `read(qh)` called while the result is alive, everything freed.
#pragma once

#include <string>
#include <vector>

#include <mirsplan/geometry.h>

#include "geometry/qhull_errors.h"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace mirsplan {

// `flags` as qhull's command line ("qhull Qt"). False when qhull failed
// (then `read` was not called and *error holds qhull's first error line).
template <typename Read>
bool run_qhull(const std::vector<Vec3>& points, const char* flags, Read read,
               std::string* error = nullptr) {
  std::vector<coordT> coords(points.size() * 3);
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < 3; ++k) coords[3 * i + k] = points[i][k];
  std::string options = flags;  // qh_new_qhull takes a mutable char*
  QhullErrorCapture errors;
  qhT storage;
  qhT* qh = &storage;
  qh_zero(qh, errors.file());
  const int code = qh_new_qhull(qh, 3, static_cast<int>(points.size()), coords.data(), False,
                                options.data(), nullptr, errors.file());
  if (code == 0)
    read(qh);
  else if (error)
    *error = errors.first_line();
  qh_freeqhull(qh, !qh_ALL);
  int curlong, totlong;
  qh_memfreeshort(qh, &curlong, &totlong);
  return code == 0;
}

}  // namespace mirsplan
