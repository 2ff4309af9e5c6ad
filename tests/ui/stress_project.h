#pragma once
// The project the kill-during-save test saves over and over: sphere_on_slab with its graph fixture
// (about 100 kB of JSON, so a save takes several milliseconds and a kill often lands inside one).
// Version k differs in its settings.json (generation N = 1000 + k, parametric step 1/(25 + k)) and
// its review note, so a bundle read back tells which save it holds. The helper that saves and the
// test that checks build the very same bytes from one base bundle (collected once by the test with
// collectProject, as the window does); the helper then only swaps those two entries per version, so
// it is up in a few milliseconds (no scene parsing) and 100 kills of two savers stay within a minute.
#include "project_bundle.h"
#include "project_settings.h"
#include "review_marks.h"

namespace catlas::ui::test {

inline BundleContents stressVersion(BundleContents base, int k) {
  GenerationParameters p;
  p.N = 1000 + k;
  p.parametricStep = 1.0 / (25 + k);
  base.files[base.settingsEntry] = projectSettingsToJson({}, p, Object{}, Object{});  // no seeds: no element names needed
  ReviewMarks review;
  review.setMark(1, {ReviewStatus::Confirmed, QStringLiteral("save %1").arg(k), QStringLiteral("cf")});
  base.files[QStringLiteral("graph.review.json")] = review.toJson(base.graphEntry);
  return base;
}

}  // namespace catlas::ui::test
