#version 330 core
// Every shape but text and images, in one program so that a frame needs few draw calls (each
// costs llvmpipe about as much as a thousand small triangles). The straight-alpha vertex colour
// times a coverage from vEdges, in feathers:
// - vEdges.w >= 0: distances to the four edges of a quad (lines, stroked paths, arrow heads);
//   coverage min(x, y, z, w). Fills feathered through vertex alpha pass large distances.
// - vEdges.w < 0: a capsule (a disc when its core has length 0): x along and y across its core
//   segment from the midpoint, z half the core's length, -w - 1 the radius.
in vec4 vEdges;
in vec4 vColor;
out vec4 fragColor;

void main() {
  float edges = min(min(vEdges.x, vEdges.y), min(vEdges.z, vEdges.w));
  vec2 q = vec2(max(abs(vEdges.x) - vEdges.z, 0.0), vEdges.y);
  float round = -vEdges.w - 1.0 - length(q) + 0.5;
  float coverage = clamp(vEdges.w < 0.0 ? round : edges, 0.0, 1.0);
  fragColor = vec4(vColor.rgb, vColor.a * coverage);
}
