#include "io/mesh_import.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include "io/input_error.h"
#include "mesh/planar_faces.h"
#include "topology/brep_builder.h"

namespace catlas {
namespace {

struct FaceText {
  std::string name;
  std::vector<std::array<std::string, 3>> patches;  // x, y, z formulas on u, v in [0, 1]
};

struct MeshObject {
  std::vector<FaceText> faces;
  std::size_t triangles = 0, patches = 0;
};

// The shortest decimal within tol of x (tol is 1e-8 of the object's size): mesh coordinates are floats
// (assimp's ai_real), and 0.1f reads far better as "0.1" than as "0.100000001490116". The error is far
// inside the weld (1e-7), plane (1e-6) and join (1e-5) tolerances, and the same text is used in memory.
std::string number(double x, double tol) {
  char buf[40];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, x);
    if (std::abs(std::strtod(buf, nullptr) - x) <= tol) break;
  }
  return buf;
}

// a + b u + c v + d u v with zero terms left out and unit coefficients written bare: "-0.5 + u".
std::string bilinear(double a, double b, double c, double d, double zero, double tol) {
  std::string s;
  auto term = [&](double k, const char* var) {
    if (std::abs(k) <= zero) return;
    const bool first = s.empty();
    if (!first) s += k < 0 ? " - " : " + ";
    else if (k < 0) s += "-";
    const double m = std::abs(k);
    const std::string digits = number(m, tol);
    if (!*var) s += digits;
    else s += (digits == "1" ? std::string() : digits + "*") + var;
  };
  term(a, "");
  term(b, "u");
  term(c, "v");
  term(d, "u*v");
  return s.empty() ? "0" : s;
}

// The builder takes derived vertices closer than 1e-3 of the object's size for one (100 x its join
// tolerance), so a mesh with smaller features (a short edge, a thin step) would come out wrong: refuse.
void checkFeatureSize(const TriangleMesh& mesh, const std::vector<PlanarFace>& faces, const std::string& path) {
  const std::vector<int> corners = cornerVertices(mesh, faces);
  const double limit = 1.5 * 100 * kJoinTolerance * mesh.size();
  for (size_t i = 0; i < corners.size(); ++i)
    for (size_t k = i + 1; k < corners.size(); ++k) {
      const Vec3 &a = mesh.vertices[corners[i]], &b = mesh.vertices[corners[k]];
      if ((a - b).norm() >= limit) continue;
      std::ostringstream os;
      os.precision(6);
      os << "the corners (" << a.x() << ", " << a.y() << ", " << a.z() << ") and (" << b.x() << ", " << b.y() << ", " << b.z()
         << ") are " << (a - b).norm() << " apart, less than 1.5e-3 of the object's size (" << mesh.size()
         << "), which the B-rep builder cannot tell apart; remove such small features from the mesh";
      throw InputError({path, 0, "", ""}, os.str());
    }
}

// The builder finds where patch sides coincide by sampling each side at 129 points and taking a run of
// two samples within its join tolerance (1e-5 of the size) for a match. Two sides leaving one corner at
// a small angle theta are that close over their first sample when L / 128 * sin(theta) < tolerance (L
// the shorter side), and are then wrongly taken for a shared side: a fine polygon (a 128-gon cap) fails
// with "the faces cannot be oriented consistently". Refuse such meshes with the reason instead.
void checkSharpCorners(const std::vector<PlanarFace>& faces, double size, const std::string& role, const std::string& path) {
  struct Ray {
    Vec3 dir;
    double length;
    int face;
  };
  std::map<std::array<double, 3>, std::vector<Ray>> at;
  for (int f = 0; f < int(faces.size()); ++f)
    for (const PlanarPatch& p : faces[f].patches)
      for (int k = 0; k < 4; ++k) {
        const Vec3 &a = p.corners[k], &b = p.corners[(k + 1) % 4];
        const double length = (b - a).norm();
        if (length == 0) continue;  // a triangle's pole
        at[{a.x(), a.y(), a.z()}].push_back({(b - a) / length, length, f});
        at[{b.x(), b.y(), b.z()}].push_back({(a - b) / length, length, f});
      }
  const double tolerance = 1.25 * kJoinTolerance * size;  // a quarter more, for the refinement's slack
  for (const auto& [point, rays] : at)
    for (size_t i = 0; i < rays.size(); ++i)
      for (size_t k = i + 1; k < rays.size(); ++k) {
        const double sine = rays[i].dir.cross(rays[k].dir).norm();
        if (rays[i].dir.dot(rays[k].dir) < 0 || sine < 1e-9) continue;  // apart, or one line (a real match)
        if (std::min(rays[i].length, rays[k].length) / 128 * sine >= tolerance) continue;
        const int fa = rays[i].face, fb = rays[k].face;
        std::ostringstream os;
        os.precision(4);
        os << "face f" << role << fa << (fa != fb ? " and face f" + role + std::to_string(fb) : std::string()) << ": at ("
           << point[0] << ", " << point[1] << ", " << point[2] << ") two patch sides meet at "
           << std::asin(std::min(1.0, sine)) * 180 / M_PI
           << " degrees, too sharp for the B-rep builder to tell them apart (it samples a side at 1/128 of its length, "
              "within 1e-5 of the object's size); the mesh has too many short sides there (a fine polygon?): use a "
              "coarser mesh";
        throw InputError({path, 0, "", ""}, os.str());
      }
}

