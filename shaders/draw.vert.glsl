#version 330 core
// The vertex shader of engine::Renderer, for shapes and text. Positions are screen pixels
// (top-left origin, y down); framebuffer row 0 is the top row, so readback needs no flip and
// the window blit flips.
layout(location = 0) in vec2 aPos;
layout(location = 1) in vec2 aUv;    // text: atlas UV; shapes: distances to the side edges
layout(location = 2) in vec4 aColor;
layout(location = 3) in vec2 aEnds;  // shapes: distances to the end edges
uniform vec2 uViewport;  // framebuffer size in pixels
out vec4 vEdges;
out vec4 vColor;

void main() {
  vEdges = vec4(aUv, aEnds);
  vColor = aColor;
  gl_Position = vec4(aPos / uViewport * 2.0 - 1.0, 0.0, 1.0);
}
