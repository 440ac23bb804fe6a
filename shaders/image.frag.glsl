#version 330 core
// Images (heat maps): the vertex colour (a tint, usually white) times the texel, sampled
// nearest so that every texel is a sharp cell.
in vec4 vEdges;  // xy: image UV
in vec4 vColor;
uniform sampler2D uImage;
out vec4 fragColor;

void main() {
  fragColor = vColor * texture(uImage, vEdges.xy);
}
