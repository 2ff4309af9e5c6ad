// The zip structure check that runs before QuaZip (ui/zip_structure.h). Archives are built byte by byte
// here, so each test states exactly which record is wrong; the sound ones are also opened by readBundle,
// and a QuaZip-written bundle is corrupted one byte at a time to show nothing reaches QuaZip that makes
// it crash (the fuzzer's finding was a central directory whose lengths ran past the end of the file).
#include <gtest/gtest.h>

#include <QByteArray>
#include <QFile>
#include <QTemporaryDir>

#include <cstdint>
#include <string>
#include <vector>

#include "project_bundle.h"
#include "zip_structure.h"

namespace catlas::ui {
namespace {

void put16(QByteArray& b, uint32_t v) { b.append(char(v & 0xff)).append(char(v >> 8 & 0xff)); }
void put32(QByteArray& b, uint32_t v) { put16(b, v & 0xffff), put16(b, v >> 16); }
void set16(QByteArray& b, qsizetype at, uint32_t v) { b[at] = char(v & 0xff), b[at + 1] = char(v >> 8 & 0xff); }
void set32(QByteArray& b, qsizetype at, uint32_t v) { set16(b, at, v & 0xffff), set16(b, at + 2, v >> 16); }

// A stored (uncompressed) archive of the given entries, with the offsets of its records kept so tests
// can corrupt one field. CRCs are left zero: the structure check does not read data, and the tests that
// go on to QuaZip use archives QuaZip wrote.
struct Archive {
  QByteArray bytes;
  std::vector<qsizetype> local, central;
  qsizetype end = 0;
};

struct EntrySpec {
  QByteArray name, data, extra;
};

Archive build(const std::vector<EntrySpec>& entries, const QByteArray& comment = {}) {
  Archive z;
  for (const EntrySpec& e : entries) {
    z.local.push_back(z.bytes.size());
    put32(z.bytes, 0x04034b50), put16(z.bytes, 20), put16(z.bytes, 0), put16(z.bytes, 0);  // sig, version, flags, stored
    put32(z.bytes, 0), put32(z.bytes, 0);                                                  // time/date, crc
    put32(z.bytes, uint32_t(e.data.size())), put32(z.bytes, uint32_t(e.data.size()));
    put16(z.bytes, uint32_t(e.name.size())), put16(z.bytes, uint32_t(e.extra.size()));
    z.bytes += e.name + e.extra + e.data;
  }
  const qsizetype directory = z.bytes.size();
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const EntrySpec& e = entries[i];
    z.central.push_back(z.bytes.size());
    put32(z.bytes, 0x02014b50), put16(z.bytes, 0x031e), put16(z.bytes, 20), put16(z.bytes, 0), put16(z.bytes, 0);
    put32(z.bytes, 0), put32(z.bytes, 0);
    put32(z.bytes, uint32_t(e.data.size())), put32(z.bytes, uint32_t(e.data.size()));
    put16(z.bytes, uint32_t(e.name.size())), put16(z.bytes, uint32_t(e.extra.size())), put16(z.bytes, 0);
    put16(z.bytes, 0), put16(z.bytes, 0), put32(z.bytes, 0100644u << 16), put32(z.bytes, uint32_t(z.local[i]));
    z.bytes += e.name + e.extra;
  }
  z.end = z.bytes.size();
  put32(z.bytes, 0x06054b50), put16(z.bytes, 0), put16(z.bytes, 0);
  put16(z.bytes, uint32_t(entries.size())), put16(z.bytes, uint32_t(entries.size()));
  put32(z.bytes, uint32_t(z.end - directory)), put32(z.bytes, uint32_t(directory)), put16(z.bytes, uint32_t(comment.size()));
  z.bytes += comment;
  return z;
}

// An Info-ZIP "UT" extended-timestamp block, as `zip` on Linux writes it.
QByteArray timestampExtra() {
  QByteArray b;
  put16(b, 0x5455), put16(b, 5), b.append(char(3)), put32(b, 1700000000u);
  return b;
}

Archive twoEntries() {
  return build({{"manifest.json", R"({"format":"contact-atlas-bundle"})", timestampExtra()}, {"scene.yaml", "A: a.yaml\n", {}}});
}

std::string problem(const QByteArray& bytes) { return zipStructureProblem(bytes).toStdString(); }

TEST(ZipStructure, SoundArchivesPass) {
  EXPECT_EQ(problem(twoEntries().bytes), "");
  EXPECT_EQ(problem(build({}).bytes), "");  // an empty archive is sound (readBundle then finds no manifest)
  EXPECT_EQ(problem(build({{"a", "x", {}}}, "a comment").bytes), "");
}

TEST(ZipStructure, ACommentHoldingAFakeEndRecordDoesNotFoolTheSearch) {
  QByteArray fake("PK\x05\x06", 4);
  fake += QByteArray(18, '\0');  // a fake end record with a zero-length comment that ends 7 bytes early
  fake += "trailer";
  EXPECT_EQ(problem(build({{"a", "x", {}}}, fake).bytes), "");
}

TEST(ZipStructure, EmptyShortAndRandomBytesAreRefused) {
  EXPECT_NE(problem({}).find("too short"), std::string::npos);
  EXPECT_NE(problem("PK\x05\x06").find("too short"), std::string::npos);
  EXPECT_NE(problem(QByteArray(4096, 'z')).find("no end-of-central-directory"), std::string::npos);
}

TEST(ZipStructure, EveryTruncationIsRefused) {
  const QByteArray whole = twoEntries().bytes;
  for (qsizetype n = 0; n < whole.size(); ++n) EXPECT_NE(problem(whole.first(n)), "") << "cut at " << n;
}

TEST(ZipStructure, BytesBeforeOrAfterTheArchiveAreRefused) {
  EXPECT_NE(problem("X" + twoEntries().bytes).find("end record puts the central directory"), std::string::npos);
  EXPECT_NE(problem(twoEntries().bytes + "junk").find("no end-of-central-directory"), std::string::npos);
}

// The fuzzer's crash, by hand: the first central entry claims a 65 280-byte extra field and a 65 535-byte
// comment in an archive of a few hundred bytes.
TEST(ZipStructure, CentralLengthsThatRunPastTheDirectoryAreRefused) {
  Archive z = twoEntries();
  set16(z.bytes, z.central[0] + 30, 65280);
  set16(z.bytes, z.central[0] + 32, 65535);
  EXPECT_NE(problem(z.bytes).find("run past the directory's end"), std::string::npos) << problem(z.bytes);
}

TEST(ZipStructure, CorruptExtraFieldsAreRefused) {
  Archive central = twoEntries();
  set16(central.bytes, central.central[0] + 46 + 13 + 2, 200);  // the UT block claims 200 bytes in a 9-byte field
  EXPECT_NE(problem(central.bytes).find("corrupt extra field in the central directory"), std::string::npos);
  Archive local = twoEntries();
  set16(local.bytes, local.local[0] + 30 + 13 + 2, 6);
  EXPECT_NE(problem(local.bytes).find("corrupt extra field in its local header"), std::string::npos);
}

TEST(ZipStructure, LocalHeadersMustBeWhereAndWhatTheDirectorySays) {
  Archive moved = twoEntries();
  set32(moved.bytes, moved.central[1] + 42, 7);
  EXPECT_NE(problem(moved.bytes).find("no local header at offset 7"), std::string::npos);
  Archive renamed = twoEntries();
  renamed.bytes[renamed.local[1] + 30] = 'S';
  EXPECT_NE(problem(renamed.bytes).find("names a different file"), std::string::npos);
  Archive oversized = twoEntries();
  set32(oversized.bytes, oversized.central[1] + 20, 100000);
  EXPECT_NE(problem(oversized.bytes).find("run into the central directory"), std::string::npos);
}

// Two directory entries whose data share bytes: the trick behind the smallest "overlapping" zip bombs.
TEST(ZipStructure, OverlappingEntriesAreRefused) {
  Archive inner = build({{"b", "payload", {}}});
  const QByteArray innerLocal = inner.bytes.first(inner.central[0]);  // b's local header and data
  Archive z = build({{"a", innerLocal, {}}, {"b", "payload", {}}});
  set32(z.bytes, z.central[1] + 42, uint32_t(z.local[0] + 30 + 1));  // b now points inside a's data
  EXPECT_NE(problem(z.bytes).find("overlap"), std::string::npos) << problem(z.bytes);
}

TEST(ZipStructure, FeaturesABundleNeverUsesAreRefused) {
  Archive encrypted = twoEntries();
  set16(encrypted.bytes, encrypted.central[0] + 8, 1);
  EXPECT_NE(problem(encrypted.bytes).find("encrypted"), std::string::npos);
  Archive bzip2 = twoEntries();
  set16(bzip2.bytes, bzip2.central[0] + 10, 12);
  EXPECT_NE(problem(bzip2.bytes).find("compression method 12"), std::string::npos);
  Archive disks = twoEntries();
  set16(disks.bytes, disks.end + 4, 1);
  EXPECT_NE(problem(disks.bytes).find("multi-disk"), std::string::npos);
  Archive zip64 = twoEntries();
  set32(zip64.bytes, zip64.central[0] + 24, 0xffffffffu);
  EXPECT_NE(problem(zip64.bytes).find("ZIP64"), std::string::npos);
  Archive counted = twoEntries();
  set16(counted.bytes, counted.end + 8, 1), set16(counted.bytes, counted.end + 10, 1);
  EXPECT_NE(problem(counted.bytes).find("more than the 1 entries"), std::string::npos);
}

// A real bundle (QuaZip-written, deflated) with each byte of its central directory and end record
// replaced in turn: readBundle accepts or refuses with a message, and never crashes.
TEST(ZipStructure, EverySingleByteCorruptionOfABundleDirectoryIsHandled) {
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("b.catlas"));
  BundleContents contents;
  contents.files[QStringLiteral("manifest.json")] = R"({"format":"contact-atlas-bundle","scene":"scene.yaml"})";
  contents.files[QStringLiteral("scene.yaml")] = "A: a.yaml\nB: b.yaml\n";
  QString error;
  ASSERT_TRUE(writeBundle(path, contents, &error)) << error.toStdString();
  QFile in(path);
  ASSERT_TRUE(in.open(QIODevice::ReadOnly));
  const QByteArray original = in.readAll();
  in.close();
  ASSERT_EQ(problem(original), "");
  const qsizetype start = original.indexOf(QByteArray("PK\x01\x02", 4));
  ASSERT_GT(start, 0);
  int refused = 0;
  for (qsizetype at = start; at < original.size(); ++at) {
    for (const char value : {char(0xff), char(0x00)}) {
      QByteArray bytes = original;
      if (bytes[at] == value) continue;
      bytes[at] = value;
      QFile out(path);
      ASSERT_TRUE(out.open(QIODevice::WriteOnly | QIODevice::Truncate));
      out.write(bytes);
      out.close();
      BundleContents read;
      QString why;
      if (!readBundle(path, read, &why)) {
        ++refused;
        EXPECT_FALSE(why.isEmpty());
      }
    }
  }
  EXPECT_GT(refused, 0);
}

}  // namespace
}  // namespace catlas::ui
