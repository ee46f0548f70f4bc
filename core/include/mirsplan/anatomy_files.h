// Readers for the files a patient's anatomy comes in: organ surfaces (STL,
// OBJ, PLY, read by mirsplan itself) and CT labelmaps (NIfTI-1 and NIfTI-2, plain or
// gzip-compressed, through nifticlib). Both read from bytes in memory, so the
// CLI (files on disk) and the server (multipart uploads) share them. Link
// mirsplan::import. Coordinates are returned as the file has them: the caller
// converts units and frames.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include <mirsplan/labelmap.h>
#include <mirsplan/mesh.h>

namespace mirsplan {

// A file that cannot be read as what it claims to be: truncated, empty,
// unknown format, not finite, no triangles. what() says why, without the
// file's name (the caller knows it).
class AnatomyFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class MeshFormat { stl, obj, ply };

// The format a file name's extension names (case-insensitive ".stl", ".obj",
// ".ply"); nullopt for anything else.
std::optional<MeshFormat> mesh_format_of(const std::string& filename);

struct MeshFile {
  TriangleMesh mesh;  // identical vertices joined, every face a triangle
  // "RAS" or "LPS" when the file's header carries a SPACE=RAS / SPACE=LPS
  // note (3D Slicer writes one into STL headers and OBJ/PLY comments).
  std::optional<std::string> space;
};

MeshFile read_mesh(const std::string& bytes, MeshFormat format);

struct LabelmapFile {
  // voxel_to_world = the sform if sform_code > 0, else the qform, scaled from
  // the header's spatial unit (xyz_units) to millimetres.
  Labelmap labelmap;
  double millimetres_per_unit = 1.0;  // 1000 for metres, 0.001 for microns, else 1
  int nifti_version = 1;              // 1 or 2
  int sform_code = 0;
  int qform_code = 0;
  // As the header gives them (the qform from its quaternion, spacings and
  // qfac); identity when their code is 0.
  Eigen::Matrix4d sform = Eigen::Matrix4d::Identity();
  Eigen::Matrix4d qform = Eigen::Matrix4d::Identity();
  // When both codes are set: the largest distance (mm) between where the two
  // transforms put a corner voxel of the volume, in units of the smallest voxel
  // spacing (the shortest column of the sform). Above 0.5 they disagree by
  // more than half a voxel.
  std::optional<double> form_disagreement_voxels;
};

// NIfTI-1 or NIfTI-2, single file (.nii), plain or gzip-compressed (.nii.gz:
// recognised by its magic bytes, not its name). The world frame of NIfTI is
// RAS (scanner or aligned anatomical coordinates). Labels must be an integer
// data type (or float holding integers); 3-D only (a 4-D file with one volume
// is accepted). Throws AnatomyFileError.
LabelmapFile read_nifti(const std::string& bytes);

}  // namespace mirsplan
