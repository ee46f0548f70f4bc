#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <mirsplan/anatomy_files.h>

namespace mirsplan {
namespace {

// A cube of side 10 with its corner at (1, 2, 3): corner c has coordinates
// from its bits; two outward triangles a face.
std::array<float, 3> corner(int c) {
  return {1.0f + 10.0f * (c & 1), 2.0f + 10.0f * ((c >> 1) & 1), 3.0f + 10.0f * ((c >> 2) & 1)};
}
const std::vector<std::array<int, 3>> kCubeTriangles = {
    {0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6},   // z = 3 (down), z = 13 (up)
    {0, 1, 5}, {0, 5, 4}, {2, 6, 7}, {2, 7, 3},   // y = 2, y = 12
    {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};  // x = 1, x = 11

void put_u32(std::string& out, std::uint32_t v) {
  for (int b = 0; b < 4; ++b) out.push_back(static_cast<char>(v >> (8 * b) & 0xff));
}
void put_float(std::string& out, float f) {
  std::uint32_t bits;
  std::memcpy(&bits, &f, 4);
  put_u32(out, bits);
}

std::string binary_stl(const std::string& header_text, float poison = 0.0f) {
  std::string out = header_text;
  out.resize(80, '\0');
  put_u32(out, static_cast<std::uint32_t>(kCubeTriangles.size()));
  bool poisoned = false;
  for (const auto& t : kCubeTriangles) {
    for (int n = 0; n < 3; ++n) put_float(out, 0.0f);  // normal: not used
    for (int c : t) {
      std::array<float, 3> p = corner(c);
      if (poison != 0.0f && !poisoned) {
        p[1] = poison;
        poisoned = true;
      }
      for (float x : p) put_float(out, x);
    }
    out += std::string(2, '\0');
  }
  return out;
}

std::string ascii_stl(const std::string& name) {
  std::ostringstream out;
  out << "solid " << name << "\n";
  for (const auto& t : kCubeTriangles) {
    out << "  facet normal 0 0 0\n    outer loop\n";
    for (int c : t) {
      const auto p = corner(c);
      out << "      vertex " << p[0] << " " << p[1] << " " << p[2] << "\n";
    }
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid " << name << "\n";
  return out.str();
}

std::string obj(const std::string& comments) {
  std::ostringstream out;
  out << comments;
  for (int c = 0; c < 8; ++c) {
    const auto p = corner(c);
    out << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
  }
  // Quads, as OBJ writers like: the reader fans them.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    out << "f " << q[0] + 1 << " " << q[1] + 1 << " " << q[2] + 1 << " " << q[3] + 1 << "\n";
  }
  return out.str();
}

std::string ply(const std::string& comments) {
  std::ostringstream out;
  out << "ply\nformat ascii 1.0\n"
      << comments << "element vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
      << "element face 12\nproperty list uchar int vertex_indices\nend_header\n";
  for (int c = 0; c < 8; ++c) {
    const auto p = corner(c);
    out << p[0] << " " << p[1] << " " << p[2] << "\n";
  }
  for (const auto& t : kCubeTriangles) out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  return out.str();
}

void expect_cube(const TriangleMesh& mesh) {
  EXPECT_EQ(mesh.vertices.size(), 8u);
  EXPECT_EQ(mesh.triangles.size(), 12u);
  EXPECT_NEAR(signed_volume(mesh), 1000.0, 1e-9);
  const Box box = bounds(mesh);
  EXPECT_EQ(box.min, Vec3(1, 2, 3));
  EXPECT_EQ(box.max, Vec3(11, 12, 13));
}

std::string error_of(const std::string& bytes, MeshFormat format) {
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  std::string what;
  try {
    read_mesh(bytes, format);
  } catch (const AnatomyFileError& e) {
    what = e.what();
  }
  // The libraries say nothing of their own: the message is the caller's to report.
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  if (what.empty()) ADD_FAILURE() << "no AnatomyFileError";
  return what;
}

TEST(MeshReader, FormatsFollowTheExtension) {
  EXPECT_EQ(mesh_format_of("liver.stl"), MeshFormat::stl);
  EXPECT_EQ(mesh_format_of("dir.v2/Liver.STL"), MeshFormat::stl);
  EXPECT_EQ(mesh_format_of("colon.obj"), MeshFormat::obj);
  EXPECT_EQ(mesh_format_of("spleen.Ply"), MeshFormat::ply);
  EXPECT_EQ(mesh_format_of("seg.nii.gz"), std::nullopt);
  EXPECT_EQ(mesh_format_of("stl"), std::nullopt);
}

TEST(MeshReader, BinaryAndAsciiStlOfACubeGiveTheSameMesh) {
  const MeshFile binary = read_mesh(binary_stl("made by a test"), MeshFormat::stl);
  const MeshFile ascii = read_mesh(ascii_stl("cube"), MeshFormat::stl);
  expect_cube(binary.mesh);
  expect_cube(ascii.mesh);
  EXPECT_EQ(binary.mesh.vertices, ascii.mesh.vertices);
  EXPECT_EQ(binary.mesh.triangles, ascii.mesh.triangles);
  EXPECT_EQ(binary.space, std::nullopt);
  EXPECT_EQ(ascii.space, std::nullopt);
}

TEST(MeshReader, ABinaryHeaderThatBeginsWithSolidIsStillBinary) {
  const MeshFile file = read_mesh(binary_stl("solid cube SPACE=LPS"), MeshFormat::stl);
  expect_cube(file.mesh);
  EXPECT_EQ(file.space, "LPS");
}

TEST(MeshReader, ObjAndPlyCubesAreReadWithTheirFacesJoined) {
  const MeshFile o = read_mesh(obj(""), MeshFormat::obj);
  const MeshFile p = read_mesh(ply(""), MeshFormat::ply);
  expect_cube(o.mesh);
  expect_cube(p.mesh);
  EXPECT_EQ(o.space, std::nullopt);
  EXPECT_EQ(p.space, std::nullopt);
}

// The cube of ply() in a binary encoding: float coordinates, uchar counts,
// int indices, each in the given byte order.
std::string binary_ply(bool big_endian) {
  std::string out = std::string("ply\nformat ") +
                    (big_endian ? "binary_big_endian" : "binary_little_endian") +
                    " 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
                    "property float z\nelement face 12\nproperty list uchar int vertex_indices\n"
                    "end_header\n";
  const auto put = [&](const void* value, std::size_t n) {
    std::string raw(static_cast<const char*>(value), n);
    if (big_endian) std::reverse(raw.begin(), raw.end());  // this machine is little-endian
    out += raw;
  };
  for (int c = 0; c < 8; ++c)
    for (const double x : corner(c)) {
      const float f = static_cast<float>(x);
      put(&f, 4);
    }
  for (const auto& t : kCubeTriangles) {
    out += '\3';
    for (const int i : t) put(&i, 4);
  }
  return out;
}

TEST(MeshReader, BinaryPlyInEitherByteOrderEqualsTheAsciiOne) {
  const MeshFile ascii = read_mesh(ply(""), MeshFormat::ply);
  for (const bool big : {false, true}) {
    const MeshFile binary = read_mesh(binary_ply(big), MeshFormat::ply);
    expect_cube(binary.mesh);
    EXPECT_EQ(binary.mesh.vertices, ascii.mesh.vertices) << big;
    EXPECT_EQ(binary.mesh.triangles, ascii.mesh.triangles) << big;
  }
}

TEST(MeshReader, PlyPolygonsAreFannedAndOtherElementsSkipped) {
  // The cube as six quads, with a colour on each vertex and an edge element.
  std::ostringstream out;
  out << "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty uchar red\n"
         "property float y\nproperty float z\nelement edge 1\nproperty int vertex1\n"
         "property int vertex2\nelement face 6\nproperty list uchar uint vertex_index\n"
         "end_header\n";
  for (int c = 0; c < 8; ++c) {
    const auto p = corner(c);
    out << p[0] << " 255 " << p[1] << " " << p[2] << "\n";
  }
  out << "0 1\n";
  const std::string text = obj("");  // its quads, 1-based after "f"
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("f ", 0) != 0) continue;
    std::istringstream f(line.substr(2));
    out << "4";
    for (int i; f >> i;) out << " " << i - 1;
    out << "\n";
  }
  const MeshFile file = read_mesh(out.str(), MeshFormat::ply);
  expect_cube(file.mesh);
}

TEST(MeshReader, PlyCountsAndIndicesAreCheckedAgainstTheFile) {
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string corners = "0 0 0\n1 0 0\n0 1 0\n";
  EXPECT_EQ(error_of(header + corners + "3 0 1 3\n", MeshFormat::ply),
            "a face refers to vertex 3 of 3");
  EXPECT_EQ(error_of(header + corners + "3 0 -1 2\n", MeshFormat::ply),
            "a face refers to vertex -1 of 3");
  EXPECT_EQ(error_of(header + corners + "3 0 1\n", MeshFormat::ply),
            "not a readable PLY file: the data ends before the header's elements do (truncated?)");
  EXPECT_EQ(error_of(header + corners + "200000000 0 1 2\n", MeshFormat::ply),
            "not a readable PLY file: a list's length 200000000.000000 is not a count the file "
            "holds");
  std::string huge = header;
  huge.replace(huge.find("vertex 3"), 8, "vertex 4000000000");
  EXPECT_EQ(error_of(huge + corners, MeshFormat::ply),
            "not a readable PLY file: the header declares 4000000000 vertex items, more than the "
            "file's 18 bytes hold");
  EXPECT_EQ(error_of(header, MeshFormat::ply),
            "not a readable PLY file: the header declares 3 vertex items, more than the file's 0 "
            "bytes hold");
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nelement vertex 3\n", MeshFormat::ply),
            "not a readable PLY file: its header has no end_header line (truncated?)");
  EXPECT_EQ(error_of("ply\nformat ascii 2.0\nend_header\n", MeshFormat::ply),
            "not a readable PLY file: its format line is not 'format <encoding> 1.0'");
  EXPECT_EQ(error_of(header + "0 0 nan\n1 0 0\n0 1 0\n3 0 1 2\n", MeshFormat::ply),
            "a vertex has a non-finite coordinate (NaN or infinite)");
}

