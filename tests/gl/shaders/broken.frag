#version 330 core
#include "broken_include.glsl"
out vec4 color;
void main() { color = vec4(brokenHelper(1.0)); }
