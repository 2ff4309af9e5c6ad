#version 330 core
// Faces of the two objects: positions in the object's frame, exact outward normals from core.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 mvp;
uniform mat4 modelView;
uniform mat3 normalMatrix;
out vec3 viewNormal;
out vec3 viewPosition;
void main() {
  viewNormal = normalMatrix * normal;
  viewPosition = (modelView * vec4(position, 1.0)).xyz;
  gl_Position = mvp * vec4(position, 1.0);
}
