#pragma once
// A structural check of a zip archive, done before QuaZip sees it.
//
// Why: QuaZip 1.4 and the minizip inside it trust the archive's own offsets and lengths. A fuzzer found a
// bundle whose central directory claims a 65 280-byte extra field and a 65 535-byte comment in an 8 KiB
// file; QuaZip::open crashed on it (tests/fuzz/regressions/bundle/). Rather than patch Debian's library,
// Contact Atlas walks the end record, the central directory and every local header itself and refuses any
// archive whose records do not fit, overlap, or use features a project bundle never needs (ZIP64,
// multi-disk, encryption, compression other than stored / deflate, bytes before the first entry).
// Only archives that pass are opened with QuaZip.
#include <QByteArrayView>
#include <QString>

namespace catlas::ui {

// The archive's bytes, whole. Returns an empty string when the structure is sound, otherwise why not
// (naming the record and entry), for a message that starts with the file's path.
QString zipStructureProblem(QByteArrayView archive);

// The same for a file on disk (memory-mapped, so a large file is not copied). `path` prefixes nothing;
// the caller names the file.
QString zipFileStructureProblem(const QString& path);

}  // namespace catlas::ui
