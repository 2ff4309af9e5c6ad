// The contact model's lookup of B's samples near a point (the broad phase of analyse()). Near a pole
// of a parametrisation the sample grid crowds; the lookup holds only enough of those samples that every
// point of B still has one within a spacing (the candidate radius is built on that).
#include <gtest/gtest.h>

#include "contact/contact_model.h"
#include "test_helpers.h"

namespace catlas {
namespace {

// Example 3: sphere octant A and notched sphere B, with spacing = candidate radius / 3 on both objects.
TEST(ContactModelLookup, EveryBSampleHasALookupSampleWithinOneSpacing) {
  const Scene s = test::loadSample("example3");
  const ContactModel m(s.a, s.b, s.tolerance);
  const double spacing = m.candidateRadius() / 3;
  for (const SurfaceSample& b : m.samples(false)) {
    double nearest = 1e300;
    m.forSamplesNearB(b.p, [&](const ContactModel::CellEntry& e) { nearest = std::min(nearest, (e.p - b.p).norm()); });
    ASSERT_LE(nearest, spacing * (1 + 1e-9)) << "B sample on patch " << b.patch << " at (" << b.i << ", " << b.j << ")";
  }
}

TEST(ContactModelLookup, ThePolesOfBsQuarterDiscsAreNotCrowded) {
  const Scene s = test::loadSample("example3");
  const ContactModel m(s.a, s.b, s.tolerance);
  const Vec3 centre = Vec3::Zero();  // vB0: the pole of the notch's three quarter discs
  const double r = m.candidateRadius();
  int samples = 0, lookup = 0;
  for (const SurfaceSample& b : m.samples(false)) samples += (b.p - centre).norm() <= r;
  m.forSamplesNearB(centre, [&](const ContactModel::CellEntry& e) { lookup += (e.p - centre).norm() <= r; });
  EXPECT_GT(samples, 600);  // 672: per disc four rows of 56 (radii 0, 0.086, 0.171, 0.257)
  EXPECT_LT(lookup, 60);
  EXPECT_GT(lookup, 3 * 3);  // still a few per disc and ring
}

// Away from poles the grid is at the nominal spacing and the lookup keeps every sample.
TEST(ContactModelLookup, AFlatSlabKeepsEverySample) {
  const Scene s = test::loadSample("cube_on_slab");
  const ContactModel m(s.a, s.b, s.tolerance);
  size_t lookup = 0;
  for (const SurfaceSample& b : m.samples(false)) {
    bool found = false;
    m.forSamplesNearB(b.p, [&](const ContactModel::CellEntry& e) { found |= e.p == b.p; });
    lookup += found;
  }
  EXPECT_EQ(lookup, m.samples(false).size());
}

}  // namespace
}  // namespace catlas
