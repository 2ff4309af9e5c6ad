#version 330 core
// Contact points and picked vertices, drawn as round dots pointSize pixels wide.
layout(location = 0) in vec3 position;
uniform mat4 mvp;
uniform float pointSize;
void main() {
  gl_Position = mvp * vec4(position, 1.0);
  gl_PointSize = pointSize;
}
