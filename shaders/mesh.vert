#version 330 core
// Instanced solid: a unit mesh (cube, sphere or cylinder) placed by a rotation, a scale
// along the mesh's own axes and a translation. Scaling along the mesh's axes keeps its
// axis-aligned or radial normals right, so normals only need the rotation.

layout(location = 0) in vec3 vertexPosition;
layout(location = 1) in vec3 vertexNormal;
layout(location = 2) in vec3 instanceAxisX;
layout(location = 3) in vec3 instanceAxisY;
layout(location = 4) in vec3 instanceAxisZ;
layout(location = 5) in vec3 instanceScale;
layout(location = 6) in vec3 instanceTranslation;
layout(location = 7) in vec4 instanceColour;

uniform mat4 viewProjection;

out vec3 worldPosition;
out vec3 worldNormal;
out vec4 surfaceColour;

void main() {
  mat3 rotation = mat3(instanceAxisX, instanceAxisY, instanceAxisZ);
  worldPosition = rotation * (vertexPosition * instanceScale) + instanceTranslation;
  worldNormal = rotation * vertexNormal;
  surfaceColour = instanceColour;
  gl_Position = viewProjection * vec4(worldPosition, 1.0);
}
