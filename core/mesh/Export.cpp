#include "core/mesh/Export.h"

#include "core/geometry/Error.h"
#include "core/mesh/MeshConversion.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <bit>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <type_traits>

namespace fm {
namespace {

static_assert(std::endian::native == std::endian::little,
              "binary STL/PLY writers assume a little-endian host");

std::string spaceTag(Frame frame) {
  return frame == Frame::Lps ? "SPACE=LPS" : "SPACE=RAS";
}

template <typename T>
void put(std::string& out, T value) {
  static_assert(std::is_trivially_copyable_v<T>);
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

struct Prepared {
  MeshArrays arrays;
  std::vector<Vec3> points;  ///< positions in the output frame
};

Prepared prepare(MeshArrays arrays, Frame frame) {
  Prepared p{std::move(arrays), {}};
  p.points.reserve(p.arrays.positions.size());
  for (const Vec3& x : p.arrays.positions) p.points.push_back(inFrame(x, frame));
  return p;
}

int pointIdOrMissing(const MeshArrays& a, std::size_t v) {
  return a.pointIds.empty() ? -1 : static_cast<int>(a.pointIds[v]);
}
int sliceOrMissing(const MeshArrays& a, std::size_t v) {
  return a.slices.empty() ? -1 : a.slices[v];
}

std::string encodeStl(const Prepared& p, Frame frame, const std::string& description) {
  // The 80-byte header must not start with "solid": readers would take the file for ASCII STL.
  std::string header = "FragMesh " + spaceTag(frame) + " " + description;
  header.resize(80, ' ');
  std::string out = header;
  const auto& tris = p.arrays.soup.triangles;
  put(out, static_cast<std::uint32_t>(tris.size()));
  for (const Triangle& t : tris) {
    const Vec3 &a = p.points[t[0]], &b = p.points[t[1]], &c = p.points[t[2]];
    const Vec3 n = (b - a).cross(c - a).normalized();
    for (const Vec3* v : {&n, &a, &b, &c}) {
      for (int k = 0; k < 3; ++k) put(out, static_cast<float>((*v)[k]));
    }
    put(out, std::uint16_t{0});
  }
  return out;
}

std::string encodePly(const Prepared& p, Frame frame, const std::string& description) {
  const auto& a = p.arrays;
  std::string out =
      "ply\nformat binary_little_endian 1.0\ncomment " + description + "\ncomment " +
      spaceTag(frame) + "\nelement vertex " + std::to_string(p.points.size()) +
      "\nproperty double x\nproperty double y\nproperty double z\n"
      "property int point_id\nproperty int slice\n"
      "element face " +
      std::to_string(a.soup.size()) +
      "\nproperty list uchar int vertex_indices\nproperty int cone\nproperty int step\n"
      "end_header\n";
  for (std::size_t v = 0; v < p.points.size(); ++v) {
    for (int k = 0; k < 3; ++k) put(out, p.points[v][k]);
    put(out, static_cast<std::int32_t>(pointIdOrMissing(a, v)));
    put(out, static_cast<std::int32_t>(sliceOrMissing(a, v)));
  }
  for (std::size_t f = 0; f < a.soup.size(); ++f) {
    put(out, std::uint8_t{3});
    for (PointId v : a.soup.triangles[f]) put(out, static_cast<std::int32_t>(v));
    put(out, static_cast<std::int32_t>(a.soup.cone[f]));
    put(out, static_cast<std::int32_t>(a.soup.step[f]));
  }
  return out;
}

std::string encodeObj(const Prepared& p, Frame frame, const std::string& description) {
  std::string out = "# " + description + "\n# " + spaceTag(frame) + "\n";
  for (const Vec3& x : p.points) {
    out += "v " + number(x.x()) + " " + number(x.y()) + " " + number(x.z()) + "\n";
  }
  for (const Triangle& t : p.arrays.soup.triangles) {
    out += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " +
           std::to_string(t[2] + 1) + "\n";
  }
  return out;
}

template <typename Range>
void vtpArray(std::string& out, const char* type, const char* name, int components,
              const Range& values) {
  out += std::string("        <DataArray type=\"") + type + "\" Name=\"" + name +
         "\" NumberOfComponents=\"" + std::to_string(components) + "\" format=\"ascii\">\n";
  std::size_t column = 0;
  for (const auto& v : values) {
    out += (column++ % 12 == 0 ? "          " : " ");
    if constexpr (std::is_floating_point_v<std::decay_t<decltype(v)>>) {
      out += number(v);
    } else {
      out += std::to_string(v);
    }
    if (column % 12 == 0) out += "\n";
  }
  if (column % 12 != 0) out += "\n";
  out += "        </DataArray>\n";
}

std::string xmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// A VTK ASCII string array holds each string as its character codes, ended by 0.
std::string vtkStringCodes(const std::string& s) {
  std::string out;
  for (unsigned char c : s) out += std::to_string(static_cast<int>(c)) + " ";
  return out + "0";
}

std::string encodeVtp(const Prepared& p, Frame frame, const std::string& description) {
  const auto& a = p.arrays;
  const std::size_t nv = p.points.size(), nf = a.soup.size();
  std::vector<double> coords;
  coords.reserve(3 * nv);
  std::vector<int> pointIds(nv), slices(nv);
  for (std::size_t v = 0; v < nv; ++v) {
    coords.insert(coords.end(), {p.points[v].x(), p.points[v].y(), p.points[v].z()});
    pointIds[v] = pointIdOrMissing(a, v);
    slices[v] = sliceOrMissing(a, v);
  }
  std::vector<std::int64_t> connectivity, offsets;
  for (std::size_t f = 0; f < nf; ++f) {
    for (PointId v : a.soup.triangles[f]) connectivity.push_back(v);
    offsets.push_back(static_cast<std::int64_t>(3 * (f + 1)));
  }
  const std::string space = frame == Frame::Lps ? "LPS" : "RAS";
  std::string out = "<?xml version=\"1.0\"?>\n<!-- " + xmlEscape(description) + " " +
                    spaceTag(frame) +
                    " -->\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
                    "header_type=\"UInt64\">\n  <PolyData>\n    <FieldData>\n"
                    "      <DataArray type=\"String\" Name=\"SPACE\" NumberOfTuples=\"1\" "
                    "format=\"ascii\">\n        " +
                    vtkStringCodes(space) + "\n      </DataArray>\n    </FieldData>\n";
  out += "    <Piece NumberOfPoints=\"" + std::to_string(nv) +
         "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"" +
         std::to_string(nf) + "\">\n";
  out += "      <PointData Scalars=\"point_id\">\n";
  vtpArray(out, "Int32", "point_id", 1, pointIds);
  vtpArray(out, "Int32", "slice", 1, slices);
  out += "      </PointData>\n      <CellData Scalars=\"cone\">\n";
  vtpArray(out, "Int32", "cone", 1, a.soup.cone);
  vtpArray(out, "Int32", "step", 1, a.soup.step);
  out += "      </CellData>\n      <Points>\n";
  vtpArray(out, "Float64", "Points", 3, coords);
  out += "      </Points>\n      <Polys>\n";
  vtpArray(out, "Int64", "connectivity", 1, connectivity);
  vtpArray(out, "Int64", "offsets", 1, offsets);
  out += "      </Polys>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  return out;
}

std::string encode(MeshArrays arrays, MeshFormat format, Frame frame,
                   const std::string& description) {
  const Prepared p = prepare(std::move(arrays), frame);
  switch (format) {
    case MeshFormat::Stl:
      return encodeStl(p, frame, description);
    case MeshFormat::Ply:
      return encodePly(p, frame, description);
    case MeshFormat::Obj:
      return encodeObj(p, frame, description);
    case MeshFormat::Vtp:
      return encodeVtp(p, frame, description);
  }
  return {};
}

}  // namespace

Vec3 inFrame(const Vec3& p, Frame frame) {
  return frame == Frame::Lps ? p : Vec3(-p.x(), -p.y(), p.z());
}

std::optional<MeshFormat> formatFromExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".stl") return MeshFormat::Stl;
  if (ext == ".ply") return MeshFormat::Ply;
  if (ext == ".obj") return MeshFormat::Obj;
  if (ext == ".vtp") return MeshFormat::Vtp;
  return std::nullopt;
}