TEST(MeshReader, AsciiStlMaySplitTheSurfaceIntoSolidsAndWriteNumbersAnyWay) {
  // The cube's triangles in two solids, keywords in capitals, numbers with a
  // sign and an exponent: the same mesh as the binary file.
  std::string text = ascii_stl("top");
  const std::size_t half = text.find("  facet", text.find("endfacet", text.find("endfacet") + 1));
  text.insert(half, "endsolid top\nSOLID bottom\n");
  std::size_t at = 0;
  while ((at = text.find("vertex 1 ", at)) != std::string::npos)
    text.replace(at, 9, "VERTEX +0.1e1 ");
  const MeshFile file = read_mesh(text, MeshFormat::stl);
  expect_cube(file.mesh);
  EXPECT_EQ(file.mesh.vertices, read_mesh(binary_stl("x"), MeshFormat::stl).mesh.vertices);
}

TEST(MeshReader, AsciiStlErrorsNameTheLine) {
  const std::string cube = ascii_stl("cube");
  std::string four = cube;
  four.insert(four.find("    endloop"), "      vertex 0 0 0\n");
  EXPECT_EQ(error_of(four, MeshFormat::stl),
            "not a readable STL file: line 7: expected 'endloop', found 'vertex'");
  std::string bad = cube;
  bad.replace(bad.find("vertex 1 2 3"), 12, "vertex 1 2 x3");
  EXPECT_EQ(error_of(bad, MeshFormat::stl),
            "not a readable STL file: line 4: expected a number, found 'x3'");
  EXPECT_EQ(error_of(cube.substr(0, cube.rfind("endsolid")), MeshFormat::stl),
            "not a readable STL file: line 85: expected 'facet' or 'endsolid', found the end of "
            "the file");
  EXPECT_EQ(error_of(cube + "garbage", MeshFormat::stl),
            "not a readable STL file: line 87: expected 'solid', found 'garbage'");
  EXPECT_EQ(error_of("solid x\n  facet normal 0 0 nan\n", MeshFormat::stl),
            "not a readable STL file: line 2: expected 'outer', found the end of the file");
  EXPECT_EQ(error_of("solid x\nfacet normal 0 0 1 outer loop vertex 0 0 0 vertex 1 0 0 vertex 0 "
                     "inf 0 endloop endfacet endsolid\n",
                     MeshFormat::stl),
            "a vertex has a non-finite coordinate (NaN or infinite)");
}

