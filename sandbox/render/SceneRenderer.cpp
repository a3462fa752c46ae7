#include "sandbox/render/SceneRenderer.h"

#include <cmath>

#include "sandbox/render/Meshes.h"

namespace tether::render {

namespace {

// Per instance: axis x, axis y, axis z, scale, translation (3 floats each), colour (4).
constexpr int instanceFloats = 19;

void appendInstance(std::vector<float>& out, const Mat3& rotation, const Vec3& scale,
                    const Vec3& translation, const Colour& colour) {
  for (int column = 0; column < 3; ++column) {
    out.insert(out.end(), {rotation(0, column), rotation(1, column), rotation(2, column)});
  }
  out.insert(out.end(), {scale.x(), scale.y(), scale.z(), translation.x(), translation.y(), translation.z(),
                         colour.r, colour.g, colour.b, colour.a});
}

// A rotation whose y column is the unit vector axis (the cylinder mesh runs along y).
Mat3 rotationAlong(const Vec3& axis) {
  const Vec3 helper = std::abs(axis.x()) < 0.9f ? Vec3::UnitX() : Vec3::UnitZ();
  const Vec3 x = helper.cross(axis).normalized().cross(axis).normalized();
  Mat3 r;
  r.col(0) = x;
  r.col(1) = axis;
  r.col(2) = x.cross(axis);
  return r;
}

void appendLine(std::vector<float>& out, const Vec3& a, const Vec3& b, const Colour& c) {
  out.insert(out.end(), {a.x(), a.y(), a.z(), c.r, c.g, c.b, c.a, b.x(), b.y(), b.z(), c.r, c.g, c.b, c.a});
}

}  // namespace

SceneRenderer::SceneRenderer()
    : meshProgram_("mesh.vert", "mesh.frag"), lineProgram_("line.vert", "line.frag") {
  cube_ = makeMesh(unitCube());
  // Two levels of detail: llvmpipe transforms vertices on the CPU, and the many small
  // spheres (anchors, round tube ends) need few of them.
  fineSphere_ = makeMesh(unitSphere(24, 48));
  coarseSphere_ = makeMesh(unitSphere(8, 16));
  cylinder_ = makeMesh(unitCylinder(24));
  glGenVertexArrays(1, &lineArray_);
  glGenBuffers(1, &lineBuffer_);
  glBindVertexArray(lineArray_);
  glBindBuffer(GL_ARRAY_BUFFER, lineBuffer_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 7 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, 7 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
  glBindVertexArray(0);
}

SceneRenderer::~SceneRenderer() {
  for (Mesh* mesh : {&cube_, &fineSphere_, &coarseSphere_, &cylinder_}) {
    glDeleteVertexArrays(1, &mesh->vertexArray);
    GLuint buffers[] = {mesh->vertexBuffer, mesh->indexBuffer, mesh->instanceBuffer};
    glDeleteBuffers(3, buffers);
  }
  glDeleteVertexArrays(1, &lineArray_);
  glDeleteBuffers(1, &lineBuffer_);
}

SceneRenderer::Mesh SceneRenderer::makeMesh(const MeshData& data) {
  Mesh mesh;
  mesh.indexCount = GLsizei(data.indices.size());
  glGenVertexArrays(1, &mesh.vertexArray);
  glBindVertexArray(mesh.vertexArray);
  glGenBuffers(1, &mesh.vertexBuffer);
  glBindBuffer(GL_ARRAY_BUFFER, mesh.vertexBuffer);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.vertices.size() * sizeof(float)), data.vertices.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
  glGenBuffers(1, &mesh.indexBuffer);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh.indexBuffer);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(data.indices.size() * sizeof(std::uint32_t)),
               data.indices.data(), GL_STATIC_DRAW);
  glGenBuffers(1, &mesh.instanceBuffer);
  glBindBuffer(GL_ARRAY_BUFFER, mesh.instanceBuffer);
  const GLsizei stride = instanceFloats * sizeof(float);
  const GLint sizes[] = {3, 3, 3, 3, 3, 4};
  size_t offset = 0;
  for (GLuint i = 0; i < 6; ++i) {
    glEnableVertexAttribArray(2 + i);
    glVertexAttribPointer(2 + i, sizes[i], GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offset * sizeof(float)));
    glVertexAttribDivisor(2 + i, 1);
    offset += size_t(sizes[i]);
  }
  glBindVertexArray(0);
  return mesh;
}

void SceneRenderer::drawInstances(const Mesh& mesh, const std::vector<float>& instances) {
  if (instances.empty()) return;
  glBindVertexArray(mesh.vertexArray);
  glBindBuffer(GL_ARRAY_BUFFER, mesh.instanceBuffer);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(instances.size() * sizeof(float)), instances.data(), GL_STREAM_DRAW);
  glDrawElementsInstanced(GL_TRIANGLES, mesh.indexCount, GL_UNSIGNED_INT, nullptr,
                          GLsizei(instances.size() / instanceFloats));
}

