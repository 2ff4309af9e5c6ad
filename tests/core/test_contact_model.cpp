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

// findSeeds looks B up once per tile of A's samples, for a ball of the candidate radius plus the
// tile's radius about its centre: each A sample is in one tile, within that radius of its centre, and
// its tile's neighbours on the same patch grid.
TEST(ContactModelTiles, EveryASampleIsInOneTileWithinItsRadius) {
  for (const char* sample : {"example1", "example3", "cube_on_slab"}) {
    const Scene s = test::loadSample(sample);
    const ContactModel m(s.a, s.b, s.tolerance);
    const auto& SA = m.samples(true);
    std::vector<int> inTiles(SA.size(), 0);
    for (const SampleTile& t : m.tilesA()) {
      ASSERT_LT(t.first, t.end) << sample;
      ASSERT_LE(t.end - t.first, SampleTile::kTileSide * SampleTile::kTileSide) << sample;
      for (int k = t.first; k < t.end; ++k) {
        const SurfaceSample& a = SA[size_t(m.tileSamplesA()[size_t(k)])];
        ++inTiles[size_t(m.tileSamplesA()[size_t(k)])];
        if (k > t.first) {
          EXPECT_LT(m.tileSamplesA()[size_t(k - 1)], m.tileSamplesA()[size_t(k)]) << sample << ": index order";
        }
        EXPECT_EQ(a.patch, t.patch) << sample;
        EXPECT_LE((a.p - t.centre).norm(), t.radius * (1 + 1e-12)) << sample;
        const SurfaceSample& first = SA[size_t(m.tileSamplesA()[size_t(t.first)])];
        EXPECT_LT(std::abs(a.i - first.i), SampleTile::kTileSide) << sample;
        EXPECT_LT(std::abs(a.j - first.j), SampleTile::kTileSide) << sample;
      }
    }
    for (size_t i = 0; i < SA.size(); ++i) ASSERT_EQ(inTiles[i], 1) << sample << ": A sample " << i;
  }
}

// A lookup with a larger radius finds every B sample within it (the tiles' gather relies on it).
TEST(ContactModelTiles, ALookupOfAnyRadiusFindsEverySampleWithinIt) {
  const Scene s = test::loadSample("example1");
  const ContactModel m(s.a, s.b, s.tolerance);
  const auto& SB = m.samples(false);
  for (double scale : {1.0, 1.7, 2.5}) {
    const double reach = scale * m.candidateRadius();
    for (size_t k = 0; k < SB.size(); k += 37) {
      const Vec3 p = SB[k].p + Vec3(0.3, -0.2, 0.1) * m.candidateRadius();
      std::vector<char> found(SB.size(), 0);
      m.forSamplesNearB(p, reach, [&](const ContactModel::CellEntry& e) { found[size_t(e.sample)] = 1; });
      // Every lookup sample (one the grid holds: a lookup about its own point finds it) within the
      // reach was visited.
      for (size_t j = 0; j < SB.size(); ++j) {
        if ((SB[j].p - p).norm() > reach * (1 - 1e-12)) continue;
        bool lookupSample = false;
        m.forSamplesNearB(SB[j].p, [&](const ContactModel::CellEntry& e) { lookupSample |= size_t(e.sample) == j; });
        if (lookupSample) {
          ASSERT_TRUE(found[j]) << "sample " << j << " at scale " << scale;
        }
      }
    }
  }
}

}  // namespace
}  // namespace catlas
