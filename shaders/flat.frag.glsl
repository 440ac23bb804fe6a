#version 330 core
// Fills: the straight-alpha vertex colour; their edges are feathered through the vertex alpha
// (alpha 0 on the outer ring), so nothing else is read per fragment.
in vec4 vColor;
out vec4 fragColor;

void main() {
  fragColor = vColor;
}
