// Nearest points on a face across its seam. The block of samples/peg_in_hole has discs
// v (cos u, sin u) with u in [0, 2 pi]: their seam runs along y = 0, x > 0. A point just short of
// u = 2 pi, started from the coarse grid's u = 0 (the seam's two sides are the same points), must
// wrap round rather than stop on a boundary that is none: stopped there, a line contact of the peg
// lying across the seam read as three lines with gaps (fA0-L-fB4,3) until the sixteenth session.
#include <gtest/gtest.h>

#include "contact/analyse.h"
#include "contact/projection.h"
#include "sample_fixture.h"

namespace catlas {
namespace {

inline constexpr char kPegInHole[] = "peg_in_hole";
using ProjectionAcrossASeam = test::SampleSuite<kPegInHole>;

int faceNamed(const Object& o, const std::string& name) { return o.findElement(name)->index; }

TEST_F(ProjectionAcrossASeam, APointJustShortOfTheSeamIsOnTheDisc) {
  const Object& b = scene_->b;
  const int bottom = faceNamed(b, "fB4");  // the block's bottom disc, z = -3
  EXPECT_EQ(b.seams(b.faces[bottom].patches.front()), (std::array<bool, 2>{true, false}));
  for (const double y : {-0.01, -1e-6, 0.0, 1e-6, 0.01}) {
    const Projection on = projectToFace(b, bottom, Vec3(1, y, -3));
    EXPECT_LT(on.distance, 1e-12) << "y " << y;
    EXPECT_FALSE(on.onBoundary) << "y " << y << ": the seam is no boundary";
    const Projection below = projectToFace(b, bottom, Vec3(1, y, -3.1));
    EXPECT_NEAR(below.distance, 0.1, 1e-12) << "y " << y;
    EXPECT_NEAR((below.foot - Vec3(1, y, -3)).norm(), 0, 1e-12) << "y " << y;
  }
  // Where the disc does end, its rim is a boundary.
  EXPECT_TRUE(projectToFace(b, bottom, Vec3(3.5, -0.01, -3)).onBoundary);
}

// A point beside a disc's centre (the pole of its polar parameters) projects onto the disc, not
// onto the centre: from the coarse grid's start at the pole Newton could not turn the angle there,
// and every point within 0.06 of the centre on the far side kept the centre as its foot.
TEST_F(ProjectionAcrossASeam, APointBesideADiscsCentreIsOnTheDisc) {
  const Object& b = scene_->b;
  const int bottom = faceNamed(b, "fB4");
  for (const double r : {1e-4, 0.004, 0.03, 0.06})
    for (int k = 0; k < 8; ++k) {
      const double a = 2 * M_PI * (k + 0.3) / 8;
      const Vec3 q(r * std::cos(a), r * std::sin(a), -3);
      const Projection on = projectToFace(b, bottom, q);
      EXPECT_LT(on.distance, 1e-9) << "r " << r << " angle " << a;
      EXPECT_NEAR((on.foot - q).norm(), 0, 1e-9) << "r " << r << " angle " << a;
    }
}

TEST_F(ProjectionAcrossASeam, ThePegLyingAcrossTheBottomDiscsSeamTouchesAlongOneLine) {
  // Under the block, axis along x turned 0.01 about z: its lowest line crosses fB4's seam at x = 1.5.
  // Rotation vector of Rz(0.01) Ry(pi/2); the peg runs from x = -0.5 to 3.5, the disc ends at x = 3.
  const Pose pose = poseFromVector({1.5, 0, -4, -0.0078539757342644505, 1.5707820568715165, 0.0078539757342644505});
  const Analysis an = analyse(*model_, pose);
  ASSERT_FALSE(an.penetration);
  EXPECT_EQ(an.cf, cf("{(fA0-L-fB4,1)}")) << an.cf.text(scene_->a, scene_->b);
  ASSERT_EQ(an.regions.size(), 1u);
  ASSERT_EQ(an.regions[0].points.size(), 2u);
  const double x0 = std::min(an.regions[0].points[0].x(), an.regions[0].points[1].x());
  const double x1 = std::max(an.regions[0].points[0].x(), an.regions[0].points[1].x());
  EXPECT_NEAR(x0, 1.5 - 2 * std::cos(0.01), 1e-3) << "the peg's rim";
  EXPECT_NEAR(x1, 3, 1e-3) << "the disc's rim";
}

}  // namespace
}  // namespace catlas
