#include "zip_structure.h"

#include <QFile>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace catlas::ui {
namespace {

// Record layouts from PKWARE's APPNOTE.TXT, sections 4.3.7 (local header), 4.3.12 (central directory
// header) and 4.3.16 (end of central directory record).
constexpr uint32_t kLocalSig = 0x04034b50;
constexpr uint32_t kCentralSig = 0x02014b50;
constexpr uint32_t kEndSig = 0x06054b50;
constexpr uint64_t kLocalSize = 30;
constexpr uint64_t kCentralSize = 46;
constexpr uint64_t kEndSize = 22;
constexpr uint64_t kMaxComment = 0xffff;

// Little-endian reads; every caller has checked that [at, at + width) lies inside the archive.
class Reader {
 public:
  explicit Reader(QByteArrayView bytes) : bytes_(bytes) {}
  uint64_t size() const { return uint64_t(bytes_.size()); }
  bool fits(uint64_t at, uint64_t length) const { return at <= size() && length <= size() - at; }
  uint32_t u16(uint64_t at) const { return byte(at) | byte(at + 1) << 8; }
  uint32_t u32(uint64_t at) const { return u16(at) | u16(at + 2) << 16; }
  QByteArrayView slice(uint64_t at, uint64_t length) const { return bytes_.sliced(qsizetype(at), qsizetype(length)); }

