#version 450 core
// Display pass, vertex stage: one triangle covering the viewport, from gl_VertexID alone (no buffers).

void main() {
  const vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));  // (0,0) (2,0) (0,2)
  gl_Position = vec4(2.0 * corner - 1.0, 0.0, 1.0);
}