std::string encodeMesh(const TriMesh& mesh, MeshFormat format, Frame frame,
                       const std::string& description) {
  return encode(fromOpenMesh(mesh), format, frame, description);
}

namespace {

MeshFormat formatOf(const std::filesystem::path& target, const ExportOptions& options) {
  const std::optional<MeshFormat> format =
      options.format ? options.format : formatFromExtension(target);
  if (!format) {
    throw InputError("cannot tell the mesh format of " + target.string() +
                     ": use the extension .stl, .ply, .obj or .vtp");
  }
  return *format;
}

/// A mesh with no triangles is no surface: written, it would look like an export that worked.
void refuseEmpty(std::size_t triangles, const std::filesystem::path& target) {
  if (triangles == 0)
    throw InputError("the mesh for " + target.string() +
                     " has no triangles: nothing was written (its piece was not meshed)");
}

void writeBytes(const std::filesystem::path& target, const std::string& bytes,
                const ExportOptions& options) {
  AtomicWriteOptions atomic;
  atomic.protectedPaths = options.protectedPaths;
  atomic.write = options.write;
  if (options.stage)
    options.stage->stage(target, bytes, atomic);
  else
    writeFileAtomically(target, bytes, atomic);
}

}  // namespace

void exportMesh(const TriMesh& mesh, const std::filesystem::path& target,
                const ExportOptions& options) {
  const MeshFormat format = formatOf(target, options);
  // Refused before encoding: a protected target is an error whatever the mesh.
  refuseProtectedTarget(target, options.protectedPaths);
  refuseEmpty(mesh.n_faces(), target);
  writeBytes(target, encode(fromOpenMesh(mesh), format, options.frame, options.description),
             options);
}

void exportMesh(const PointCloud& cloud, const TriangleSoup& soup,
                const std::filesystem::path& target, const ExportOptions& options) {
  const MeshFormat format = formatOf(target, options);
  refuseProtectedTarget(target, options.protectedPaths);
  refuseEmpty(soup.size(), target);
  writeBytes(target, encode(arraysOf(cloud, soup), format, options.frame, options.description),
             options);
}

}  // namespace fm
