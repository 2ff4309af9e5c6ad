#version 330 core
// Wide lines in a core profile: each segment becomes a screen-aligned quad lineWidth pixels wide.
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
uniform vec2 viewport;   // in device pixels
uniform float lineWidth; // in device pixels
void main() {
  vec4 p0 = gl_in[0].gl_Position;
  vec4 p1 = gl_in[1].gl_Position;
  if (p0.w <= 0.0 || p1.w <= 0.0) return;
  vec2 s0 = p0.xy / p0.w * viewport * 0.5;
  vec2 s1 = p1.xy / p1.w * viewport * 0.5;
  vec2 dir = s1 - s0;
  dir = length(dir) < 1e-6 ? vec2(1.0, 0.0) : normalize(dir);
  vec2 offset = vec2(-dir.y, dir.x) * (lineWidth * 0.5) / (viewport * 0.5);
  gl_Position = vec4(p0.xy + offset * p0.w, p0.zw); EmitVertex();
  gl_Position = vec4(p0.xy - offset * p0.w, p0.zw); EmitVertex();
  gl_Position = vec4(p1.xy + offset * p1.w, p1.zw); EmitVertex();
  gl_Position = vec4(p1.xy - offset * p1.w, p1.zw); EmitVertex();
  EndPrimitive();
}
