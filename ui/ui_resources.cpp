#include "ui_resources.h"

#include <QApplication>
#include <QIcon>
#include <QSurfaceFormat>

// Outside any namespace, as Q_INIT_RESOURCE requires: pulls the .qrc's object into the executable.
static void initCompiledResources() { Q_INIT_RESOURCE(contact_atlas); }

namespace catlas::ui {

void setDefaultSurfaceFormat() {
  QSurfaceFormat format;
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  format.setSamples(4);
  QSurfaceFormat::setDefaultFormat(format);
}

void initApplication() {
  initCompiledResources();
  QCoreApplication::setOrganizationName(QStringLiteral("ContactAtlas"));
  QCoreApplication::setApplicationName(QStringLiteral("contact-atlas"));
  QCoreApplication::setApplicationVersion(QStringLiteral(CATLAS_VERSION));
  QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/contact-atlas.svg")));
}

}  // namespace catlas::ui
