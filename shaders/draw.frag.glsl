#version 330 core
// Straight-alpha colour times atlas coverage: glyph texels for text, a full-coverage texel for
// everything else (its edges are feathered through the vertex alpha).
in vec2 vUv;
in vec4 vColor;
uniform sampler2D uAtlas;
out vec4 fragColor;

void main() {
  fragColor = vec4(vColor.rgb, vColor.a * texture(uAtlas, vUv).r);
}
