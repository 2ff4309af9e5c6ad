#pragma once
// Project bundles (.catlas): one zip (QuaZip) holding the scene file, the object files it names, the
// graph (JSON) and its review marks, the project settings (seeds and generation settings,
// project_settings.h), with a manifest.json naming them. Saved atomically (QSaveFile).
// Opening checks every entry before anything is written to disk: names that escape the bundle ("../",
// absolute paths, drive letters, backslashes), absurd sizes or counts, a truncated or corrupt zip are
// refused with a message naming the bundle and the entry.
#include <QByteArray>
#include <QString>
#include <map>

namespace catlas::ui {

struct BundleContents {
  QString sceneEntry;   // e.g. "scene.yaml"
  QString graphEntry;   // empty when the bundle has no graph
  QString settingsEntry;  // empty in bundles written before settings were kept (the scene's seeds then)
  std::map<QString, QByteArray> files;  // entry name -> bytes (scene, objects, graph, review, manifest)
};

// The files of a scene under their paths relative to the scene's folder, and the graph (JSON bytes,
// empty for none) and its review marks as graph.json / graph.review.json, the settings (empty for
// none) as settings.json; false with *error when an object file lies outside the scene's folder.
bool collectBundle(const QString& sceneFile, const QStringList& objectFiles, const QByteArray& graphJson,
                   const QByteArray& reviewJson, const QByteArray& settingsJson, BundleContents& out,
                   QString* error);
bool writeBundle(const QString& path, const BundleContents& contents, QString* error);
// Reads and checks the whole bundle into memory (nothing extracted yet).
bool readBundle(const QString& path, BundleContents& out, QString* error);
// Writes the checked entries under dir (which must exist).
bool extractBundle(const BundleContents& contents, const QString& dir, QString* error);
// Why an entry name may not be extracted, or empty when it may.
QString unsafeEntryReason(const QString& name);

}  // namespace catlas::ui
