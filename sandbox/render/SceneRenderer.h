#pragma once
// Draws a DrawList with OpenGL 3.3 core into the bound framebuffer: instanced lit
// meshes for boxes, spheres and tubes, and unlit lines for the ground grid. One code
// path for off-screen and window contexts. Text (labels, legend, overlay) is drawn on
// top by TextLayer.

#include <glad/gl.h>

#include <vector>

#include "sandbox/render/Camera.h"
#include "sandbox/render/DrawList.h"
#include "sandbox/render/ShaderProgram.h"

namespace tether::render {

class SceneRenderer {
 public:
  SceneRenderer();  // needs a current context with GL functions loaded
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;
  ~SceneRenderer();

  void draw(const DrawList& list, const Grid& grid, const Camera& camera, int width, int height);

 private:
  struct Mesh {
    GLuint vertexArray = 0, vertexBuffer = 0, indexBuffer = 0, instanceBuffer = 0;
    GLsizei indexCount = 0;
  };
  Mesh makeMesh(const struct MeshData& data);
  void drawInstances(const Mesh& mesh, const std::vector<float>& instances);
  void drawGrid(const Grid& grid, const Eigen::Matrix4f& viewProjection);

  ShaderProgram meshProgram_;
  ShaderProgram lineProgram_;
  Mesh cube_, fineSphere_, coarseSphere_, cylinder_;
  GLuint lineArray_ = 0, lineBuffer_ = 0;
  // Per-frame instance data, kept to reuse their memory.
  std::vector<float> cubeInstances_, fineSphereInstances_, coarseSphereInstances_, cylinderInstances_, lineVertices_;
};

}  // namespace tether::render
