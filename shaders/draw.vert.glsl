#version 330 core
// The vertex shader of engine::Renderer, for shapes and text. Positions are screen pixels
// (top-left origin, y down); framebuffer row 0 is the top row, so readback needs no flip and
// the window blit flips.
layout(location = 0) in vec2 aPos;
layout(location = 1) in vec2 aUv;
layout(location = 2) in vec4 aColor;
uniform vec2 uViewport;  // framebuffer size in pixels
out vec2 vUv;
out vec4 vColor;

void main() {
  vUv = aUv;
  vColor = aColor;
  gl_Position = vec4(aPos / uViewport * 2.0 - 1.0, 0.0, 1.0);
}
