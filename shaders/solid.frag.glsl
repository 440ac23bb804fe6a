#version 330 core
// Shapes: the straight-alpha vertex colour; edges are anti-aliased by the feather vertices
// (alpha 0 on the outer ring), so no texture is sampled.
in vec4 vColor;
out vec4 fragColor;

void main() {
  fragColor = vColor;
}
