#version 450 core
// The fill-rate baseline of the benchmarks: glass.vert's geometry and camera with nothing else, drawn
// with passthrough.frag (vitrail bench render, tests/bench/bench_render.cpp).

layout(location = 0) in vec3 a_position;  // world ENU metres (RenderVertex, offset 0)

layout(location = VITRAIL_LOC_BASELINE_VIEW_PROJECTION) uniform mat4 u_view_projection;  // 0-2 are passthrough.frag's

void main() {
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
