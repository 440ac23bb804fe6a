#version 330 core
// Lines: the straight-alpha vertex colour times the coverage given by the distances (in
// feathers) to the quad's four edges; parts feathered through vertex alpha (caps, arrow
// heads) pass large distances.
in vec4 vEdges;
in vec4 vColor;
out vec4 fragColor;

void main() {
  float coverage = clamp(min(min(vEdges.x, vEdges.y), min(vEdges.z, vEdges.w)), 0.0, 1.0);
  fragColor = vec4(vColor.rgb, vColor.a * coverage);
}