TEST(MeshReader, ObjTakesEveryCornerFormNegativeIndicesAndContinuedLines) {
  // The cube again: colours after the coordinates, texture and normal
  // indices on the corners, relative indices, a statement over two lines,
  // comments, and statements that are skipped.
  std::ostringstream out;
  out << "mtllib cube.mtl\no cube\n";
  for (int c = 0; c < 8; ++c) {
    const auto p = corner(c);
    out << "v " << p[0] << " " << p[1] << " " << p[2] << " 0.5 0.5 0.5  # corner " << c << "\n";
  }
  out << "vt 0 0\nvn 0 0 1\ng faces\nusemtl skin\ns 1\nl 1 2\n";
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  out << "f " << quads[0][0] + 1 << "/1/1 " << quads[0][1] + 1 << "/1/1 " << quads[0][2] + 1
      << "/1/1 " << quads[0][3] + 1 << "/1/1\n";
  out << "f " << quads[1][0] + 1 << "//1 " << quads[1][1] + 1 << "//1 \\\n  " << quads[1][2] + 1
      << "//1 " << quads[1][3] + 1 << "//1\n";
  for (int q = 2; q < 6; ++q) {
    out << "f";
    for (int k = 0; k < 4; ++k) out << " " << quads[q][k] - 8 << "/1";
    out << "\n";
  }
  const MeshFile file = read_mesh(out.str(), MeshFormat::obj);
  expect_cube(file.mesh);
  const MeshFile plain = read_mesh(obj(""), MeshFormat::obj);
  EXPECT_EQ(file.mesh.vertices, plain.mesh.vertices);
  EXPECT_EQ(file.mesh.triangles, plain.mesh.triangles);
}

