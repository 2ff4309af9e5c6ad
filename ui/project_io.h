#pragma once
// A whole project, as the window holds it, into bundle contents: the one way a project is written,
// shared by File > Save project bundle, the autosave and the kill-during-save stress helper (so the
// stress test exercises exactly the code users run).
#include <QString>
#include <vector>

#include "graph/contact_graph.h"
#include "project_bundle.h"
#include "review_marks.h"
#include "io/scene_file.h"
#include "seed_list.h"

namespace catlas::ui {

// What is written: the scene (its files and objects; no contact model is needed to write), the
// seeds, the generation settings, the graph and its marks.
struct ProjectSnapshot {
  const Scene* scene = nullptr;
  const std::vector<SeedEntry>* seeds = nullptr;
  GenerationParameters parameters;
  const ContactGraph* graph = nullptr;  // none yet (or a generation is running)
  const ReviewMarks* review = nullptr;
};

bool collectProject(const ProjectSnapshot& project, BundleContents& out, QString* error);
// collectProject, then writeBundle (atomic: QSaveFile).
bool writeProject(const ProjectSnapshot& project, const QString& path, QString* error);

}  // namespace catlas::ui
