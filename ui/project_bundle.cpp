#include "project_bundle.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <quazip/quazip.h>
#include <quazip/quazipfile.h>

#include "review_marks.h"
#include "zip_structure.h"

namespace catlas::ui {
namespace {

const QString kManifest = QStringLiteral("manifest.json");
const QString kFormat = QStringLiteral("contact-atlas-bundle");
// Far above any real project (object files are a few kB, graphs a few MB), far below what would hurt.
constexpr qint64 kMaxEntryBytes = 64LL << 20;
constexpr qint64 kMaxTotalBytes = 256LL << 20;
constexpr int kMaxEntries = 512;

bool readFileBytes(const QString& path, QByteArray& out, QString* error) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) {
    *error = QStringLiteral("%1: cannot read: %2").arg(path, f.errorString());
    return false;
  }
  out = f.readAll();
  return true;
}

bool addFile(const QDir& base, const QString& file, BundleContents& out, QString* entry, QString* error) {
  const QString name = base.relativeFilePath(QFileInfo(file).absoluteFilePath());
  if (const QString why = unsafeEntryReason(name); !why.isEmpty()) {
    *error = QStringLiteral("%1 lies outside the scene's folder %2: a bundle holds that folder only (%3)")
                 .arg(file, base.path(), why);
    return false;
  }
  if (entry) *entry = name;
  return readFileBytes(file, out.files[name], error);
}

// Unix zip tools store the file mode in the high 16 bits of the external attributes (S_IFLNK = 0120000).
bool isSymlinkEntry(const QuaZipFileInfo64& info) { return ((info.externalAttr >> 16) & 0170000) == 0120000; }

}  // namespace

QString unsafeEntryReason(const QString& name) {
  if (name.isEmpty()) return QStringLiteral("empty name");
  if (name.contains(QLatin1Char('\\'))) return QStringLiteral("backslash in the name");
  if (name.startsWith(QLatin1Char('/')) || (name.size() > 1 && name[1] == QLatin1Char(':')))
    return QStringLiteral("absolute path");
  for (const QString& part : name.split(QLatin1Char('/')))
    if (part == QLatin1String("..")) return QStringLiteral("'../' leaves the bundle");
  return {};
}

bool collectBundle(const QString& sceneFile, const QStringList& objectFiles, const QByteArray& graphJson,
                   const QByteArray& reviewJson, const QByteArray& settingsJson, BundleContents& out,
                   QString* error) {
  out = {};
  const QDir base = QFileInfo(sceneFile).absoluteDir();
  if (!addFile(base, sceneFile, out, &out.sceneEntry, error)) return false;
  for (const QString& f : objectFiles)
    if (!f.isEmpty() && !addFile(base, f, out, nullptr, error)) return false;
  if (!graphJson.isEmpty()) {
    out.graphEntry = QStringLiteral("graph.json");
    if (out.files.count(out.graphEntry)) out.graphEntry = QStringLiteral("contact-atlas-graph.json");  // a scene file's name
    out.files[out.graphEntry] = graphJson;
    if (!reviewJson.isEmpty()) out.files[QFileInfo(reviewSidecarPath(out.graphEntry)).fileName()] = reviewJson;
  }
  if (!settingsJson.isEmpty()) {
    out.settingsEntry = QStringLiteral("settings.json");
    if (out.files.count(out.settingsEntry)) out.settingsEntry = QStringLiteral("contact-atlas-settings.json");
    out.files[out.settingsEntry] = settingsJson;
  }
  // Version 1 still: "settings" is optional, so older bundles open unchanged.
  const QJsonObject manifest{{QStringLiteral("format"), kFormat}, {QStringLiteral("version"), 1},
                             {QStringLiteral("scene"), out.sceneEntry}, {QStringLiteral("graph"), out.graphEntry},
                             {QStringLiteral("settings"), out.settingsEntry}};
  out.files[kManifest] = QJsonDocument(manifest).toJson();
  return true;
}

bool writeBundle(const QString& path, const BundleContents& contents, QString* error) {
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) {
    *error = QStringLiteral("%1: cannot write: %2").arg(path, file.errorString());
    return false;
  }
  QuaZip zip(&file);
  zip.setAutoClose(false);  // QSaveFile must stay open: commit() is what renames it over the target
  if (!zip.open(QuaZip::mdCreate)) {
    *error = QStringLiteral("%1: cannot create the zip (error %2)").arg(path).arg(zip.getZipError());
    return false;
  }
  for (const auto& [name, data] : contents.files) {
    QuaZipFile entry(&zip);
    if (!entry.open(QIODevice::WriteOnly, QuaZipNewInfo(name)) || entry.write(data) != data.size()) {
      *error = QStringLiteral("%1: cannot write entry %2").arg(path, name);
      return false;
    }
    entry.close();
  }
  zip.close();
  if (zip.getZipError() != 0) {
    *error = QStringLiteral("%1: cannot finish the zip (error %2)").arg(path).arg(zip.getZipError());
    return false;
  }
  if (!file.commit()) {  // nothing replaces the old bundle unless all went well
    *error = QStringLiteral("%1: cannot write: %2").arg(path, file.errorString());
    return false;
  }
  return true;
}