TEST(MeshReader, ObjVerticesComeInTheOrderTheFacesUseThem) {
  // Unused vertices are left out; the first face's corners come first.
  const MeshFile file =
      read_mesh("v 9 9 9\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 4 3 2\nf 2 3 5\n", MeshFormat::obj);
  EXPECT_EQ(file.mesh.vertices, (std::vector<Vec3>{{0, 1, 0}, {1, 0, 0}, {0, 0, 0}, {0, 0, 1}}));
  EXPECT_EQ(file.mesh.triangles, (std::vector<std::array<int, 3>>{{0, 1, 2}, {2, 1, 3}}));
}

TEST(MeshReader, ObjErrorsNameTheLine) {
  const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  EXPECT_EQ(error_of(v + "f 1 2 4\n", MeshFormat::obj),
            "not a readable OBJ file: line 4: a face refers to vertex 4 of 3");
  EXPECT_EQ(error_of(v + "f 1 2 -4\n", MeshFormat::obj),
            "not a readable OBJ file: line 4: a face refers to vertex 0 of 3");
  EXPECT_EQ(error_of(v + "f 1 0 2\n", MeshFormat::obj),
            "not a readable OBJ file: line 4: vertex number 0 (OBJ counts vertices from 1)");
  EXPECT_EQ(error_of(v + "f 1 2\n", MeshFormat::obj),
            "not a readable OBJ file: line 4: a face needs at least three corners");
  EXPECT_EQ(error_of(v + "f 1 two 3\n", MeshFormat::obj),
            "not a readable OBJ file: line 4: 'two' is not a vertex number");
  EXPECT_EQ(error_of("v 0 0\n", MeshFormat::obj),
            "not a readable OBJ file: line 1: a vertex needs three coordinates");
  EXPECT_EQ(error_of("# a\nv 0 \\\n 0 z\n", MeshFormat::obj),
            "not a readable OBJ file: line 2: 'z' is not a coordinate");
  EXPECT_EQ(error_of(v + "v nan 0 0\nf 1 2 4\n", MeshFormat::obj),
            "a vertex has a non-finite coordinate (NaN or infinite)");
  EXPECT_EQ(error_of(v, MeshFormat::obj), "the OBJ file has no triangles");
}

