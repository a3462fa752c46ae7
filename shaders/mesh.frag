#version 330 core
// Blinn-Phong with one key light, a sky/ground hemisphere ambient and a soft specular
// highlight; two-sided so open or flipped faces still read as lit.

in vec3 worldPosition;
in vec3 worldNormal;
in vec4 surfaceColour;

uniform vec3 eyePosition;
uniform vec3 lightDirection;  // towards the light, unit length

out vec4 fragmentColour;

void main() {
  vec3 normal = normalize(worldNormal);
  vec3 toEye = normalize(eyePosition - worldPosition);
  if (dot(normal, toEye) < 0.0) normal = -normal;
  float diffuse = max(dot(normal, lightDirection), 0.0);
  float hemisphere = 0.5 + 0.5 * normal.y;
  vec3 halfway = normalize(lightDirection + toEye);
  float specular = 0.22 * pow(max(dot(normal, halfway), 0.0), 48.0);
  vec3 lit = surfaceColour.rgb * (0.28 + 0.17 * hemisphere + 0.62 * diffuse) + vec3(specular);
  fragmentColour = vec4(min(lit, vec3(1.0)), surfaceColour.a);
}
