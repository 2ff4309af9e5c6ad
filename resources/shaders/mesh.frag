#version 330 core
// Two-sided head-light shading, semi-transparent (alpha from the colour): both objects stay visible
// through each other, as in the paper's figures.
in vec3 viewNormal;
in vec3 viewPosition;
uniform vec4 color;
out vec4 fragColor;
void main() {
  vec3 n = normalize(viewNormal);
  vec3 toEye = normalize(-viewPosition);
  float facing = abs(dot(n, toEye));
  float diffuse = 0.35 + 0.65 * facing;
  float specular = 0.25 * pow(facing, 48.0);
  fragColor = vec4(color.rgb * diffuse + vec3(specular), color.a);
}