TEST(MeshReader, TheSpaceNoteIsFoundWhereSlicerWritesIt) {
  EXPECT_EQ(read_mesh(binary_stl("3D Slicer output. SPACE=RAS"), MeshFormat::stl).space, "RAS");
  EXPECT_EQ(read_mesh(ascii_stl("liver SPACE=RAS"), MeshFormat::stl).space, "RAS");
  EXPECT_EQ(read_mesh(obj("# Slicer\n# SPACE=LPS\n"), MeshFormat::obj).space, "LPS");
  EXPECT_EQ(read_mesh(ply("comment SPACE=RAS\n"), MeshFormat::ply).space, "RAS");
  // Not a header note: after the first statement, or a PLY comment without one.
  EXPECT_EQ(read_mesh(obj("o cube\n# SPACE=RAS\n"), MeshFormat::obj).space, std::nullopt);
  EXPECT_EQ(read_mesh(ply("comment made by a test\n"), MeshFormat::ply).space, std::nullopt);
}

TEST(MeshReader, EmptyTruncatedAndGarbageFilesAreRejected) {
  EXPECT_EQ(error_of("", MeshFormat::stl), "the file is empty");
  const std::string whole = binary_stl("cube");
  EXPECT_EQ(error_of(whole.substr(0, whole.size() - 7), MeshFormat::stl),
            "binary STL of the wrong size: its header announces 12 triangles (684 bytes), the "
            "file has 677 bytes (truncated?)");
  EXPECT_NE(error_of(whole.substr(0, 40), MeshFormat::stl).find("shorter than a binary STL"),
            std::string::npos);
  std::string garbage(300, '\0');
  for (std::size_t i = 0; i < garbage.size(); ++i) garbage[i] = static_cast<char>(i * 37 + 11);
  EXPECT_NE(error_of(garbage, MeshFormat::stl), "");
  EXPECT_NE(error_of(garbage, MeshFormat::ply), "");
  EXPECT_NE(error_of(garbage, MeshFormat::obj), "");
}

TEST(MeshReader, ANonFiniteCoordinateIsRejected) {
  EXPECT_EQ(error_of(binary_stl("cube", std::numeric_limits<float>::quiet_NaN()), MeshFormat::stl),
            "a vertex has a non-finite coordinate (NaN or infinite)");
  EXPECT_EQ(error_of(binary_stl("cube", std::numeric_limits<float>::infinity()), MeshFormat::stl),
            "a vertex has a non-finite coordinate (NaN or infinite)");
}

TEST(MeshReader, AFileWithoutFacesIsRejected) {
  EXPECT_NE(error_of("v 0 0 0\nv 1 0 0\nv 0 1 0\n", MeshFormat::obj), "");
  const std::string no_faces = binary_stl("cube").substr(0, 80) + std::string(4, '\0');
  EXPECT_NE(error_of(no_faces, MeshFormat::stl), "");
  EXPECT_NE(error_of("solid empty\nendsolid empty\n", MeshFormat::stl), "");
}

}  // namespace
}  // namespace mirsplan
