// libFuzzer target: the .catlas project bundle reader (QuaZip). The bytes are written to a file in
// /dev/shm (readBundle reads a path, as the GUI does) and read back; readBundle must refuse bad zips
// with a message, never crash, and never accept an entry name that unsafeEntryReason rejects.
#include <QFile>
#include <QString>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "project_bundle.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const QString path = QStringLiteral("/dev/shm/catlas-fuzz-%1.catlas").arg(getpid());
  {
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate)) return 0;
    f.write(reinterpret_cast<const char*>(data), static_cast<qint64>(size));
  }
  catlas::ui::BundleContents contents;
  QString error;
  if (catlas::ui::readBundle(path, contents, &error)) {
    for (const auto& [name, bytes] : contents.files) {
      if (!catlas::ui::unsafeEntryReason(name).isEmpty()) {
        std::fprintf(stderr, "bundle accepted unsafe entry '%s'\n", name.toUtf8().constData());
        std::abort();
      }
    }
  } else if (error.isEmpty()) {
    std::fprintf(stderr, "bundle refused without a message\n");
    std::abort();
  }
  return 0;
}
