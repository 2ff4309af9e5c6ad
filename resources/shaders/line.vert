#version 330 core
// Edges and contact segments: polyline points in the object's frame.
layout(location = 0) in vec3 position;
uniform mat4 mvp;
void main() {
  gl_Position = mvp * vec4(position, 1.0);
}