bool readBundle(const QString& path, BundleContents& out, QString* error) {
  out = {};
  if (const QString why = zipFileStructureProblem(path); !why.isEmpty()) {  // before QuaZip trusts any offset
    *error = QStringLiteral("%1: not a zip archive, or a damaged one: %2").arg(path, why);
    return false;
  }
  QuaZip zip(path);
  if (!zip.open(QuaZip::mdUnzip)) {
    *error = QStringLiteral("%1: not a zip archive, or truncated (error %2)").arg(path).arg(zip.getZipError());
    return false;
  }
  const QList<QuaZipFileInfo64> entries = zip.getFileInfoList64();
  if (entries.size() > kMaxEntries) {
    *error = QStringLiteral("%1: %2 entries is absurd for a project (at most %3)").arg(path).arg(entries.size()).arg(kMaxEntries);
    return false;
  }
  qint64 total = 0;
  for (const QuaZipFileInfo64& info : entries) {  // check every name and size before reading any data
    if (const QString why = unsafeEntryReason(info.name); !why.isEmpty()) {
      *error = QStringLiteral("%1: entry '%2' refused: %3").arg(path, info.name, why);
      return false;
    }
    if (isSymlinkEntry(info)) {  // a link could point anywhere once extracted; a project holds plain files
      *error = QStringLiteral("%1: entry '%2' refused: a symbolic link").arg(path, info.name);
      return false;
    }
    total += qint64(info.uncompressedSize);
    if (qint64(info.uncompressedSize) > kMaxEntryBytes || total > kMaxTotalBytes) {
      *error = QStringLiteral("%1: entry '%2' is absurdly large (%3 bytes)").arg(path, info.name).arg(info.uncompressedSize);
      return false;
    }
  }
  for (const QuaZipFileInfo64& info : entries) {
    if (info.name.endsWith(QLatin1Char('/'))) continue;  // a folder entry
    zip.setCurrentFile(info.name);
    QuaZipFile entry(&zip);
    if (!entry.open(QIODevice::ReadOnly)) {
      *error = QStringLiteral("%1: cannot read entry '%2'").arg(path, info.name);
      return false;
    }
    QByteArray data = entry.read(kMaxEntryBytes + 1);  // never more than the limit, whatever the header says
    entry.close();
    if (entry.getZipError() != 0 || data.size() != qint64(info.uncompressedSize)) {
      *error = QStringLiteral("%1: entry '%2' is corrupt or truncated").arg(path, info.name);
      return false;
    }
    out.files[info.name] = std::move(data);
  }
  const QJsonObject manifest = QJsonDocument::fromJson(out.files[kManifest]).object();
  if (manifest.value(QStringLiteral("format")).toString() != kFormat) {
    *error = QStringLiteral("%1: no %2 of a Contact Atlas bundle").arg(path, kManifest);
    return false;
  }
  out.sceneEntry = manifest.value(QStringLiteral("scene")).toString();
  out.graphEntry = manifest.value(QStringLiteral("graph")).toString();
  out.settingsEntry = manifest.value(QStringLiteral("settings")).toString();
  const auto missing = [&](const QString& e) { return !e.isEmpty() && !out.files.count(e); };
  if (!out.files.count(out.sceneEntry) || missing(out.graphEntry) || missing(out.settingsEntry)) {
    *error = QStringLiteral("%1: the manifest names a scene, graph or settings the bundle does not hold").arg(path);
    return false;
  }
  return true;
}

bool extractBundle(const BundleContents& contents, const QString& dir, QString* error) {
  const QDir root(dir);
  for (const auto& [name, data] : contents.files) {
    if (const QString why = unsafeEntryReason(name); !why.isEmpty()) {  // readBundle checked; never trust twice-removed
      *error = QStringLiteral("entry '%1' refused: %2").arg(name, why);
      return false;
    }
    const QString target = root.filePath(name);
    QFile f(target);
    if (!root.mkpath(QFileInfo(target).path()) || !f.open(QIODevice::WriteOnly) || f.write(data) != data.size()) {
      *error = QStringLiteral("%1: cannot write: %2").arg(target, f.errorString());
      return false;
    }
  }
  return true;
}

}  // namespace catlas::ui
