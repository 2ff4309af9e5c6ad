// contact-atlas: the Qt desktop authoring tool of Contact Atlas (ui/). A thin main: the surface format
// (OpenGL 3.3 core, set before QApplication), the command line, the main window.
#include <QApplication>
#include <QSurfaceFormat>
#include <iostream>

#include "gui_session.h"
#include "main_window.h"
#include "ui_resources.h"

int main(int argc, char** argv) {
  catlas::ui::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  catlas::ui::initApplication();
  QString error;
  const auto options = catlas::ui::parseGuiOptions(QApplication::arguments(), &error);
  if (!options) {
    std::cerr << "contact-atlas: " << error.toStdString() << "\n";
    return 2;
  }
  catlas::ui::MainWindow window;
  window.show();
  catlas::ui::settleWindow(100);
  const int code = catlas::ui::applyGuiOptions(window, *options);
  if (!options->screenshot.isEmpty()) return code;
  return QApplication::exec();
}