void SceneRenderer::drawGrid(const Grid& grid, const Eigen::Matrix4f& viewProjection) {
  lineVertices_.clear();
  const Colour minor{0.76f, 0.79f, 0.83f, 1.0f}, axis{0.52f, 0.56f, 0.62f, 1.0f};
  const int lines = int(std::lround(grid.halfExtent / grid.spacing));
  for (int i = -lines; i <= lines; ++i) {
    const float offset = float(i) * grid.spacing;
    const float u = grid.centre.x() + offset;
    const float v = (grid.dimension == 2 ? grid.centre.y() : grid.centre.z()) + offset;
    const float uLow = grid.centre.x() - grid.halfExtent, uHigh = grid.centre.x() + grid.halfExtent;
    const float vLow = (grid.dimension == 2 ? grid.centre.y() : grid.centre.z()) - grid.halfExtent;
    const float vHigh = vLow + 2.0f * grid.halfExtent;
    const Colour& cu = std::abs(u) < 0.5f * grid.spacing ? axis : minor;
    const Colour& cv = std::abs(v) < 0.5f * grid.spacing ? axis : minor;
    if (grid.dimension == 2) {
      appendLine(lineVertices_, Vec3(u, vLow, grid.level), Vec3(u, vHigh, grid.level), cu);
      appendLine(lineVertices_, Vec3(uLow, v, grid.level), Vec3(uHigh, v, grid.level), cv);
    } else {
      appendLine(lineVertices_, Vec3(u, grid.level, vLow), Vec3(u, grid.level, vHigh), cu);
      appendLine(lineVertices_, Vec3(uLow, grid.level, v), Vec3(uHigh, grid.level, v), cv);
    }
  }
  lineProgram_.use();
  glUniformMatrix4fv(lineProgram_.uniform("viewProjection"), 1, GL_FALSE, viewProjection.data());
  glBindVertexArray(lineArray_);
  glBindBuffer(GL_ARRAY_BUFFER, lineBuffer_);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(lineVertices_.size() * sizeof(float)), lineVertices_.data(), GL_STREAM_DRAW);
  glDrawArrays(GL_LINES, 0, GLsizei(lineVertices_.size() / 7));
}

void SceneRenderer::draw(const DrawList& list, const Grid& grid, const Camera& camera, int width, int height) {
  const Eigen::Matrix4f viewProjection = camera.viewProjection(float(width) / float(height));
  glViewport(0, 0, width, height);
  glClearColor(0.93f, 0.94f, 0.96f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glEnable(GL_MULTISAMPLE);

  const auto clearInstances = [&] {
    cubeInstances_.clear();
    fineSphereInstances_.clear();
    coarseSphereInstances_.clear();
    cylinderInstances_.clear();
  };
  clearInstances();
  // A sphere under about 10 pixels across gets the coarse mesh.
  const float pixelsPerMetreAtUnitDistance =
      float(height) / (camera.orthographic ? camera.orthoHeight : 2.0f * std::tan(0.5f * camera.fovYDegrees * 3.14159265f / 180.0f));
  const Eigen::Vector3f eye = camera.eye();
  auto addSphere = [&](const Vec3& centre, float radius, const Colour& colour) {
    const float distance = camera.orthographic ? 1.0f : std::max((centre - eye).norm(), 1e-6f);
    const bool small = 2.0f * radius * pixelsPerMetreAtUnitDistance / distance < 10.0f;
    appendInstance(small ? coarseSphereInstances_ : fineSphereInstances_, Mat3::Identity(), Vec3::Constant(radius), centre, colour);
  };
  const auto addTubes = [&](const std::vector<Tube>& tubes) {
    for (const Tube& tube : tubes) {
      const Vec3 span = tube.to - tube.from;
      const float length = span.norm();
      if (length > 1e-7f) {
        appendInstance(cylinderInstances_, rotationAlong(span / length), Vec3(tube.radius, length, tube.radius),
                       tube.from, tube.colour);
      }
      if (tube.roundEnds) {
        for (const Vec3& end : {tube.from, tube.to}) addSphere(end, tube.radius, tube.colour);
      }
    }
  };
  for (const SolidBox& box : list.boxes) appendInstance(cubeInstances_, box.rotation, box.halfExtents, box.centre, box.colour);
  for (const SolidSphere& s : list.spheres) addSphere(s.centre, s.radius, s.colour);
  addTubes(list.tubes);

  if (grid.visible) {
    // In 3D a light ground plane just under the grid lines.
    if (grid.dimension == 3) {
      const float thickness = 0.001f * grid.halfExtent;
      appendInstance(cubeInstances_, Mat3::Identity(), Vec3(grid.halfExtent, thickness, grid.halfExtent),
                     Vec3(grid.centre.x(), grid.level - 2.0f * thickness, grid.centre.z()),
                     Colour{0.84f, 0.86f, 0.88f, 1.0f});
    }
    drawGrid(grid, viewProjection);
  }

  meshProgram_.use();
  glUniformMatrix4fv(meshProgram_.uniform("viewProjection"), 1, GL_FALSE, viewProjection.data());
  glUniform3f(meshProgram_.uniform("eyePosition"), eye.x(), eye.y(), eye.z());
  // Key light from over the viewer's left shoulder, a little above.
  const Eigen::Matrix4f view = camera.view();
  const Eigen::Vector3f right = view.block<1, 3>(0, 0).transpose(), up = view.block<1, 3>(1, 0).transpose(),
                        back = view.block<1, 3>(2, 0).transpose();
  const Eigen::Vector3f light = (-0.45f * right + 0.6f * up + 0.8f * back + 0.4f * Eigen::Vector3f::UnitY()).normalized();
  glUniform3f(meshProgram_.uniform("lightDirection"), light.x(), light.y(), light.z());
  const auto drawAll = [&] {
    drawInstances(cube_, cubeInstances_);
    drawInstances(fineSphere_, fineSphereInstances_);
    drawInstances(coarseSphere_, coarseSphereInstances_);
    drawInstances(cylinder_, cylinderInstances_);
  };
  drawAll();
  // The front layer: depth cleared, so it shows through whatever is in front of it.
  if (!list.frontSpheres.empty() || !list.frontTubes.empty()) {
    clearInstances();
    for (const SolidSphere& s : list.frontSpheres) addSphere(s.centre, s.radius, s.colour);
    addTubes(list.frontTubes);
    glClear(GL_DEPTH_BUFFER_BIT);
    drawAll();
  }
  glBindVertexArray(0);
}

}  // namespace tether::render
