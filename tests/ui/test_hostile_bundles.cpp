// Hostile project bundles (robustness issue): archives crafted byte by byte the way an attacker or a
// broken tool would -- a symbolic link, a zip bomb, absurd entry counts, garbage after a valid zip, a
// zip of zero bytes -- are refused by readBundle with a message naming the bundle, with memory bounded
// (the bomb is never inflated). The names-that-escape cases ("../", absolute, backslash, truncated) are
// in test_main_window.cpp, where the window's dialog is checked too.
#include <gtest/gtest.h>
#include <quazip/quazip.h>
#include <quazip/quazipfile.h>
#include <quazip/quazipnewinfo.h>
#include <dlfcn.h>
#include <sys/resource.h>

#include <QByteArray>
#include <QFile>
#include <QTemporaryDir>

#include <string>

#include "project_bundle.h"

namespace catlas::ui {
namespace {

// Writes entries (name -> bytes) as a zip; mode, when non-zero, is stored as the Unix file mode.
void writeZip(const QString& path, const std::vector<std::pair<QString, QByteArray>>& entries, unsigned mode = 0) {
  QuaZip zip(path);
  ASSERT_TRUE(zip.open(QuaZip::mdCreate));
  for (const auto& [name, bytes] : entries) {
    QuaZipNewInfo info(name);
    if (mode) info.externalAttr = quint32(mode) << 16;
    QuaZipFile f(&zip);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly, info));
    f.write(bytes);
    f.close();
  }
  zip.close();
  ASSERT_EQ(zip.getZipError(), 0);
}

QByteArray manifestFor(const QString& scene) {
  return QByteArray(R"({"format":"contact-atlas-bundle","version":1,"scene":")") + scene.toUtf8() + R"(","graph":""})";
}

long peakRssMiB() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024;
}

class HostileBundles : public ::testing::Test {
 protected:
  QString path(const char* name) const { return dir_.filePath(QString::fromLatin1(name)); }
  QString refusal(const QString& bundle) const {
    BundleContents contents;
    QString error;
    EXPECT_FALSE(readBundle(bundle, contents, &error)) << "accepted " << bundle.toStdString();
    EXPECT_TRUE(error.contains(bundle)) << error.toStdString();
    return error;
  }
  QTemporaryDir dir_;
};

TEST_F(HostileBundles, AValidBundleIsAccepted) {  // the control: the crafted archives below differ only as described
  const QString bundle = path("ok.catlas");
  writeZip(bundle, {{"manifest.json", manifestFor("scene.yaml")}, {"scene.yaml", "A: a.yaml\nB: b.yaml\n"}});
  BundleContents contents;
  QString error;
  EXPECT_TRUE(readBundle(bundle, contents, &error)) << error.toStdString();
  EXPECT_EQ(contents.sceneEntry, QStringLiteral("scene.yaml"));
}

// QuaZip's functions call its own copy of minizip's unzGoToFirstFile by name; if the system libminizip
// (a dependency of assimp) comes first in the loader's search order, that one is called with QuaZip's
// differently laid-out state and every bundle open crashes. The top CMakeLists.txt links --as-needed so
// it cannot; this checks the binary the tests run is linked that way.
TEST(QuaZipLinking, UnzipFunctionsResolveToQuaZipsOwnCopy) {
  void* symbol = dlsym(RTLD_DEFAULT, "unzGoToFirstFile");
  ASSERT_NE(symbol, nullptr);
  Dl_info info{};
  ASSERT_NE(dladdr(symbol, &info), 0);
  EXPECT_NE(std::string(info.dli_fname).find("quazip"), std::string::npos)
      << "unzGoToFirstFile comes from " << info.dli_fname << ", not from libquazip";
}

TEST_F(HostileBundles, SymbolicLinkEntryIsRefused) {
  const QString bundle = path("link.catlas");
  writeZip(bundle, {{"manifest.json", manifestFor("scene.yaml")}, {"scene.yaml", "/etc/passwd"}}, 0120777);
  EXPECT_TRUE(refusal(bundle).contains(QStringLiteral("symbolic link")));
}

// 80 MiB of zeros deflate to under 100 KiB: the declared size is checked before a byte is inflated.
TEST_F(HostileBundles, ZipBombIsRefusedWithoutInflating) {
  const QString bundle = path("bomb.catlas");
  {
    QuaZip zip(bundle);
    ASSERT_TRUE(zip.open(QuaZip::mdCreate));
    QuaZipFile f(&zip);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly, QuaZipNewInfo(QStringLiteral("scene.yaml"))));
    const QByteArray zeros(1 << 20, '\0');
    for (int k = 0; k < 80; ++k) f.write(zeros);
    f.close();
    zip.close();
  }
  EXPECT_LT(QFile(bundle).size(), 1 << 20);
  const long before = peakRssMiB();
  EXPECT_TRUE(refusal(bundle).contains(QStringLiteral("absurdly large")));
  EXPECT_LT(peakRssMiB() - before, 32) << "reading a refused bomb must not allocate its size";
}

TEST_F(HostileBundles, AbsurdEntryCountIsRefused) {
  const QString bundle = path("many.catlas");
  std::vector<std::pair<QString, QByteArray>> entries{{"manifest.json", manifestFor("scene.yaml")}};
  for (int k = 0; k < 600; ++k) entries.push_back({QStringLiteral("objects/o%1.yaml").arg(k), "x"});
  writeZip(bundle, entries);
  EXPECT_TRUE(refusal(bundle).contains(QStringLiteral("absurd")));
}

TEST_F(HostileBundles, EmptyFileAndRandomBytesAreRefused) {
  const QString empty = path("empty.catlas");
  QFile(empty).open(QIODevice::WriteOnly);
  EXPECT_TRUE(refusal(empty).contains(QStringLiteral("not a zip")));
  const QString noise = path("noise.catlas");
  QFile f(noise);
  ASSERT_TRUE(f.open(QIODevice::WriteOnly));
  QByteArray bytes(4096, '\0');
  for (int k = 0; k < bytes.size(); ++k) bytes[k] = char((k * 2654435761u) >> 13);
  bytes.replace(0, 4, "PK\x03\x04");  // looks like a zip to a sniffing tool
  f.write(bytes);
  f.close();
  refusal(noise);
}

TEST_F(HostileBundles, BundleWithoutManifestOrWithAMissingSceneIsRefused) {
  const QString none = path("nomanifest.catlas");
  writeZip(none, {{"scene.yaml", "A: a.yaml\n"}});
  EXPECT_TRUE(refusal(none).contains(QStringLiteral("manifest")));
  const QString missing = path("missing.catlas");
  writeZip(missing, {{"manifest.json", manifestFor("elsewhere.yaml")}, {"scene.yaml", "A: a.yaml\n"}});
  EXPECT_TRUE(refusal(missing).contains(QStringLiteral("does not hold")));
}

}  // namespace
}  // namespace catlas::ui
