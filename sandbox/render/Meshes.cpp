#include "sandbox/render/Meshes.h"

#include <cmath>

namespace tether::render {

namespace {

constexpr float pi = 3.14159265358979f;

void addVertex(MeshData& mesh, float x, float y, float z, float nx, float ny, float nz) {
  mesh.vertices.insert(mesh.vertices.end(), {x, y, z, nx, ny, nz});
}

std::uint32_t vertexCount(const MeshData& mesh) { return std::uint32_t(mesh.vertices.size() / 6); }

}  // namespace

MeshData unitCube() {
  MeshData mesh;
  // One face per axis and sign, four vertices each so every face has its own normal.
  for (int axis = 0; axis < 3; ++axis) {
    for (float sign : {-1.0f, 1.0f}) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const std::uint32_t first = vertexCount(mesh);
      for (int corner = 0; corner < 4; ++corner) {
        float p[3], n[3] = {0, 0, 0};
        p[axis] = sign;
        p[u] = (corner == 1 || corner == 2) ? 1.0f : -1.0f;
        p[v] = (corner >= 2) ? 1.0f : -1.0f;
        n[axis] = sign;
        addVertex(mesh, p[0], p[1], p[2], n[0], n[1], n[2]);
      }
      // Counter-clockwise seen from outside the face.
      if (sign > 0) mesh.indices.insert(mesh.indices.end(), {first, first + 1, first + 2, first, first + 2, first + 3});
      else mesh.indices.insert(mesh.indices.end(), {first, first + 2, first + 1, first, first + 3, first + 2});
    }
  }
  return mesh;
}

MeshData unitSphere(int stacks, int slices) {
  MeshData mesh;
  for (int i = 0; i <= stacks; ++i) {
    const float polar = pi * float(i) / float(stacks);
    for (int j = 0; j <= slices; ++j) {
      const float azimuth = 2.0f * pi * float(j) / float(slices);
      const float x = std::sin(polar) * std::cos(azimuth), y = std::cos(polar),
                  z = -std::sin(polar) * std::sin(azimuth);
      addVertex(mesh, x, y, z, x, y, z);
    }
  }
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const std::uint32_t a = std::uint32_t(i * (slices + 1) + j), b = a + std::uint32_t(slices + 1);
      mesh.indices.insert(mesh.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  }
  return mesh;
}

MeshData unitCylinder(int slices) {
  MeshData mesh;
  for (int j = 0; j <= slices; ++j) {
    const float azimuth = 2.0f * pi * float(j) / float(slices);
    const float x = std::cos(azimuth), z = -std::sin(azimuth);
    addVertex(mesh, x, 0.0f, z, x, 0.0f, z);
    addVertex(mesh, x, 1.0f, z, x, 0.0f, z);
  }
  for (int j = 0; j < slices; ++j) {
    const std::uint32_t a = std::uint32_t(2 * j);
    mesh.indices.insert(mesh.indices.end(), {a, a + 2, a + 1, a + 1, a + 2, a + 3});
  }
  // Flat caps at both ends (a fan around a centre vertex).
  for (float y : {0.0f, 1.0f}) {
    const float ny = y > 0.5f ? 1.0f : -1.0f;
    const std::uint32_t centre = vertexCount(mesh);
    addVertex(mesh, 0.0f, y, 0.0f, 0.0f, ny, 0.0f);
    for (int j = 0; j <= slices; ++j) {
      const float azimuth = 2.0f * pi * float(j) / float(slices);
      addVertex(mesh, std::cos(azimuth), y, -std::sin(azimuth), 0.0f, ny, 0.0f);
    }
    for (int j = 0; j < slices; ++j) {
      const std::uint32_t a = centre + 1 + std::uint32_t(j);
      if (ny > 0) mesh.indices.insert(mesh.indices.end(), {centre, a, a + 1});
      else mesh.indices.insert(mesh.indices.end(), {centre, a + 1, a});
    }
  }
  return mesh;
}

}  // namespace tether::render
