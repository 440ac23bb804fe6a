#version 330 core
// Glyph quads: the straight-alpha vertex colour times the atlas' 8-bit coverage.
in vec4 vEdges;  // xy: atlas UV
in vec4 vColor;
uniform sampler2D uAtlas;
out vec4 fragColor;

void main() {
  fragColor = vec4(vColor.rgb, vColor.a * texture(uAtlas, vEdges.xy).r);
}
