#pragma once
// Process-wide set-up shared by contact-atlas and the GUI tests: the OpenGL 3.3 core surface format
// (must precede QApplication), the application names QSettings uses, and the compiled-in resources
// (shaders, icon) of the static catlas_ui library.
namespace catlas::ui {

void setDefaultSurfaceFormat();
void initApplication();  // after QApplication exists

}  // namespace catlas::ui
