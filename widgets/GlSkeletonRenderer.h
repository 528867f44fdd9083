#pragma once

#include <Eigen/Core>
#include <QOpenGLBuffer>
#include <QOpenGLFunctions>
#include <QOpenGLShaderProgram>
#include <QOpenGLVertexArrayObject>

#include <vector>

class QColor;

namespace ms {

class SkeletonFigure;
struct LimbMesh;
class OrbitCamera;

// What the OpenGL viewport draws with, and how: its shader programs and the unit meshes of
// every limb and joint (LimbMeshes), and the passes of a frame, back to front: the background
// gradient, the floor (grid, the body's shadow, a spot under each foot and a ring under one
// that stands), and the figure as lit tapered limbs and joint spheres. Every call wants the
// view's context current.
class GlSkeletonRenderer : protected QOpenGLFunctions
{
public:
    // Compiles the programs and uploads the meshes.
    void initialize();
    // Frees the buffers, which belong to the context.
    void destroy();

    void drawBackground();
    // shadows: the figure is posed, and its shadow and foot spots are drawn.
    void drawFloor(const Eigen::Matrix4f &viewProjection, const SkeletonFigure &figure, bool grid,
                   bool shadows);
    // A path over the floor (x, z in the figure's units) as a line of dots on it.
    void drawFloorPath(const Eigen::Matrix4f &viewProjection, const SkeletonFigure &figure,
                       const std::vector<Eigen::Vector2d> &path, const QColor &color);
    void drawFigure(const Eigen::Matrix4f &viewProjection, const OrbitCamera &camera,
                    const SkeletonFigure &figure);

private:
    int upload(QOpenGLVertexArrayObject &vao, QOpenGLBuffer &vertices, QOpenGLBuffer &indices,
               const LimbMesh &mesh);
    void drawSphere(const Eigen::Vector3d &center, double radius, const QColor &color,
                    float glow = 0);
    void drawDisc(const Eigen::Vector3d &center, double radiusX, double radiusZ,
                  const QColor &color, bool ring);

    QOpenGLShaderProgram m_lit, m_background, m_grid, m_disc;
    QOpenGLVertexArrayObject m_tubeVao, m_sphereVao, m_quadVao, m_emptyVao;
    QOpenGLBuffer m_tubeVertices{QOpenGLBuffer::VertexBuffer},
        m_tubeIndices{QOpenGLBuffer::IndexBuffer}, m_sphereVertices{QOpenGLBuffer::VertexBuffer},
        m_sphereIndices{QOpenGLBuffer::IndexBuffer}, m_quadVertices{QOpenGLBuffer::VertexBuffer};
    int m_tubeIndexCount = 0, m_sphereIndexCount = 0;
};

} // namespace ms
