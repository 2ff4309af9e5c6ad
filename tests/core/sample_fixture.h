#pragma once
// A test suite on one sample scene: the scene and its contact model, built once for the suite (the
// model's sampling is the slow part) and shared by its tests.
#include <gtest/gtest.h>

#include <string>

#include "contact/contact_formation.h"
#include "contact/contact_model.h"
#include "test_helpers.h"

namespace catlas::test {

template <const char* Sample>
class SampleSuite : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = new Scene(loadSample(Sample));
    model_ = new ContactModel(scene_->a, scene_->b, scene_->tolerance);
  }
  static void TearDownTestSuite() {
    delete model_;
    delete scene_;
  }
  static ContactFormation cf(const std::string& text) { return parseContactFormation(text, scene_->a, scene_->b); }
  static inline Scene* scene_ = nullptr;
  static inline ContactModel* model_ = nullptr;
};

inline constexpr char kExample3[] = "example3";

}  // namespace catlas::test
