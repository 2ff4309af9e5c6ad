#include "contact/pose.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "io/input_error.h"

namespace catlas {

Pose poseFromVector(const std::array<double, 6>& v) {
  Pose p = Pose::Identity();
  const Eigen::Vector3d r(v[3], v[4], v[5]);
  const double angle = r.norm();
  if (angle > 0) p.linear() = Eigen::AngleAxisd(angle, r / angle).toRotationMatrix();
  p.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  return p;
}

std::array<double, 6> poseToVector(const Pose& p) {
  const Eigen::AngleAxisd aa(p.linear());
  const Eigen::Vector3d r = aa.axis() * aa.angle();
  const Eigen::Vector3d t = p.translation();
  return {t.x(), t.y(), t.z(), r.x(), r.y(), r.z()};
}

Pose parsePose(const std::string& text) {
  std::istringstream in(text);
  std::array<double, 6> v{};
  InputLocation where{"", 0, "pose", text};
  for (int i = 0; i < 6; ++i) {
    std::string tok;
    if (!(in >> tok)) throw InputError(where, "a pose needs six numbers: tx ty tz rx ry rz");
    try {
      size_t used = 0;
      v[i] = std::stod(tok, &used);
      if (used != tok.size()) throw std::invalid_argument(tok);
    } catch (const std::exception&) {
      throw InputError(where, "'" + tok + "' is not a number");
    }
    if (!std::isfinite(v[i])) throw InputError(where, "value " + std::to_string(i + 1) + " is not finite");
  }
  std::string extra;
  if (in >> extra) throw InputError(where, "a pose has exactly six numbers; '" + extra + "' is one too many");
  return poseFromVector(v);
}

std::array<double, 16> poseToRowMajor(const Pose& p) {
  std::array<double, 16> m{};
  const Eigen::Matrix4d mat = p.matrix();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[r * 4 + c] = mat(r, c);
  return m;
}

Pose poseFromRowMajor(const std::array<double, 16>& m) {
  Eigen::Matrix4d mat;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) mat(r, c) = m[r * 4 + c];
  Pose p = Pose::Identity();
  const Eigen::Matrix3d R = mat.topLeftCorner<3, 3>();
  p.translation() = mat.topRightCorner<3, 1>();
  // A rotation written at full precision (our own files) is taken bit for bit, so a resumed run
  // starts from exactly the poses the interrupted one had. Composed motion steps leave rotations
  // some 1e-14 off orthonormal, hence the bound; rounded numbers are re-orthonormalised.
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-10 && R.determinant() > 0) {
    p.linear() = R;
    return p;
  }
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  p.linear() = svd.matrixU() * svd.matrixV().transpose();
  return p;
}

Pose applyTwist(const Pose& p, const Eigen::Vector3d& dt, const Eigen::Vector3d& dr, const Eigen::Vector3d& c) {
  Pose step = Pose::Identity();
  const double angle = dr.norm();
  if (angle > 0) step.linear() = Eigen::AngleAxisd(angle, dr / angle).toRotationMatrix();
  const Eigen::Vector3d pivot = c + dt;
  step.translation() = pivot - step.linear() * pivot + dt;
  return step * p;
}

std::vector<Pose> readPoseRows(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError({path, 0, "poses", ""}, "cannot be read");
  std::vector<Pose> out;
  int lineNo = 0;
  for (std::string line; std::getline(in, line);) {
    ++lineNo;
    if (line.find_first_not_of(" \t") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    std::istringstream numbers(line);
    Pose p = Pose::Identity();
    for (int k = 0; k < 12; ++k) {
      double v = NAN;
      if (!(numbers >> v) || !std::isfinite(v))
        throw InputError({path, lineNo, "pose " + std::to_string(out.size() + 1), line}, "a pose is 12 finite numbers: the first three rows of its 4x4");
      p.matrix()(k / 4, k % 4) = v;
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace catlas