MeshObject meshObject(const std::string& path, const std::string& role, const MeshImportOptions& options) {
  TriangleMesh mesh = readMeshFile(path, options.read);
  checkClosedSolid(mesh, path);
  const std::vector<PlanarFace> faces = planarFaces(mesh);
  MeshObject out;
  out.triangles = mesh.triangles.size();
  for (const PlanarFace& f : faces) out.patches += f.patches.size();
  if (out.patches > options.maxPatches) {
    std::ostringstream os;
    os << "the mesh's " << out.triangles << " triangles give " << faces.size() << " planar faces (" << out.patches
       << " patches), more than the limit of " << options.maxPatches
       << " patches; Contact Atlas needs polyhedra with few faces: simplify the mesh first";
    throw InputError({path, 0, "", ""}, os.str());
  }
  checkFeatureSize(mesh, faces, path);
  checkSharpCorners(faces, mesh.size(), role, path);
  // Differences of coordinates leave rounding noise where a coefficient should be 0: drop it.
  const double zero = 1e-12 * std::max(mesh.size(), 1e-300), tol = 1e-8 * mesh.size();
  for (size_t k = 0; k < faces.size(); ++k) {
    FaceText ft;
    ft.name = "f" + role + std::to_string(k);
    for (const PlanarPatch& p : faces[k].patches) {
      const auto& q = p.corners;  // q00, q10, q11, q01
      std::array<std::string, 3> xyz;
      for (int c = 0; c < 3; ++c)
        xyz[c] = bilinear(q[0][c], q[1][c] - q[0][c], q[3][c] - q[0][c], q[2][c] - q[1][c] - q[3][c] + q[0][c], zero, tol);
      ft.patches.push_back(xyz);
    }
    out.faces.push_back(std::move(ft));
  }
  return out;
}

Object buildMeshObject(const MeshObject& m, const std::string& path, const std::string& role) {
  ObjectSpec spec;
  spec.role = role;
  spec.file = path;
  const Constants none;
  for (const FaceText& ft : m.faces) {
    FaceSpec fs;
    fs.name = ft.name;
    for (const auto& xyz : ft.patches) {
      fs.patches.emplace_back(Expression(xyz[0], none), Expression(xyz[1], none), Expression(xyz[2], none), Interval{0, 1},
                              Interval{0, 1});
      fs.patchLines.push_back(0);
    }
    spec.faces.push_back(std::move(fs));
  }
  return buildObject(std::move(spec));
}

}  // namespace

Object loadMeshObject(const std::string& path, const std::string& role, const MeshImportOptions& options) {
  return buildMeshObject(meshObject(path, role, options), path, role);
}

std::string meshObjectYaml(const std::string& path, const std::string& role, const MeshImportOptions& options,
                           std::string* summary) {
  const MeshObject m = meshObject(path, role, options);
  const Object o = buildMeshObject(m, path, role);
  std::ostringstream s;
  s << m.triangles << " triangles -> " << m.faces.size() << " planar faces, " << m.patches << " patches; " << o.edges.size()
    << " edges, " << o.vertices.size() << " vertices";
  if (summary) *summary = s.str();
  std::ostringstream y;
  const std::string file = std::filesystem::path(path).filename().string();
  y << "# Imported from " << file << " by catlas import-mesh: " << s.str() << ".\n"
    << "# Each patch is planar: s(u,v) = q00 + u (q10 - q00) + v (q01 - q00) + u v (q11 - q10 - q01 + q00);\n"
    << "# a triangle p0 p1 p2 is written with q01 = q00 (its side u = 0 is a pole at p0).\n"
    << "name: " << std::filesystem::path(path).stem().string() << "\n"
    << "source: \"mesh " << file << (options.read.scale != 1.0 ? ", scale " + number(options.read.scale, 1e-15 * options.read.scale) : "") << "\"\n"
    << "faces:\n";
  auto patchKeys = [&](const std::array<std::string, 3>& xyz, const std::string& indent) {
    y << indent << "x: " << xyz[0] << "\n" << indent << "y: " << xyz[1] << "\n" << indent << "z: " << xyz[2] << "\n"
      << indent << "u: [0, 1]\n" << indent << "v: [0, 1]\n";
  };
  for (const FaceText& ft : m.faces) {
    y << "  - name: " << ft.name << "\n";
    if (ft.patches.size() == 1) {
      patchKeys(ft.patches.front(), "    ");
      continue;
    }
    y << "    patches:\n";
    for (const auto& xyz : ft.patches) {
      y << "      - x: " << xyz[0] << "\n";
      y << "        y: " << xyz[1] << "\n        z: " << xyz[2] << "\n        u: [0, 1]\n        v: [0, 1]\n";
    }
  }
  return y.str();
}

}  // namespace catlas
