#version 330 core
// Unlit coloured lines: the ground grid and its axes.

layout(location = 0) in vec3 vertexPosition;
layout(location = 1) in vec4 vertexColour;

uniform mat4 viewProjection;

out vec4 lineColour;

void main() {
  lineColour = vertexColour;
  gl_Position = viewProjection * vec4(vertexPosition, 1.0);
}