 private:
  uint32_t byte(uint64_t at) const { return uint8_t(bytes_[qsizetype(at)]); }
  QByteArrayView bytes_;
};

struct EndRecord {
  uint64_t at = 0;  // offset of the end record
  uint64_t entries = 0;
  uint64_t directorySize = 0;
  uint64_t directoryOffset = 0;
};

struct Entry {
  QByteArrayView name;
  uint64_t localOffset = 0;
  uint64_t compressedSize = 0;
  uint64_t dataEnd = 0;  // filled in once the local header is read
};

// The end record is the last signature whose comment runs exactly to the end of the file; a comment that
// merely contains the signature bytes cannot fool that.
bool findEndRecord(const Reader& zip, EndRecord& end, QString& why) {
  if (zip.size() < kEndSize) {
    why = QStringLiteral("too short for a zip archive (%1 bytes)").arg(zip.size());
    return false;
  }
  const uint64_t last = zip.size() - kEndSize;
  const uint64_t first = last > kMaxComment ? last - kMaxComment : 0;
  for (uint64_t at = last + 1; at-- > first;) {
    if (zip.u32(at) != kEndSig || at + kEndSize + zip.u16(at + 20) != zip.size()) continue;
    if (zip.u16(at + 4) != 0 || zip.u16(at + 6) != 0 || zip.u16(at + 8) != zip.u16(at + 10)) {
      why = QStringLiteral("a multi-disk archive");
      return false;
    }
    end = {at, zip.u16(at + 10), zip.u32(at + 12), zip.u32(at + 16)};
    if (end.entries == 0xffff || end.directorySize == 0xffffffff || end.directoryOffset == 0xffffffff) {
      why = QStringLiteral("a ZIP64 archive (a project bundle is far smaller than 4 GiB)");
      return false;
    }
    if (end.directoryOffset + end.directorySize != end.at) {
      why = QStringLiteral("the end record puts the central directory at %1..%2 but the record itself is at %3"
                           " (bytes before or after the archive, or a corrupt end record)")
                .arg(end.directoryOffset).arg(end.directoryOffset + end.directorySize).arg(end.at);
      return false;
    }
    return true;
  }
  why = QStringLiteral("no end-of-central-directory record (not a zip archive, or truncated)");
  return false;
}

// An extra field is a sequence of (id, length, data) blocks that must fill it exactly.
bool extraFieldSound(const Reader& zip, uint64_t at, uint64_t length) {
  const uint64_t end = at + length;
  while (at < end) {
    if (end - at < 4) return false;
    const uint64_t blockEnd = at + 4 + zip.u16(at + 2);
    if (blockEnd > end) return false;
    at = blockEnd;
  }
  return true;
}

QString entryLabel(std::size_t index, QByteArrayView name) {
  return QStringLiteral("entry %1 ('%2')").arg(index + 1).arg(QString::fromUtf8(name.first(std::min<qsizetype>(name.size(), 80))));
}

bool readCentralEntry(const Reader& zip, const EndRecord& end, uint64_t& at, std::size_t index, Entry& entry, QString& why) {
  if (!zip.fits(at, kCentralSize) || at + kCentralSize > end.at || zip.u32(at) != kCentralSig) {
    why = QStringLiteral("central directory entry %1 is missing or cut short").arg(index + 1);
    return false;
  }
  const uint64_t nameLength = zip.u16(at + 28), extraLength = zip.u16(at + 30), commentLength = zip.u16(at + 32);
  const uint64_t next = at + kCentralSize + nameLength + extraLength + commentLength;
  if (next > end.at) {
    why = QStringLiteral("central directory entry %1 claims a %2-byte name, a %3-byte extra field and a %4-byte"
                         " comment, which run past the directory's end")
              .arg(index + 1).arg(nameLength).arg(extraLength).arg(commentLength);
    return false;
  }
  entry.name = zip.slice(at + kCentralSize, nameLength);
  const QString label = entryLabel(index, entry.name);
  const uint32_t flags = zip.u16(at + 8), method = zip.u16(at + 10);
  entry.compressedSize = zip.u32(at + 20);
  entry.localOffset = zip.u32(at + 42);
  if (flags & 1u) why = QStringLiteral("%1 is encrypted").arg(label);
  else if (method != 0 && method != 8) why = QStringLiteral("%1 uses compression method %2 (only stored and deflate)").arg(label).arg(method);
  else if (zip.u16(at + 34) != 0) why = QStringLiteral("%1 starts on another disk").arg(label);
  else if (entry.compressedSize == 0xffffffff || zip.u32(at + 24) == 0xffffffff || entry.localOffset == 0xffffffff)
    why = QStringLiteral("%1 has ZIP64 sizes").arg(label);
  else if (!extraFieldSound(zip, at + kCentralSize + nameLength, extraLength))
    why = QStringLiteral("%1 has a corrupt extra field in the central directory").arg(label);
  if (!why.isEmpty()) return false;
  at = next;
  return true;
}

bool checkLocalHeader(const Reader& zip, const EndRecord& end, std::size_t index, Entry& entry, QString& why) {
  const QString label = entryLabel(index, entry.name);
  const uint64_t at = entry.localOffset;
  if (!zip.fits(at, kLocalSize) || at + kLocalSize > end.directoryOffset || zip.u32(at) != kLocalSig) {
    why = QStringLiteral("%1: no local header at offset %2").arg(label).arg(at);
    return false;
  }
  const uint64_t nameLength = zip.u16(at + 26), extraLength = zip.u16(at + 28);
  const uint64_t dataStart = at + kLocalSize + nameLength + extraLength;
  entry.dataEnd = dataStart + entry.compressedSize;
  if (entry.dataEnd > end.directoryOffset)
    why = QStringLiteral("%1: its header and %2 bytes of data run into the central directory").arg(label).arg(entry.compressedSize);
  else if (zip.slice(at + kLocalSize, nameLength) != entry.name)
    why = QStringLiteral("%1: the local header names a different file").arg(label);
  else if (!extraFieldSound(zip, at + kLocalSize + nameLength, extraLength))
    why = QStringLiteral("%1 has a corrupt extra field in its local header").arg(label);
  return why.isEmpty();
}

// Entries whose data overlap are how the smallest zip bombs reuse one compressed stream many times.
bool checkNoOverlap(std::vector<Entry> entries, QString& why) {
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.localOffset < b.localOffset; });
  for (std::size_t i = 1; i < entries.size(); ++i) {
    if (entries[i].localOffset < entries[i - 1].dataEnd) {
      why = QStringLiteral("entries '%1' and '%2' overlap").arg(QString::fromUtf8(entries[i - 1].name), QString::fromUtf8(entries[i].name));
      return false;
    }
  }
  return true;
}

}  // namespace

QString zipStructureProblem(QByteArrayView archive) {
  const Reader zip(archive);
  EndRecord end;
  QString why;
  if (!findEndRecord(zip, end, why)) return why;
  std::vector<Entry> entries(end.entries);
  uint64_t at = end.directoryOffset;
  for (std::size_t i = 0; i < entries.size(); ++i)
    if (!readCentralEntry(zip, end, at, i, entries[i], why)) return why;
  if (at != end.at)
    return QStringLiteral("the central directory holds more than the %1 entries the end record counts").arg(end.entries);
  for (std::size_t i = 0; i < entries.size(); ++i)
    if (!checkLocalHeader(zip, end, i, entries[i], why)) return why;
  if (!checkNoOverlap(entries, why)) return why;
  return {};
}

QString zipFileStructureProblem(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return QStringLiteral("cannot read: %1").arg(file.errorString());
  if (file.size() == 0) return zipStructureProblem({});
  if (const uchar* mapped = file.map(0, file.size()))
    return zipStructureProblem(QByteArrayView(reinterpret_cast<const char*>(mapped), file.size()));
  return zipStructureProblem(file.readAll());  // a file system without mmap
}

}  // namespace catlas::ui
