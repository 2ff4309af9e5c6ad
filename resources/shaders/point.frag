#version 330 core
uniform vec4 color;
out vec4 fragColor;
void main() {
  vec2 c = gl_PointCoord * 2.0 - 1.0;
  float r = dot(c, c);
  if (r > 1.0) discard;
  fragColor = vec4(r > 0.55 ? color.rgb * 0.45 : color.rgb, color.a);
}
