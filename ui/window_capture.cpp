#include "window_capture.h"

#include <QOpenGLWidget>
#include <QPainter>
#include <QPixmap>
#include <QWidget>

namespace catlas::ui {

QImage captureWindow(QWidget* window) {
  QImage image = window->grab().toImage().convertToFormat(QImage::Format_RGB32);
  QPainter painter(&image);
  for (QOpenGLWidget* gl : window->findChildren<QOpenGLWidget*>()) {
    if (!gl->isVisible()) continue;
    const QImage frame = gl->grabFramebuffer();
    const QRect target(gl->mapTo(window, QPoint(0, 0)), gl->size());
    painter.drawImage(target, frame);
  }
  return image;
}

}  // namespace catlas::ui
