#pragma once
// A pose: A's placement in B's frame (x_B = R x_A + t). Written on the command line as
// "tx ty tz rx ry rz": the translation, then the rotation vector (axis times angle, radians).
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

namespace catlas {

using Pose = Eigen::Isometry3d;

Pose poseFromVector(const std::array<double, 6>& v);
std::array<double, 6> poseToVector(const Pose& p);
// Parses "tx ty tz rx ry rz"; throws InputError on a malformed or non-finite value.
Pose parsePose(const std::string& text);
// Row-major 4x4, the form graph files and the CLI's JSON use.
std::array<double, 16> poseToRowMajor(const Pose& p);
Pose poseFromRowMajor(const std::array<double, 16>& m);
// A file of poses, one per line as the first three rows of the 4x4 (12 numbers); blank lines and
// lines starting with '#' are skipped. Throws InputError naming the file and line on a short or
// non-finite row, or when the file cannot be read (the fixtures of tests and benchmarks).
std::vector<Pose> readPoseRows(const std::string& path);
// Small motion: first translate by dt, then rotate by the rotation vector dr about the point c (B frame).
Pose applyTwist(const Pose& p, const Eigen::Vector3d& dt, const Eigen::Vector3d& dr, const Eigen::Vector3d& c);

}  // namespace catlas
