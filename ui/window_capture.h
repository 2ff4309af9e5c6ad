#pragma once
// A picture of a whole window for --screenshot and File > Save screenshot: QWidget::grab() with the
// framebuffer of every QOpenGLWidget inside composited in at its place, so the 3D view is never black.
#include <QImage>

class QWidget;

namespace catlas::ui {

QImage captureWindow(QWidget* window);

}  // namespace catlas::ui
