#pragma once
// Unit meshes the renderer instances for every primitive: a cube of half extent 1, a
// sphere of radius 1, and a capped cylinder of radius 1 from y = 0 to y = 1. Each
// vertex has a position and a normal; scaling a mesh along its own axes keeps these
// normals right, so the shader needs only the instance's rotation to turn them.

#include <cstdint>
#include <vector>

namespace tether::render {

struct MeshData {
  std::vector<float> vertices;  // x, y, z, nx, ny, nz per vertex
  std::vector<std::uint32_t> indices;
};

MeshData unitCube();
MeshData unitSphere(int stacks, int slices);
MeshData unitCylinder(int slices);

}  // namespace tether::render
